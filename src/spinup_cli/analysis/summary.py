"""Statistics of a sweep or campaign file: what ``spinup summarize`` prints.

A campaign (a ``landing`` column): per compare level, the landings, the
failures, the landings whose tire bottomed, and for each result column its
mean with a 95 % confidence interval (Student's t over the landings, which
are independent draws for the random sampler and conservative for the
quasi-random ones), sd, the 5th, 50th, 95th and 99th percentiles and how many
values it left out as missing (NaN in a landing that did not fail); from the
second level on, its mean wear relative to the first level's, with a 95 %
interval from the paired landings (the delta method: the ratio of two means
of the same landings) and the number of pairs it rests on.
A grid sweep: the range of each result column and where its extremes lie.
A sensitivity analysis's file: as a campaign, its indices, and a caveat: its
rows are a design, not independent draws.
"""

from __future__ import annotations

import json
import math
import os
from typing import TYPE_CHECKING

import numpy as np

from ..axes import AXES
from ..columns import COLUMN_UNITS, column_kind
from ..config.sensitivity_methods import METHODS

if TYPE_CHECKING:
    import pandas as pd

# The result columns are the float columns of the sweep's one column list
# (columns.COLUMN_UNITS), so that a column added there is summarized too. Left
# out: the axes and initial_wheel_speed, which the inputs fix before the
# landing runs; the step counts, status and tire_bottomed are not float (a
# level counts its bottomed tires instead).
GIVEN = (*AXES, "initial_wheel_speed")


RESULTS = tuple(c for c in COLUMN_UNITS if column_kind(c) == "float" and c not in GIVEN)


PERCENTILES = (5, 50, 95, 99)


CONFIDENCE = 0.95


# Why a column holds NaN in a landing that did not fail, where the docs say.
MISSING_REASONS = {
    "spinup_time": "the wheel had not spun up within [solver] duration; lengthen it to see when",
}


CAVEAT = (
    "These rows are {design}, with each input spread over its range, not "
    "independent draws of landings. The 95 % intervals and percentiles below treat "
    "them as if they were: they are not confidence intervals of a random sample's "
    "mean, only a description of the design's rows."
)


def _read(source):
    """A sweep file (path) or DataFrame: ``(frame, units, axes, compare key)``.

    A DataFrame's file metadata is in ``attrs["spinup"]``, as
    :func:`spinup_cli.output.reader.read_frame` puts it.
    """
    import pandas as pd

    from ..output.reader import read_frame
    from ..output.schema import layout

    frame = source if isinstance(source, pd.DataFrame) else read_frame(source)
    return (frame, *layout(frame.attrs.get("spinup", {}), frame.columns))


def _t(n):
    from scipy import stats

    return float(stats.t.ppf(0.5 + CONFIDENCE / 2, n - 1)) if n > 1 else math.nan


def column_statistics(values):
    """Mean with its 95 % interval, sd and percentiles of the finite values;
    ``missing``: how many of ``values`` were not finite, and so left out."""
    values = np.asarray(values, dtype=np.float64)
    finite = np.isfinite(values)
    missing = int(values.size - finite.sum())
    values = values[finite]
    n = values.size
    if n == 0:
        return {"n": 0, "missing": missing}
    mean = float(values.mean())
    sd = float(values.std(ddof=1)) if n > 1 else math.nan
    half = _t(n) * sd / math.sqrt(n)
    out = {"n": n, "mean": mean, "ci95": [mean - half, mean + half], "sd": sd}
    out.update({f"p{p}": float(np.percentile(values, p)) for p in PERCENTILES})
    out["missing"] = missing
    return out


def paired_ratio(numerator, denominator):
    """``mean(numerator) / mean(denominator)`` over paired values, with its 95 % interval.

    The delta method: with ``R`` the ratio, ``d_i = x_i - R y_i`` has mean 0
    and the ratio's standard error is ``sd(d) / (sqrt(n) mean(y))``.
    ``pairs``: the pairs with both values finite, the only ones it uses.
    """
    x = np.asarray(numerator, dtype=np.float64)
    y = np.asarray(denominator, dtype=np.float64)
    both = np.isfinite(x) & np.isfinite(y)
    x, y = x[both], y[both]
    n = x.size
    if n == 0 or y.mean() == 0:
        return {"pairs": int(n), "ratio": math.nan, "ci95": [math.nan, math.nan]}
    ratio = float(x.mean() / y.mean())
    se = float((x - ratio * y).std(ddof=1) / (math.sqrt(n) * y.mean())) if n > 1 else math.nan
    half = _t(n) * se
    return {"pairs": int(n), "ratio": ratio, "ci95": [ratio - half, ratio + half]}


def _ratio_reason(relative, key, first):
    """Why a paired ratio has no value or no interval, in words; None if it has both."""
    if relative["pairs"] == 0:
        return "no landing has a wear at both levels (each failed at one of them or both)"
    if not math.isfinite(relative["ratio"]):
        # paired_ratio's one other NaN: a zero denominator.
        return (
            f"the mean wear at {key} = {first} over the {relative['pairs']} paired landings "
            "is 0, so there is no ratio to it"
        )
    if not all(map(math.isfinite, relative["ci95"])):
        return "one pair gives no interval"
    return None


def _bottomed(rows, column="tire_bottomed"):
    """Rows whose tire (or, by ``column``, strut) bottomed (a failed landing's is
    false); None without the column."""
    return int(rows[column].sum()) if column in rows.columns else None


def _sampled(frame):
    """``(kind, its resolved table)``: "campaign" or "sensitivity" from the file's
    metadata; ``(None, {})`` for a frame without it."""
    resolved = json.loads(frame.attrs.get("spinup", {}).get("resolved", "{}"))
    for kind in ("sensitivity", "campaign"):
        if kind in resolved:
            return kind, resolved[kind]
    return None, {}


def _caveat(spec, indices):
    """What a sensitivity file's statistics are, and are not."""
    indices = indices or {}
    method = METHODS.get(spec.get("method") or indices.get("method"))
    if method is None:
        return CAVEAT.format(design="a sensitivity analysis's design")
    inputs = len(spec.get("inputs") or indices.get("inputs") or {})
    rows = indices.get("group", method.group(inputs))
    return CAVEAT.format(design=method.design.format(rows=rows))


def summarize(source: str | os.PathLike | pd.DataFrame) -> dict:
    """Statistics of a sweep, campaign or analysis file: what ``spinup summarize`` prints.

    Parameters
    ----------
    source : path or pandas.DataFrame
        The file, or its rows as :func:`spinup_cli.output.reader.read_frame`
        gives them (the metadata in ``attrs["spinup"]``).

    Returns
    -------
    dict
        A campaign's: per compare level, its counts and each result column's
        statistics, and the paired ratios to the first level; a grid's: each
        result column's range and where its extremes lie (docs/output.md).

    Raises
    ------
    ConfigError
        A path that is no readable spinup file.
    """
    frame, units, axes, compare = _read(source)
    kind, spec = _sampled(frame)
    given = {*axes, *spec.get("inputs", {}), compare}
    results = [c for c in RESULTS if c in frame.columns and c not in given]
    ok = frame["status"] == "ok"
    if "landing" not in frame.columns:
        return _grid_summary(frame, ok, results, axes, units)
    levels = [None] if compare is None else list(dict.fromkeys(frame[compare]))
    first = None
    summary = {"kind": "campaign", "compare": compare, "units": _units(units, results)}
    summary["levels"] = []
    for level in levels:
        rows = frame if level is None else frame[frame[compare] == level]
        good = rows[ok[rows.index]]
        entry = {
            "level": _plain(level),
            "landings": int(rows["landing"].nunique()),
            "failures": int(len(rows) - len(good)),
            "tire_bottomed": _bottomed(rows),
            "strut_bottomed": _bottomed(rows, "strut_bottomed"),
            "columns": {c: column_statistics(good[c]) for c in results},
        }
        wear = rows.set_index("landing")["wear"].where(ok[rows.index].to_numpy())
        if first is None:
            first = wear
        else:
            paired = wear.to_frame("level").join(first.to_frame("first"), how="inner")
            relative = paired_ratio(paired["level"], paired["first"])
            reason = _ratio_reason(relative, compare, summary["levels"][0]["level"])
            if reason is not None:
                relative["reason"] = reason
            entry["wear_relative"] = relative
        summary["levels"].append(entry)
    indices = frame.attrs.get("spinup", {}).get("sensitivity")
    if indices is not None:  # a sensitivity analysis's file: its indices too
        summary["sensitivity"] = json.loads(indices)
    if kind == "sensitivity" or indices is not None:
        summary["caveat"] = _caveat(spec, summary.get("sensitivity"))
    return summary


def _plain(value):
    return value.item() if hasattr(value, "item") else value


def _units(units, names):
    return {name: units.get(name, "-") for name in names}


def _grid_summary(frame, ok, results, axes, units):
    good = frame[ok]
    columns: dict[str, dict] = {}
    for name in results:
        values = good[name]
        finite = values[np.isfinite(values)]
        missing = int(values.size - finite.size)
        if finite.empty:
            columns[name] = {"n": 0, "missing": missing}
            continue
        low, high = finite.idxmin(), finite.idxmax()
        columns[name] = {
            "n": int(finite.size),
            "min": float(finite[low]),
            "min_at": {a: _plain(frame.at[low, a]) for a in axes},
            "max": float(finite[high]),
            "max_at": {a: _plain(frame.at[high, a]) for a in axes},
            "missing": missing,
        }
    return {
        "kind": "grid",
        "points": int(len(frame)),
        "failures": int((~ok).sum()),
        "tire_bottomed": _bottomed(frame),
        "strut_bottomed": _bottomed(frame, "strut_bottomed"),
        "units": _units(units, results),
        "columns": columns,
    }
