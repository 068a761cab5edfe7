"""A pydantic error as one ConfigError: the key it is at, its line or its ``--set``."""

from __future__ import annotations

import re
from typing import Any

from ..text import did_you_mean
from .cross import CHECKED_TOGETHER
from .errors import DOCS, ConfigError, find_line, set_of
from .tables import TABLES, Config


def _unknown_key(table, key):
    """What to say of an unknown key: the nearest valid one, and where they are listed."""
    if key is None:
        where, name, valid = "a table", table, list(TABLES)
    else:
        model: Any = Config.model_fields[table].annotation
        model = next(
            (t for t in getattr(model, "__args__", (model,)) if isinstance(t, type)), model
        )
        where, name, valid = f"[{table}]", key, list(model.model_fields)
    hint = did_you_mean(name, valid)
    hint = f"{hint} " if hint else ""
    return (
        f"unknown key in {where if key else 'the top level'}; {hint}"
        f"valid: {', '.join(valid)} (see {DOCS})"
    )


def describe_error(error, ctx):
    """pydantic's ``error`` as the ConfigError of the config ``ctx`` (a
    :class:`~.errors.ConfigText`): at its key's line, or its ``--set``."""
    overrides = ctx.given
    loc = [str(part) for part in error["loc"]]
    table, key = (loc[0], loc[1] if len(loc) > 1 else None) if loc else (None, None)
    message = error["msg"].removeprefix("Value error, ")
    if error["type"] == "extra_forbidden":
        message = _unknown_key(table, key)
        if not key:
            key, table = table, None
    elif error["type"] == "finite_number":
        message = f"must be a finite number, got {error.get('input')!r}"
    elif error["type"] != "value_error" and not isinstance(error.get("input"), dict):
        message += f" (got {error.get('input')!r})"
    named = re.match(r"([a-z_]+)(?:\.([a-z_]+))?: (.*)", message, re.DOTALL)
    if key is None and named:
        # A check across keys names its key in its message ("tire.radius: ...").
        first, second, message = named.groups()
        if second:
            table, key = first, second
        else:  # a key of the table in error, or (at the top level) a table
            table, key = (table, first) if table else (first, None)
    name = ".".join(part for part in (table, key) if part)
    setting = set_of(overrides, name, deeper=error["type"] == "extra_forbidden")
    if setting is None and len(error["loc"]) <= 1 and overrides:
        # A check across keys, of a table or of tables (ramp_load wanted by
        # the ramp, the tire against its rim), fails where a --set changed one
        # of its keys: the file's line of the key it is reported at may hold a
        # valid value, or be no line at all (a key the --set made necessary).
        keys = CHECKED_TOGETHER.get(name, ())
        setting = next(((n, o) for n, o in overrides.items() if n in keys), None)
    if setting is not None:
        return ConfigError(f"--set {setting[1]}", None if setting[0] == name else name, message)
    line = find_line(ctx.text, table, key) if table else None
    if line is None and table and key:
        line = find_line(ctx.text, table, None)
    return ConfigError(ctx.source, name, message, line)
