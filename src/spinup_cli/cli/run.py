"""``spinup run``: one landing, its summary, and its time history on request."""

import json
import math
import sys
from pathlib import Path

import click

from ..errors import Incomplete
from .common import (
    CONFIG,
    SET,
    BadInput,
    holds_sweep_results,
    interruptible,
    load_config_or_exit,
    say,
    writable_target,
    written,
)
from .status_codes import EXIT_FAILED_POINTS, EXIT_INTERRUPTED


@click.command()
@CONFIG
@SET
@click.option("--slip", type=float, help="Initial slip ratio s0 [-] (default: [landing]).")
@click.option("--speed", type=float, help="Touchdown speed [m/s] (default: [landing]).")
@click.option("--sink", type=float, help="Sink rate [m/s] (default: [landing]).")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object.")
@click.option(
    "--output",
    type=click.Path(path_type=Path),
    help="Write the time history here (.parquet or .csv).",
)
def run(config_path, overrides, slip, speed, sink, as_json, output):
    """Run one landing and print its summary.

    Example: spinup run configs/baseline.toml --slip 0 --json
    """
    from ..axes import check_axis_value

    config = load_config_or_exit(config_path, overrides)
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
        output = writable_target(output, "--output", (".parquet", ".csv"))
        if holds_sweep_results(output):
            raise BadInput(
                f"--output {output}: holds the results of a sweep, which a history "
                "would replace; give another file, or remove this one first"
            )
        _check_history_size(config)
    from ..solve.kernels import landing_kernel_cached
    from ..solve.landing import run_landing
    from ..solve.model import landing_model

    try:
        with interruptible():
            if not landing_kernel_cached(landing_model(config)):
                say(
                    "compiling the one-landing kernel for this machine, once (about a "
                    "minute); "
                    "`spinup compile` builds every kernel ahead"
                )
            result = run_landing(config, slip, speed, sink, history=output is not None)
    except KeyboardInterrupt:
        say("interrupted; nothing was written")
        sys.exit(EXIT_INTERRUPTED)
    except MemoryError:
        raise Incomplete(
            f"the landing's history did not fit in memory; {_smaller_history(config)}"
        ) from None
    # The summary first: a history that cannot be written does not lose it.
    if as_json:
        clean = {
            k: (None if isinstance(v, float) and not math.isfinite(v) else v)
            for k, v in result.summary.items()
        }
        click.echo(json.dumps(clean))
    else:
        from ..columns import COLUMN_UNITS
        from ..text import with_unit

        width = max(map(len, result.summary))
        for name, value in result.summary.items():
            click.echo(f"{name:<{width}}  {with_unit(value, COLUMN_UNITS.get(name, '-'))}")
    if output is not None:
        from ..output.writer import write_history
        from ..text import counted

        with written(output, "--output"):
            write_history(result.history, output)
        if not as_json:
            rows = counted(len(result.history), "row")
            click.echo(f"{'history':<{width}}  {output} ({rows}: touchdown and each step)")
    if result.summary["status"] != "ok":
        sys.exit(EXIT_FAILED_POINTS)


def _shortest_step(solver):
    """The key of the shortest step the solver takes (the step control's floor)."""
    return "step" if solver.method == "fixed" else "min_step"


def _smaller_history(config):
    key = _shortest_step(config.solver)
    return f"lower [solver] max_steps or raise {key}, or leave out --output"


def _check_history_size(config):
    """Refuse a history that may not fit in this machine's memory, as a
    campaign's results are refused (:func:`spinup_cli.config.sampled.check_rows`).

    Its rows, one per accepted step and one at touchdown, are at most
    ``max_steps`` + 1 (the step budget counts every step), and at most
    ``duration / min_step`` + 2 (``step`` for the fixed method), the step
    control's floor; the kernel holds them whole, a float64 each column.
    """
    from ..columns import HISTORY_UNITS
    from ..config.sampled import physical_memory
    from ..text import in_bytes

    solver = config.solver
    key = _shortest_step(solver)
    rows = min(solver.max_steps + 1, math.ceil(solver.duration / getattr(solver, key)) + 2)
    columns = len(HISTORY_UNITS)
    memory, size = physical_memory(), rows * columns * 8
    if memory is not None and size > memory:
        raise BadInput(
            f"--output: the landing's history, up to {rows} rows (the fewer of [solver] "
            f"max_steps and duration / {key}) x {columns} columns x 8 bytes = "
            f"{in_bytes(size)}, is held whole in memory, more than this machine's memory "
            f"({in_bytes(memory)}); {_smaller_history(config)}"
        )
