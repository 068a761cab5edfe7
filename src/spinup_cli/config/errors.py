"""ConfigError, and where in the TOML text (or which ``--set``) a key was given."""

from __future__ import annotations

import re
from dataclasses import dataclass, field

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


@dataclass(frozen=True)
class ConfigText:
    """A config as written, for its messages: its TOML ``text``, the
    ``source`` errors name as its place (a file name), and ``given``: each
    dotted name a ``--set`` gave -> that --set as written
    (:func:`~.overrides.apply_overrides`)."""

    text: str = ""
    source: str = "<config>"
    given: dict = field(default_factory=dict)

    def error(self, where, message, section=None, key=None):
        """The ConfigError of dotted key ``where``: at ``key``'s line in
        ``[section]`` (the table's line without a key; the section is
        ``where``'s table unless given), or naming the ``--set`` that gave
        the key, since the file's line does not hold the value in error."""
        name = where.replace('"', "")
        setting = set_of(self.given, name)
        if setting is not None:
            return ConfigError(
                f"--set {setting[1]}", None if setting[0] == name else where, message
            )
        section = section or where.partition(".")[0]
        line = (
            find_line(self.text, section, None)
            if key is None
            else key_line(self.text, section, key)
        )
        return ConfigError(self.source, where, message, line)
