"""The [sweep] parameter axes, and checks of a whole config at the corners of what its rows take."""

from __future__ import annotations

import itertools
import math
from typing import Any

from pydantic import (
    ValidationError,
)

from ..axes import (
    AXES,
    INTEGER_AXES,
    MAX_POINTS,
    PARAMETERS,
    STRING_AXES,
    axis_extremes,
    check_axis_value,
)
from ..text import did_you_mean
from .cross import CROSS_CHECKED
from .errors import DOCS, ConfigError, ConfigText, key_line
from .locate import describe_error
from .tables import TABLES, Config, axis_values

_LANDING_TABLES = ("landing", "sweep")


def split_sweep(data):
    """``data`` with the parameter axes taken out of [sweep], and those axes
    as (dotted name, raw value) pairs in the order written.

    A parameter is a dotted key, quoted (``"aircraft.mass" = ...``) or not
    (TOML then nests it: ``aircraft = {mass = ...}``).
    """
    sweep = data.get("sweep")
    if not isinstance(sweep, dict):
        return data, []
    pairs = dotted_entries(sweep, lambda value: set(value) <= {"start", "stop", "num"})
    kept = {name: value for name, value in pairs if "." not in name}
    return {**data, "sweep": kept}, [(name, value) for name, value in pairs if "." in name]


def not_sweepable(name):
    """Why ``name`` cannot be a parameter axis, and what to write instead."""
    table, _, key = name.partition(".")
    if table in _LANDING_TABLES and key in AXES:
        return f"the landing axes are written without a table: {key} = ..."
    if table == "solver":
        return "solver settings are not parameter axes; run one sweep per setting"
    if name == "aircraft.name":
        return "is a label, not a number"
    hint = did_you_mean(name, PARAMETERS)
    hint = f"{hint} " if hint else ""
    return f"not a parameter that can be swept; {hint}they are listed in {DOCS}"


def parameter_check(name, data, ctx):
    """check(value) for axis ``name``: the value as its own table validates it."""
    table, _, key = name.partition(".")
    model: Any = Config.model_fields[table].annotation
    base = dict(data.get(table) or {})

    def check(value):
        try:
            validated = model.model_validate({**base, key: value})
        except ValidationError as exc:
            error = exc.errors()[0]
            error = {**error, "loc": (table, *error["loc"])}
            raise ValueError(describe_error(error, ctx).message) from None
        return getattr(validated, key)

    return check


def parameter_axes(parameters, data, ctx):
    """Validate the parameter axes: dotted name -> values, in the order written."""
    axes = {}
    for name, raw in parameters:
        where = f'sweep."{name}"'

        def fail(message, name=name, where=where):
            if f"sweep.{name}" in ctx.given:
                return ConfigError(f"--set {ctx.given[f'sweep.{name}']}", None, message)
            return ConfigError(ctx.source, where, message, key_line(ctx.text, "sweep", name))

        if name not in PARAMETERS:
            raise fail(not_sweepable(name))
        if name in axes:
            raise fail("given twice; give each parameter axis once")
        check = parameter_check(name, data, ctx)
        ranges = name not in STRING_AXES and name not in INTEGER_AXES
        try:
            axes[name] = axis_values(name, raw, check, ranges)
        except ValueError as exc:
            raise fail(str(exc)) from None
    return axes


def check_corners(data, ends, blame):
    """Validate the whole config at every corner of the values its rows take.

    ends: dotted name -> its ends, each ``(value, words)``: a grid axis's
    smallest and largest value, the support of a campaign input's
    distribution (after truncation), an analysis input's range, the levels of
    a compare key; one end for a value that does not vary. Each check across
    keys is monotonic in each of :data:`~.cross.CROSS_CHECKED` (the tire against its
    rim, the static load against the tire), so a config valid at every corner
    is valid inside. blame(names, message) gives the ConfigError of a corner
    that fails, ``names`` the keys that make it fail: those whose other end
    would mend it (all of them, where none alone would).
    """
    crossed = [name for name in ends if name in CROSS_CHECKED]

    def error_at(corner):
        changed: dict[str, dict] = {}
        for name, (value, _) in zip(crossed, corner, strict=True):
            table, _, key = name.partition(".")
            changed.setdefault(table, dict(data.get(table) or {}))[key] = value
        try:
            Config.model_validate({**data, **changed})
        except ValidationError as exc:
            return describe_error(exc.errors()[0], ConfigText()).message
        return None

    for corner in itertools.product(*(ends[name] for name in crossed)) if crossed else ():
        message = error_at(corner)
        if message is None:
            continue
        causes = [
            i
            for i, name in enumerate(crossed)
            if any(
                error_at((*corner[:i], end, *corner[i + 1 :])) is None
                for end in ends[name]
                if end != corner[i]
            )
        ] or range(len(crossed))
        at = ", ".join(corner[i][1] for i in causes)
        raise blame([crossed[i] for i in causes], f"at {at}: {message}")


def value_extremes(name, values):
    """The ends of a list of values (or a range) for :func:`check_corners`."""
    low, high = axis_extremes(values)
    return [(low, f"{name} = {low:g}")] + ([(high, f"{name} = {high:g}")] if high != low else [])


def check_grid(config, data, axes, ctx):
    """A grid valid at every corner of its parameter axes, and small enough
    to be indexed, its parameter axes included."""

    def blame(names, message):
        if len(names) == 1:
            return ctx.error(f'sweep."{names[0]}"', message, "sweep", names[0])
        setting = next((f"sweep.{n}" for n in names if f"sweep.{n}" in ctx.given), None)
        return ctx.error(setting or "sweep", message)

    crossed = {name: values for name, values in axes.items() if name in CROSS_CHECKED}
    check_corners(
        data, {name: value_extremes(name, values) for name, values in crossed.items()}, blame
    )
    shape = [len(v) for v in axes.values()] + [len(config.axis(name)) for name in AXES]
    points = math.prod(shape)
    if points > MAX_POINTS:
        raise ctx.error(
            "sweep",
            f"the grid has {points:.3g} points, more than can be indexed ({MAX_POINTS:.3g}); "
            "make its axes shorter",
        )


def key_check(name, data, ctx):
    """check(value) for a landing axis or a parameter, as [sweep] validates it."""
    if name in AXES:
        return lambda value: check_axis_value(name, value)
    return parameter_check(name, data, ctx)


def dotted_entries(table, is_value):
    """(name, value) pairs of a TOML table whose keys may be dotted names.

    An unquoted dotted key (``aircraft.mass = ...``) reaches us nested, as a
    table named like one of the config's; it is flattened back to its name,
    unless ``is_value`` says the table is a value itself (a range, a
    distribution).
    """
    pairs = []
    for key, value in table.items():
        if isinstance(value, dict) and key in TABLES and not is_value(value):
            pairs += [(f"{key}.{sub}", v) for sub, v in value.items()]
        else:
            pairs.append((key, value))
    return pairs
