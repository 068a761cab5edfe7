"""The Dormand-Prince kernel against closed forms.

The gear alone (eq. 1) is a linear oscillator with a closed-form solution. With
the static load, the static radius and zero initial slip the wheel never
slips, so the strut is the only moving part. The step control's error norm
is held against the RMS norm computed a row at a time.
"""

import math
import threading
import time

import numpy as np
import pytest

from spinup_cli.config.load import parse_config
from spinup_cli.core.control import FRACTION_ATOL_MIN, error_norms
from spinup_cli.core.dopri import integrate_landing
from spinup_cli.core.rhs import BRISTLE, FRICTION_ENERGY, ONE_MASS, STATE_SIZE, TWO_MASS, UNSPRUNG
from spinup_cli.core.tableau import ERROR
from spinup_cli.solve.landing import run_landing
from spinup_cli.solve.points import Problem

from assembly import compiled, packed, x86_only
from oracle import landing as oracle_landing

M, K, C, G = 295743.0, 5.0e6, 5.473e6, 9.81
STILL_WHEEL = '[model]\nvertical_load = "static"\nrolling_radius = "static"\n'


def gear_closed_form(t, sink):
    """z(t) of m z'' + c z' + k z = m g, z(0) = 0, z'(0) = sink (overdamped here)."""
    disc = math.sqrt(C * C - 4 * M * K)
    r1, r2 = (-C + disc) / (2 * M), (-C - disc) / (2 * M)
    zs = M * G / K
    # z = zs + a e^{r1 t} + b e^{r2 t}: a + b = -zs, r1 a + r2 b = sink.
    b = (sink + r1 * zs) / (r2 - r1)
    a = -zs - b
    return zs + a * np.exp(r1 * t) + b * np.exp(r2 * t)


MU, N, KT = 6000.0, 16, 1.7e6  # unsprung mass, wheels, tire stiffness: the config's defaults


def two_mass_closed_form(t, sink):
    """``(z - z_u, k_t z_u)`` of the two-mass gear while the tires touch the runway.

    m z'' = m g - F_s and m_u z_u'' = m_u g + F_s - n k_t z_u with F_s = k (z - z_u)
    + c (z' - z_u'), both masses at the sink rate at z = z_u = 0: a linear system
    x' = A x + b, whose solution is x_eq + V exp(Λ t) V^-1 (x(0) - x_eq).
    """
    A = np.array(
        [
            [0, 1, 0, 0],
            [-K / M, -C / M, K / M, C / M],
            [0, 0, 0, 1],
            [K / MU, C / MU, -(K + N * KT) / MU, -C / MU],
        ]
    )
    b = np.array([0, G, 0, G])
    x_eq = -np.linalg.solve(A, b)
    lam, V = np.linalg.eig(A)
    weights = np.linalg.solve(V, np.array([0, sink, 0, sink]) - x_eq)
    x = x_eq[:, None] + (V @ (weights[:, None] * np.exp(np.outer(lam, t)))).real
    return x[0] - x[2], KT * x[2]


def test_the_two_mass_gear_is_its_linear_closed_form():
    """vertical_load = "tire": the strut and the tire's load follow the linear system
    as long as the tire stays on the runway (the wheel plays no part in it)."""
    config = parse_config(
        '[model]\nvertical_load = "tire"\n'
        "[solver]\nduration = 0.5\nrtol = 1e-10\natol = 1e-10\nmax_step = 1e-3\n"
    )
    history = run_landing(config, slip_ratio=0.0, sink_rate=2.0, history=True).history
    t = history["time"].to_numpy()
    strut, load = two_mass_closed_form(t, 2.0)
    assert (history["vertical_load"].iloc[1:] > 0).all()  # in contact: the system is linear
    assert history["vertical_load"].iloc[0] == 0  # the tire starts unloaded
    assert np.max(np.abs(history["strut_compression"] - strut)) < 1e-9
    assert np.max(np.abs(history["vertical_load"] - load)) < 1e-9 * load.max()
    assert np.max(np.abs(history["tire_deflection"] - load / KT)) < 1e-9


def compression_error(solver_toml, sink=2.0):
    config = parse_config(STILL_WHEEL + "[solver]\nduration = 0.5\n" + solver_toml)
    result = run_landing(config, slip_ratio=0.0, sink_rate=sink, history=True)
    assert result.summary["status"] == "ok"
    h = result.history
    return np.max(np.abs(h["strut_compression"] - gear_closed_form(h["time"], sink)))


def test_fixed_step_is_fifth_order():
    steps = (0.01, 0.005, 0.0025)
    errors = [compression_error(f'method = "fixed"\nstep = {h}\n') for h in steps]
    orders = [math.log2(errors[i] / errors[i + 1]) for i in range(2)]
    # Halving the step cuts the global error by about 2^5 = 32.
    for order in orders:
        assert 4.7 < order < 5.4, (errors, orders)


# The last: an atol below FRACTION_ATOL_MIN, whose every step takes the error
# norm's divisions (error_norms).
@pytest.mark.parametrize("rtol, atol", [(1e-6, 1e-6), (1e-9, 1e-9), (1e-9, 1e-18)])
def test_adaptive_gear_meets_tolerance(rtol, atol):
    error = compression_error(f"rtol = {rtol}\natol = {atol}\nmax_step = 0.1\n")
    assert error < 100 * rtol * 0.05  # z is ~0.05 m: a relative error near rtol


def test_fixed_step_counts():
    config = parse_config('[solver]\nmethod = "fixed"\nstep = 0.001\nduration = 0.25\n')
    s = run_landing(config).summary
    assert s["steps"] == 250 and s["rejected_steps"] == 0


def test_adaptive_respects_max_step():
    config = parse_config("[solver]\nmax_step = 1e-3\n")
    result = run_landing(config, history=True)
    dt = np.diff(result.history["time"])
    assert dt.max() <= 1e-3 * (1 + 1e-12)
    assert result.history["time"].iloc[-1] == 2.0
    assert result.summary["steps"] == len(dt)


def test_failure_is_data_not_an_exception():
    # A step floor far above what the tolerance needs: the error cannot be met.
    config = parse_config("[solver]\nrtol = 1e-14\natol = 1e-14\nmin_step = 1e-3\n")
    s = run_landing(config).summary
    assert s["status"].startswith("step size fell below min_step")


def test_non_finite_state_is_reported():
    # An explicit step far beyond the stability limit, μ left unbounded, and
    # tolerances so loose that the error estimate lets it run away.
    config = parse_config(
        '[model]\nfriction_limit = "none"\n[solver]\nmethod = "fixed"\nstep = 0.05\n'
        "rtol = 1e300\natol = 1e300\n"
    )
    s = run_landing(config).summary
    assert "non-finite" in s["status"]
    # A failed point carries no physical results that could be averaged by mistake.
    assert all(math.isnan(s[k]) for k in ("wear", "spinup_time", "peak_load", "peak_friction"))


@pytest.mark.parametrize("step", [0.1, 1.0, 0.05])
def test_a_fixed_step_beyond_the_tolerances_fails(step):
    # Unchecked, these steps gave wear of 1e8 to 1e39 N s marked "ok".
    config = parse_config(f'[solver]\nmethod = "fixed"\nstep = {step}\n')
    s = run_landing(config).summary
    assert s["status"].startswith("a fixed step's error estimate exceeded the tolerances")
    assert math.isnan(s["wear"]) and math.isnan(s["peak_load"])


def test_a_fixed_step_within_the_tolerances_agrees_with_the_oracle():
    # The check must not refuse a step that is fine: 1e-5 s is well inside
    # rtol = atol = 1e-3, and its wear is the independent solution's.
    config = parse_config('[solver]\nmethod = "fixed"\nstep = 1e-5\n')
    s = run_landing(config).summary
    assert s["status"] == "ok"
    assert s["steps"] == 200_000
    reference = oracle_landing(1.0, 75.6, 2.0, rtol=1e-10, atol=1e-10)["wear"]
    assert s["wear"] == pytest.approx(reference, rel=1e-3)


def test_the_step_budget_ends_a_landing_with_a_status():
    config = parse_config("[solver]\nrtol = 1e-10\natol = 1e-10\nmax_step = 0.1\nmax_steps = 100\n")
    s = run_landing(config).summary
    assert s["status"].startswith("max_steps steps were taken before the end of the run")
    assert s["steps"] + s["rejected_steps"] == 100
    assert math.isnan(s["wear"])


def test_the_abort_flag_stops_a_long_landing_at_once():
    """Set from another thread, the flag stops the kernel at its next step."""
    config = parse_config("[solver]\nduration = 2000.0\nmax_steps = 100000000\n")
    problem = Problem.from_config(config)
    flag = np.zeros(1, dtype=np.int64)
    omega0 = 0.0
    args = (problem.model, problem.solver, 75.6, 2.0, omega0, False)
    integrate_landing(problem.model, problem.solver._replace(duration=0.0), *args[2:], flag)
    timer = threading.Timer(0.5, flag.__setitem__, (0, 1))
    begun = time.perf_counter()
    timer.start()
    stats, counts, _, _ = integrate_landing(*args, flag)  # 2 000 000 steps: seconds
    took = time.perf_counter() - begun
    assert 0.5 <= took < 1.0, took
    assert 0 < counts[0] < 2_000_000


@compiled
def one_mass_norms(Y, Y_new, K, h, atol, rtol, bristle_atol, err, check):
    error_norms(Y, Y_new, K, h, atol, rtol, bristle_atol, err, check, ONE_MASS)


@compiled
def two_mass_norms(Y, Y_new, K, h, atol, rtol, bristle_atol, err, check):
    error_norms(Y, Y_new, K, h, atol, rtol, bristle_atol, err, check, TWO_MASS)


def norm_inputs(rows, lanes=64, seed=7):
    """Stages of ``lanes`` lanes over 24 orders of magnitude; the first half of
    the lanes with atol from FRACTION_ATOL_MIN up, the second half below it."""
    rng = np.random.default_rng(seed)
    Y = rng.normal(size=(rows, lanes)) * 10.0 ** rng.uniform(-12, 3, (rows, lanes))
    Y[1, ::5] = 0.0  # a row at zero: its scale is atol alone
    Y_new = Y * (1 + 1e-3 * rng.normal(size=Y.shape))
    K = rng.normal(size=(7, rows, lanes)) * 10.0 ** rng.uniform(-3, 6, (1, rows, lanes))
    h = 10.0 ** rng.uniform(-6, -2, lanes)
    half = lanes // 2
    atol = np.concatenate([10.0 ** rng.uniform(-15, 0, half), 10.0 ** rng.uniform(-300, -16, half)])
    assert atol[:half].min() >= FRACTION_ATOL_MIN > atol[half:].max()
    rtol = 10.0 ** rng.uniform(-12, -1, lanes)
    for lane, tiny in ((half + 8, 1e-200), (half + 13, 1e-160)):
        # A row at zero, its scale atol, its error as small: a product of
        # squared scales would underflow, the norm does not.
        atol[lane] = tiny
        Y[1, lane] = Y_new[1, lane] = 0.0
        K[:, 1, lane] *= tiny
    K[:, 0, 3] = 1e200  # error terms that overflow a product
    K[:, 2, half + 3] = 1e200
    K[6, 0, 4] = np.nan  # the derivative at the step's end (SOLUTION)
    # The bristle row's own atol, atol / sigma0 for sigma0 over five decades.
    bristle_atol = atol / 10.0 ** rng.uniform(-1, 4, lanes)
    return Y, Y_new, K, h, atol, rtol, bristle_atol


def rms_norm(Y, Y_new, K, h, atol, rtol, bristle_atol):
    """The RMS of h e_i / s_i over the weighed rows, computed a row at a time,
    the bristle row's scale from its own atol."""
    weighed = [i for i in range(Y.shape[0]) if i != FRICTION_ENERGY]
    e = np.einsum("s,sil->il", ERROR, K)[weighed]
    row_atol = np.tile(atol, (Y.shape[0], 1))
    row_atol[BRISTLE] = bristle_atol
    scale = (row_atol + rtol * np.maximum(abs(Y), abs(Y_new)))[weighed]
    with np.errstate(over="ignore", invalid="ignore"):
        return np.sqrt(np.mean((h * e / scale) ** 2, axis=0))


@pytest.mark.parametrize("norms, rows", [(one_mass_norms, UNSPRUNG), (two_mass_norms, STATE_SIZE)])
def test_the_error_norm_is_the_rms_of_the_scaled_errors(norms, rows):
    # The compiled norm builds one fraction, or divides row by row for
    # tolerances outside the fraction's range: either is the RMS norm.
    inputs = norm_inputs(rows)
    err, check = np.empty(inputs[0].shape[1]), np.empty(inputs[0].shape[1])
    norms(*inputs, err, check)
    expected = rms_norm(*inputs)
    assert np.isinf(expected[3]) and np.isnan(expected[4])
    np.testing.assert_allclose(err, expected, rtol=8 * np.finfo(float).eps)
    assert np.isnan(check[4]) and np.isfinite(np.delete(check, 4)).all()


@x86_only
def test_the_vectorised_error_norm_divides_once():
    # As in the evaluation (tests/core/test_rhs.py): one division a lane and
    # step, and the norm's square root, in the loop that LLVM vectorises.
    inputs = norm_inputs(UNSPRUNG)
    one_mass_norms(*inputs, np.empty(64), np.empty(64))
    divisions, roots = packed(one_mass_norms, "div"), packed(one_mass_norms, "sqrt")
    assert roots > 0, "the loop over lanes did not vectorise"
    assert divisions == roots
