"""Quick-look figures of output files (``spinup plot``), with matplotlib.

A sweep with one varying axis as lines, two as a heatmap, three as a row of
heatmaps over the third; a campaign as histograms per compare level; a
sensitivity analysis as bar charts of its indices; a ``spinup run`` history
as the time plots of the paper's Figs. 6-8. Axis labels carry the units the file records. matplotlib
is an optional extra: this module is imported only by ``spinup plot``.
"""

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .sensitivity import design_words  # noqa: E402
from .storage import label  # noqa: E402

MAX_FACETS = 12  # panels over a third axis before --where is asked for
FORMATS = {".png": "png", ".svg": "svg", ".pdf": "pdf"}


def _titled(fixed, units):
    return ", ".join(label(axis, units, value) for axis, value in fixed.items())


def campaign_figure(frame, value, compare, units):
    """Histograms of ``value`` over a campaign's landings, one per compare level."""
    levels = [None] if compare is None else list(dict.fromkeys(frame[compare]))
    fig, axes = plt.subplots(1, len(levels), figsize=(4.2 * len(levels), 3.6), squeeze=False)
    for ax, level in zip(axes[0], levels, strict=True):
        rows = frame if level is None else frame[frame[compare] == level]
        values = rows.loc[rows["status"] == "ok", value].to_numpy(dtype=float)
        values = values[np.isfinite(values)]
        ax.hist(values, bins=40, color="tab:blue", alpha=0.8)
        if values.size:
            ax.axvline(values.mean(), color="k", lw=1, label=f"mean {values.mean():.4g}")
            ax.legend(frameon=False, fontsize=8)
        ax.set_xlabel(label(value, units))
        if level is not None:
            ax.set_title(label(compare, units, level))
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("landings")
    fig.suptitle(f"{label(value, units)} over {frame['landing'].nunique()} sampled landings")
    fig.tight_layout()
    return fig


#: Per method: the bars drawn per input (index, its interval or None, legend).
INDEX_BARS = {
    "sobol": (("S1", "S1_conf", "first order S1"), ("ST", "ST_conf", "total order ST")),
    "morris": (("mu_star", "mu_star_conf", "mu* (mean |effect|)"), ("sigma", None, "sigma")),
}


def sensitivity_figure(indices):
    """Bar charts of an analysis's indices, a panel per output, inputs ranked."""
    results = indices["results"]
    columns = min(len(results), 3)
    rows = -(-len(results) // columns)
    fig, axes = plt.subplots(
        rows, columns, figsize=(5.2 * columns, panel_height(indices) * rows), squeeze=False
    )
    for ax, entry in zip(axes.flat, results, strict=False):
        index_panel(ax, entry, indices["method"])
    for ax in axes.flat[len(results) :]:
        ax.set_visible(False)
    axes.flat[0].legend(fontsize=8, frameon=False, loc="lower right")
    fig.suptitle(design_words(indices))
    fig.tight_layout()
    return fig


def panel_height(indices):
    """Inches a panel of these indices needs: a bar pair per input."""
    return 0.9 + 0.32 * len(indices["inputs"])


def index_panel(ax, entry, method, title=None):
    """One output's indices as horizontal bars, the most influential input on top."""
    bars = INDEX_BARS[method]
    names = list(entry["indices"])[::-1]
    y = np.arange(len(names))
    width = 0.8 / len(bars)
    for k, (index, interval, legend) in enumerate(bars):
        values = [_finite(entry["indices"][n][index]) for n in names]
        errors = [_finite(entry["indices"][n][interval]) for n in names] if interval else None
        ax.barh(y + (k - 0.5) * width, values, width, xerr=errors, label=legend,
                capsize=2, error_kw={"lw": 0.8})  # fmt: skip
    ax.set_yticks(y, names, fontsize=8)
    ax.set_title(title or entry["label"], fontsize=9)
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
    title = label(value, units) + (f" at {_titled(fixed, units)}" if fixed else "")
    if len(varying) == 1:
        (axis,) = varying
        fig, ax = plt.subplots(figsize=(6, 4))
        ordered = frame.sort_values(axis)
        ax.plot(ordered[axis], ordered[value], marker="o", ms=3)
        ax.set_xlabel(label(axis, units))
        ax.set_ylabel(label(value, units))
        ax.grid(alpha=0.3)
        ax.set_title(title)
        return fig
    rows, columns = varying[-2], varying[-1]
    panels = [((), frame)] if len(varying) == 2 else list(frame.groupby(varying[0], sort=True))
    fig, axes = plt.subplots(
        1, len(panels), figsize=(5.5 * len(panels), 4.2), squeeze=False, sharey=True
    )
    values = frame[value].to_numpy(dtype=float)
    low, high = np.nanmin(values), np.nanmax(values)
    for ax, (key, part) in zip(axes[0], panels, strict=True):
        grid = part.pivot_table(index=rows, columns=columns, values=value, aggfunc="first")
        x, x_ticks = _coordinates(grid.columns)
        y, y_ticks = _coordinates(grid.index)
        mesh = ax.pcolormesh(x, y, grid.to_numpy(), shading="nearest", vmin=low, vmax=high)
        if x_ticks:
            ax.set_xticks(x, x_ticks)
        if y_ticks:
            ax.set_yticks(y, y_ticks)
        ax.set_xlabel(label(columns, units))
        if len(varying) == 3:
            ax.set_title(_titled({varying[0]: key}, units))
    axes[0][0].set_ylabel(label(rows, units))
    fig.colorbar(mesh, ax=axes[0].tolist(), label=label(value, units))
    fig.suptitle(title)
    return fig


HISTORY_PANELS = (  # columns, the y label: Figs. 6, 7 and 8
    (("vertical_load", "friction_force"), "load [N]"),
    (("slip_ratio", "friction_coefficient"), "[-]"),
    (("wheel_speed",), "wheel speed [rad/s]"),
)


def history_figure(frame, units):
    """A landing's time history in three panels, as the paper's Figs. 6-8."""
    fig, axes = plt.subplots(len(HISTORY_PANELS), 1, figsize=(6.5, 7.5), sharex=True)
    for ax, (columns, ylabel) in zip(axes, HISTORY_PANELS, strict=True):
        for column in columns:
            ax.plot(frame["time"], frame[column], label=label(column, units))
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small")
    axes[-1].set_xlabel(label("time", units))
    axes[0].set_title("A landing from touchdown (as the paper's Figs. 6-8)")
    return fig


def save(fig, path):
    fig.savefig(path, format=FORMATS[path.suffix.lower()], dpi=120, bbox_inches="tight")
    plt.close(fig)
