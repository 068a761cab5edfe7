"""What a campaign and an analysis share: the compare key, counts, unknown keys, corners, size."""

from __future__ import annotations

import os

from ..axes import AXES, MAX_POINTS, PARAMETERS
from ..text import did_you_mean, in_bytes
from .checks import (
    check_corners,
    dotted_entries,
    key_check,
    not_sweepable,
    value_extremes,
)
from .cross import CROSS_CHECKED
from .errors import DOCS, set_of
from .tables import axis_values


def whole_number(raw, table, key, least, default, ctx):
    """A whole number >= ``least`` at ``raw[key]`` (``default`` if absent; None: required)."""
    value = raw.get(key, default)
    if value is None:
        raise ctx.error(f"{table}.{key}", f"is missing: give it, a whole number >= {least}")
    if isinstance(value, bool) or not isinstance(value, int) or value < least:
        raise ctx.error(
            f"{table}.{key}", f"must be a whole number >= {least}, got {value!r}", key=key
        )
    return value


def refuse_unknown(raw, table, valid, ctx):
    """Refuse a key of [table] not in ``valid``, naming the nearest valid one."""
    unknown = [key for key in raw if key not in valid]
    if not unknown:
        return
    key = unknown[0]
    head, dot, rest = key.partition(".")
    if dot and head in valid:  # a quoted "inputs.x": one key, not x in [table.inputs]
        hint = f"write {rest!r} in [{table}.{head}]; "
    else:
        hint = did_you_mean(key, valid)
        hint = f"{hint} " if hint else ""
    raise ctx.error(
        f"{table}.{key}",
        f"unknown key in [{table}]; {hint}valid: {', '.join(valid)} (see {DOCS})",
        key=key,
    )


def parse_compare(raw_compare, table, inputs, data, ctx):
    """The ``[TABLE.compare]`` of a campaign or an analysis: ``(key, levels)``, or ()."""
    if raw_compare is None:
        return ()
    section = f"{table}.compare"
    pairs = (
        dotted_entries(raw_compare, lambda value: False) if isinstance(raw_compare, dict) else []
    )
    if len(pairs) != 1:
        raise ctx.error(section, "give exactly one key, its levels a list", section)
    ((key, levels),) = pairs
    where = f'{section}."{key}"'
    if key not in AXES and key not in PARAMETERS:
        raise ctx.error(where, not_sweepable(key), section, key)
    if key in inputs:
        raise ctx.error(
            where,
            "is also an input; a compare key is run at each of its levels for every "
            "landing, so it cannot be sampled too",
            section,
            key,
        )
    if not isinstance(levels, list):
        raise ctx.error(where, "give its levels as a list", section, key)
    try:
        levels = axis_values(key, levels, key_check(key, data, ctx), False)
    except ValueError as exc:
        raise ctx.error(where, str(exc), section, key) from None
    return (key, levels)


def check_sampled(data, ends, compare, table, ctx):
    """The corners of a campaign's or an analysis's inputs and compare levels
    (:func:`check_corners`), a corner's error at the input that makes it, or
    the --set that gave one."""
    sections = dict.fromkeys(ends, f"{table}.inputs")
    if compare and compare[0] in CROSS_CHECKED:
        key, levels = compare
        ends = {
            **ends,
            key: [(v, f"{w} (a compare level)") for v, w in value_extremes(key, levels)],
        }
        sections[key] = f"{table}.compare"

    def blame(names, message):
        if len(names) > 1:  # the one a --set gave, if any: what changed
            names = [n for n in names if set_of(ctx.given, f"{sections[n]}.{n}")] or [None]
        name = names[0]
        if name is None:
            return ctx.error(f"{table}.inputs", message, f"{table}.inputs")
        return ctx.error(f'{sections[name]}."{name}"', message, sections[name], name)

    check_corners(data, {name: e for name, e in ends.items() if e}, blame)


def physical_memory():
    """This machine's physical memory in bytes, or None where the system does not say."""
    try:
        pages, size = os.sysconf("SC_PHYS_PAGES"), os.sysconf("SC_PAGE_SIZE")
    except (AttributeError, ValueError, OSError):
        return None
    return pages * size if pages > 0 and size > 0 else None


def table_width(config, inputs, compare):
    """Columns of a campaign's or an analysis's results table: landing, its
    inputs and compare key, the result columns."""
    from ..columns import result_columns

    names = (*inputs, *compare[:1])
    varied = tuple(name for name in names if name not in AXES)
    return 1 + len(names) + sum(c not in names for c in result_columns(config, varied))


def check_rows(landings, rows, levels, columns, key, reader, ctx):
    """Refuse rows that cannot be indexed (int64) or held: the table of
    ``rows`` x ``columns`` numbers of 8 bytes, which ``reader`` holds whole
    (a sampler's design, ``rows`` x its inputs, is smaller), must fit in this
    machine's physical memory. ``landings``: how they come, in words."""
    counted = landings + (f" x {levels} compare levels = {rows} rows" if levels > 1 else "")
    smaller = f"lower {key}" + (" or the compare levels" if levels > 1 else "")
    if rows > MAX_POINTS:
        raise ctx.error(
            key,
            f"{counted}: more rows than can be indexed ({MAX_POINTS}, int64); {smaller}",
            key=key.rpartition(".")[2],
        )
    memory, size = physical_memory(), rows * columns * 8
    if memory is not None and size > memory:
        raise ctx.error(
            key,
            f"{counted}: their results, {rows} rows x {columns} columns x 8 bytes = "
            f"{in_bytes(size)}, are held whole by {reader}, more than this machine's memory "
            f"({in_bytes(memory)}); {smaller}",
            key=key.rpartition(".")[2],
        )
