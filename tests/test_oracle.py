"""The project's solver against an independent DOP853 solution (issue 2)."""

import math

import pytest

from spinup_cli.config import parse_config
from spinup_cli.landing import run_landing

from oracle import landing as oracle_landing

TIGHT = "[solver]\nrtol = 1e-10\natol = 1e-10\nmax_step = 1e-4\n"


@pytest.mark.parametrize("vertical_load", ["gear", "static"])
@pytest.mark.parametrize("s0", [1.0, 0.5, 0.0])
def test_agrees_with_dop853(s0, vertical_load):
    config = parse_config(TIGHT + f'[model]\nvertical_load = "{vertical_load}"\n')
    ours = run_landing(config, slip_ratio=s0).summary
    assert ours["status"] == "ok"
    ref = oracle_landing(s0, 75.6, 2.0, vertical_load=vertical_load)
    keys = ("wear", "spinup_time", "peak_load", "peak_friction", "peak_drag", "friction_energy",
            "wheel_energy")  # fmt: skip
    for key in keys:
        assert math.isclose(ours[key], ref[key], rel_tol=1e-5, abs_tol=1e-9), (
            key,
            ours[key],
            ref[key],
        )


@pytest.mark.parametrize("vertical_load", ["gear", "static"])
@pytest.mark.parametrize("s0", [1.0, 0.3])
def test_the_drag_work_is_the_wheels_energy_and_the_friction_heat(s0, vertical_load):
    """∫ F_x v dt = ½ I (ω(T)² − ω(0)²) + ∫ F_x v_r dt: v = v_r + r_e ω and
    I dω/dt = F_x r_e (eqs. 10, 21-22), whatever the load and the friction."""
    config = parse_config(TIGHT + f'[model]\nvertical_load = "{vertical_load}"\n')
    ours = run_landing(config, slip_ratio=s0).summary
    work = oracle_landing(s0, 75.6, 2.0, vertical_load=vertical_load)["drag_work"]
    total = ours["wheel_energy"] + ours["friction_energy"]
    assert math.isclose(total, work, rel_tol=1e-6), (total, work)
