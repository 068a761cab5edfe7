"""Quick-look figures of output files (``spinup plot``), with matplotlib.

A sweep with one varying axis as lines, two as a heatmap, three as a grid of
heatmaps over the third; a campaign as histograms per compare level; a
sensitivity analysis as bar charts of its indices; a ``spinup run`` history
as the time plots of the paper's Figs. 6-8. Every axis is labelled with the
unit the file records ("[-]" for none). Each function returns the Figure,
which :func:`save` writes. matplotlib is an optional extra: this module is
imported only by ``spinup plot`` and the paper's figures.
"""

import math
import textwrap

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.font_manager import FontProperties
from matplotlib.ticker import MaxNLocator, ScalarFormatter

from .config.sensitivity_methods import METHODS
from .markdown import design_words
from .output.files import new_file
from .output.schema import label

MAX_FACETS = 12  # panels over a third axis before --where is asked for
#: Panels a row holds: more would shrink each below legibility, or widen the
#: figure past what a screen or a page shows whole.
MAX_COLUMNS = 4
MAX_WIDTH = 16.0  # inches, the widest figure (1920 px at the saved 120 dpi)
HEATMAP_PANEL = (3.6, 3.0)  # inches, one heatmap facet with its labels
HISTOGRAM_PANEL = (4.2, 3.4)
COLORBAR_WIDTH = 0.9  # inches beside the panels for a shared colour scale
FORMATS = {".png": "png", ".svg": "svg", ".pdf": "pdf"}
DPI = 120
#: The average advance of a title's glyphs in DejaVu Sans, in em: digits are
#: 0.64, lower-case letters 0.5 to 0.6; the larger keeps wrapped lines inside.
GLYPH_EM = 0.62


def axis_label(name, units):
    """``name [unit]`` for an axis: the unit always shown, "[-]" for a number without one."""
    return f"{name} [{units.get(name, '-')}]"


def wrapped(text, inches, size="large"):
    """``text`` broken into lines that fit ``inches`` at font ``size``: a title
    longer than its figure or panel would otherwise run off the image."""
    points = FontProperties(size=size).get_size_in_points()
    width = max(12, int(inches * 72 / (GLYPH_EM * points)))
    return "\n".join(textwrap.wrap(text, width, break_long_words=False, break_on_hyphens=False))


def suptitle(fig, text):
    fig.suptitle(wrapped(text, fig.get_figwidth() * 0.95))


def spaced(fig):
    """Room between panels side by side: constrained layout's default lets the
    last tick label of one panel touch the first of the next."""
    fig.get_layout_engine().set(w_pad=0.12, wspace=0.03)


def readable_ticks(axis, bins=5):
    """Few ticks, and large or small numbers as a mantissa with a shared ×10ⁿ:
    matplotlib's defaults write 0.00025 or 250000 at every tick, and a narrow
    panel runs such labels into one another."""
    formatter = ScalarFormatter(useMathText=True)
    formatter.set_powerlimits((-3, 4))
    axis.set_major_formatter(formatter)
    axis.set_major_locator(MaxNLocator(nbins=bins, steps=[1, 2, 2.5, 5, 10]))


def facets(count, panel, reserved=0.0):
    """A figure of ``count`` panels in rows of at most :data:`MAX_COLUMNS`,
    ``panel`` (width, height) inches each, narrowed to :data:`MAX_WIDTH` with
    ``reserved`` inches beside them; returns the figure and its panels."""
    columns = min(count, MAX_COLUMNS)
    rows = math.ceil(count / columns)
    width = min(panel[0] * columns + reserved, MAX_WIDTH)
    height = panel[1] * rows + 0.6  # the figure's title
    fig, axes = plt.subplots(
        rows, columns, figsize=(width, height), squeeze=False, layout="constrained"
    )
    for ax in axes.flat[count:]:
        ax.remove()
    return fig, list(axes.flat[:count])


def _titled(fixed, units):
    return ", ".join(label(axis, units, value) for axis, value in fixed.items())


def _unbroken(text):
    """``text`` with no-break spaces: a wrapped title keeps each "name = value
    unit" on one line, a value beside its unit."""
    return text.replace(" ", "\u00a0")


def value_columns(frame, excluded=()):
    """The columns a figure can draw, numbers and flags, less ``excluded``
    (the axes or keys it is drawn over), in file order."""
    return [c for c in frame.columns if c not in excluded and frame[c].dtype.kind in "fiub"]


def campaign_figure(frame, value, compare, units):
    """Histograms of ``value`` over a campaign's landings, one per compare level."""
    levels = [None] if compare is None else list(dict.fromkeys(frame[compare]))
    fig, axes = facets(len(levels), HISTOGRAM_PANEL)
    for ax, level in zip(axes, levels, strict=True):
        rows = frame if level is None else frame[frame[compare] == level]
        values = rows.loc[rows["status"] == "ok", value].to_numpy(dtype=float)
        values = values[np.isfinite(values)]
        readable_ticks(ax.xaxis)
        ax.hist(values, bins=40, color="tab:blue", alpha=0.8)
        if values.size:
            ax.axvline(values.mean(), color="k", lw=1, label=f"mean {values.mean():.4g}")
            ax.legend(frameon=False, fontsize=8)
        ax.set_xlabel(axis_label(value, units))
        ax.set_ylabel("landings [-]")
        if level is not None:
            ax.set_title(wrapped(label(compare, units, level), HISTOGRAM_PANEL[0], "medium"))
        ax.grid(alpha=0.3)
    suptitle(fig, f"{label(value, units)} over {frame['landing'].nunique()} sampled landings")
    return fig


def input_order(method, entries, inputs):
    """One order of the inputs for every panel, the most influential first: the
    ranking of the first of ``entries`` with a finite index (each analysed
    output is ranked by its own ST or μ*), else the config's order
    (``inputs``). Panels that each ranked their own way would put an input
    at a different height in each, and reading one across them would need a
    search for its name."""
    ranked = METHODS[method].ranked_by
    for entry in entries:
        if any(_finite(v[ranked]) for v in entry["indices"].values()):
            return sorted(entry["indices"], key=lambda n: -_finite(entry["indices"][n][ranked]))
    return list(inputs)


def index_unit(entry, units):
    """The unit of an output's indices: Sobol' indices are shares of a variance
    [-]; Morris's μ* and σ are in the output's unit per the input's whole
    range, and a level's output relative to the first level's
    ("... / at ...") is a ratio, with none."""
    if " / " in entry["label"]:
        return "-"
    return units.get(entry["output"], "-")


def sensitivity_figure(indices, units):
    """Bar charts of an analysis's indices, a panel per output, the inputs in one order.

    units: the file's column units, for the outputs' (Morris's indices carry them).
    """
    results = indices["results"]
    method = indices["method"]
    columns = min(len(results), 3)
    rows = math.ceil(len(results) / columns)
    fig, axes = plt.subplots(
        rows, columns, figsize=(min(2.2 + 4.2 * columns, MAX_WIDTH), panel_height(indices) * rows),
        squeeze=False, sharey=True, layout="constrained",
    )  # fmt: skip
    spaced(fig)
    order = input_order(method, results, indices["inputs"])
    for ax, entry in zip(axes.flat, results, strict=False):
        index_panel(ax, entry, indices, order, index_unit(entry, units), title=entry["label"])
    for ax in axes.flat[len(results) :]:
        ax.remove()
    for row in axes:
        row[0].set_ylabel("input")
    axes.flat[0].legend(fontsize=8, frameon=False, loc="lower right")
    suptitle(fig, design_words(indices))
    return fig


def panel_height(indices):
    """Inches a panel of these indices needs: a bar pair per input."""
    return 1.3 + 0.32 * len(indices["inputs"])


def index_panel(ax, entry, indices, order, unit="-", title=None):
    """One output's indices as horizontal bars, ``order``'s first input on top.

    indices: the analysis (its method, and its inputs' units for the tick
    labels); unit: the output's (:func:`index_unit`); title wrapped to the panel.
    """
    method = METHODS[indices["method"]]
    bars = method.bars
    names = order[::-1]
    y = np.arange(len(names))
    width = 0.8 / len(bars)
    readable_ticks(ax.xaxis, bins=4)
    for k, (index, interval, legend) in enumerate(bars):
        values = [_finite(entry["indices"][n][index]) for n in names]
        errors = [_finite(entry["indices"][n][interval]) for n in names] if interval else None
        ax.barh(y + (k - 0.5) * width, values, width, xerr=errors, label=legend,
                capsize=2, error_kw={"lw": 0.8})  # fmt: skip
    input_units = {name: given["unit"] for name, given in indices["inputs"].items()}
    ax.set_yticks(y, [axis_label(n, input_units) for n in names], fontsize=8)
    ax.set_xlabel(method.xlabel(unit), fontsize=9)
    panel = ax.get_figure().get_figwidth() / max(1, ax.get_subplotspec().get_gridspec().ncols)
    ax.set_title(wrapped(title or entry["label"], panel * 0.9, 9), fontsize=9)
    ax.axvline(0.0, color="k", lw=0.6)
    ax.grid(axis="x", alpha=0.3)


def _finite(value):
    return value if value is not None and np.isfinite(value) else 0.0


FEW_VALUES = 4  # an axis of at most this many values is drawn as categories


def _coordinates(values):
    """Positions of an axis's values on a heatmap, and tick labels where they
    are no plain numbers (a switch's names, friction_limit's inf for "none")
    or so few that cells centred on them would span a misleading range."""
    array = values.to_numpy()
    if array.dtype.kind in "fiu" and np.isfinite(array).all() and len(array) > FEW_VALUES:
        return array, None
    return np.arange(len(array)), [f"{v:g}" if isinstance(v, float) else str(v) for v in array]


def sweep_figure(frame, value, varying, fixed, units):
    """A figure of column ``value`` over the ``varying`` axes (1 to 3, slowest first)."""
    held = ", ".join(_unbroken(label(axis, units, v)) for axis, v in fixed.items())
    title = label(value, units) + (f" at {held}" if fixed else "")
    if len(varying) == 1:
        (axis,) = varying
        fig, ax = plt.subplots(figsize=(6, 4), layout="constrained")
        ordered = frame.sort_values(axis)
        readable_ticks(ax.xaxis)
        readable_ticks(ax.yaxis)
        ax.plot(ordered[axis], ordered[value], marker="o", ms=3)
        ax.set_xlabel(axis_label(axis, units))
        ax.set_ylabel(axis_label(value, units))
        ax.grid(alpha=0.3)
        suptitle(fig, title)
        return fig
    rows, columns = varying[-2], varying[-1]
    panels = [((), frame)] if len(varying) == 2 else list(frame.groupby(varying[0], sort=True))
    shape = (5.0, 4.2) if len(panels) == 1 else HEATMAP_PANEL
    fig, axes = facets(len(panels), shape, reserved=COLORBAR_WIDTH)
    values = frame[value].to_numpy(dtype=float)
    low, high = np.nanmin(values), np.nanmax(values)
    for ax, (key, part) in zip(axes, panels, strict=True):
        grid = part.pivot_table(index=rows, columns=columns, values=value, aggfunc="first")
        x, x_ticks = _coordinates(grid.columns)
        y, y_ticks = _coordinates(grid.index)
        readable_ticks(ax.xaxis, bins=4)
        readable_ticks(ax.yaxis, bins=4)
        mesh = ax.pcolormesh(x, y, grid.to_numpy(), shading="nearest", vmin=low, vmax=high)
        if x_ticks:
            ax.set_xticks(x, x_ticks)
        if y_ticks:
            ax.set_yticks(y, y_ticks)
        # Every panel names its axes: in a grid the panel below or beside one may be missing.
        ax.set_xlabel(axis_label(columns, units))
        ax.set_ylabel(axis_label(rows, units))
        if len(varying) == 3:
            ax.set_title(wrapped(_titled({varying[0]: key}, units), shape[0] * 0.9, "medium"))
    colorbar = fig.colorbar(mesh, ax=axes, label=axis_label(value, units))
    readable_ticks(colorbar.ax.yaxis)
    suptitle(fig, title)
    return fig


HISTORY_PANELS = (  # columns, the y label: Figs. 6, 7 and 8
    (("vertical_load", "friction_force"), "load [N]"),
    (("slip_ratio", "friction_coefficient"), "slip ratio, friction coefficient [-]"),
    (("wheel_speed",), "wheel speed [rad/s]"),
)


def history_figure(frame, units):
    """A landing's time history in three panels, as the paper's Figs. 6-8."""
    fig, axes = plt.subplots(
        len(HISTORY_PANELS), 1, figsize=(6.5, 7.5), sharex=True, layout="constrained"
    )
    for ax, (columns, ylabel) in zip(axes, HISTORY_PANELS, strict=True):
        for column in columns:
            ax.plot(frame["time"], frame[column], label=label(column, units))
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small")
    axes[-1].set_xlabel(axis_label("time", units))
    suptitle(fig, "A landing from touchdown (as the paper's Figs. 6-8)")
    return fig


def save(fig, path):
    """Write the figure to ``path`` whole or not at all (:func:`~.output.files.new_file`)."""
    try:
        with new_file(path) as tmp:
            fig.savefig(tmp, format=FORMATS[path.suffix.lower()], dpi=DPI, bbox_inches="tight")
    finally:
        plt.close(fig)
