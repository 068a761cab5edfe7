"""Statistics of a sweep or campaign file: what ``spinup summarize`` prints.

A campaign (a ``landing`` column): per compare level, the landings, the
failures, and for each result column its mean with a 95 % confidence
interval (Student's t over the landings, which are independent draws for
the random sampler and conservative for the quasi-random ones), sd and the
5th, 50th, 95th and 99th percentiles; from the second level on, its mean
wear relative to the first level's, with a 95 % interval from the paired
landings (the delta method: the ratio of two means of the same landings).
A grid sweep: the range of each result column and where its extremes lie.
A sensitivity analysis's file: as a campaign, and its indices.
"""

import json
import math

import numpy as np

RESULTS = (
    "wear",
    "wear_volume",
    "rubber_mass",
    "energy_wear_volume",
    "energy_rubber_mass",
    "spinup_time",
    "peak_load",
    "peak_friction",
    "peak_drag",
    "friction_energy",
    "wheel_energy",
)
PERCENTILES = (5, 50, 95, 99)
CONFIDENCE = 0.95


def _read(source):
    """A sweep file (path) or DataFrame: ``(frame, units, axes, compare key)``.

    A DataFrame's file metadata is in ``attrs["spinup"]``, as
    :func:`spinup_cli.storage.read_frame` puts it.
    """
    import pandas as pd

    from .storage import layout, read_frame

    frame = source if isinstance(source, pd.DataFrame) else read_frame(source)
    return (frame, *layout(frame.attrs.get("spinup", {}), frame.columns))


def _t(n):
    from scipy import stats

    return float(stats.t.ppf(0.5 + CONFIDENCE / 2, n - 1)) if n > 1 else math.nan


def column_statistics(values):
    """Mean with its 95 % interval, sd and percentiles of the finite values."""
    values = np.asarray(values, dtype=np.float64)
    values = values[np.isfinite(values)]
    n = values.size
    if n == 0:
        return {"n": 0}
    mean = float(values.mean())
    sd = float(values.std(ddof=1)) if n > 1 else math.nan
    half = _t(n) * sd / math.sqrt(n)
    out = {"n": n, "mean": mean, "ci95": [mean - half, mean + half], "sd": sd}
    out.update({f"p{p}": float(np.percentile(values, p)) for p in PERCENTILES})
    return out


def paired_ratio(numerator, denominator):
    """``mean(numerator) / mean(denominator)`` over paired values, with its 95 % interval.

    The delta method: with ``R`` the ratio, ``d_i = x_i - R y_i`` has mean 0
    and the ratio's standard error is ``sd(d) / (sqrt(n) mean(y))``.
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


def summarize(source):
    """Statistics of a sweep or campaign file (a path or a DataFrame), as a dict."""
    frame, units, axes, compare = _read(source)
    results = [c for c in RESULTS if c in frame.columns]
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
            "columns": {c: column_statistics(good[c]) for c in results},
        }
        wear = rows.set_index("landing")["wear"].where(ok[rows.index].to_numpy())
        if first is None:
            first = wear
        else:
            paired = wear.to_frame("level").join(first.to_frame("first"), how="inner")
            entry["wear_relative"] = paired_ratio(paired["level"], paired["first"])
        summary["levels"].append(entry)
    indices = frame.attrs.get("spinup", {}).get("sensitivity")
    if indices is not None:  # a sensitivity analysis's file: its indices too
        summary["sensitivity"] = json.loads(indices)
    return summary


def _plain(value):
    return value.item() if hasattr(value, "item") else value


def _units(units, names):
    return {name: units.get(name, "-") for name in names}


def _grid_summary(frame, ok, results, axes, units):
    good = frame[ok]
    columns = {}
    for name in results:
        values = good[name]
        finite = values[np.isfinite(values)]
        if finite.empty:
            columns[name] = {"n": 0}
            continue
        low, high = finite.idxmin(), finite.idxmax()
        columns[name] = {
            "n": int(finite.size),
            "min": float(finite[low]),
            "min_at": {a: _plain(frame.at[low, a]) for a in axes},
            "max": float(finite[high]),
            "max_at": {a: _plain(frame.at[high, a]) for a in axes},
        }
    return {
        "kind": "grid",
        "points": int(len(frame)),
        "failures": int((~ok).sum()),
        "units": _units(units, results),
        "columns": columns,
    }


def _point(values):
    return ", ".join(
        f"{a} = {v:g}" if isinstance(v, float) else f"{a} = {v}" for a, v in values.items()
    )


def strict_json(value):
    """The summary with NaN as None: JSON has no NaN."""
    if isinstance(value, dict):
        return {k: strict_json(v) for k, v in value.items()}
    if isinstance(value, list):
        return [strict_json(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def as_markdown(summary, title):
    """The summary as Markdown tables."""
    lines = [f"# {title}", ""]
    units = summary["units"]
    if summary["kind"] == "grid":
        lines += [f"{summary['points']} points, {summary['failures']} failed.", ""]
        lines += ["| column | min | at | max | at |", "|---|---|---|---|---|"]
        for name, stats in summary["columns"].items():
            if stats["n"]:
                where = [_point(stats[k]) for k in ("min_at", "max_at")]
                lines.append(
                    f"| {name} [{units[name]}] | {stats['min']:.6g} | {where[0]} "
                    f"| {stats['max']:.6g} | {where[1]} |"
                )
        return "\n".join(lines) + "\n"
    key = summary["compare"]
    for entry in summary["levels"]:
        heading = "All landings" if key is None else f"{key} = {entry['level']}"
        lines += [
            f"## {heading}",
            "",
            f"{entry['landings']} landings, {entry['failures']} failed.",
            "",
            "| column | n | mean | 95 % CI | sd | p5 | p50 | p95 | p99 |",
            "|---|---|---|---|---|---|---|---|---|",
        ]
        for name, s in entry["columns"].items():
            if not s["n"]:
                continue
            cells = [f"{s[k]:.5g}" for k in ("mean",)]
            cells.append(f"{s['ci95'][0]:.5g} to {s['ci95'][1]:.5g}")
            cells += [f"{s[k]:.5g}" for k in ("sd", "p5", "p50", "p95", "p99")]
            lines.append(f"| {name} [{units[name]}] | {s['n']} | " + " | ".join(cells) + " |")
        relative = entry.get("wear_relative")
        if relative:
            first = summary["levels"][0]["level"]
            lines += [
                "",
                f"Mean wear relative to {key} = {first}: {relative['ratio']:.4g} "
                f"(95 % CI {relative['ci95'][0]:.4g} to {relative['ci95'][1]:.4g}, "
                f"{relative['pairs']} paired landings).",
            ]
        lines.append("")
    if "sensitivity" in summary:
        from .sensitivity import as_markdown as indices_markdown

        lines += ["## Sensitivity indices", "", indices_markdown(summary["sensitivity"])]
    return "\n".join(lines)
