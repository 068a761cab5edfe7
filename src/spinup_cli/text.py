"""Numbers, counts, sizes and suggestions in words: every message says them one way.

At the bottom of the house beside ``settings.py`` and ``cancel.py``: any layer
may import it, and it imports nothing of the package. Sizes are binary units
(KiB, MiB, ... 1024 apart) everywhere; a float prints with six significant
digits (``0.2921``, not ``0.29209999999999997``).
"""

import difflib

#: Binary units, largest first.
BYTE_UNITS = (("EiB", 2**60), ("PiB", 2**50), ("TiB", 2**40), ("GiB", 2**30),
              ("MiB", 2**20), ("KiB", 2**10))  # fmt: skip

#: Units a long duration is said in, largest first [s each].
DURATION_UNITS = (("years", 365.25 * 86400), ("days", 86400), ("h", 3600), ("min", 60))


def number(value):
    """A value as messages print it: a float with six significant digits
    (``nan`` and ``inf`` as Python writes them), anything else as ``str``."""
    return f"{value:.6g}" if isinstance(value, float) else str(value)


def with_unit(value, unit):
    """``value unit`` (``0.2921 m``); a unit of "-" or "" (none) is left out."""
    shown = number(value)
    return shown if unit in ("-", "", None) else f"{shown} {unit}"


def counted(count, noun, plural=None):
    """``count`` with ``noun``, plural unless the count is 1: "1 point", "0 points"."""
    return f"{count} {noun if count == 1 else plural or noun + 's'}"


def in_bytes(count):
    """A number of bytes in words, binary units: "48 TiB", "3.2 MiB", "512 bytes"."""
    for unit, size in BYTE_UNITS:
        if count >= size:
            return f"{count / size:.3g} {unit}"
    return f"{count} bytes"


def duration(seconds):
    """A duration in words: seconds below two minutes, then min, h, days, years."""
    for unit, size in DURATION_UNITS:
        if seconds >= 2 * size:
            return f"{seconds / size:.3g} {unit}"
    return f"{seconds:.2g} s"


def closest(name, valid, cutoff=0.6, n=1):
    """The ``n`` names of ``valid`` nearest ``name`` (difflib's ratio >= ``cutoff``)."""
    return difflib.get_close_matches(name, list(valid), n=n, cutoff=cutoff)


def did_you_mean(name, valid, cutoff=0.6):
    """``did you mean 'near'?`` for the name of ``valid`` nearest ``name``, or "" if none is."""
    near = closest(name, valid, cutoff)
    return f"did you mean {near[0]!r}?" if near else ""
