"""parse_config on its own: TOML text in, a validated Config or one ConfigError out."""

import math
from pathlib import Path

import pytest

from spinup_cli.axes import AxisRange
from spinup_cli.config import CampaignSpec, ConfigError, Distribution, parse_config

ROOT = Path(__file__).resolve().parents[2]


def test_an_empty_config_is_the_baseline_with_every_default():
    config = parse_config("")
    assert config.aircraft.mass == 295743.0 and config.aircraft.main_gear_wheels == 16
    assert config.model.vertical_load == "gear" and config.solver.method == "adaptive"
    assert config.axis("slip_ratio") == (1.0,) and config.campaign is None


def test_a_key_of_a_table_replaces_its_default_and_nothing_else():
    config = parse_config("[tire]\nradius = 0.7\n")
    assert config.tire.radius == 0.7
    assert config.tire.mass == parse_config("").tire.mass


def test_an_unknown_key_names_its_line_and_the_nearest_valid_key():
    with pytest.raises(ConfigError) as caught:
        parse_config("[aircraft]\n\nmas = 1.0\n", source="a.toml")
    error = caught.value
    assert (error.source, error.line, error.key) == ("a.toml", 3, "aircraft.mas")
    assert "did you mean 'mass'" in error.message


def test_a_string_is_not_a_mass_and_inf_is_not_a_number():
    for text in ('[aircraft]\nmass = "heavy"\n', "[aircraft]\nmass = inf\n"):
        with pytest.raises(ConfigError, match="aircraft.mass"):
            parse_config(text)


def test_set_overrides_the_file_and_is_blamed_for_its_own_bad_value():
    config = parse_config("[aircraft]\nmass = 2e5\n", overrides=["aircraft.mass=2.5e5"])
    assert config.aircraft.mass == 2.5e5 and config.overrides == ("aircraft.mass=2.5e5",)
    with pytest.raises(ConfigError) as caught:
        parse_config("[aircraft]\nmass = 2e5\n", overrides=["aircraft.mass=-1.0"])
    assert caught.value.source == "--set aircraft.mass=-1.0"


WRITTEN = (ROOT / "configs/baseline.toml").read_text()  # a file that writes every key


@pytest.mark.parametrize(
    "override, key",
    [
        ("model.vertical_load=ramp", "model.ramp_load"),
        ("model.wear_coefficient=1e-4", "model.hardness"),
        ("solver.max_step=1e-7", "solver.min_step"),
        ("solver.max_steps=10", "solver.duration"),
    ],
)
def test_a_set_that_makes_another_key_wrong_is_blamed_not_the_file(override, key):
    """The check fails at a key the file writes well, or not at all: the --set did it."""
    with pytest.raises(ConfigError) as caught:
        parse_config(WRITTEN, "baseline.toml", overrides=[override])
    error = caught.value
    assert (error.source, error.key, error.line) == (f"--set {override}", key, None)
    # The same keys written in a file are blamed at the line of the key reported.
    table, _, name = override.partition("=")[0].partition(".")
    value = override.partition("=")[2]
    value = f'"{value}"' if value == "ramp" else value
    with pytest.raises(ConfigError) as written:
        parse_config(f"[{table}]\n{name} = {value}\n", "own.toml")
    assert written.value.source == "own.toml" and written.value.key == key


def test_a_range_axis_stays_three_numbers_with_linspace_values():
    config = parse_config("[sweep]\ntouchdown_speed = { start = 60.0, stop = 80.0, num = 5 }\n")
    axis = config.axis("touchdown_speed")
    assert isinstance(axis, AxisRange) and len(axis) == 5
    assert list(axis) == [60.0, 65.0, 70.0, 75.0, 80.0]


def test_parameter_axes_keep_the_order_they_are_written_in():
    text = '[sweep]\n"tire.radius" = [0.6, 0.7]\n"aircraft.mass" = [2e5, 2.5e5]\n'
    assert list(parse_config(text).parameter_axes) == ["tire.radius", "aircraft.mass"]


def test_a_campaign_becomes_its_spec_with_distributions_and_compare_levels():
    text = (
        "[campaign]\nlandings = 10\nseed = 3\n[campaign.inputs]\n"
        'sink_rate = { distribution = "lognormal", median = 0.6, sigma = 0.2, max = 3.05 }\n'
        '"aircraft.mass" = 2.4e5\n[campaign.compare]\nslip_ratio = [1.0, 0.0]\n'
    )
    spec = parse_config(text).campaign
    assert isinstance(spec, CampaignSpec) and (spec.landings, spec.seed) == (10, 3)
    sink = spec.inputs["sink_rate"]
    assert isinstance(sink, Distribution) and sink.kind == "lognormal"
    assert sink.get("median") == 0.6 and sink.get("max") == 3.05
    assert spec.inputs["aircraft.mass"] == 2.4e5
    assert spec.compare == ("slip_ratio", (1.0, 0.0))
    # The truncation keeps the part of the CDF below 3.05 m/s: a lognormal's CDF there.
    z = math.log(3.05 / 0.6) / 0.2
    assert sink.window()[1] == pytest.approx(0.5 * math.erfc(-z / math.sqrt(2.0)), rel=1e-12)


def test_the_digest_follows_the_physics_not_the_output_path():
    base = parse_config("")
    assert parse_config('[output]\npath = "elsewhere.parquet"\n').digest() == base.digest()
    assert parse_config("[tire]\nradius = 0.7\n").digest() != base.digest()


def test_a_tire_smaller_than_its_rim_is_refused_at_the_tire():
    with pytest.raises(ConfigError, match="must be larger than its rim") as caught:
        parse_config("[tire]\nradius = 0.2\n")
    assert caught.value.key == "tire.radius"


def test_a_refusal_prints_a_value_as_people_write_it():
    # The A380's rim, 23 in, is 0.2921 m: its float printed as 0.29209999999999997.
    with pytest.raises(ConfigError) as refused:
        parse_config('[aircraft]\npreset = "A388"\n[tire]\nradius = 0.25\n')
    assert "(rim.radius = 0.2921 m)" in str(refused.value)
