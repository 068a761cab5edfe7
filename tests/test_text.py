"""The words every message uses for numbers, counts, sizes and suggestions."""

import math

import pytest

from spinup_cli import text


@pytest.mark.parametrize(
    ("value", "shown"),
    [(0.29209999999999997, "0.2921"), (8157.0312, "8157.03"), (3, "3"), (True, "True"),
     (math.nan, "nan"), (-math.inf, "-inf"), (1.5e-7, "1.5e-07"), ("gear", "gear")],
)  # fmt: skip
def test_a_number_has_six_significant_digits_and_non_finite_ones_read_as_python(value, shown):
    assert text.number(value) == shown


def test_a_value_takes_its_unit_unless_it_has_none():
    assert text.with_unit(0.29209999999999997, "m") == "0.2921 m"
    assert text.with_unit(0.5, "-") == "0.5"
    assert text.with_unit(2, "") == "2"


@pytest.mark.parametrize(("count", "shown"), [(0, "0 points"), (1, "1 point"), (2, "2 points")])
def test_a_count_is_singular_only_at_one(count, shown):
    assert text.counted(count, "point") == shown
    assert text.counted(1, "analysis", "analyses") == "1 analysis"
    assert text.counted(3, "analysis", "analyses") == "3 analyses"


@pytest.mark.parametrize(
    ("count", "shown"),
    [(512, "512 bytes"), (1024, "1 KiB"), (3 * 2**20 + 2**19, "3.5 MiB"), (48 * 2**40, "48 TiB"),
     (2**60, "1 EiB"), (2**20 - 1, "1.02e+03 KiB")],
)  # fmt: skip
def test_sizes_are_binary_units(count, shown):
    assert text.in_bytes(count) == shown


@pytest.mark.parametrize(
    ("seconds", "shown"),
    [(0.5, "0.5 s"), (119.0, "1.2e+02 s"), (120.0, "2 min"), (7200.0, "2 h"),
     (3 * 86400.0, "3 days"), (2 * 365.25 * 86400, "2 years")],
)  # fmt: skip
def test_a_duration_takes_the_largest_unit_it_is_two_of(seconds, shown):
    assert text.duration(seconds) == shown


def test_a_suggestion_names_the_nearest_valid_name_or_nothing():
    assert text.did_you_mean("sink_rat", ["sink_rate", "slip_ratio"]) == "did you mean 'sink_rate'?"
    assert text.did_you_mean("zzz", ["sink_rate"]) == ""
    assert sorted(text.closest("A32", ["A320", "A321", "B738"], cutoff=0.3, n=3)[:2]) == [
        "A320",
        "A321",
    ]
