"""Sensitivity indices from a finished analysis file: SALib's Sobol' or Morris.

A failed landing (or an output that is NaN) takes its whole group or
trajectory out of the analysis, since each index is a difference within one.
What differs between the methods is each method's
(:data:`~spinup_cli.config.sensitivity_methods.METHODS`), SALib's analysis too.
"""

import json
import math
import warnings

import numpy as np

from ..config.sensitivity_methods import METHODS
from ..design.sensitivity import require_salib, salib_problem
from ..text import counted

CONFIDENCE = 0.95


RESAMPLES = 100  # bootstrap resamples behind SALib's confidence intervals


def _targets(spec):
    """What is analysed: (label, output, level index, level index divided by or None)."""
    from ..output.schema import label

    if not spec.compare:
        return [(output, output, 0, None) for output in spec.outputs]
    key, levels = spec.compare
    named = [label(key, {}, v) for v in levels]
    targets: list[tuple[str, str, int, int | None]] = [
        (f"{output} at {named[k]}", output, k, None)
        for output in spec.outputs
        for k in range(len(levels))
    ]
    # Each level's wear relative to the first level's, paired at the same inputs.
    targets += [
        (f"wear at {named[k]} / at {named[0]}", "wear", k, 0) for k in range(1, len(levels))
    ]
    return targets


def _left_out_reason(ok, y):
    """Why groups are left out: the landings that failed, and those whose output is NaN."""
    failed = int((~ok).sum())
    nan = int((ok & ~np.isfinite(y)).sum())
    parts = []
    if failed:
        parts.append(f"{counted(failed, 'landing')} failed")
    if nan:
        parts.append(f"{counted(nan, 'landing')} {'gives' if nan == 1 else 'give'} no finite value")
    return ", ".join(parts)


def _salib_indices(spec, problem, inputs, y):
    """SALib's analysis of the kept rows: ``inputs`` (Morris's trajectories) and outputs ``y``."""
    with warnings.catch_warnings(), np.errstate(divide="ignore", invalid="ignore"):
        warnings.simplefilter("ignore")  # a constant output: NaN indices, said by analyze
        return METHODS[spec.method].analyze(problem, inputs, y, spec, RESAMPLES, CONFIDENCE)


def analyze(frame, spec):
    """The indices of every output, from an analysis's rows (a DataFrame in file order).

    Returns plain data: the method and design, how many landings failed, and
    per output (each compare level's, and each level's wear relative to the
    first's) the groups analysed and each input's indices (its method's
    ``indices``), ranked by its ``ranked_by`` (ST; Morris: mu*), with a
    warning for every group left out.
    """
    require_salib()
    levels = len(spec.compare[1]) if spec.compare else 1
    rows = spec.landings * levels
    if len(frame) != rows:
        raise ValueError(f"an analysis of {rows} rows was given {len(frame)}")
    problem = salib_problem(spec.inputs)
    ok = (frame["status"].to_numpy() == "ok").reshape(spec.landings, levels).all(axis=1)
    first = frame.iloc[::levels]  # a landing's inputs, at its first level
    inputs = np.column_stack([first[name].to_numpy(np.float64) for name in spec.inputs])
    method = METHODS[spec.method]
    unit = method.groups
    results = []
    for label, output, level, divisor in _targets(spec):
        values = frame[output].to_numpy(np.float64).reshape(spec.landings, levels)
        with np.errstate(divide="ignore", invalid="ignore"):
            y = values[:, level] / values[:, divisor] if divisor is not None else values[:, level]
        usable = (ok & np.isfinite(y)).reshape(spec.samples, spec.group).all(axis=1)
        kept = int(usable.sum())
        entry = {"label": label, "output": output, "groups": kept, "warnings": []}
        left = spec.samples - kept
        if left:
            entry["warnings"].append(
                f"{label}: {_left_out_reason(ok, y)}; their {left} of {spec.samples} {unit} "
                "are left out of the analysis"
            )
        names = method.indices
        if kept < 2:
            entry["warnings"].append(f"{label}: fewer than 2 {unit} left; no indices")
            indices = {name: dict.fromkeys(names, math.nan) for name in spec.inputs}
        else:
            keep = np.repeat(usable, spec.group)
            found = _salib_indices(spec, problem, inputs[keep], y[keep])
            indices = {
                name: {index: float(found[index][j]) for index in names}
                for j, name in enumerate(spec.inputs)
            }
            if np.ptp(y[keep]) == 0:  # finite: groups with a NaN were left out
                entry["warnings"].append(f"{label}: the output does not vary; no indices")
        ranked = method.ranked_by
        order = sorted(indices, key=lambda n: -_or_low(indices[n][ranked]))
        entry["indices"] = {name: indices[name] for name in order}
        results.append(entry)
    from ..columns import column_unit

    return {
        "method": spec.method,
        "inputs": {
            name: {"min": low, "max": high, "unit": column_unit(name)}
            for name, (low, high) in spec.inputs.items()
        },
        "compare": {spec.compare[0]: list(spec.compare[1])} if spec.compare else {},
        "samples": spec.samples,
        "group": spec.group,
        "landings": spec.landings,
        "levels": levels,
        "failed_landings": int((~ok).sum()),
        "confidence": CONFIDENCE,
        "results": results,
    }


def _or_low(value):
    return value if math.isfinite(value) else -math.inf


def indices_metadata(spec):
    """``annotate`` for :func:`~spinup_cli.orchestration.sweep_to_file`: the
    file's indices as its ``spinup.sensitivity`` metadata (None if it has them)."""

    def annotate(path):
        from ..output.reader import read_metadata

        if "sensitivity" in read_metadata(path):
            return None
        import pandas as pd

        from ..output.schema import strict_json

        columns = dict.fromkeys(["status", *spec.inputs, *spec.outputs, "wear"])
        frame = pd.read_parquet(path, columns=list(columns))
        return {"sensitivity": json.dumps(strict_json(analyze(frame, spec)), allow_nan=False)}

    return annotate
