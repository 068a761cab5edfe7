"""``spinup sweep``: every point of a config's grid or campaign, on processes or Dask."""

import sys
from pathlib import Path

import click

from ..preflight import campaign_warnings
from .common import (
    CONFIG,
    SET,
    BadInput,
    given_on_command_line,
    interruptible,
    load_config_or_exit,
    say,
)
from .status_codes import EXIT_FAILED_POINTS, EXIT_INTERRUPTED


def backend_of(workers, scheduler, scheduler_file):
    """Local processes, or a Dask cluster; explicit options beat the environment."""
    from click.core import ParameterSource

    from ..execution.local import LocalProcesses

    ctx = click.get_current_context()
    from_env = ctx.get_parameter_source("scheduler") is ParameterSource.ENVIRONMENT
    workers_given = given_on_command_line("workers")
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
        from ..execution.cluster import DaskCluster

        return DaskCluster(address=scheduler, scheduler_file=scheduler_file)
    return LocalProcesses(workers)


def sweep_options(command):
    """The options of the commands that run a sweep (sweep, sensitivity)."""
    options = [
        click.option("--output", type=click.Path(path_type=Path), help="Overrides [output] path."),
        click.option(
            "--workers",
            type=click.IntRange(min=1),
            default=2,
            show_default=True,
            help="Worker processes (a grid under 5000 points runs in this process).",
        ),
        click.option(
            "--scheduler",
            metavar="ADDRESS",
            envvar="DASK_SCHEDULER_ADDRESS",
            help="Run the chunks on this Dask scheduler (tcp://HOST:8786) instead of local "
            "processes; also read from DASK_SCHEDULER_ADDRESS. Needs spinup-cli[dask].",
        ),
        click.option(
            "--scheduler-file",
            type=click.Path(exists=True, dir_okay=False, path_type=Path),
            help="Run on the Dask scheduler this file names (dask scheduler --scheduler-file).",
        ),
        click.option(
            "--resume", is_flag=True, help="Continue an interrupted sweep of the same config."
        ),
        click.option(
            "--force", is_flag=True, help="Replace an existing output and its checkpoints."
        ),
        click.option("--quiet", is_flag=True, help="No progress on stderr."),
        SET,
    ]
    for option in reversed(options):
        command = option(command)
    return CONFIG(command)


@click.command()
@sweep_options
def sweep(config_path, output, workers, scheduler, scheduler_file, resume, force, quiet, overrides):
    """Run every point of the config's grid (or its [campaign]'s landings) into one Parquet file.

    Locally over --workers processes, or on a Dask cluster with --scheduler
    or --scheduler-file; the file is the same to the bit either way. The
    config with any --set is what the file's metadata and --resume see.

    Example: spinup sweep configs/table3.toml --output t3.parquet --workers 2
    """
    backend = backend_of(workers, scheduler, scheduler_file)
    config = load_config_or_exit(config_path, overrides)
    if config.sensitivity is not None:
        raise BadInput(
            f"{config_path}: a [sensitivity] analysis runs with `spinup sensitivity "
            f"{config_path}`, which also computes its indices"
        )
    if config.sweep is None and config.campaign is None:
        raise BadInput(
            f"{config_path}: [sweep] is missing; add it with the axes to sweep "
            "(or a [campaign] of sampled landings)"
        )
    for warning in campaign_warnings(config):
        say(f"warning: {warning}")
    report = run_sweep(config, config_path, output, backend, resume, force, quiet)
    print_report(report, quiet)
    if report.failures:
        sys.exit(EXIT_FAILED_POINTS)


def run_sweep(config, config_path, output, backend, resume, force, quiet, annotate=None):
    """Run a config's rows into its output file; exit 130 if interrupted, and
    a refused or stopped sweep raises its SweepError (2) or SweepIncomplete (3).

    Returns the :class:`~spinup_cli.orchestration.SweepReport`.
    """
    if resume and force:
        raise BadInput("--resume and --force exclude each other; choose one")
    output = Path(output if output is not None else config.output.path)
    from ..design import design_of
    from ..execution.progress import meter
    from ..output.files import output_problem

    option = "--output" if given_on_command_line("output") else f"{config_path}: output.path"
    problem = output_problem(output)
    if problem:
        raise BadInput(f"{option} {output}: {problem}")
    from ..orchestration import SweepInterrupted, sweep_to_file

    progress = meter(design_of(config).size, quiet=quiet)
    try:
        with interruptible():
            return sweep_to_file(
                config,
                output,
                resume=resume,
                force=force,
                progress=progress,
                backend=backend,
                log=say,
                annotate=annotate,
                quiet=quiet,
            )
    except SweepInterrupted as exc:
        say(f"interrupted; {exc.kept}")
        sys.exit(EXIT_INTERRUPTED)
    except KeyboardInterrupt:
        say(f"interrupted; rerun with --resume to finish {output}")
        sys.exit(EXIT_INTERRUPTED)


def print_report(report, quiet):
    """The sweep's last line; failures are said even with --quiet."""
    from ..text import counted

    points = counted(report.points, "point")
    bottomed = f", {report.bottomed} with the tire bottomed on its rim" if report.bottomed else ""
    if report.already_complete:
        line = (
            f"{report.output} is already complete: {points}, "
            f"{report.failures} failed{bottomed}; nothing to do"
        )
    else:
        compiled = (
            f" ({report.compile_time:.0f} s of it compiling the kernels)"
            if report.compile_time
            else ""
        )
        speed = (
            f"{report.rate:.0f} landings/s on {report.backend}"
            if report.computed
            else "every chunk from its checkpoint"
        )
        line = (
            f"{points}, {report.failures} failed{bottomed}, "
            f"{report.wall_time:.1f} s{compiled}, {speed} -> {report.output}"
        )
    if not quiet:
        say(line)
    elif report.failures:
        say(
            f"{report.failures} of {points} failed (their status column says "
            f"why) -> {report.output}"
        )
