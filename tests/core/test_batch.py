"""The batched kernel against the one-landing kernel."""

import os
import subprocess
import sys
from pathlib import Path

import llvmlite.binding as llvm
import numpy as np
import pytest

from spinup_cli.config.load import parse_config
from spinup_cli.core.batch import points_kernel
from spinup_cli.core.dopri import landing_kernel
from spinup_cli.core.outputs import REAL_OUTPUTS
from spinup_cli.core.types import (
    STATUS_FIXED_STEP_ERROR,
    STATUS_MAX_STEPS,
    STATUS_MIN_STEP,
    STATUS_NONFINITE,
    STATUS_OK,
    solver_table,
)
from spinup_cli.design.grid import Grid
from spinup_cli.solve.model import landing_model, solver_settings
from spinup_cli.solve.points import Problem, solve_points

SOLVERS = [
    "",  # the paper's adaptive settings
    '[solver]\nmethod = "fixed"\nstep = 5e-4\n',
    "[solver]\nrtol = 1e-9\natol = 1e-9\nmax_step = 1e-2\n",
    "[solver]\nrtol = 1e-5\natol = 1e-5\nmax_step = 0.5\nduration = 0.3\n",  # finishes early
    "[solver]\nrtol = 1e-14\natol = 1e-14\nmin_step = 1e-3\n",  # fails at once
    # runs away to non-finite numbers, the tolerances too loose to stop it
    '[solver]\nmethod = "fixed"\nstep = 0.05\nrtol = 1e300\natol = 1e300\n',
    '[solver]\nmethod = "fixed"\nstep = 0.05\n',  # the error estimate stops it first
    "[solver]\nrtol = 1e-9\natol = 1e-9\nmax_step = 1e-2\nmax_steps = 300\n",  # out of steps
]
NO_ABORT = np.zeros(1, dtype=np.int64)
ALL_STATUSES = {
    STATUS_OK,
    STATUS_MIN_STEP,
    STATUS_NONFINITE,
    STATUS_FIXED_STEP_ERROR,
    STATUS_MAX_STEPS,
}


def single(p, s, speed, sink, omega0):
    """One landing by the one-landing kernel, its results in the batched kernel's order."""
    real, counts, _, _ = landing_kernel(p)(p, s, speed, sink, omega0, False, NO_ABORT)
    return real, counts


def mixed_batch(n, seed, width, model='[model]\nfriction_limit = "none"\n'):
    """``n`` random landings over every solver of SOLVERS, through the batched kernel.

    Returns ``(p, solvers, which, speeds, sinks, omega0s, real, ints)``.
    """
    p = landing_model(parse_config(model))
    solvers = tuple(solver_settings(parse_config(text)) for text in SOLVERS)
    rng = np.random.default_rng(seed)
    which = rng.integers(0, len(solvers), n)
    speeds = rng.uniform(60, 100, n)
    sinks = rng.uniform(0.5, 3.0, n)
    omega0s = rng.uniform(0.0, 1.1, n) * speeds / p.static_radius
    real = np.empty((n, len(REAL_OUTPUTS)))
    ints = np.empty((n, 3), dtype=np.int64)
    table = solver_table(solvers)
    points_kernel(p)(p, table, which, speeds, sinks, omega0s, real, ints, width, NO_ABORT)
    return p, solvers, which, speeds, sinks, omega0s, real, ints


@pytest.mark.parametrize(
    "width, model",
    [
        (1, '[model]\nfriction_limit = "none"\n'),
        (3, '[model]\nfriction_limit = "none"\n'),
        (8, '[model]\nfriction_limit = "none"\n'),
        (64, '[model]\nfriction_limit = "none"\n'),
        (8, '[model]\nfriction_limit = "none"\nvertical_load = "tire"\n'),  # two more rows
    ],
)
def test_lanes_match_the_one_landing_kernel_to_the_bit(width, model):
    n = 60
    p, solvers, which, speeds, sinks, omega0s, real, ints = mixed_batch(n, 7, width, model)
    statuses = set()
    steps = set()
    for k in range(n):
        ref_real, ref_counts = single(p, solvers[which[k]], speeds[k], sinks[k], omega0s[k])
        assert np.array_equal(real[k], ref_real, equal_nan=True), k
        assert np.array_equal(ints[k], ref_counts), k
        statuses.add(int(ints[k, 2]))
        steps.add(int(ints[k, 0]))
    # The grid did mix what it should: successes, every failure, varied step counts.
    assert statuses == ALL_STATUSES
    assert len(steps) > 10


def test_stiff_bristle_lanes_match_the_one_landing_kernel_to_the_bit():
    # sigma0 = 1000: the bristle row's atol is atol / sigma0, and the bound of
    # the stick oscillation, not max_step, sets the adaptive step.
    n = 24
    model = "[friction]\nsigma0 = 1000.0\n"
    p, solvers, which, speeds, sinks, omega0s, real, ints = mixed_batch(n, 11, 8, model)
    for k in range(n):
        ref_real, ref_counts = single(p, solvers[which[k]], speeds[k], sinks[k], omega0s[k])
        assert np.array_equal(real[k], ref_real, equal_nan=True), k
        assert np.array_equal(ints[k], ref_counts), k


def test_a_sigma0_axis_matches_one_landing_at_a_time_to_the_bit():
    # Each lane's own sigma0, so each its own bristle atol and stick bound.
    from spinup_cli.solve.landing import run_landing

    text = '[sweep]\nslip_ratio = [1.0, 0.3]\n"friction.sigma0" = [1.0, 300.0]\n'
    config = parse_config(text + "[solver]\nduration = 0.3\n")
    problem, grid = Problem.from_config(config), Grid.from_config(config)
    rows = solve_points(problem, grid.points())
    for i in range(grid.size):
        sigma0 = float(rows["friction.sigma0"][i])
        one = parse_config(f"[friction]\nsigma0 = {sigma0!r}\n[solver]\nduration = 0.3\n")
        summary = run_landing(one, slip_ratio=rows["slip_ratio"][i]).summary
        for name in ("wear", "spinup_time", "peak_drag", "steps", "peak_strut_compression"):
            assert summary[name] == rows[name][i], (i, name)


def test_sweep_output_does_not_depend_on_width():
    config = parse_config(
        "[sweep]\nslip_ratio = { start = 0.0, stop = 1.0, num = 7 }\n"
        "sink_rate = [1.0, 2.0, 3.0]\ntouchdown_speed = [70.0, 90.0]\n"
    )
    problem, grid = Problem.from_config(config), Grid.from_config(config)
    results = [solve_points(problem, grid.points(), width=w) for w in (1, 2, 5, 16, 100)]
    for other in results[1:]:
        for name, column in results[0].items():
            assert np.array_equal(column, other[name]), name


VECTOR_WIDTH_CHILD = """
import sys
import numpy as np
import numba
sys.path.insert(0, {here!r})
from test_batch import mixed_batch
*_, real, ints = mixed_batch(200, 11, 64)
np.save(sys.argv[1], np.concatenate([real.view(np.int64), ints], axis=1))
print(numba.config.CPU_FEATURES or "")
"""


def test_results_do_not_depend_on_the_vector_width_or_the_interleave(tmp_path):
    """The built kernels (512-bit vectors where the CPU has AVX-512,
    core._jit.prefer_512_bit_vectors; two vectors of lanes per loop iteration,
    core.target.interleave_loops) against LLVM's 256-bit default with one
    vector at a time: the same bits. Both choices changed in one child, so that
    the test compiles one kernel of its own, not two."""
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_CPU_FEATURES"}
    code = VECTOR_WIDTH_CHILD.format(here=str(Path(__file__).parent))
    runs = {}
    for name, changes in (
        ("built", {}),
        ("changed", {"SPINUP_PREFER_512_BIT": "0", "SPINUP_INTERLEAVE": "1"}),
    ):
        out = tmp_path / f"{name}.npy"
        done = subprocess.run(
            [sys.executable, "-c", code, str(out)],
            env={**env, **changes},
            capture_output=True,
            text=True,
            check=True,
        )
        runs[name] = (np.load(out), done.stdout.strip())
    (built, built_features), (changed, changed_features) = runs["built"], runs["changed"]
    assert "-prefer-256-bit" not in changed_features
    if llvm.get_host_cpu_features().get("avx512f"):
        assert built_features.endswith("-prefer-256-bit")  # the choice did take effect
    assert np.array_equal(built, changed)  # bit for bit, NaNs included (compared as integers)
    assert len(np.unique(built[:, 0])) > 100  # the landings differ: the test can fail
