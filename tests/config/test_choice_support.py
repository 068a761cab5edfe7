"""A choice's support is the values it can draw: a value of weight 0 never is,
so it does not widen what the config's checks and check's worst corner take,
while each value is still checked alone as its own table checks it."""

import pytest

from spinup_cli.config import Distribution
from spinup_cli.config.distributions import input_ends
from spinup_cli.config.errors import ConfigError
from spinup_cli.config.load import parse_config

# 1e4 N/m alone flattens the baseline tire under its static load (the rolling
# radius would be below 0): a choice that could draw it is refused.
STIFFNESS = '"tire.vertical_stiffness" = {{ distribution = "choice", values = {values}{weights} }}'


def campaign(values, weights=""):
    inputs = STIFFNESS.format(values=values, weights=weights and f", weights = {weights}")
    return f"[campaign]\nlandings = 20\nseed = 1\n[campaign.inputs]\n{inputs}\n"


def test_a_value_that_can_be_drawn_is_checked_at_the_corners():
    with pytest.raises(ConfigError, match="smallest"):
        parse_config(campaign("[1.7e6, 1.0e4]"))


def test_a_value_of_weight_0_does_not_widen_the_support():
    spec = parse_config(campaign("[1.7e6, 1.0e4]", "[1.0, 0.0]")).campaign
    value = spec.inputs["tire.vertical_stiffness"]
    assert value.support() == (1.7e6, 1.7e6)
    assert value.reach(0.001) == ((1.7e6,), {})
    assert input_ends("tire.vertical_stiffness", value) == [
        (1.7e6, "tire.vertical_stiffness = 1.7e+06 (its smallest choice)")
    ]


def test_a_value_of_weight_0_is_still_checked_alone():
    with pytest.raises(ConfigError, match="tire.vertical_stiffness"):
        parse_config(campaign("[1.7e6, -1.0]", "[1.0, 0.0]"))


def test_the_support_of_a_choice_spans_the_values_of_a_weight_above_0():
    value = Distribution("choice", (), (3.0, 1.0, 2.0), (1.0, 0.0, 2.0))
    assert value.support() == (2.0, 3.0)
