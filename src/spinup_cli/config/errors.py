"""ConfigError, and where in the TOML text (or which ``--set``) a key was given."""

from __future__ import annotations

import re

from ..errors import BadUsage


class ConfigError(BadUsage, ValueError):
    """A config that cannot be used: where, which key, what is wrong."""

    def __init__(self, source, key, message, line=None):
        self.source = str(source)
        self.key = key
        self.line = line
        self.message = message
        where = self.source if line is None else f"{self.source}:{line}"
        super().__init__(f"{where}: {key}: {message}" if key else f"{where}: {message}")


DOCS = "docs/configuration.md"  # every key, its unit and default: named in messages


def find_line(text, table, key):
    """Line number of ``key = ...`` inside ``[table]`` of TOML source, or None."""
    current = None
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.split("#", 1)[0].strip()
        header = re.fullmatch(r"\[\s*([A-Za-z0-9_.-]+)\s*\]", line)
        if header:
            current = header.group(1)
            if key is None and current == table:
                return number
            continue
        if current == table and key is not None and re.match(rf"{re.escape(key)}\s*=", line):
            return number
    return None


def set_of(given, name, deeper=False):
    """The ``--set`` that gave dotted ``name`` (or a table above it): ``(its
    dotted name, the --set as written)``, or None when the file did.

    deeper: also one that gave a key below ``name`` (an unknown table that
    only a --set could have written).
    """
    if not given:
        return None
    parts = name.split(".")
    for end in range(len(parts), 0, -1):
        above = ".".join(parts[:end])
        if above in given:
            return above, given[above]
    if deeper:
        below = next((set_ for set_ in given if set_.startswith(f"{name}.")), None)
        if below is not None:
            return below, given[below]
    return None


def key_line(text, table, name):
    """The line of a dotted key in ``[table]``, quoted or not; else the table's line."""
    for written in (f'"{name}"', f"'{name}'", name):
        line = find_line(text, table, written)
        if line is not None:
            return line
    return find_line(text, table, None)


def table_errors(text, source, table, given=None):
    """fail(where, message, section=table, key=None): a ConfigError at a key's
    line, or naming the ``--set`` that gave the key (``given``: dotted name ->
    the --set, from :func:`apply_overrides`), since the file's line does not
    hold the value in error."""

    def fail(where, message, section=table, key=None):
        name = where.replace('"', "")
        setting = set_of(given, name)
        if setting is not None:
            return ConfigError(
                f"--set {setting[1]}", None if setting[0] == name else where, message
            )
        line = find_line(text, section, None) if key is None else key_line(text, section, key)
        return ConfigError(source, where, message, line)

    return fail
