"""The Dormand-Prince kernel against closed forms (issue 2).

The gear alone (eq. 1) is a linear oscillator with a closed-form solution. With
the static load, the static radius and zero initial slip the wheel never
slips, so the strut is the only moving part.
"""

import math

import numpy as np
import pytest

from spinup_cli.config import parse_config
from spinup_cli.landing import run_landing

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


@pytest.mark.parametrize("tol", [1e-6, 1e-9])
def test_adaptive_gear_meets_tolerance(tol):
    error = compression_error(f"rtol = {tol}\natol = {tol}\nmax_step = 0.1\n")
    assert error < 100 * tol * 0.05  # z is ~0.05 m: a relative error near tol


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
    # An explicit step far beyond the stability limit, μ left unbounded.
    config = parse_config(
        '[model]\nfriction_limit = "none"\n[solver]\nmethod = "fixed"\nstep = 0.05\n'
    )
    s = run_landing(config).summary
    assert "non-finite" in s["status"]
    # A failed point carries no physical results that could be averaged by mistake.
    assert all(math.isnan(s[k]) for k in ("wear", "spinup_time", "peak_load", "peak_friction"))
