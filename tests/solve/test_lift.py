"""Wing lift on the sprung mass, ``m z̈ = m g (1 - L/W) - F_s`` (docs/model.md,
"Wing lift"): against the independent DOP853 solution, the gear's closed form,
and what a tire off the ground must do."""

import math

import numpy as np
import pytest

from spinup_cli.config.errors import ConfigError
from spinup_cli.config.load import parse_config
from spinup_cli.orchestration import sweep
from spinup_cli.solve.landing import run_landing

from oracle import B747, assert_agrees
from oracle import landing as oracle_landing

TIGHT = "[solver]\nrtol = 1e-11\natol = 1e-11\nmax_step = 1e-4\n"


def _config(lift, vertical_load="gear", extra=""):
    return parse_config(
        TIGHT + f"[aircraft]\nlift_ratio = {lift}\n"
        f'[model]\nvertical_load = "{vertical_load}"\n{extra}'
    )


@pytest.mark.parametrize("vertical_load", ["gear", "tire"])
@pytest.mark.parametrize("s0", [1.0, 0.5, 0.0])
@pytest.mark.parametrize("lift", [1.0, 0.5])
def test_a_lifted_landing_agrees_with_dop853(lift, s0, vertical_load):
    ours = run_landing(_config(lift, vertical_load), slip_ratio=s0).summary
    assert ours["status"] == "ok"
    ref = oracle_landing(s0, 75.6, 2.0, vertical_load=vertical_load, p={**B747, "KL": lift})
    assert_agrees(ours, ref)


def test_with_the_weight_lifted_the_strut_peaks_as_the_free_oscillator_does():
    """K_L = 1 on the one-mass gear: m z̈ + c ż + k z = 0, z(0) = 0, ż(0) = w.
    With roots r1, r2 of m r² + c r + k (overdamped here), z = w (e^{r1 t} -
    e^{r2 t}) / (r1 - r2), largest at t* = ln(r2 / r1) / (r1 - r2)."""
    m, c, k, w = B747["m"], B747["c"], B747["k"], 2.0
    r1, r2 = np.roots([m, c, k])
    assert np.isreal(r1) and np.isreal(r2), "the closed form below is the overdamped one"
    r1, r2 = float(np.real(r1)), float(np.real(r2))
    t_star = math.log(r2 / r1) / (r1 - r2)
    peak = w * (math.exp(r1 * t_star) - math.exp(r2 * t_star)) / (r1 - r2)
    ours = run_landing(_config(1.0), sink_rate=w).summary
    assert math.isclose(ours["peak_strut_compression"], peak, rel_tol=1e-8), (
        ours["peak_strut_compression"],
        peak,
    )


def test_lift_unloads_the_tire_the_more_the_larger_it_is():
    loads = [
        run_landing(_config(lift, "tire"), slip_ratio=1.0).summary["peak_load"]
        for lift in (0.0, 0.5, 1.0)
    ]
    assert loads[0] > loads[1] > loads[2] > 0.0, loads


def test_a_tire_that_leaves_the_ground_carries_nothing_and_its_wheel_keeps_its_speed():
    """The two-mass gear with L = W: after the impact the aircraft rebounds and
    lifts the unsprung mass, so the tires leave the runway; while they are off
    it, the load, the drag and the wear rate are 0 and ω does not change."""
    result = run_landing(_config(1.0, "tire"), slip_ratio=1.0, sink_rate=3.0, history=True)
    assert result.summary["status"] == "ok"
    h = result.history
    off = ((h["vertical_load"] == 0.0) & (h["time"] > 0.0)).to_numpy()
    assert off.sum() > 10, "the tire never left the ground: the case tests nothing"
    # Each stretch of steps off the ground: one wheel speed, no drag, no wear.
    stretch = np.cumsum(np.diff(off, prepend=False) & off)[off]
    airborne = h[off].assign(stretch=stretch).groupby("stretch")
    assert (airborne["friction_force"].agg(lambda f: (f == 0.0).all())).all()
    assert (airborne["wheel_speed"].nunique() == 1).all()
    assert (airborne["wear"].nunique() == 1).all()


def test_a_lift_axis_gives_each_row_the_landing_of_its_own_lift():
    config = parse_config(
        '[model]\nvertical_load = "tire"\n'
        "[sweep]\n"
        '"aircraft.lift_ratio" = [0.0, 0.25, 1.0]\n'
        "slip_ratio = [1.0, 0.0]\n"
    )
    frame = sweep(config, workers=1)
    assert len(frame) == 6 and (frame["status"] == "ok").all()
    for row in frame.to_dict("records"):
        lift = row["aircraft.lift_ratio"]
        alone = parse_config(f'[aircraft]\nlift_ratio = {lift}\n[model]\nvertical_load = "tire"\n')
        expected = run_landing(alone, slip_ratio=row["slip_ratio"]).summary
        assert (row["wear"], row["peak_load"]) == (expected["wear"], expected["peak_load"])


def test_no_lift_is_the_papers_eq_1_to_the_bit():
    """lift_ratio = 0 written out, or not written: the same landing and hash."""
    written = parse_config("[aircraft]\nlift_ratio = 0.0\n")
    default = parse_config("")
    assert run_landing(written).summary == run_landing(default).summary
    assert written.digest() == default.digest()


@pytest.mark.parametrize("value", ["-0.1", "1.5"])
def test_a_lift_ratio_outside_0_to_1_is_refused_naming_the_key_and_its_bound(value):
    with pytest.raises(ConfigError) as error:
        parse_config(f"[aircraft]\nlift_ratio = {value}\n")
    message = str(error.value)
    bound = "greater than or equal to 0" if value.startswith("-") else "less than or equal to 1"
    assert "aircraft.lift_ratio" in message and bound in message, message
