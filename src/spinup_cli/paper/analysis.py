"""Numbers the report and figures share: comparisons, fits, sensitivities."""

import itertools
import json

import numpy as np

from ..axes import axis_array
from ..config.load import load_config, parse_config
from ..orchestration import sweep
from ..solve.landing import run_landing
from .reference import TABLE3_SLIPS, TABLE3_SPEEDS, TABLE3_WEAR

#: the model switches of docs/model.md and the values the report compares.
SWITCHES = {
    "vertical_load": ("gear", "static"),
    "rolling_radius": ("dynamic", "static"),
    "friction_limit": (1.0, "none"),
    "wear_slip": ("abs", "signed", "positive"),
}


def pivot(frame, rows, columns, values="wear"):
    """A grid's values as a 2-D array, rows and columns in ascending order."""
    return frame.pivot_table(index=rows, columns=columns, values=values).to_numpy()


def relative_error(ours, paper=TABLE3_WEAR):
    """(ours - paper) / paper, cell by cell [-]."""
    return (ours - paper) / paper


def table3_config(switches=None, axes=""):
    """The Table 3 grid; with ``switches`` (name -> value), under those
    switches; ``axes``: TOML lines of parameter axes for its [sweep]."""
    model = "\n".join(f"{key} = {_toml(value)}" for key, value in (switches or {}).items())
    speeds = ", ".join(str(v) for v in TABLE3_SPEEDS)
    slips = ", ".join(str(s) for s in TABLE3_SLIPS)
    return parse_config(
        f"[model]\n{model}\n[sweep]\n{axes}slip_ratio = [{slips}]\ntouchdown_speed = [{speeds}]\n"
    )


def _toml(value):
    return f'"{value}"' if isinstance(value, str) else str(value)


def switch_ranking():
    """Every combination of the switches on the Table 3 grid, ranked by mean |error|.

    One sweep, the switches its parameter axes. Returns a list of dicts: the
    switches, mean and largest |relative error|, and the static-wheel and
    pre-spun wear at 75.6 m/s.
    """
    axes = "".join(
        f'"model.{key}" = [{", ".join(_toml(v) for v in values)}]\n'
        for key, values in SWITCHES.items()
    )
    frame = sweep(table3_config(axes=axes))
    rows = []
    for combo in itertools.product(*SWITCHES.values()):
        switches = dict(zip(SWITCHES, combo, strict=True))
        chosen = np.ones(len(frame), dtype=bool)
        for key, value in switches.items():
            stored = axis_array(f"model.{key}", [value])[0]  # "none" is inf in the file
            chosen &= (frame[f"model.{key}"] == stored).to_numpy()
        wear = pivot(frame[chosen], "slip_ratio", "touchdown_speed")
        error = np.abs(relative_error(wear))
        rows.append(
            dict(
                switches,
                mean_error=float(error.mean()),
                max_error=float(error.max()),
                static=float(wear[-1, 0]),
                prespun=float(wear[0, 0]),
            )
        )
    return sorted(rows, key=lambda r: r["mean_error"])


def quadratic_fit(x, y):
    """Least-squares ``y = a x^2 + b x + c``: ((a, b, c), R^2)."""
    coeffs = np.polyfit(x, y, 2)
    fitted = np.polyval(coeffs, x)
    r2 = 1 - np.sum((y - fitted) ** 2) / np.sum((y - np.mean(y)) ** 2)
    return tuple(float(c) for c in coeffs), float(r2)


def elasticity(values, axis_values):
    """Percent change of wear per percent change of the input, per row [-].

    values: rows (slip ratios) x columns (the input's values). Central
    differences of log wear against log input across the columns, averaged
    over the columns: d ln V / d ln x.
    """
    logv = np.log(values)
    logx = np.log(np.asarray(axis_values, dtype=float))
    return np.gradient(logv, logx, axis=1).mean(axis=1)


#: A pre-spun wheel whose wear stays below this fraction of the static
#: wheel's does not skid: what is left is rounding in λ(0) = 1 - r ω(0) / v.
ROUNDING = 1e-9
#: The outputs of configs/sensitivity.toml's analysis, in its file's order.
SENSITIVITY_OUTPUTS = ("static", "prespun", "ratio")


def sensitivity_case(frame):
    """What the report says of one analysis of configs/sensitivity.toml.

    frame: its file, as output.reader.read_frame gives it (its metadata in attrs).
    Returns the switches it ran under, its indices per output (static wheel,
    pre-spun wheel, their ratio), why its failed rows failed, whether the
    pre-spun wheel skids at all, and the spread of the pre-spun to static
    ratio over the sample.
    """
    metadata = frame.attrs["spinup"]
    indices = json.loads(metadata["sensitivity"])
    model = json.loads(metadata["resolved"])["model"]
    static = frame.loc[frame["slip_ratio"] == 1.0, "wear"].to_numpy()
    prespun = frame.loc[frame["slip_ratio"] == 0.0, "wear"].to_numpy()
    ratio = prespun / static
    failed = frame.loc[frame["status"] != "ok", "status"]
    return {
        "switches": {key: model[key] for key in SWITCHES},
        # Why landings failed, each status's first clause -> its rows, most first.
        "failures": failed.str.split(":").str[0].value_counts().to_dict(),
        "indices": indices,
        "outputs": dict(zip(SENSITIVITY_OUTPUTS, indices["results"], strict=True)),
        "skids": bool(np.nanmax(prespun) > ROUNDING * np.nanmean(static)),
        "prespun_max": float(np.nanmax(prespun)),
        "ratio": {
            "min": float(np.nanmin(ratio)),
            "max": float(np.nanmax(ratio)),
            **{f"p{q}": float(np.nanpercentile(ratio, q)) for q in (5, 50, 95)},
        },
    }


def loads_and_energy(config_path, switches):
    """The spin-up loads and energy of the baseline landing under ``switches``
    (name -> value), for the static wheel (s0 = 1) and the pre-spun one (s0 = 0).

    Returns per s0 the run's summary and the vertical load F_R [N] at the
    moment of its peak drag. That moment lies between the solver's steps (the
    peak is located on the dense output): F_R is the last row of a run that
    ends there.
    """
    overrides = [f"model.{key}={_toml(value)}" for key, value in switches.items()]
    config = load_config(config_path, overrides)
    cases = {}
    for s0 in (1.0, 0.0):
        result = run_landing(config, slip_ratio=s0, history=True)
        moment = result.summary["peak_drag_time"]
        load = result.history["vertical_load"].iloc[0]  # at touchdown
        if moment > 0.0:
            ended = load_config(config_path, [*overrides, f"solver.duration={moment!r}"])
            load = run_landing(ended, slip_ratio=s0, history=True).history["vertical_load"].iloc[-1]
        cases[s0] = dict(result.summary, vertical_load_at_peak_drag=float(load))
    return cases
