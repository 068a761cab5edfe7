"""The distributions of [campaign.inputs]: validated from TOML, and sampled by inverse CDF.

Each kind is a class, a pydantic model of its table (:mod:`.continuous`:
normal, lognormal, uniform, triangular, weibull; :mod:`.discrete`: choice,
empirical), looked up by name in :data:`DISTRIBUTIONS`; its errors become
one sentence naming the key to change. :class:`Distribution` is the
validated input the designs sample from, its kind named; a new kind is a
new class here and nothing elsewhere.
"""

from __future__ import annotations

from typing import Annotated, get_args

from pydantic import Field, TypeAdapter, ValidationError

from ...text import closest, did_you_mean
from ..cross import CROSS_CHECKED
from .base import Distribution, RangeSpec
from .continuous import Lognormal, Normal, Triangular, Uniform, Weibull
from .discrete import Choice, Empirical

__all__ = ["DISTRIBUTIONS", "Distribution", "RangeSpec", "describe", "input_ends"]

#: Every kind, in the order messages list them: the one list a new kind joins.
KINDS = Normal | Lognormal | Uniform | Triangular | Weibull | Choice | Empirical

#: Each kind by its name.
DISTRIBUTIONS = {kind.name(): kind for kind in get_args(KINDS)}

#: A distribution's table, told apart by its ``distribution`` key.
DISTRIBUTION_SPEC = TypeAdapter(Annotated[KINDS, Field(discriminator="distribution")])


def _spec_error(kind, spec, error):
    """pydantic's errors of a distribution's table as one sentence: what to change."""
    errors = error.errors()
    takes = [key for keys in DISTRIBUTIONS[kind].keys() for key in keys]
    unknown = [e["loc"][-1] for e in errors if e["type"] == "extra_forbidden"]
    if unknown:
        hint = did_you_mean(unknown[0], takes)
        hint = f"; {hint}" if hint else ""
        return (
            f"a {kind} distribution takes {', '.join(takes)}; "
            f"unknown: {', '.join(sorted(unknown))}{hint}"
        )
    missing = [e["loc"][-1] for e in errors if e["type"] == "missing"]
    if missing:
        return f"a {kind} distribution needs {', '.join(missing)}"
    first = errors[0]
    key = next((part for part in reversed(first["loc"]) if isinstance(part, str)), kind)
    if first["type"] == "value_error":
        return first["msg"].removeprefix("Value error, ")
    if first["type"] == "greater_than":
        return f"{key} must be > 0, got {first['input']:g}"
    if key == "values":
        return "values must be a non-empty list"
    if first["type"] == "string_type":
        return f"{key} must be a string (a file path or a column name), got {first['input']!r}"
    if key == "weights" and first["loc"][-1] == "weights":
        count = len(spec.get("values") or ())
        return f"weights must be a list of {count} numbers, one per value"
    return f"{key} must be a finite number, got {first['input']!r}"


def parse_distribution(name, spec, check, base):
    """A validated :class:`Distribution` from its TOML table, for input ``name``.

    check(value) validates a value as the input's own table does; base: the
    config's path, which an empirical input's file is relative to.
    """
    if "distribution" not in spec:
        near = closest("distribution", spec)
        hint = f" ({near[0]!r} looks like a typo of it)" if near else ""
        raise ValueError(
            f"the key distribution is missing{hint}: give distribution = one of "
            f"{', '.join(DISTRIBUTIONS)}, with its parameters"
        )
    kind = spec["distribution"]
    if kind not in DISTRIBUTIONS:
        raise ValueError(f"distribution must be one of {', '.join(DISTRIBUTIONS)}, got {kind!r}")
    try:
        model = DISTRIBUTION_SPEC.validate_python(spec)
    except ValidationError as exc:
        raise ValueError(_spec_error(kind, spec, exc)) from None
    return DISTRIBUTIONS[kind].validated(name, model, spec, check, base)


def input_ends(name, value):
    """The ends of a campaign input for :func:`~..checks.check_corners`: its
    fixed value, or the support of its distribution after truncation (choice:
    its smallest and largest value of a weight above 0; empirical: its file's).
    An end the distribution only tends to (infinity, a lognormal's or a
    Weibull's 0) is checked at a value that far."""
    if name not in CROSS_CHECKED:
        return []  # not checked across keys: its own table's check is enough
    if not isinstance(value, Distribution):
        return [(value, f"{name} = {value:g} (fixed)")]
    return value.ends(name)


def describe(distribution):
    """A distribution in words, for ``spinup check``."""
    if not isinstance(distribution, Distribution):
        return f"fixed at {distribution}"
    return distribution.describe()
