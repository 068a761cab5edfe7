"""Selecting rows of an output by the values of its axes (``--where AXIS=VALUE``)."""

from decimal import Decimal, InvalidOperation

import numpy as np

from ..errors import BadUsage


class SelectionError(BadUsage, ValueError):
    """A condition that selects nothing: which, and the values it could take."""


def select_rows(frame, axes, conditions):
    """The rows of ``frame`` where each ``AXIS=VALUE`` of ``conditions`` holds.

    axes: the names a condition may fix (a file's axes); a switch is matched
    by its name, a number as :func:`_number` says.
    Returns ``(rows, fixed)``, fixed the value each axis was held at; raises
    :class:`SelectionError` naming the condition and what would do.
    """
    fixed = {}
    for condition in conditions:
        axis, sep, text = condition.partition("=")
        axis = axis.strip()
        if not sep or axis not in axes:
            raise SelectionError(
                f"--where {condition}: give AXIS=VALUE with AXIS one of {', '.join(axes)}"
            )
        if axis in fixed:
            raise SelectionError(f"--where {condition}: {axis} is fixed twice; give it once")
        present = np.unique(frame[axis].to_numpy())
        if present.dtype.kind not in "fiu":  # a switch: its values are names
            if text.strip() not in present:
                listed = ", ".join(str(v) for v in present)
                raise SelectionError(
                    f"--where {condition}: {axis} has no such value; it has {listed}"
                )
            nearest = text.strip()
        else:
            nearest = _number(condition, axis, text, present)
        fixed[axis] = nearest
        frame = frame[frame[axis] == nearest]
    return frame, fixed


def _number(condition, axis, text, present):
    """The value of ``present`` (an axis's values, sorted) that number ``text`` names.

    The nearest one to 1e-9 relative; else the one that ``text`` writes to
    the digits it has, with at least the significant digits ``:g`` prints
    it with: a value as printed (``0.525253`` for 0.52525252...) selects
    its row, and a shorter number (``76`` for 75.6) selects nothing rather
    than a value it only rounds. Raises SelectionError where none does, or
    several would.
    """
    try:
        value = float(text)
        written = Decimal(text.strip())
    except (ValueError, InvalidOperation):
        raise SelectionError(f"--where {condition}: {text!r} is not a number") from None
    with np.errstate(invalid="ignore"):
        gaps = np.where(present == value, 0.0, np.abs(present - value))
    nearest = present[np.argmin(gaps)]
    if nearest == value or np.isclose(nearest, value, rtol=1e-9, atol=1e-12):
        return nearest
    rounded = []
    if written.is_finite():
        # Half a unit of the last digit written, widened by a float's rounding of it.
        half = 0.5 * 10.0 ** int(written.as_tuple().exponent) * (1 + 1e-9)
        digits = len(written.as_tuple().digits)
        rounded = [
            v
            for v, gap in zip(present, gaps, strict=True)
            if gap <= half and digits >= len(Decimal(f"{v:g}").as_tuple().digits)
        ]
    if len(rounded) == 1:
        return rounded[0]
    if rounded:
        raise SelectionError(
            f"--where {condition}: {axis} has {', '.join(distinct_text(rounded))} at the "
            "digits given; give more digits"
        )
    raise SelectionError(
        f"--where {condition}: {axis} has no such value; it has "
        + ", ".join(distinct_text(present[:20]))
    )


def distinct_text(values):
    """Numbers as ``:g`` writes them, with more digits where that would make
    two of them alike: each one, so written, selects its own row."""
    for precision in range(6, 18):
        written = [f"{v:.{precision}g}" for v in values]
        if len(set(written)) == len(written):
            return written
    return [repr(float(v)) for v in values]
