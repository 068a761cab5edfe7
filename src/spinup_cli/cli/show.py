"""``spinup show``: a sweep file as tables, one value, one axis down, one across."""

from pathlib import Path

import click

from .common import WHERE, BadInput, read_sweep_file

MAX_SLICES = 20  # slices show prints before it asks for --where


@click.command()
@click.argument(
    "parquet_path",
    metavar="SWEEP.parquet",
    type=click.Path(exists=True, dir_okay=False, path_type=Path),
)
@click.option("--values", default="wear", show_default=True, help="Column to tabulate.")
@click.option("--rows", default="slip_ratio", show_default=True, help="Axis down the table.")
@click.option(
    "--columns",
    "columns_axis",
    default=None,
    help="Axis across the table (default: the other axis that varies).",
)
@WHERE
@click.option("--format", "fmt", default=".0f", show_default=True, help="Number format.")
def show(parquet_path, values, rows, columns_axis, conditions, fmt):
    """Print a sweep file as tables: one value, one axis down, one across.

    Every other axis is either fixed by the file, fixed by --where, or shown
    as one table per value (titled with it), up to 20 tables.

    Example: spinup show results/table3.parquet --values spinup_time --format .4f
    """
    from ..analysis.select import select_rows
    from ..output.schema import label

    frame, units, axes, _ = read_sweep_file(parquet_path)
    if "landing" in frame.columns:
        raise BadInput(
            f"{parquet_path}: sampled landings (a campaign or a sensitivity analysis) have no "
            f"grid to tabulate; spinup summarize {parquet_path} gives their statistics"
        )
    if values not in frame.columns:
        raise BadInput(f"--values {values}: no such column; have {', '.join(frame.columns)}")
    if values in axes:
        raise BadInput(f"--values {values}: is an axis; tabulate a result column such as wear")
    for option, name in (("--rows", rows), ("--columns", columns_axis)):
        if name is not None and name not in axes:
            raise BadInput(
                f"{option} {name}: not an axis of the grid; give one of {', '.join(axes)}"
            )
    if rows == columns_axis:
        raise BadInput(f"--rows and --columns are both {rows}; give two different axes")
    try:
        format(1.5, fmt)
    except ValueError:
        raise BadInput(f"--format {fmt}: not a number format (Python's, e.g. .0f or .3g)") from None
    frame, fixed = select_rows(frame, axes, conditions)
    if columns_axis is None:
        others = [a for a in axes if a != rows and a not in fixed]
        varying = [a for a in others if frame[a].nunique() > 1]
        columns_axis = (varying or others or [a for a in axes if a != rows])[0]
    if columns_axis in fixed or rows in fixed:
        raise BadInput("--where fixes an axis shown as rows or columns; fix another")
    rest = [a for a in axes if a not in (rows, columns_axis) and a not in fixed]
    for axis in rest:
        if frame[axis].nunique() == 1:
            fixed[axis] = frame[axis].iloc[0]
    sliced = [a for a in rest if a not in fixed]
    groups = list(frame.groupby(sliced, sort=True)) if sliced else [((), frame)]
    if len(groups) > MAX_SLICES:
        listed = ", ".join(f"{a} ({frame[a].nunique()} values)" for a in sliced)
        raise BadInput(
            f"{parquet_path}: {len(groups)} slices of {listed}; choose some with "
            f"--where {sliced[0]}=VALUE"
        )
    title = f"{label(values, units)} by {rows} (rows) and {columns_axis} (columns)"
    for key, part in groups:
        key = key if isinstance(key, tuple) else (key,)
        at = {**fixed, **dict(zip(sliced, key, strict=True))}
        where = ", ".join(label(a, units, at[a]) for a in axes if a in at)
        click.echo(f"{title}{', at ' + where if where else ''}")
        table = part.pivot_table(index=rows, columns=columns_axis, values=values, aggfunc="first")
        click.echo(table.to_string(float_format=lambda x: format(x, fmt)))
        if len(groups) > 1:
            click.echo()
