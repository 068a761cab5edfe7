"""The Arrow schema of an output, its ``spinup.*`` metadata keys, and column labels.

A column's Arrow type follows :func:`spinup_cli.columns.column_kind`; the
metadata a sweep writes is handed to :mod:`.writer` finished.
"""

import json
import math
import numbers

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc

from ..columns import column_description, column_kind, column_unit

META_PREFIX = "spinup."


ARROW_TYPES = {"string": pa.string(), "bool": pa.bool_(), "int": pa.int64(), "float": pa.float64()}


NUMPY_TYPES = {pa.float64(): np.float64, pa.int64(): np.int64}


def count_failures(table):
    """Rows of a sweep table whose status is not "ok"."""
    # By message counts: comparing with a Python "ok" would import pandas.
    counts = pc.value_counts(table.column("status")).to_pylist()
    return sum(c["counts"] for c in counts if c["values"] != "ok")


def _column_type(name):
    return ARROW_TYPES[column_kind(name)]


def count_bottomed(table):
    """Rows of a sweep table whose tire bottomed on its rim."""
    if "tire_bottomed" not in table.column_names:
        return 0
    return int(pc.sum(table.column("tire_bottomed")).as_py() or 0)


def schema(columns):
    """Arrow schema of the sweep columns, each field carrying its unit and description."""
    return pa.schema(
        [
            pa.field(
                n,
                _column_type(n),
                metadata={"unit": column_unit(n), "description": column_description(n)},
            )
            for n in columns
        ]
    )


def row_bytes(columns):
    """Uncompressed bytes per row of these columns: a bound for the file's size."""
    # A value of 8 bytes, a bit of a boolean rounded up, a string its offset too.
    per_type = {pa.bool_(): 1, pa.string(): 12}
    return sum(per_type.get(_column_type(n), 8) for n in columns)


def label(name, units, value=None):
    """``name [unit]``, or with a value ``name = value unit``, from a file's units.

    units: column -> unit, as the file records them; "-" (no unit) is left out.
    """
    unit = units.get(name, "-")
    if value is not None:
        shown = f"{value:g}" if isinstance(value, numbers.Number) else str(value)
        return f"{name} = {shown}" + ("" if unit == "-" else f" {unit}")
    return name if unit == "-" else f"{name} [{unit}]"


def layout(metadata, columns):
    """``(units, axes, compare key)`` of a sweep or campaign file from its metadata.

    units: column -> unit; axes: the grid's axes among ``columns``, slowest
    first; compare key: a campaign's, or None.
    """
    from ..axes import AXIS_NAMES

    resolved = json.loads(metadata.get("resolved", "{}"))
    axes = [a for a in resolved.get("grid_order", AXIS_NAMES) if a in columns]
    sampled = resolved.get("campaign") or resolved.get("sensitivity") or {}
    compare = next(iter(sampled.get("compare", {})), None)
    return json.loads(metadata.get("units", "{}")), axes, compare


def to_table(columns, table_schema):
    """The sweep columns (numpy arrays) as an Arrow table of ``table_schema``.

    Built from the arrays' buffers: ``pa.array`` would import pandas for
    numpy input, and the sweep needs none of it.
    """
    return pa.Table.from_arrays(
        [_arrow_array(columns[f.name], f.type) for f in table_schema], schema=table_schema
    )


def _arrow_array(values, kind):
    if kind == pa.string():
        encoded = [str(v).encode() for v in values]
        offsets = np.zeros(len(encoded) + 1, dtype=np.int32)
        np.cumsum([len(e) for e in encoded], out=offsets[1:])
        buffers = [None, pa.py_buffer(offsets), pa.py_buffer(b"".join(encoded))]
    elif kind == pa.bool_():
        bits = np.packbits(np.asarray(values, dtype=bool), bitorder="little")
        buffers = [None, pa.py_buffer(bits)]
    else:
        numbers = np.ascontiguousarray(values, dtype=NUMPY_TYPES[kind])
        buffers = [None, pa.py_buffer(numbers)]
    return pa.Array.from_buffers(kind, len(values), buffers)


def strict_json(value):
    """The summary with NaN as None: JSON has no NaN."""
    if isinstance(value, dict):
        return {k: strict_json(v) for k, v in value.items()}
    if isinstance(value, list):
        return [strict_json(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value
