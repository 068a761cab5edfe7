"""Renderers: a summary and sensitivity indices as Markdown (``spinup summarize``,
``spinup sensitivity``).

May import :mod:`.analysis` and :mod:`.output` (the JSON of a finished
summary), and the sensitivity methods (how each's indices are written); it
computes nothing, it writes what the analysis found.
"""

import math

from .analysis.summary import MISSING_REASONS
from .config.sensitivity_methods import METHODS
from .text import counted


def _point(values):
    return ", ".join(
        f"{a} = {v:g}" if isinstance(v, float) else f"{a} = {v}" for a, v in values.items()
    )


def _counts_line(count, noun, failures, bottomed, strut=None):
    """E.g. "40 landings, 2 failed, 16 with the tire bottomed on its rim."; the
    landings whose strut went past its stroke too, where any did."""
    line = f"{counted(count, noun)}, {failures} failed"
    if bottomed is not None:
        line += f", {bottomed} with the tire bottomed on its rim (past the model's validity)"
    if strut:
        line += f", {strut} with the strut past its stroke (strut.stroke)"
    return line + "."


def _missing_lines(columns, failures):
    """A line per result column that left values out as NaN: how many of how many, why.

    The statistics' n alone would hide it: a spin-up time over the 4 landings
    that spun up, of 2000, reads as the campaign's.
    """
    lines = []
    for name, s in columns.items():
        if not s.get("missing"):
            continue
        total = s["n"] + s["missing"]
        of = f"{total} landings" + (" that did not fail" if failures else "")
        why = MISSING_REASONS.get(name, "NaN in a landing that did not fail")
        rest = f"its statistics are of the other {s['n']}" if s["n"] else "no statistics"
        lines.append(f"- {name}: {s['missing']} of {of} left out as missing ({why}); {rest}.")
    return ["", "Missing values:", "", *lines] if lines else []


def _relative_lines(summary, entry):
    """The mean wear relative to the first level's, and a warning where it
    rests on only some of the landings, or why it has no value."""
    key = summary["compare"]
    first = summary["levels"][0]
    relative = entry["wear_relative"]
    head = f"Mean wear relative to {key} = {first['level']}: "
    if math.isfinite(relative["ratio"]):
        ci = relative["ci95"]
        interval = (
            f"95 % CI {ci[0]:.4g} to {ci[1]:.4g}"
            if all(map(math.isfinite, ci))
            else f"no 95 % CI: {relative['reason']}"
        )
        pairs = f"{relative['pairs']} paired landings"
        lines = [f"{head}{relative['ratio']:.4g} ({interval}, {pairs})."]
    else:
        lines = [f"{head}none ({relative.get('reason', 'no ratio')})."]
    landings = min(entry["landings"], first["landings"])
    if relative["pairs"] < landings:
        # Failed landings drop out of both levels: the ratio is then of a
        # subset, which need not be like the whole campaign.
        lines += [
            "",
            f"Warning: the ratio rests on {relative['pairs']} of {landings} landings, those "
            f"with a wear at both levels ({first['failures']} failed at {key} = "
            f"{first['level']}, {entry['failures']} at {key} = {entry['level']}); it is "
            "the ratio over that subset, not over all the landings.",
        ]
    return lines


def summary_markdown(summary, title):
    """The summary as Markdown tables."""
    lines = [f"# {title}", ""]
    units = summary["units"]
    if summary["kind"] == "grid":
        counts = _counts_line(
            summary["points"],
            "point",
            summary["failures"],
            summary.get("tire_bottomed"),
            summary.get("strut_bottomed"),
        )
        lines += [counts, ""]
        lines += ["| column | min | at | max | at |", "|---|---|---|---|---|"]
        for name, stats in summary["columns"].items():
            if stats["n"]:
                where = [_point(stats[k]) for k in ("min_at", "max_at")]
                lines.append(
                    f"| {name} [{units[name]}] | {stats['min']:.6g} | {where[0]} "
                    f"| {stats['max']:.6g} | {where[1]} |"
                )
        lines += _missing_lines(summary["columns"], summary["failures"])
        return "\n".join(lines) + "\n"
    if "caveat" in summary:
        lines += [f"Note: {summary['caveat']}", ""]
    key = summary["compare"]
    for entry in summary["levels"]:
        heading = "All landings" if key is None else f"{key} = {entry['level']}"
        lines += [
            f"## {heading}",
            "",
            _counts_line(
                entry["landings"],
                "landing",
                entry["failures"],
                entry.get("tire_bottomed"),
                entry.get("strut_bottomed"),
            ),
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
        lines += _missing_lines(entry["columns"], entry["failures"])
        if "wear_relative" in entry:
            lines += ["", *_relative_lines(summary, entry)]
        lines.append("")
    if "sensitivity" in summary:
        lines += ["## Sensitivity indices", "", indices_markdown(summary["sensitivity"])]
    return "\n".join(lines)


def design_words(indices, groups=None):
    """E.g. "Sobol' indices, 2048 of 2048 groups of 18 landings" (``groups``
    those analysed; without it, the design alone)."""
    method = METHODS[indices["method"]]
    counted = indices["samples"] if groups is None else f"{groups} of {indices['samples']}"
    return f"{method.title}, {counted} {method.groups} of {indices['group']} landings"


def indices_markdown(indices):
    """The indices as Markdown tables, one per output, inputs ranked."""
    units = {name: given["unit"] for name, given in indices["inputs"].items()}
    method = METHODS[indices["method"]]
    out = []
    for entry in indices["results"]:
        out += [
            f"### {entry['label']}",
            "",
            f"{design_words(indices, entry['groups'])}.",
            "",
            method.header,
            "|" + "---|" * (len(method.indices) + 1),
        ]
        for name, values in entry["indices"].items():
            shown = name + (f" [{units[name]}]" if units.get(name, "-") != "-" else "")
            cells = [_or_dash(values[k], method) for k in method.indices]
            out.append(f"| {shown} | " + " | ".join(cells) + " |")
        out += [*(f"Warning: {w}" for w in entry["warnings"]), ""]
    return "\n".join(out) + "\n"


def _or_dash(value, method):
    if value is None or not math.isfinite(value):
        return "-"
    return method.formatted(value)
