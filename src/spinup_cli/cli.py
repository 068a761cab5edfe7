"""The ``spinup`` command line (INTERFACE.md).

Exit status: 0 done; 1 the sweep ran but some points failed (marked in the
output); 2 bad usage or a bad config, nothing run and nothing written;
3 a sweep stopped early (a worker died, the Dask scheduler went away), completed
chunks kept for --resume;
130 interrupted (Ctrl-C or SIGTERM), completed chunks kept for --resume.

Heavy modules (numba, pandas, pyarrow) are imported inside the commands that
need them, so ``spinup --help`` and ``spinup check`` start quickly.
"""

import gc
import json
import math
import os
import signal
import sys
import warnings
from pathlib import Path

import click

from . import __version__

EXIT_FAILED_POINTS = 1
EXIT_USAGE = 2
EXIT_INCOMPLETE = 3
EXIT_INTERRUPTED = 130


class BadInput(click.ClickException):
    """A bad config or argument: exit status 2, nothing run or written."""

    exit_code = EXIT_USAGE

    def format_message(self):
        return self.message


def _load(path):
    from .config import ConfigError, load_config

    try:
        return load_config(path)
    except ConfigError as exc:
        raise BadInput(str(exc)) from None


def _writable_target(path, option, suffixes=None):
    path = Path(path)
    if suffixes and path.suffix.lower() not in suffixes:
        raise BadInput(f"{option} {path}: give a file ending in {' or '.join(suffixes)}")
    if path.is_dir():
        raise BadInput(f"{option} {path}: is a folder; give a file name")
    parent = path.parent
    if not parent.is_dir():
        raise BadInput(f"{option} {path}: the folder {parent} does not exist")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise BadInput(f"{option} {path}: the folder {parent} is not writable")
    return path


CONFIG = click.argument(
    "config_path", metavar="CONFIG.toml", type=click.Path(dir_okay=False, path_type=Path)
)


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="spinup")
def main():
    """Simulate an airliner's main-gear wheel at touchdown and the tire wear of its
    spin-up skid (Alroqi & Wang 2015)."""


def _format_value(name, value):
    from .landing import COLUMN_UNITS

    unit = COLUMN_UNITS.get(name, "")
    unit = "" if unit == "-" else f" {unit}"
    if isinstance(value, float):
        return f"{value:.6g}{unit}" if math.isfinite(value) else f"{value}{unit}"
    return f"{value}{unit}"


@main.command()
@CONFIG
@click.option("--slip", type=float, help="Initial slip ratio s0 [-] (default: [landing]).")
@click.option("--speed", type=float, help="Touchdown speed [m/s] (default: [landing]).")
@click.option("--sink", type=float, help="Sink rate [m/s] (default: [landing]).")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object.")
@click.option(
    "--output",
    type=click.Path(path_type=Path),
    help="Write the time history here (.parquet or .csv).",
)
def run(config_path, slip, speed, sink, as_json, output):
    """Run one landing and print its summary."""
    from .config import check_axis_value

    config, _ = _load(config_path)
    for option, axis, value in (
        ("--slip", "slip_ratio", slip),
        ("--speed", "touchdown_speed", speed),
        ("--sink", "sink_rate", sink),
    ):
        if value is not None:
            try:
                check_axis_value(axis, value)
            except ValueError as exc:
                raise BadInput(f"{option}: {exc}") from None
    if output is not None:
        output = _writable_target(output, "--output", (".parquet", ".csv"))
    from .landing import run_landing

    result = run_landing(config, slip, speed, sink, history=output is not None)
    if output is not None:
        from .storage import write_history

        write_history(result.history, output)
    if as_json:
        clean = {
            k: (None if isinstance(v, float) and not math.isfinite(v) else v)
            for k, v in result.summary.items()
        }
        click.echo(json.dumps(clean))
    else:
        width = max(map(len, result.summary))
        for name, value in result.summary.items():
            click.echo(f"{name:<{width}}  {_format_value(name, value)}")
        if output is not None:
            click.echo(f"{'history':<{width}}  {output} ({len(result.history)} steps)")
    if result.summary["status"] != "ok":
        sys.exit(EXIT_FAILED_POINTS)


@main.command()
@CONFIG
@click.option("--points", default=5, show_default=True, help="Grid points to list.")
def check(config_path, points):
    """Validate a config; print its parameters, derived values and grid. Runs nothing."""
    from .grid import AXIS_NAMES, Grid
    from .parameters import DERIVED_UNITS, derived_values

    config, _ = _load(config_path)
    click.echo(f"{config_path}: valid")
    for table, values in config.resolved().items():
        if table == "sweep":
            continue
        click.echo(f"[{table}]")
        for key, value in values.items():
            click.echo(f"  {key} = {value!r}")
    click.echo("[derived]")
    for key, value in derived_values(config).items():
        click.echo(f"  {key} = {value:.6g} {DERIVED_UNITS[key]}")
    grid = Grid.from_config(config)
    shape = " x ".join(f"{n} {name}" for n, name in zip(grid.shape, AXIS_NAMES, strict=True))
    click.echo(f"[grid] {grid.size} points ({shape})")
    slip, speed, sink = grid.points(0, points)
    for i in range(len(slip)):
        click.echo(
            f"  {i}: slip_ratio={slip[i]:g} touchdown_speed={speed[i]:g} sink_rate={sink[i]:g}"
        )
    if grid.size > points:
        click.echo(f"  ... {grid.size - points} more")


def _backend(workers, scheduler, scheduler_file):
    """Local processes, or a Dask cluster; explicit options beat the environment."""
    from click.core import ParameterSource

    from .chunks import LocalProcesses

    ctx = click.get_current_context()
    from_env = ctx.get_parameter_source("scheduler") is ParameterSource.ENVIRONMENT
    workers_given = ctx.get_parameter_source("workers") is ParameterSource.COMMANDLINE
    if scheduler and from_env and (scheduler_file or workers_given):
        scheduler = None  # DASK_SCHEDULER_ADDRESS yields to what the command line says
    if scheduler and scheduler_file:
        raise BadInput("--scheduler and --scheduler-file exclude each other; give one")
    if (scheduler or scheduler_file) and workers_given:
        raise BadInput(
            "--workers and --scheduler/--scheduler-file exclude each other: --workers sets "
            "local processes; a Dask cluster's workers are set where it is started"
        )
    if scheduler or scheduler_file:
        from .cluster import DaskCluster

        return DaskCluster(address=scheduler, scheduler_file=scheduler_file)
    return LocalProcesses(workers)


def _terminate_as_interrupt(signum, frame):
    raise KeyboardInterrupt


@main.command()
@CONFIG
@click.option("--output", type=click.Path(path_type=Path), help="Overrides [output] path.")
@click.option(
    "--workers",
    type=click.IntRange(min=1),
    default=2,
    show_default=True,
    help="Worker processes (a grid under 5000 points runs in this process).",
)
@click.option(
    "--scheduler",
    metavar="ADDRESS",
    envvar="DASK_SCHEDULER_ADDRESS",
    help="Run the chunks on this Dask scheduler (tcp://HOST:8786) instead of local "
    "processes; also read from DASK_SCHEDULER_ADDRESS. Needs spinup-cli[dask].",
)
@click.option(
    "--scheduler-file",
    type=click.Path(exists=True, dir_okay=False, path_type=Path),
    help="Run on the Dask scheduler this file names (dask scheduler --scheduler-file).",
)
@click.option("--resume", is_flag=True, help="Continue an interrupted sweep of the same config.")
@click.option("--force", is_flag=True, help="Replace an existing output and its checkpoints.")
@click.option("--quiet", is_flag=True, help="No progress on stderr.")
def sweep(config_path, output, workers, scheduler, scheduler_file, resume, force, quiet):
    """Run every point of the config's grid into one Parquet file.

    Locally over --workers processes, or on a Dask cluster with --scheduler
    or --scheduler-file; the file is the same to the bit either way.
    """
    backend = _backend(workers, scheduler, scheduler_file)
    config, text = _load(config_path)
    if config.sweep is None:
        raise BadInput(f"{config_path}: [sweep] is missing; add it with the axes to sweep")
    if resume and force:
        raise BadInput("--resume and --force exclude each other; choose one")
    output = Path(output if output is not None else config.output.path)
    if output.is_dir():
        raise BadInput(f"output {output}: is a folder; give a file name")
    from .grid import Grid
    from .progress import meter
    from .sweep import SweepError, SweepIncomplete, sweep_to_file

    progress = meter(Grid.from_config(config).size, quiet=quiet)
    # Both signals stop the sweep the same way, whatever the caller left them
    # as (a background job of a non-interactive shell starts with SIGINT ignored).
    previous = {
        signum: signal.signal(signum, _terminate_as_interrupt)
        for signum in (signal.SIGINT, signal.SIGTERM)
    }
    try:
        report = sweep_to_file(
            config, text, output, resume=resume, force=force, progress=progress, backend=backend
        )
    except SweepError as exc:
        raise BadInput(str(exc)) from None
    except SweepIncomplete as exc:
        click.echo(f"spinup: {exc}", err=True)
        sys.exit(EXIT_INCOMPLETE)
    except KeyboardInterrupt:
        click.echo(
            f"spinup: interrupted; completed chunks are kept beside {output}: rerun with --resume",
            err=True,
        )
        sys.exit(EXIT_INTERRUPTED)
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)
    if not quiet:
        click.echo(
            f"spinup: {report.points} points, {report.failures} failed, "
            f"{report.wall_time:.1f} s, {report.rate:.0f} landings/s on {report.backend} "
            f"-> {report.output}",
            err=True,
        )
    if report.failures:
        sys.exit(EXIT_FAILED_POINTS)


@main.command()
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
@click.option("--format", "fmt", default=".0f", show_default=True, help="Number format.")
def show(parquet_path, values, rows, columns_axis, fmt):
    """Print a sweep file as a table: one value, one axis down, one across."""
    import pandas as pd

    from .grid import AXIS_NAMES

    try:
        frame = pd.read_parquet(parquet_path)
    except Exception as exc:  # noqa: BLE001
        raise BadInput(f"{parquet_path}: not a readable Parquet file ({exc})") from None
    for option, name in (("--values", values), ("--rows", rows), ("--columns", columns_axis)):
        if name is not None and name not in frame.columns:
            raise BadInput(f"{option} {name}: no such column; have {', '.join(frame.columns)}")
    if columns_axis is None:
        varying = [a for a in AXIS_NAMES if a != rows and frame[a].nunique() > 1]
        columns_axis = varying[0] if varying else next(a for a in AXIS_NAMES if a != rows)
    table = frame.pivot_table(index=rows, columns=columns_axis, values=values, aggfunc="first")
    click.echo(f"{values} by {rows} (rows) and {columns_axis} (columns)")
    click.echo(table.to_string(float_format=lambda x: format(x, fmt)))


_python_format_warning = warnings.formatwarning


def _format_warning(message, category, filename, lineno, line=None):
    # Ours say what to do in words ("spinup: ..."); a source line would add nothing.
    if str(message).startswith("spinup: "):
        return f"{message}\n"
    return _python_format_warning(message, category, filename, lineno, line)


def entry_point():
    """The ``spinup`` executable: the command, then a quick exit.

    Two libraries would start idle threads at import that this process does
    not need (spinup does no linear algebra, and pyarrow's jemalloc purges
    without a thread too); without them a sweep can fork its workers
    (:func:`spinup_cli.chunks.start_method`). A value the user set is kept.

    The interpreter's last garbage collection walks every object numba made
    where the kernels ran from its cache (0.2 s of each sweep here); freezing
    them first skips that walk. Files are all closed by then, and nothing of
    ours needs it.
    """
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    os.environ.setdefault("JE_ARROW_MALLOC_CONF", "background_thread:false")
    warnings.formatwarning = _format_warning
    try:
        main()
    finally:
        gc.freeze()
