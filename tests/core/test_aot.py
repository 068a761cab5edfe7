"""The prebuilt batched kernel (core.aot) against numba's own."""

import os
import subprocess
import sys
import tempfile
import threading
import time
import warnings
from pathlib import Path

import numpy as np
import pytest
from test_batch import ALL_STATUSES, NO_ABORT, SOLVERS

from spinup_cli.config.load import parse_config
from spinup_cli.core import aot
from spinup_cli.core.batch import integrate_points
from spinup_cli.core.outputs import REAL_OUTPUTS
from spinup_cli.core.types import solver_table
from spinup_cli.solve.model import landing_model, solver_settings


def pycc_compiler_check():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # pycc's pending-deprecation notice
        from numba.pycc.platform import external_compiler_works
    return external_compiler_works


@pytest.fixture(scope="module")
def prebuilt():
    """The prebuilt function, built here if this machine has none yet."""
    kernel = aot.batch_kernel()
    state = aot.status()
    if state.startswith("failed") and not pycc_compiler_check()():
        pytest.skip(f"no working C compiler to build the prebuilt module: {state}")
    assert state == "built", state
    assert kernel is not integrate_points
    return kernel


def landings(n, seed):
    p = landing_model(parse_config('[model]\nfriction_limit = "none"\n'))
    rng = np.random.default_rng(seed)
    speeds = rng.uniform(60, 100, n)
    sinks = rng.uniform(0.5, 3.0, n)
    omega0s = rng.uniform(0.0, 1.1, n) * speeds / p.static_radius
    return p, speeds, sinks, omega0s


def solve(kernel, p, solver, speeds, sinks, omega0s, width):
    n = speeds.shape[0]
    real, ints = np.empty((n, len(REAL_OUTPUTS))), np.empty((n, 3), dtype=np.int64)
    which = np.zeros(n, dtype=np.int64)
    kernel(p, solver_table([solver]), which, speeds, sinks, omega0s, real, ints, width, NO_ABORT)
    return real, ints


@pytest.mark.parametrize("width", [1, 8, 64])
def test_prebuilt_kernel_computes_numba_kernels_bits(prebuilt, width):
    p, speeds, sinks, omega0s = landings(70, 3)
    statuses, steps = set(), set()
    for text in SOLVERS:  # adaptive, fixed, tight, finishing early, failing, running away
        solver = solver_settings(parse_config(text))
        real, ints = solve(prebuilt, p, solver, speeds, sinks, omega0s, width)
        ref_real, ref_ints = solve(integrate_points, p, solver, speeds, sinks, omega0s, width)
        assert np.array_equal(real.view(np.int64), ref_real.view(np.int64)), text  # NaNs too
        assert np.array_equal(ints, ref_ints), text
        statuses.update(ints[:, 2].tolist())
        steps.update(ints[:, 0].tolist())
    assert statuses == ALL_STATUSES
    assert len(steps) > 10


def test_prebuilt_kernel_releases_the_gil(prebuilt):
    # While a thread is inside the kernel this thread keeps running Python; a
    # kernel that held the GIL would leave it no turn until the kernel returned.
    p, speeds, sinks, omega0s = landings(2000, 5)
    solver = solver_settings(parse_config(""))
    window = []

    def work():
        window.append(time.perf_counter())
        solve(prebuilt, p, solver, speeds, sinks, omega0s, 64)
        window.append(time.perf_counter())

    thread = threading.Thread(target=work)
    turns = []
    thread.start()
    while thread.is_alive():
        turns.append(time.perf_counter())
    thread.join()
    start, stop = window
    middle = (start + 0.25 * (stop - start), start + 0.75 * (stop - start))
    assert any(middle[0] < t < middle[1] for t in turns), (stop - start, len(turns))


def test_warm_sweep_does_not_import_numba(prebuilt, tmp_path):
    args = ["sweep", "configs/table3.toml", "--output", str(tmp_path / "t.parquet"), "--quiet"]
    code = (
        "import sys\nfrom spinup_cli.cli import main\n"
        f"try:\n    main({args!r})\nexcept SystemExit as exit:\n    assert not exit.code, exit\n"
        "print('numba' in sys.modules)"
    )
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=300
    )
    assert done.stdout.splitlines()[-1] == "False", done.stdout + done.stderr


def test_sweep_files_are_the_same_from_either_kernel(prebuilt, tmp_path):
    files = {}
    for choice in ("1", "0"):
        files[choice] = tmp_path / f"aot-{choice}.parquet"
        args = ["sweep", "configs/table3.toml", "--output", str(files[choice]), "--quiet"]
        subprocess.run(
            [sys.executable, "-m", "spinup_cli", *args],
            env={**os.environ, "SPINUP_AOT": choice},
            check=True,
            timeout=300,
        )
    assert files["1"].read_bytes() == files["0"].read_bytes()


@pytest.fixture
def module_in(monkeypatch, tmp_path):
    """The prebuilt module's place moved into tmp_path."""
    path = tmp_path / "aot-key" / aot.module_path().name
    monkeypatch.setattr(aot, "module_path", lambda fields=(): path)
    return path


@pytest.mark.parametrize("checked", [False, True], ids=["compiler-check-fails", "compile-fails"])
def test_a_failed_build_is_recorded_once_and_numba_runs(monkeypatch, module_in, checked):
    external_compiler_works = pycc_compiler_check()
    path = module_in
    pycc_folders = set(Path(tempfile.gettempdir()).glob("pycc-build-*"))
    # pycc checks the C compiler once per process; where that check passed
    # the build fails later, inside pycc's own temporary folder.
    external_compiler_works.cache_clear()
    if checked and not external_compiler_works():
        pytest.skip("no C compiler here to pass pycc's check")
    monkeypatch.setenv("CC", "/bin/false")  # a C compiler that cannot compile
    try:
        with pytest.warns(RuntimeWarning, match="could not be built"):
            assert aot._prebuilt() is None
    finally:
        external_compiler_works.cache_clear()
    reason = (path.parent / aot.FAILED).read_text()
    assert reason.count("\n") == 1 and "compile" in reason.lower(), reason  # one line
    assert aot.status().startswith("failed: ")
    assert [f.name for f in path.parent.iterdir()] == [aot.FAILED]  # nothing half-built
    assert set(Path(tempfile.gettempdir()).glob("pycc-build-*")) == pycc_folders

    def no_second_try(_):
        raise AssertionError("built again after a recorded failure")

    monkeypatch.setattr(aot, "_build", no_second_try)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert aot._prebuilt() is None


def test_a_module_that_does_not_load_falls_back_to_numba(module_in):
    module_in.parent.mkdir()
    module_in.write_bytes(b"not an ELF file")
    with pytest.warns(RuntimeWarning, match="could not be loaded"):
        assert aot._prebuilt() is None


def test_spinup_aot_0_keeps_to_numba(monkeypatch):
    monkeypatch.setenv("SPINUP_AOT", "0")
    assert aot.status() == "off"
    assert aot._prebuilt() is None
