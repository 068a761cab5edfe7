"""Every design offers the interface chunks and workers rely on, and agrees with itself on it."""

import numpy as np
import pytest

from spinup_cli.axes import AXES
from spinup_cli.config.load import parse_config
from spinup_cli.design import PointDesign, design_of

CONFIGS = {
    "grid": "[sweep]\nslip_ratio = { start = 0.0, stop = 1.0, num = 3 }\n"
    'touchdown_speed = [70.0, 80.0]\n"aircraft.mass" = [2.5e5, 2.8e5]\n',
    "campaign": "[campaign]\nlandings = 7\nseed = 3\n[campaign.inputs]\n"
    'touchdown_speed = { distribution = "uniform", min = 70.0, max = 80.0 }\n'
    '"aircraft.mass" = { distribution = "uniform", min = 2.5e5, max = 2.8e5 }\n',
    "sensitivity": "[sensitivity]\nsamples = 4\n[sensitivity.inputs]\n"
    "touchdown_speed = { min = 70.0, max = 85.0 }\n",
}


@pytest.mark.parametrize("kind", CONFIGS)
def test_each_design_is_a_point_design_whose_ranges_match_its_indices(kind):
    if kind == "sensitivity":
        pytest.importorskip("SALib")
    design = design_of(parse_config(CONFIGS[kind]))
    assert isinstance(design, PointDesign)
    assert isinstance(design.size, int) and design.size > 3
    assert set(design.parameters) <= set(design.names)
    ranged = design.points(1, design.size - 1)
    indexed = design.points_at(np.arange(1, design.size - 1, dtype=np.int64))
    assert set(ranged) == set(indexed) >= {*design.names, *AXES}
    for name in ranged:
        np.testing.assert_array_equal(ranged[name], indexed[name])
        assert len(ranged[name]) == design.size - 2


def test_an_object_without_the_interface_is_not_a_design():
    class Partial:
        size = 3
        names = ("slip_ratio",)

    assert not isinstance(Partial(), PointDesign)
