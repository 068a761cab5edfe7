"""docs/model.md's 'checks that need no paper': energy and the Coulomb skid (issue 2).

With a constant load and radius and |μ| held at the friction limit through the
whole skid, the slip velocity falls linearly: dv_r/dt = -μ F_R r_e^2 / I.
"""

import math

import numpy as np
import pytest

from spinup_cli.config import parse_config
from spinup_cli.landing import run_landing

from oracle import inertia, static_radius

V = 75.6
MU = 0.3  # below the LuGre μ all along the skid, so |μ| sits at the limit
F = 295743.0 * 9.81 / 16
COULOMB = (
    f'[model]\nvertical_load = "static"\nrolling_radius = "static"\nfriction_limit = {MU}\n'
    "[solver]\nrtol = 1e-10\natol = 1e-10\nmax_step = 1e-4\nduration = 0.5\n"
)


def interpolate(history, column, t):
    return float(np.interp(t, history["time"], history[column]))


@pytest.mark.parametrize("s0", [1.0, 0.5])
def test_coulomb_skid(s0):
    result = run_landing(parse_config(COULOMB), slip_ratio=s0, touchdown_speed=V, history=True)
    I, re = inertia(), static_radius()
    decel = MU * F * re**2 / I  # of the slip velocity [m/s^2]
    t_spin = (s0 - 0.01) * V / decel  # |λ| = 0.01
    assert math.isclose(result.summary["spinup_time"], t_spin, rel_tol=1e-7)
    assert result.summary["peak_friction"] == MU
    # V_N = I v s0^2 / (2 μ r_e^2), counted down to λ = 0.01.
    wear = I * V * (s0**2 - 0.01**2) / (2 * MU * re**2)
    assert math.isclose(interpolate(result.history, "wear", t_spin), wear, rel_tol=1e-6)


def test_friction_work_equals_rotational_energy():
    result = run_landing(parse_config(COULOMB), slip_ratio=1.0, history=True)
    h = result.history
    skid = h[h["time"] <= result.summary["spinup_time"]]
    power = skid["friction_force"] * skid["rolling_radius"] * skid["wheel_speed"]
    work = np.trapezoid(power, skid["time"])
    w = skid["wheel_speed"].to_numpy()
    energy = 0.5 * inertia() * (w[-1] ** 2 - w[0] ** 2)
    assert math.isclose(work, energy, rel_tol=1e-6)
