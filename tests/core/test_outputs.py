"""The output columns' one table (core.outputs): the slots the kernels write by
name, and the columns, units and kinds the files take from it."""

import inspect
import re

from spinup_cli.core import batch, dopri, layout
from spinup_cli.core.outputs import (
    ABOVE,
    HISTORY,
    HISTORY_COLUMNS,
    INT,
    OUTPUT_COLUMNS,
    REAL,
    HistorySlot,
    IntSlot,
    RealSlot,
)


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


def test_the_counts_rows_are_the_integer_outputs():
    assert (layout.STEPS, layout.REJECTED, layout.STATUS) == tuple(IntSlot)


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
