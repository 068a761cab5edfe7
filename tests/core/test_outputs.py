"""The output columns' one table (core.outputs): the slots the kernels write by
name, and the columns, units and kinds the files take from it."""

import inspect
import re

from spinup_cli import columns
from spinup_cli.core import batch, dopri, layout
from spinup_cli.core.outputs import (
    ABOVE,
    HISTORY,
    HISTORY_COLUMNS,
    INT,
    INT_OUTPUTS,
    OUTPUT_COLUMNS,
    REAL,
    REAL_OUTPUTS,
    HistorySlot,
    IntSlot,
    RealSlot,
)


def test_slots_number_the_table_in_order():
    for slots, names in (
        (RealSlot, REAL_OUTPUTS),
        (IntSlot, INT_OUTPUTS),
        (HistorySlot, HISTORY_COLUMNS),
    ):
        assert [(s.name, s.value) for s in slots] == [
            (name.upper(), slot) for slot, name in enumerate(names)
        ]


def test_every_column_has_one_entry_and_a_writer():
    names = [c.name for c in OUTPUT_COLUMNS]
    assert len(names) == len(set(names))
    assert len(HISTORY_COLUMNS) == len(set(HISTORY_COLUMNS))
    for c in OUTPUT_COLUMNS:
        assert c.written in (REAL, INT, ABOVE)
        assert c.kind in ("float", "int", "bool", "string")
        assert c.unit and c.description
        # What only the kernel keeps is one of its outputs.
        assert c.stored or c.written != ABOVE
    assert all(c.unit and c.description for c in HISTORY)


def test_the_files_take_units_descriptions_and_kinds_from_the_table():
    stored = [c for c in OUTPUT_COLUMNS if c.stored]
    assert list(columns.COLUMN_UNITS) == [c.name for c in stored]
    assert list(columns.COLUMN_UNITS.values()) == [c.unit for c in stored]
    assert list(columns.COLUMN_DESCRIPTIONS.values()) == [c.description for c in stored]
    assert [columns.column_kind(c.name) for c in stored] == [c.kind for c in stored]
    assert columns.HISTORY_UNITS == {c.name: c.unit for c in HISTORY}


def test_the_counts_rows_are_the_integer_outputs():
    assert (layout.STEPS, layout.REJECTED, layout.STATUS) == tuple(IntSlot)
    assert layout.COUNTS == len(INT_OUTPUTS)


def _written_slots(function, array, slots):
    """The members of ``slots`` that ``function`` writes into ``array`` by
    name, and whether it writes any slot by a number."""
    source = inspect.getsource(function)
    named = re.findall(rf"{array}\[\w+, {slots.__name__}\.(\w+)\] =", source)
    numbered = re.findall(rf"{array}\[\w+, \d+\]", source)
    return named, numbered


def test_the_kernels_write_every_slot_once_by_name():
    for function, array, slots in (
        (dopri.write_results, "real_out", RealSlot),
        (dopri.record_row, "history", HistorySlot),
        (batch.land_points, "int_out", IntSlot),
    ):
        named, numbered = _written_slots(function.py_func, array, slots)
        assert sorted(named) == sorted(s.name for s in slots), function
        assert not numbered, function
