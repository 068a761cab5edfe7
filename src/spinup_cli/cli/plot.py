"""``spinup plot``: a quick-look figure of a sweep, campaign, analysis or history file."""

import json
from pathlib import Path

import click

from .common import (
    WHERE,
    BadInput,
    given_on_command_line,
    read_sweep_file,
    writable_target,
    written,
)


def _read_history(path):
    """A `spinup run --output` history (Parquet or CSV) as a DataFrame, or None."""
    import pandas as pd

    from ..columns import HISTORY_UNITS

    try:
        if path.suffix.lower() == ".csv":
            frame = pd.read_csv(path)
        else:
            frame = pd.read_parquet(path)
    except Exception:  # noqa: BLE001 - not a history; the caller says what it is not
        return None
    return frame if set(HISTORY_UNITS) <= set(frame.columns) else None


@click.command()
@click.argument(
    "data_path", metavar="FILE", type=click.Path(exists=True, dir_okay=False, path_type=Path)
)
@click.option(
    "--output",
    required=True,
    type=click.Path(dir_okay=False, path_type=Path),
    help="The figure: .png, .svg or .pdf.",
)
@click.option("--value", default="wear", show_default=True, help="Column of a sweep to plot.")
@WHERE
def plot(data_path, output, value, conditions):
    """A quick-look figure of a sweep, campaign or analysis file, or a `spinup run` history.

    A sweep: one varying axis as lines, two as a heatmap, three as heatmaps
    over the slowest, in rows of up to 4 (up to 12; else --where). A campaign:
    the histogram of --value per compare level. A sensitivity analysis: its
    indices as bars, a panel per output (--value: that output's only). A
    history: the paper's Figs. 6-8, loads, slip and friction, wheel speed
    against time.
    Needs matplotlib: pip install 'spinup-cli[figures]'.

    Example: spinup plot results/table3.parquet --output table3.png
    """

    output = writable_target(output, "--output", (".png", ".svg", ".pdf"))
    try:
        from .. import plots
    except ImportError:
        raise BadInput("spinup plot needs matplotlib: pip install 'spinup-cli[figures]'") from None
    figure = _figure(plots, data_path, value, conditions)
    with written(output, "--output"):
        plots.save(figure, output)


def _figure(plots, data_path, value, conditions):
    """The figure of the file at ``data_path``, as :func:`plot` describes it."""
    history = _read_history(data_path)
    if history is not None:
        from ..columns import HISTORY_UNITS

        if conditions or given_on_command_line("value"):
            raise BadInput("--value and --where are for sweep files; a history is plotted whole")
        return plots.history_figure(history, HISTORY_UNITS)
    frame, units, axes, compare = read_sweep_file(data_path)
    indices = frame.attrs["spinup"].get("sensitivity")
    if indices is not None:  # an analysis: its indices, an output a panel
        if conditions:
            raise BadInput("--where is for grid sweeps; an analysis is plotted whole")
        indices = json.loads(indices)
        if given_on_command_line("value"):
            chosen = [e for e in indices["results"] if e["output"] == value]
            if not chosen:
                outputs = ", ".join(dict.fromkeys(e["output"] for e in indices["results"]))
                raise BadInput(f"--value {value}: not an output of this analysis; it has {outputs}")
            indices["results"] = chosen
        return plots.sensitivity_figure(indices, units)
    if "landing" in frame.columns:  # a campaign: its distributions, per compare level
        # The landing's index and the compare key are what the histograms are drawn over.
        plottable = plots.value_columns(frame, ("landing", compare))
        if value not in plottable:
            raise BadInput(
                f"--value {value}: not a number column of this campaign; "
                f"plottable: {', '.join(plottable)}"
            )
        if conditions:
            raise BadInput("--where is for grid sweeps; a campaign is plotted per compare level")
        return plots.campaign_figure(frame, value, compare, units)
    from ..analysis.select import select_rows

    plottable = plots.value_columns(frame, axes)
    if value not in plottable:
        why = "not a number column" if value in frame.columns else "not a result column"
        why = "an axis, not a result column" if value in axes else why
        raise BadInput(f"--value {value}: {why}; plottable: {', '.join(plottable)}")
    frame, fixed = select_rows(frame, axes, conditions)
    varying = [a for a in axes if a not in fixed and frame[a].nunique() > 1]
    fixed.update({a: frame[a].iloc[0] for a in axes if a not in fixed and a not in varying})
    if not varying:
        raise BadInput(f"{data_path}: no axis varies here; one point is shown by spinup show")
    if len(varying) > 3:
        raise BadInput(
            f"{data_path}: {len(varying)} axes vary ({', '.join(varying)}); a figure shows up "
            f"to 3: fix the others with --where {varying[0]}=VALUE"
        )
    if len(varying) == 3 and frame[varying[0]].nunique() > plots.MAX_FACETS:
        raise BadInput(
            f"{data_path}: {frame[varying[0]].nunique()} values of {varying[0]}; choose fewer "
            f"with --where {varying[0]}=VALUE"
        )
    return plots.sweep_figure(frame, value, varying, fixed, units)
