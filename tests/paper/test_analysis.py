"""The paper's analysis: fits, sensitivities, comparisons."""

import numpy as np
import pandas as pd
import pytest

from spinup_cli.paper.analysis import (
    elasticity,
    loads_and_energy,
    pivot,
    quadratic_fit,
    relative_error,
)
from spinup_cli.paper.reference import TABLE3_WEAR

from oracle import landing as oracle_landing


def test_quadratic_fit_recovers_a_quadratic():
    x = np.linspace(0, 130, 11)
    (a, b, c), r2 = quadratic_fit(x, 0.3 * x**2 - 90 * x + 8000)
    assert (a, b, c) == pytest.approx((0.3, -90, 8000), rel=1e-9)
    assert r2 == pytest.approx(1.0, abs=1e-12)
    _, noisy = quadratic_fit(x, np.random.default_rng(0).normal(size=x.size))  # no trend
    assert noisy < 0.5


def test_elasticity_of_a_power_law_is_its_exponent():
    x = np.array([2.0, 2.1, 2.2, 2.3, 2.4, 2.5, 2.6])
    values = np.vstack([3.0 * x**k for k in (0.5, 1.0, 2.0)])
    assert elasticity(values, x) == pytest.approx([0.5, 1.0, 2.0], rel=1e-12)


def test_relative_error_and_pivot():
    frame = pd.DataFrame({"a": [0, 0, 1, 1], "b": [5, 6, 5, 6], "wear": [1.0, 2.0, 3.0, 4.0]})
    assert pivot(frame, "a", "b").tolist() == [[1.0, 2.0], [3.0, 4.0]]
    assert np.all(relative_error(TABLE3_WEAR * 1.1) == pytest.approx(0.1))


@pytest.mark.parametrize("vertical_load", ["gear", "tire"])
def test_the_vertical_load_at_the_peak_drag_is_the_oracles(vertical_load):
    """The report's drag-to-vertical ratio: F_R at the moment of the peak drag,
    which lies between steps, against DOP853's dense output at its own peak."""
    cases = loads_and_energy("configs/baseline.toml", {"vertical_load": vertical_load})
    for s0, ours in cases.items():
        ref = oracle_landing(s0, 75.6, 2.0, vertical_load=vertical_load)
        # The baseline's tolerances are 1e-3: its solution, not the oracle's, sets the gap.
        assert ours["peak_drag_time"] == pytest.approx(ref["peak_drag_time"], abs=1e-4)
        assert ours["vertical_load_at_peak_drag"] == pytest.approx(
            ref["load_at_peak_drag"], rel=1e-3
        )
        assert ours["peak_drag"] / ours["vertical_load_at_peak_drag"] <= 1.0 + 1e-12  # |μ| <= 1
