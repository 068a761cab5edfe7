"""select_rows on its own: a frame's rows by the values of its axes."""

import pandas as pd
import pytest

from spinup_cli.analysis.select import SelectionError, select_rows

FRAME = pd.DataFrame(
    {
        "slip_ratio": [1.0, 1.0, 0.5, 0.5],
        "touchdown_speed": [70.0, 80.0, 70.0, 80.0],
        "model.vertical_load": ["gear", "tire", "gear", "tire"],
        "wear": [1.0, 2.0, 3.0, 4.0],
    }
)
AXES = ("slip_ratio", "touchdown_speed", "model.vertical_load")


def test_numbers_match_the_nearest_value_and_names_exactly():
    rows, fixed = select_rows(FRAME, AXES, ["slip_ratio=0.5000000001", "model.vertical_load=tire"])
    assert rows["wear"].tolist() == [4.0]
    assert fixed == {"slip_ratio": 0.5, "model.vertical_load": "tire"}


@pytest.mark.parametrize(
    "condition, says",
    [
        ("wear=1", "AXIS one of slip_ratio, touchdown_speed, model.vertical_load"),
        ("slip_ratio", "give AXIS=VALUE"),
        ("slip_ratio=0.7", "has no such value; it has 0.5, 1"),
        ("slip_ratio=fast", "'fast' is not a number"),
        ("model.vertical_load=tyre", "has no such value; it has gear, tire"),
    ],
)
def test_a_condition_that_selects_nothing_says_what_would(condition, says):
    with pytest.raises(SelectionError, match=says):
        select_rows(FRAME, AXES, [condition])


def test_an_axis_fixed_twice_is_refused():
    with pytest.raises(SelectionError, match="fixed twice"):
        select_rows(FRAME, AXES, ["slip_ratio=1", "slip_ratio=0.5"])


THIRDS = pd.DataFrame({"sink_rate": [0.0, 0.5 / 0.99 + 0.02, 52 / 99], "wear": [1.0, 2.0, 3.0]})


def test_a_value_as_the_error_lists_it_selects_its_row():
    with pytest.raises(SelectionError) as refused:
        select_rows(THIRDS, ["sink_rate"], ["sink_rate=0.6"])
    listed = str(refused.value).rpartition("it has ")[2].split(", ")
    assert listed == ["0", "0.525051", "0.525253"]
    for text, wear in zip(listed, THIRDS["wear"], strict=True):
        rows, fixed = select_rows(THIRDS, ["sink_rate"], [f"sink_rate={text}"])
        assert rows["wear"].tolist() == [wear] and fixed["sink_rate"] == rows["sink_rate"].iloc[0]


@pytest.mark.parametrize(
    "condition, says",
    [
        ("sink_rate=0.53", "has no such value"),
        ("sink_rate=0.5", "has no such value"),
        ("sink_rate=0.5251", "has no such value"),  # within 0.00005 of 0.525051
    ],
)
def test_a_number_with_fewer_digits_than_printed_selects_nothing(condition, says):
    """A shorter number only rounds to a value: it may be a typo, and selects nothing."""
    with pytest.raises(SelectionError, match=says):
        select_rows(THIRDS, ["sink_rate"], [condition])


def test_values_alike_at_six_digits_are_listed_with_more_and_ambiguity_is_said():
    close = pd.DataFrame({"sink_rate": [0.5000001, 0.5000002], "wear": [1.0, 2.0]})
    with pytest.raises(SelectionError, match="it has 0.5000001, 0.5000002$"):
        select_rows(close, ["sink_rate"], ["sink_rate=0.6"])
    with pytest.raises(SelectionError, match="has 0.5000001, 0.5000002 at the digits given"):
        select_rows(close, ["sink_rate"], ["sink_rate=0.5"])
    assert select_rows(close, ["sink_rate"], ["sink_rate=0.5000002"])[0]["wear"].tolist() == [2.0]
