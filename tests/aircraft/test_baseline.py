"""The paper's baseline as one data file: every value with its unit and source,
the config's defaults taken from it, configs/baseline.toml writing the same
values, and ``spinup aircraft show baseline`` printing it."""

import fnmatch
import json
import tomllib
from importlib import resources
from pathlib import Path

import pytest

from spinup_cli.aircraft import baseline
from spinup_cli.config import Config

from processes import invoke

ROOT = Path(__file__).resolve().parents[2]
# The tables of configs/baseline.toml that hold no value of the paper's case:
# the model switches are spinup's readings of the paper (docs/model.md), and
# [output] says where a file goes.
NOT_THE_PAPERS = ("model", "output")


def data_file():
    text = resources.files("spinup_cli.aircraft").joinpath("baseline.toml").read_text()
    return tomllib.loads(text)


def written(path):
    """Dotted key -> value of every key a config file writes, but the tables
    that hold no value of the paper's case."""
    data = tomllib.loads(path.read_text())
    return {
        f"{table}.{key}": value
        for table, keys in data.items()
        if table not in NOT_THE_PAPERS
        for key, value in keys.items()
    }


def same(a, b):
    """Equal and of one type: 16 is not 16.0, as a strict config sees it."""
    return type(a) is type(b) and a == b


def test_every_entry_has_a_unit_and_a_source_or_an_assumption():
    entries = [
        (f"{table}.{key}", raw)
        for table, keys in data_file().items()
        if isinstance(keys, dict)
        for key, raw in keys.items()
    ]
    assert len(entries) == len(baseline.load().parameters) > 20
    for key, raw in entries:
        assert set(raw) in ({"value", "unit", "source"}, {"value", "unit", "assumption"}), key
        assert raw["unit"].strip(), key
        words = raw.get("source") or raw.get("assumption")
        assert len(words.strip()) > 10, key
    # The one value whose source is the words of an assumption in docs/model.md.
    assert baseline.load().parameters["aircraft.unsprung_mass"].assumption


def test_configs_baseline_writes_the_data_files_values_every_one():
    in_file = written(ROOT / "configs" / "baseline.toml")
    values = {key: entry.value for key, entry in baseline.load().parameters.items()}
    assert set(in_file) == set(values)
    differ = {
        key: (in_file[key], values[key]) for key in values if not same(in_file[key], values[key])
    }
    assert differ == {}


def test_the_config_defaults_are_the_data_files_values():
    config = Config()
    parameters = baseline.load().parameters
    for key, entry in parameters.items():
        table, _, name = key.partition(".")
        assert same(getattr(getattr(config, table), name), entry.value), key


def test_an_entry_without_its_source_or_unit_is_refused():
    with pytest.raises(ValueError, match="tire.mass: give value, unit, and a source"):
        baseline._entry("tire.mass", {"value": 110.0, "unit": "kg"})
    with pytest.raises(ValueError, match="must not be empty"):
        baseline._entry("tire.mass", {"value": 110.0, "unit": "", "source": "Table 2"})
    with pytest.raises(ValueError, match="a source or an assumption"):
        baseline._entry("tire.mass", {"value": 1.0, "unit": "kg", "source": "a", "assumption": "b"})


def test_the_data_file_is_package_data():
    package_data = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"][
        "package-data"
    ]["spinup_cli.aircraft"]
    assert any(fnmatch.fnmatch("baseline.toml", pattern) for pattern in package_data)


def test_show_baseline_prints_every_value_with_its_unit_and_source():
    result = invoke("aircraft", "show", "baseline")
    assert result.exit_code == 0, result.output
    assert result.output.startswith("baseline: Boeing 747-400")
    lines = result.output.splitlines()
    for key, entry in baseline.load().parameters.items():
        assert any(
            line.startswith(f"  {key} = ") and f" [{entry.unit}]  " in line for line in lines
        ), key
    assert "  tire.radius = 0.622 [m]  Alroqi & Wang (2015), Table 2" in result.output
    assert "  aircraft.unsprung_mass = 6000 [kg]  assumption: " in result.output


def test_show_baseline_json_in_any_case():
    result = invoke("aircraft", "show", " BaseLine", "--json")
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert data["name"] == "baseline"
    raw = {f"{t}.{k}": v["value"] for t, ks in data_file().items() if isinstance(ks, dict)
           for k, v in ks.items()}  # fmt: skip
    assert {k: p["value"] for k, p in data["parameters"].items()} == raw
    assert data["parameters"]["aircraft.mass"] == {
        "value": 295743.0,
        "unit": "kg",
        "source": baseline.load().parameters["aircraft.mass"].source,
        "derived": False,
        "assumption": False,
    }


def test_the_help_says_what_the_baseline_is():
    result = invoke("aircraft", "show", "--help")
    assert result.exit_code == 0
    assert 'NAME "baseline" is the paper\'s case' in result.output
