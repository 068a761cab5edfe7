"""The compiled kernels are a set that does not grow: whichever parameters a
grid, a campaign or an analysis varies, its batches run in one of them, and
``spinup compile`` builds them all."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numba
import numpy as np
import pytest

from spinup_cli.config.load import parse_config
from spinup_cli.design import design_of
from spinup_cli.solve import build, kernels, points
from spinup_cli.solve.points import Problem, solve_points

from processes import alive, children, invoke, spinup

SHORT = "[solver]\nduration = 0.05\n"
# Configs that vary different sets of parameters: every one of them runs in
# the six built kernels.
VARIED = {
    "mass axis": '[sweep]\n"aircraft.mass" = [2.0e5, 2.5e5]\n',
    "three axes": (
        '[sweep]\n"friction.sigma0" = [0.8, 1.2]\n"rim.mass" = [60.0, 80.0]\n'
        '"tire.vertical_stiffness" = [1.6e6, 1.8e6]\n'
    ),
    "switch and a parameter": (
        '[aircraft]\nunsprung_mass = 8000.0\n[sweep]\n"model.vertical_load" = ["gear", "tire"]\n'
        '"friction.mu_static" = [0.8, 0.9]\n'
    ),
    "two-mass axes": (
        '[aircraft]\nunsprung_mass = 8000.0\n[model]\nvertical_load = "tire"\n'
        '[sweep]\n"aircraft.gear_damping" = [4e6, 6e6]\n"aircraft.unsprung_mass" = [7e3, 9e3]\n'
    ),
    "campaign": (
        "[campaign]\nlandings = 8\n[campaign.inputs]\n"
        '"friction.sigma1" = { distribution = "uniform", min = 0.1, max = 0.2 }\n'
        '"aircraft.gravity" = { distribution = "uniform", min = 9.7, max = 9.9 }\n'
        'sink_rate = { distribution = "uniform", min = 1.0, max = 2.0 }\n'
        '[campaign.compare]\n"model.rolling_radius" = ["dynamic", "static"]\n'
    ),
    "campaign compare gear": (
        "[aircraft]\nunsprung_mass = 8000.0\n[campaign]\nlandings = 8\n[campaign.inputs]\n"
        '"tire.mass" = { distribution = "uniform", min = 100.0, max = 120.0 }\n'
        '"friction.mu_coulomb" = { distribution = "uniform", min = 0.4, max = 0.6 }\n'
        '"rim.radius" = { distribution = "uniform", min = 0.24, max = 0.26 }\n'
        '[campaign.compare]\n"model.vertical_load" = ["gear", "tire"]\n'
    ),
    "analysis": (
        '[sensitivity]\nsamples = 2\noutputs = ["wear"]\n[sensitivity.inputs]\n'
        '"friction.stribeck_velocity" = { min = 10.0, max = 15.0 }\n'
        '"aircraft.gear_stiffness" = { min = 4e6, max = 6e6 }\n'
        '"friction.sigma2" = { min = 0.003, max = 0.005 }\n'
    ),
}


@pytest.fixture
def kernel_types(monkeypatch):
    """The numba type of every model solve_points hands a batched kernel."""
    seen = []
    real = points.integrate_batch

    def recording(model, *args):
        seen.append(numba.typeof(model))
        return real(model, *args)

    monkeypatch.setattr(points, "integrate_batch", recording)
    return seen


def built_types(base):
    return {
        numba.typeof(kernels.model_for(k, base)) for k in kernels.ALL if k.layout != "one landing"
    }


@pytest.mark.parametrize("name", VARIED)
def test_every_set_of_varied_parameters_runs_one_of_the_built_kernels(name, kernel_types):
    config = parse_config(SHORT + VARIED[name])
    problem = Problem.from_config(config)
    grid = design_of(config)
    solve_points(problem, grid.points())
    assert kernel_types  # the recording saw the calls
    allowed = {numba.typeof(kernels.model_for(k, problem.model)) for k in kernels.needed(problem)}
    assert set(kernel_types) <= allowed, name
    assert allowed <= built_types(problem.model)
    # The kernel set is the same six for any config: the types do not depend on it.
    assert built_types(problem.model) == built_types(build.baseline_model())


def test_a_varied_parameter_runs_per_lane_and_a_shared_one_on_numbers(kernel_types):
    config = parse_config(SHORT + VARIED["mass axis"])
    problem = Problem.from_config(config)
    points = design_of(config).points()
    solve_points(problem, points)  # the two masses in one batch
    solve_points(problem, {name: values[:1] for name, values in points.items()})
    per_lane, numbers = kernel_types
    assert all(isinstance(t, numba.types.Array) for t in per_lane.types if t != numba.int64)
    assert not any(isinstance(t, numba.types.Array) for t in numbers.types)


def test_per_lane_parameters_give_the_bits_of_numbers():
    """The same parameters as numbers and repeated in every lane: same bits."""
    config = parse_config(
        "[sweep]\nslip_ratio = [1.0, 0.3, 0.0]\nsink_rate = [1.0, 3.0]\n"
        "touchdown_speed = [60.0, 90.0]\n"
    )
    problem = Problem.from_config(config)
    points = design_of(config).points()
    as_numbers = solve_points(problem, points)
    # An axis of one value per point that repeats the config's: the per-lane kernel.
    mass = np.full(len(points["slip_ratio"]), problem.values["aircraft.mass"])
    mass[0] = np.nextafter(mass[0], np.inf)  # one lane apart, so that the batch varies
    per_lane = solve_points(
        Problem(problem.values, problem.model, problem.solver, ("aircraft.mass",)),
        {**points, "aircraft.mass": mass},
    )
    for name, column in as_numbers.items():
        if name != "aircraft.mass":
            assert np.array_equal(column[1:], per_lane[name][1:]), name


def test_compile_builds_every_kernel_and_then_nothing_compiles(write_config, tmp_path):
    """After `spinup compile`, runs of kinds no shipped config uses load their
    kernels: nothing said about compiling, no file added to the cache."""
    from spinup_cli.core.sources import cache_root

    done = subprocess.run(
        [sys.executable, "-m", "spinup_cli", "compile"], capture_output=True, text=True
    )
    assert done.returncode == 0, done.stderr
    assert kernels.missing(kernels.ALL, build.baseline_model()) == ()
    before = sorted(p for p in Path(cache_root()).rglob("*") if p.is_file())
    runs = [
        ("run", "configs/baseline.toml", "--set", "model.vertical_load=tire"),
        ("sweep", "configs/table3.toml", "--set", "model.vertical_load=tire"),
        ("sweep", write_config(SHORT + VARIED["three axes"], "axes.toml")),
        ("sweep", write_config(SHORT + VARIED["campaign compare gear"], "campaign.toml")),
        ("sensitivity", write_config(SHORT + VARIED["analysis"], "analysis.toml")),
    ]
    for number, args in enumerate(runs):
        extra = () if args[0] == "run" else ("--output", tmp_path / f"{number}.parquet")
        result = invoke(*args, *extra)
        assert result.exit_code == 0, result.output
        assert "compiling" not in result.output, result.output
    after = sorted(p for p in Path(cache_root()).rglob("*") if p.is_file())
    assert after == before
    again = invoke("compile")
    assert again.exit_code == 0 and "all 6 kernels are built" in again.output


def test_a_command_that_would_compile_says_so_first_two_mass_included(
    monkeypatch, write_config, tmp_path
):
    """The two-mass kernels not built (the others are): a sweep and a run of the
    two-mass gear say they compile; those of the one-mass gear do not."""
    real = kernels.is_built
    monkeypatch.setattr(
        kernels, "is_built", lambda kernel, base: kernel.kind != "two-mass" and real(kernel, base)
    )
    monkeypatch.setattr(
        kernels, "landing_kernel_cached", lambda model: type(model).__name__ != "TwoMassModel"
    )
    tire = '[aircraft]\nunsprung_mass = 8000.0\n[model]\nvertical_load = "tire"\n'
    grid = "[sweep]\nslip_ratio = [1.0, 0.0]\n"
    for text, says in ((SHORT + grid, False), (SHORT + tire + grid, True)):
        config = write_config(text)
        swept = invoke("sweep", config, "--output", tmp_path / "s.parquet", "--force")
        assert swept.exit_code == 0, swept.output
        assert ("compiling the kernels" in swept.output) == says, swept.output
        ran = invoke("run", config)
        assert ran.exit_code == 0, ran.output
        assert ("compiling the one-landing kernel" in ran.output) == says, ran.output
    # A campaign that compares the two gears needs both kinds.
    compare = write_config(SHORT + VARIED["campaign compare gear"])
    swept = invoke("sweep", compare, "--output", tmp_path / "c.parquet")
    assert swept.exit_code == 0 and "compiling the kernels" in swept.output, swept.output


def test_an_interrupted_compile_exits_130_and_stops_its_builds(tmp_path):
    """SIGTERM (only to spinup) during `spinup compile`: exit 130 at once, the
    builds it started killed, not waited for."""
    env = {**os.environ, "SPINUP_CACHE_DIR": str(tmp_path / "cache")}
    proc = spinup("compile", env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    builds = []
    while not builds and time.monotonic() < deadline:
        builds = children(proc.pid)  # the pool's processes: the builds have started
        time.sleep(0.1)
    assert builds, "no build process started"
    time.sleep(2.0)  # inside numba's compiler
    proc.send_signal(signal.SIGTERM)
    started = time.monotonic()
    _, err = proc.communicate(timeout=30)
    assert proc.returncode == 130, err
    assert time.monotonic() - started < 10
    assert "interrupted" in err
    time.sleep(0.5)
    assert not [pid for pid in builds if alive(pid)]


def test_compile_says_each_kernel_as_its_build_finishes(monkeypatch):
    """Each kernel's line comes as its build ends (build's on_built), not all
    at the end: a build of minutes is not silent until the last one."""
    from spinup_cli.solve.build import BuildReport

    todo = kernels.ALL[:2]
    heard = []

    def fake_build(kernels_, processes=None, on_built=None):
        assert on_built is not None, "compile must be told of each build as it ends"
        for kernel in kernels_:
            on_built(kernel, 1.5, 2**30)
            heard.append(kernel)
        return BuildReport(tuple((k, 1.5, 2**30) for k in kernels_), 3.0)

    monkeypatch.setattr(kernels, "missing", lambda wanted, model: todo)
    monkeypatch.setattr(build, "build", fake_build)
    result = invoke("compile")
    assert result.exit_code == 0, result.output
    assert heard == list(todo)
    for kernel in todo:
        assert result.output.count(f"  {kernel}: 1.5 s, peak memory 1024 MiB") == 1
