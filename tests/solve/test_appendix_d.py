"""The ramp load against the closed form of 14 CFR 23 Appendix D, and the certification columns.

Under ``vertical_load = "ramp"`` the tire's load rises as F_Vmax t / t_s. With
constant friction n (stiff LuGre bristles that settle at once, σ1 = σ2 = 0,
μ_S = μ_C = n, no limit) and the static rolling radius r_e, the wheel's
I dω/dt = n F_R r_e integrates in closed form: from rim speed V_c = (1 - s0)
V_H it reaches the ground speed at t* = sqrt(2 I (V_H - V_c) t_s / (n F_Vmax
r_e^2)) if that is before t_s, with the drag there n F_Vmax t*/t_s, which is
the appendix's F_Hmax; else at t_s / 2 + (V_H - V_c) I / (n F_Vmax r_e^2),
with the drag n F_Vmax (docs/model.md).
"""

import json
import math
import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT
from spinup_cli.config.errors import ConfigError
from spinup_cli.config.load import parse_config
from spinup_cli.solve.landing import run_landing

from oracle import inertia, static_radius

V = 75.6  # touchdown speed V_H [m/s]
N = 0.8  # the constant friction n [-]
LOAD = 180000.0  # F_Vmax [N per tire]


def ramp_config(rise_time, max_step=1e-4):
    return parse_config(
        "[model]\n"
        f'vertical_load = "ramp"\nramp_load = {LOAD}\nramp_time = {rise_time}\n'
        'rolling_radius = "static"\nfriction_limit = "none"\n'
        f"[friction]\nsigma0 = 1000.0\nsigma1 = 0.0\nsigma2 = 0.0\n"
        f"mu_coulomb = {N}\nmu_static = {N}\n"
        # atol in the rows' natural sizes: the bristle row's is atol / sigma0 = 1e-10 m.
        f"[solver]\nrtol = 1e-10\natol = 1e-7\nmax_step = {max_step}\nduration = 0.4\n"
    )


def rim_at_ground_speed(history):
    """``(t, drag)`` where the slip ratio first falls to 0, interpolated
    between the accepted steps (the drag n F_R is linear in t up to there)."""
    slip = history["slip_ratio"].to_numpy()
    i = int(np.argmax(slip <= 0.0))
    t0, t1 = history["time"].iloc[i - 1], history["time"].iloc[i]
    s0, s1 = slip[i - 1], slip[i]
    t = t0 + (t1 - t0) * s0 / (s0 - s1)
    drag = float(np.interp(t, history["time"], history["friction_force"]))
    return t, drag


def f_hmax(s0, rise_time):
    """Appendix D's F_Hmax, before its cap, from the independent r_e and I."""
    return math.sqrt(2 * inertia() * s0 * V * N * LOAD / rise_time) / static_radius()


@pytest.mark.parametrize("s0", [1.0, 0.5])
def test_the_rim_reaches_ground_speed_at_the_closed_forms_time_and_drag(s0):
    rise = 0.2
    I, r = inertia(), static_radius()
    t_star = math.sqrt(2 * I * s0 * V * rise / (N * LOAD * r**2))
    assert t_star < rise  # the regime of the appendix's formula
    result = run_landing(ramp_config(rise), slip_ratio=s0, touchdown_speed=V, history=True)
    row = result.summary
    assert row["status"] == "ok"
    # The spin-up time is where |λ| falls to 0.01: the same closed form to s0 - 0.01.
    t_spin = math.sqrt(2 * I * (s0 - 0.01) * V * rise / (N * LOAD * r**2))
    assert math.isclose(row["spinup_time"], t_spin, rel_tol=1e-4), (row["spinup_time"], t_spin)
    t, drag = rim_at_ground_speed(result.history)
    assert math.isclose(t, t_star, rel_tol=1e-4), (t, t_star)
    assert math.isclose(drag, N * LOAD * t_star / rise, rel_tol=1e-4)
    assert math.isclose(drag, f_hmax(s0, rise), rel_tol=1e-4)
    # The row's own appendix_d_drag, from its peak_load and peak_load_time: F_Hmax.
    assert row["peak_load"] == LOAD
    assert math.isclose(row["peak_load_time"], rise, rel_tol=1e-9)
    assert math.isclose(row["appendix_d_drag"], f_hmax(s0, rise), rel_tol=1e-4)


@pytest.mark.parametrize("s0", [1.0, 0.5])
def test_past_the_rise_time_the_second_phase_spins_up_at_the_full_load(s0):
    rise = 0.02
    I, r = inertia(), static_radius()
    phase_one = N * LOAD * r**2 * rise / (2 * I * V)  # slip ratio taken off by t_s
    assert phase_one < s0 - 0.01
    result = run_landing(ramp_config(rise), slip_ratio=s0, touchdown_speed=V, history=True)
    row = result.summary
    t_star = rise / 2 + s0 * V * I / (N * LOAD * r**2)
    t_spin = rise / 2 + (s0 - 0.01) * V * I / (N * LOAD * r**2)
    assert math.isclose(row["spinup_time"], t_spin, rel_tol=1e-4), (row["spinup_time"], t_spin)
    t, drag = rim_at_ground_speed(result.history)
    assert math.isclose(t, t_star, rel_tol=1e-4)
    assert math.isclose(drag, N * LOAD, rel_tol=1e-4)
    # The appendix's formula would exceed its cap here: the cap holds.
    assert f_hmax(s0, rise) > 0.8 * LOAD
    assert row["appendix_d_drag"] == 0.8 * LOAD


@pytest.mark.parametrize("max_step", [1e-2, 1e-4])
def test_the_ramps_peak_load_time_is_its_rise_time_wherever_the_steps_fall(max_step):
    row = run_landing(ramp_config(0.137, max_step), slip_ratio=1.0).summary
    assert row["peak_load"] == LOAD
    assert math.isclose(row["peak_load_time"], 0.137, rel_tol=1e-9), row["peak_load_time"]


def appendix_formula(row, n=0.8):
    """appendix_d_drag recomputed from a row alone, as docs/output.md defines it."""
    load, rise = row["peak_load"], row["peak_load_time"]
    if rise == 0.0:
        return 0.8 * load
    speed_difference = row["slip_ratio"] * row["touchdown_speed"]
    drag = math.sqrt(2 * inertia() * abs(speed_difference) * n * load / rise) / static_radius()
    return min(drag, 0.8 * load)


@pytest.mark.parametrize("vertical_load", ["gear", "static", "tire", "ramp"])
@pytest.mark.parametrize("s0", [1.0, 0.5])
def test_appendix_d_drag_is_the_formula_of_the_rows_own_peak_load_and_time(vertical_load, s0):
    text = f'[model]\nvertical_load = "{vertical_load}"\nrolling_radius = "static"\n'
    if vertical_load == "ramp":
        text += "ramp_load = 2.0e5\nramp_time = 0.06\n"
    row = run_landing(parse_config(text + "[solver]\nduration = 0.3\n"), slip_ratio=s0).summary
    assert row["status"] == "ok"
    assert math.isclose(row["appendix_d_drag"], appendix_formula(row), rel_tol=1e-12)
    assert row["drag_ratio"] == row["peak_drag"] / row["peak_load"]
    if vertical_load in ("gear", "static"):  # their loads peak at touchdown: the cap
        assert row["peak_load_time"] == 0.0
        assert row["appendix_d_drag"] == 0.8 * row["peak_load"]
    else:
        assert row["peak_load_time"] > 0.0


def test_appendix_d_friction_scales_the_formula_under_its_cap():
    text = '[model]\nvertical_load = "ramp"\nramp_load = 2.0e5\nramp_time = 0.3\n'
    rows = [
        run_landing(parse_config(text + f"appendix_d_friction = {n}\n"), slip_ratio=0.2).summary
        for n in (0.4, 0.8)
    ]
    assert rows[1]["appendix_d_drag"] < 0.8 * rows[1]["peak_load"]
    assert math.isclose(rows[1]["appendix_d_drag"] / rows[0]["appendix_d_drag"], math.sqrt(2))


@pytest.mark.parametrize(
    "text, key",
    [
        ('vertical_load = "ramp"\nramp_time = 0.1\n', "model.ramp_load"),
        ('vertical_load = "ramp"\nramp_load = 1e5\n', "model.ramp_time"),
        ('vertical_load = "ramp"\nramp_load = -1e5\nramp_time = 0.1\n', "model.ramp_load"),
        ('vertical_load = "ramp"\nramp_load = 1e5\nramp_time = 0.0\n', "model.ramp_time"),
        ("appendix_d_friction = 0.0\n", "model.appendix_d_friction"),
    ],
)
def test_the_ramp_needs_a_positive_load_and_time(text, key):
    with pytest.raises(ConfigError) as caught:
        parse_config("[model]\n" + text)
    assert caught.value.key == key, caught.value


def test_a_ramp_axis_needs_the_ramps_keys():
    with pytest.raises(ConfigError, match="ramp_load"):
        parse_config('[sweep]\n"model.vertical_load" = ["gear", "ramp"]\n')


def test_ramp_load_and_time_sweep_as_axes_with_the_bits_of_single_runs():
    from spinup_cli.orchestration import sweep

    text = (
        '[model]\nvertical_load = "ramp"\nramp_load = 1.5e5\nramp_time = 0.1\n'
        '[solver]\nduration = 0.3\n[sweep]\n"model.ramp_time" = [0.05, 0.1]\n'
        '"model.ramp_load" = [1.5e5, 2.0e5]\n'
    )
    frame = sweep(parse_config(text), workers=1)
    assert len(frame) == 4
    for _, row in frame.iterrows():
        single = parse_config(
            '[model]\nvertical_load = "ramp"\n'
            f"ramp_load = {row['model.ramp_load']!r}\nramp_time = {row['model.ramp_time']!r}\n"
            "[solver]\nduration = 0.3\n"
        )
        alone = run_landing(single).summary
        for key in ("wear", "peak_load", "peak_load_time", "peak_drag", "appendix_d_drag"):
            assert row[key] == alone[key], (key, row[key], alone[key])
        assert row["peak_load"] == row["model.ramp_load"]


@pytest.mark.parametrize("vertical_load", ["gear", "ramp"])
def test_a_wheel_pre_spun_to_the_ground_speed_needs_no_spin_up_drag(vertical_load):
    text = f'[model]\nvertical_load = "{vertical_load}"\nramp_load = 2.0e5\nramp_time = 0.06\n'
    row = run_landing(parse_config(text + "[solver]\nduration = 0.3\n"), slip_ratio=0.0).summary
    assert row["appendix_d_drag"] == 0.0


def test_an_overflowing_friction_is_the_cap_and_warns_nothing():
    # n = 1e308 overflowed the formula's product: numpy's RuntimeWarning
    # leaked to stderr. The drag is then past any cap, and the cap it is.
    done = subprocess.run(
        [sys.executable, "-m", "spinup_cli", "run", "configs/baseline.toml", "--json",
         "--set", "model.appendix_d_friction=1e308"],
        capture_output=True, text=True, cwd=ROOT,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    assert done.stderr == ""
    row = json.loads(done.stdout)
    assert row["appendix_d_drag"] == 0.8 * row["peak_load"]
