"""The ``spinup`` command line (README.md, "The commands").

Exit status: 0 done; 1 the sweep ran but some points failed (marked in the
output); 2 bad usage or a bad config, nothing run and nothing written;
3 a sweep stopped early (a worker died, the Dask scheduler went away, the disk
is full), completed chunks kept for --resume;
130 interrupted (Ctrl-C or SIGTERM), completed chunks kept for --resume.

Heavy modules (numba, pandas, pyarrow) are imported inside the commands that
need them, so ``spinup --help`` and ``spinup check`` start quickly.
"""

import gc
import json
import math
import numbers
import os
import signal
import sys
import threading
import time
import warnings
from contextlib import contextmanager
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


def _load(path, overrides=()):
    from .config import ConfigError, load_config

    try:
        return load_config(path, overrides)
    except ConfigError as exc:
        raise BadInput(str(exc)) from None


def _say(line):
    click.echo(f"spinup: {line}", err=True)


def _terminate_as_interrupt(signum, frame):
    raise KeyboardInterrupt


@contextmanager
def _interruptible():
    """Ctrl-C and SIGTERM both raise KeyboardInterrupt in the main thread meanwhile.

    Whatever the caller left them as: a background job of a non-interactive
    shell starts with SIGINT ignored.
    """
    previous = {
        signum: signal.signal(signum, _terminate_as_interrupt)
        for signum in (signal.SIGINT, signal.SIGTERM)
    }
    try:
        yield
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)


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


def _holds_sweep_results(path):
    """Whether ``path`` is the output of a sweep, a campaign or an analysis
    (its metadata has the config hash a resume checks): hours of work that a
    one-landing history would overwrite. A history, or a file
    that is not readable Parquet, is not."""
    if path.suffix.lower() != ".parquet" or not path.is_file():
        return False
    from .storage import read_metadata

    try:
        return "config_hash" in read_metadata(path)
    except (OSError, ValueError):  # pyarrow's ArrowInvalid is a ValueError
        return False


CONFIG = click.argument(
    "config_path", metavar="CONFIG.toml", type=click.Path(dir_okay=False, path_type=Path)
)
WHERE = click.option(
    "--where",
    "conditions",
    multiple=True,
    metavar="AXIS=VALUE",
    help="Keep only the points of a sweep where AXIS has VALUE (repeatable).",
)
SET = click.option(
    "--set",
    "overrides",
    multiple=True,
    metavar="KEY=VALUE",
    help="Override a config key by its dotted name, the value as in TOML "
    "(repeatable), e.g. --set aircraft.mass=250000.0 --set model.vertical_load=static.",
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
    from .config import check_axis_value

    config = _load(config_path, overrides)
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
        if _holds_sweep_results(output):
            raise BadInput(
                f"--output {output}: holds the results of a sweep, which a history "
                "would replace; give another file, or remove this one first"
            )
    from .landing import landing_kernel_cached, run_landing
    from .parameters import landing_model

    try:
        with _interruptible():
            if not landing_kernel_cached(landing_model(config)):
                _say(
                    "compiling the one-landing kernel for this machine, once (about a "
                    "minute); "
                    "`spinup compile` builds every kernel ahead"
                )
            result = run_landing(config, slip, speed, sink, history=output is not None)
    except KeyboardInterrupt:
        _say("interrupted; nothing was written")
        sys.exit(EXIT_INTERRUPTED)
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


@main.command(name="compile")
@click.option(
    "--processes",
    type=click.IntRange(min=1),
    default=None,
    help="Build processes at a time [default: this machine's cores].",
)
def compile_kernels(processes):
    """Build every compiled kernel this machine needs, once.

    Six kernels, for the one-mass and the two-mass gear: the batched kernel of
    a grid, the batched kernel whose parameters vary by landing (any parameter
    axes, campaign or analysis inputs), and the one-landing kernel of `spinup
    run`. They go into the kernel cache (SPINUP_CACHE_DIR), where every later
    command loads them without compiling. `make run` and `make test` run this
    at set-up. Kernels already built are not built again. Exit status 1 if a
    kernel cannot be built (the message says which and why).

    Example: spinup compile --processes 1
    """
    from .core.sources import cache_root
    from .kernels import ALL, BuildFailed, build, missing

    todo = missing(ALL)
    if not todo:
        click.echo(f"all {len(ALL)} kernels are built, in {cache_root()}")
        return
    click.echo(f"building {len(todo)} of {len(ALL)} kernels into {cache_root()}:")
    for kernel in todo:
        click.echo(f"  {kernel}")
    try:
        with _interruptible():
            report = build(todo, processes)
    except KeyboardInterrupt:
        _say("interrupted; kernels built so far are kept")
        sys.exit(EXIT_INTERRUPTED)
    except BuildFailed as exc:
        _say(f"could not build a kernel: {exc}")
        sys.exit(EXIT_FAILED_POINTS)
    for kernel, seconds, peak in report.built:
        click.echo(f"  {kernel}: {seconds:.1f} s, peak memory {peak / 2**20:.0f} MiB")
    processes = min(len(report.built), processes or os.cpu_count() or 1)
    click.echo(
        f"built {len(report.built)} kernels in {report.wall_time:.1f} s, {processes} at a time"
    )


def _toml_value(value):
    """A resolved value as TOML writes it (strings quoted, lists bracketed)."""
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, dict):
        return "{ " + ", ".join(f"{k} = {_toml_value(v)}" for k, v in value.items()) + " }"
    if isinstance(value, list):
        return "[" + ", ".join(map(_toml_value, value)) + "]"
    return str(value)


def _duration(seconds):
    for unit, size in (("years", 365.25 * 86400), ("days", 86400), ("h", 3600), ("min", 60)):
        if seconds >= 2 * size:
            return f"{seconds / size:.3g} {unit}"
    return f"{seconds:.2g} s"


def _size(nbytes):
    for unit, size in (("TB", 1e12), ("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if nbytes >= size:
            return f"{nbytes / size:.3g} {unit}"
    return f"{nbytes:.0f} B"


SAMPLE_LANDINGS = 64  # landings check times to estimate a sweep's run time
ESTIMATE_BUDGET = 2.0  # s those landings may take before check stops them


def _estimate_time(config, grid):
    """A sentence on how long the grid would run here, from landings timed now."""
    import numpy as np

    from .cancel import AbortFlag, Interrupted, call_interruptibly
    from .chunks import IN_PROCESS_POINTS, load_kernels
    from .kernels import missing, needed
    from .landing import Problem, solve_points

    n = min(SAMPLE_LANDINGS, grid.size)
    # Spread over the grid in exact integers (a float would round past its end).
    spread = [i * (grid.size - 1) // max(n - 1, 1) for i in range(n)]
    index = np.unique(np.array(spread, dtype=np.int64))
    problem = Problem.from_config(config)
    points = grid.points_at(index)
    unbuilt = missing(needed(problem), problem.model)
    if unbuilt:
        return (
            f"not estimated: {len(unbuilt)} of the kernels it needs "
            f"({'; '.join(map(str, unbuilt))}) are not built yet; `spinup compile` builds them"
        )
    load_kernels(problem)
    workers = 1 if grid.size < IN_PROCESS_POINTS else min(2, os.cpu_count() or 1)
    on = f"on {workers} worker{'s' if workers > 1 else ''}"
    # The landings run in a thread (Ctrl-C is heard meanwhile), stopped by the
    # abort flag once they have had their budget: check stays quick.
    abort = AbortFlag()
    timer = threading.Timer(ESTIMATE_BUDGET, abort.set)
    begun = time.perf_counter()
    timer.start()
    try:
        call_interruptibly(solve_points, abort, problem, points, None, abort)
    except Interrupted:
        least = grid.size * ESTIMATE_BUDGET / len(index) / workers
        return (
            f"at least {_duration(least)} {on} ({len(index)} of its landings took more "
            f"than {ESTIMATE_BUDGET:g} s; not timed further)"
        )
    finally:
        timer.cancel()
    each = (time.perf_counter() - begun) / len(index)
    return (
        f"about {_duration(grid.size * each / workers)} {on} ({each * 1e3:.3g} ms a landing, "
        f"{len(index)} of its landings timed now)"
    )


@main.command()
@CONFIG
@SET
@click.option("--points", default=5, show_default=True, help="Grid points to list.")
def check(config_path, overrides, points):
    """Validate a config; print its parameters, derived values, grid and its cost. Runs nothing.

    Example: spinup check configs/table3.toml --set aircraft.mass=250000.0
    """
    from .grid import grid_of
    from .landing import output_columns
    from .parameters import DERIVED_UNITS, derived_values, validity_warnings
    from .storage import row_bytes

    config = _load(config_path, overrides)
    click.echo(f"{config_path}: valid" + "".join(f" --set {o}" for o in overrides))
    # What a campaign or an analysis varies is not read from its table: say so.
    roles = {}
    if config.sampled is not None:
        kind = "[campaign]" if config.campaign is not None else "[sensitivity]"
        roles = {name: f"an input of {kind}" for name in config.sampled.inputs}
        if config.sampled.compare:
            roles[config.sampled.compare[0]] = f"the compare key of {kind}"
    for table, values in config.resolved().items():
        if table in ("sweep", "grid_order"):
            continue
        click.echo(f"[{table}]")
        for key, value in values.items():
            if f"{table}.{key}" in config.parameter_axes:
                click.echo(f"  # {key}: a parameter axis of [sweep]")
            elif f"{table}.{key}" in roles:
                click.echo(f"  # {key}: {roles[f'{table}.{key}']}")
            elif value is None:
                click.echo(f"  # {key}: not set")
            else:
                click.echo(f"  {key} = {_toml_value(value)}")
    point, where = _derived_point(config)
    click.echo(f"[derived] {where}: {_point_text(point)}")
    for key, value in derived_values(_at_point(config, point)).items():
        click.echo(f"  {key} = {value:.6g} {DERIVED_UNITS[key]}")
    grid = grid_of(config)
    if config.sensitivity is not None:
        # SALib makes its rows when it runs; check imports none of it and
        # times a stand-in of as many rows over the same ranges.
        _echo_sensitivity(grid)
        timed = grid.stand_in()
    else:
        _echo_campaign(grid) if config.campaign is not None else _echo_grid(grid)
        _echo_points(grid, points)
        timed = grid
    try:
        with _interruptible():
            estimate = _estimate_time(config, timed)
    except KeyboardInterrupt:
        _say("interrupted")
        sys.exit(EXIT_INTERRUPTED)
    click.echo(f"[cost] run time: {estimate}")
    size = grid.size * row_bytes(output_columns(config))
    click.echo(f"[cost] output: at most {_size(size)} ({grid.size} rows, before compression)")
    # A grid's worst corner is its axes'; a campaign's or an analysis's, its inputs'.
    bottoming = validity_warnings(config) if config.sampled is None else _corner_warnings(config)
    for warning in (*bottoming, *_campaign_warnings(config)):
        _say(f"warning: {warning}")
    if config.sensitivity is not None:
        from importlib.util import find_spec

        from .sensitivity import INSTALL, sample_warnings

        for warning in sample_warnings(config.sensitivity):
            _say(f"warning: {warning}")
        if find_spec("SALib") is None:
            _say(f"warning: SALib is not installed; spinup sensitivity needs it: {INSTALL}")


# An end of a continuous input that no min or max bounds is reached by no
# landing (a normal's infinities, a lognormal's or a Weibull's 0 and infinity):
# the worst corner takes it at this quantile, or at 1 less it, and says so.
FAR_QUANTILE = 0.001


def _reach(value):
    """The values an input's worst corner chooses from, and which of them are
    far quantiles: ``(values, far)``, far a dict value -> its quantile.

    value: a [campaign.inputs] value (a number, or a Distribution), a compare
    key's levels (a tuple) or a [sensitivity] range (a pair, also a tuple).
    A continuous distribution reaches from its lowest to its highest value
    after truncation, its min and max; an end that neither bounds is its
    :data:`FAR_QUANTILE` (or 1 less it) quantile of the truncated
    distribution. A choice reaches the values it draws with a weight above 0,
    an empirical input its file's smallest and largest value.
    """
    from .campaign import Distribution

    if isinstance(value, tuple):
        return value, {}
    if not isinstance(value, Distribution):
        return (value,), {}
    if value.kind == "choice":
        weights = value.weights or (1.0,) * len(value.values)
        return tuple(v for v, w in zip(value.values, weights, strict=True) if w > 0), {}
    if value.kind == "empirical":
        values = sorted(value.values)
        return (values[0], values[-1]), {}
    if value.kind in ("uniform", "triangular"):
        return (value.get("min"), value.get("max")), {}
    ends, far = [], {}
    for side, q in (("min", FAR_QUANTILE), ("max", 1.0 - FAR_QUANTILE)):
        end = value.get(side)
        if end is None:
            end = value.quantile(q)
            far[end] = q
        elif side == "min" and value.kind != "normal":
            end = max(end, 0.0)  # a lognormal or Weibull starts at 0, whatever min says
        ends.append(end)
    return tuple(ends), far


def _median(value):
    """An input's value at its median landing.

    A continuous input's median after truncation; a choice of numbers the
    value at half its weight, in increasing order, of names its most likely
    one; an empirical input its file's median (the lower one of an even
    count, a value of the file).
    """
    from .campaign import Distribution

    if not isinstance(value, Distribution):
        return value
    if value.kind == "choice":
        weights = value.weights or (1.0,) * len(value.values)
        pairs = list(zip(value.values, weights, strict=True))
        if not all(isinstance(v, numbers.Number) for v in value.values):
            return max(pairs, key=lambda pair: pair[1])[0]
        total, running = math.fsum(weights), 0.0
        for number, weight in sorted(pairs):
            running += weight
            if running >= total / 2:
                return number
    if value.kind == "empirical":
        values = sorted(value.values)
        return values[(len(values) - 1) // 2]
    return value.quantile(0.5)


def _derived_point(config):
    """Where [derived] is evaluated, and that point in words: ``(point, where)``.

    point: the landing axes, and a grid's parameter axes or a campaign's or an
    analysis's inputs and compare key, name -> value. A grid's is its
    [landing] point, its parameter axes at their tables' values; a
    campaign's its median landing, an analysis's the middle of its ranges;
    either at its compare key's first level, the level the others are
    compared with.
    """
    from .grid import AXIS_NAMES

    point = {name: getattr(config.landing, name) for name in AXIS_NAMES}
    spec = config.sampled
    if spec is None:
        from .parameters import parameter_values

        values = parameter_values(config)
        point.update((name, values[name]) for name in config.parameter_axes)
        return point, "at the [landing] point" + (
            " (each parameter axis at its table's value)" if config.parameter_axes else ""
        )
    if config.campaign is not None:
        point.update((name, _median(value)) for name, value in spec.inputs.items())
        where = "at the campaign's median landing (each input at its median"
    else:
        point.update((name, (low + high) / 2) for name, (low, high) in spec.inputs.items())
        where = "at the centre of the analysis (each input at the middle of its range"
    if spec.compare:
        key, levels = spec.compare
        point[key] = levels[0]
        where += f", {key} at its first compare level"
    return point, where + ")"


def _named(name, value):
    """``name = value unit``, as check writes a point's coordinate."""
    from .landing import column_unit

    unit = column_unit(name)
    return f"{name} = {_axis_value(value)}{'' if unit in ('-', '') else ' ' + unit}"


def _point_text(point):
    return ", ".join(_named(name, value) for name, value in point.items())


def _at_point(config, point):
    """The config with each name of ``point`` (a landing axis or a dotted
    parameter) set to its value, unvalidated: the values are a campaign's or an
    analysis's, each validated where it was read."""
    tables = {}
    for name, value in point.items():
        table, _, key = name.rpartition(".")
        tables.setdefault(table or "landing", {})[key] = value
    changed = {
        table: getattr(config, table).model_copy(update=keys) for table, keys in tables.items()
    }
    return config.model_copy(update=changed)


class _Corners:
    """A campaign's or an analysis's config as a grid of its inputs' ends.

    What :func:`spinup_cli.parameters.validity_warnings` reads of a config
    (its tables, ``parameter_axes`` and ``axis``), with each input and the
    compare key an axis of the values it reaches (:func:`_reach`): the grid's
    worst corner is then the campaign's.
    """

    def __init__(self, config, reach):
        self._config, self._reach = config, reach

    def __getattr__(self, name):
        return getattr(self._config, name)

    @property
    def parameter_axes(self):
        from .config import AXES

        return {name: values for name, values in self._reach.items() if name not in AXES}

    def axis(self, name):
        return self._reach.get(name) or self._config.axis(name)


def _corner_warnings(config):
    """Sentences on a campaign or analysis whose worst corner bottoms the tire:
    the grid's :func:`~spinup_cli.parameters.validity_warnings` over the
    values its inputs and compare key reach, saying which ends of the corner
    are far quantiles rather than bounds."""
    from .parameters import _WORST_END, validity_warnings

    spec = config.sampled
    kind = "campaign" if config.campaign is not None else "analysis"
    given = {**spec.inputs, **dict([spec.compare] if spec.compare else [])}
    reach, quantiles = {}, []
    for name, value in given.items():
        reach[name], far = _reach(value)
        # The end validity_warnings takes: the largest sink rate, each
        # parameter's worst end; other inputs do not load the tire.
        worst = max if name == "sink_rate" else _WORST_END.get(name)
        if worst is not None and worst(reach[name]) in far:
            end = worst(reach[name])
            side = "max" if worst is max else "min"
            quantiles.append(
                f"{_named(name, end)} is its {far[end]:.1%} quantile: no {side} bounds it"
            )
    note = f" ({'; '.join(quantiles)})" if quantiles else ""
    return [
        f"at the {kind}'s worst corner{note}, {warning}"
        for warning in validity_warnings(_Corners(config, reach))
    ]


def _campaign_warnings(config):
    """Sentences on a campaign whose landings are all one landing: no input
    that takes more than one value."""
    spec = config.campaign
    if spec is None or any(len(set(_reach(v)[0])) > 1 for v in spec.inputs.values()):
        return []
    what = (
        "has no [campaign.inputs]"
        if not spec.inputs
        else "samples none of its inputs (each takes one value)"
    )
    fix = "give an input of [campaign.inputs] a distribution to sample landings"
    if spec.compare:
        key, levels = spec.compare
        return [
            f"[campaign] {what}: at each of the {len(levels)} levels of {key}, its "
            f"{spec.landings} landings are one landing run {spec.landings} times; {fix}"
        ]
    return [
        f"[campaign] {what}: its {spec.landings} landings are one landing run "
        f"{spec.landings} times; {fix}"
    ]


def _echo_points(grid, points):
    from .grid import AXIS_NAMES

    listed = grid.points(0, points)
    names = [*grid.names, *(n for n in AXIS_NAMES if n not in grid.names)]
    for i in range(len(listed["slip_ratio"])):
        values = " ".join(f"{name}={_axis_value(listed[name][i])}" for name in names)
        click.echo(f"  {i}: {values}")
    if grid.size > points:
        click.echo(f"  ... {grid.size - points} more")


def _echo_sensitivity(design):
    from .landing import column_unit

    spec = design.spec
    levels = len(design.levels)
    if spec.method == "sobol":
        what = f"Sobol' indices: {spec.samples} Saltelli groups"
    else:
        what = f"Morris elementary effects on {spec.levels} levels: {spec.samples} trajectories"
    click.echo(
        f"[sensitivity] {what} of {spec.group} landings, {spec.landings} landings x {levels} "
        f"compare level{'s' if levels > 1 else ''} = {design.size} rows, seed {spec.seed}"
    )
    for name, (low, high) in spec.inputs.items():
        click.echo(f"  {name} [{column_unit(name)}]: {low:g} to {high:g}")
    outputs = ", ".join(spec.outputs)
    _echo_compare(spec.compare)
    if spec.compare:
        key, values = spec.compare
        outputs += (
            f" at each level, and wear at each level relative to {key} = {_axis_value(values[0])}"
        )
    click.echo(f"  outputs: {outputs}")
    click.echo("  rows: SALib's sample of these ranges, made when spinup sensitivity runs")


def _echo_campaign(campaign):
    from .campaign import describe
    from .landing import column_unit

    spec = campaign.spec
    levels = len(campaign.levels)
    click.echo(
        f"[campaign] {campaign.size} rows ({spec.landings} landings x {levels} compare "
        f"level{'s' if levels > 1 else ''}), sampler {spec.sampler}, seed {spec.seed}"
    )
    for name, value in spec.inputs.items():
        click.echo(f"  {name} [{column_unit(name)}]: {describe(value)}")
    _echo_compare(spec.compare)


def _echo_compare(compare):
    """A campaign's or an analysis's compare key and its levels, if it has one."""
    from .landing import column_unit

    if compare:
        key, values = compare
        listed = ", ".join(_axis_value(v) for v in values)
        click.echo(f"  compare {key} [{column_unit(key)}]: {listed}")


def _echo_grid(grid):
    import numpy as np

    from .config import SWITCH_AXES, axis_at
    from .landing import column_unit

    shape = " x ".join(f"{n} {name}" for n, name in zip(grid.shape, grid.names, strict=True))
    click.echo(f"[grid] {grid.size} points ({shape})")
    for (name, values), count in zip(grid.axes.items(), grid.shape, strict=True):
        if name in SWITCH_AXES:  # names, not a span
            span = ", ".join(str(v) for v in values)
        else:
            ends = [_axis_value(v) for v in axis_at(values, np.array([0, count - 1]))]
            span = ends[0] if count == 1 else f"{ends[0]} to {ends[1]}"
        unit = column_unit(name)
        click.echo(f"  {name} [{unit}]: {count} value{'s' if count > 1 else ''}, {span}")


def _axis_value(value):
    return f"{value:g}" if isinstance(value, numbers.Number) else str(value)


def _backend(workers, scheduler, scheduler_file):
    """Local processes, or a Dask cluster; explicit options beat the environment."""
    from click.core import ParameterSource

    from .chunks import LocalProcesses

    ctx = click.get_current_context()
    from_env = ctx.get_parameter_source("scheduler") is ParameterSource.ENVIRONMENT
    workers_given = _given("workers")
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


def _sweep_options(command):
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


@main.command()
@_sweep_options
def sweep(config_path, output, workers, scheduler, scheduler_file, resume, force, quiet, overrides):
    """Run every point of the config's grid (or its [campaign]'s landings) into one Parquet file.

    Locally over --workers processes, or on a Dask cluster with --scheduler
    or --scheduler-file; the file is the same to the bit either way. The
    config with any --set is what the file's metadata and --resume see.

    Example: spinup sweep configs/table3.toml --output t3.parquet --workers 2
    """
    backend = _backend(workers, scheduler, scheduler_file)
    config = _load(config_path, overrides)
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
    for warning in _campaign_warnings(config):
        _say(f"warning: {warning}")
    report = _run_sweep(config, config_path, output, backend, resume, force, quiet)
    _report(report, quiet)
    if report.failures:
        sys.exit(EXIT_FAILED_POINTS)


def _run_sweep(config, config_path, output, backend, resume, force, quiet, annotate=None):
    """Run a config's rows into its output file; exit 2, 3 or 130 as the sweep ends.

    Returns the :class:`~spinup_cli.orchestration.SweepReport`.
    """
    if resume and force:
        raise BadInput("--resume and --force exclude each other; choose one")
    output = Path(output if output is not None else config.output.path)
    from .grid import grid_of
    from .progress import meter
    from .storage import output_problem

    option = "--output" if _given("output") else f"{config_path}: output.path"
    problem = output_problem(output)
    if problem:
        raise BadInput(f"{option} {output}: {problem}")
    from .orchestration import SweepError, SweepIncomplete, SweepInterrupted, sweep_to_file

    progress = meter(grid_of(config).size, quiet=quiet)
    try:
        with _interruptible():
            return sweep_to_file(
                config,
                output,
                resume=resume,
                force=force,
                progress=progress,
                backend=backend,
                log=_say,
                annotate=annotate,
                quiet=quiet,
            )
    except SweepError as exc:
        raise BadInput(str(exc)) from None
    except SweepIncomplete as exc:
        _say(str(exc))
        sys.exit(EXIT_INCOMPLETE)
    except SweepInterrupted as exc:
        _say(f"interrupted; {exc.kept}")
        sys.exit(EXIT_INTERRUPTED)
    except KeyboardInterrupt:
        _say(f"interrupted; rerun with --resume to finish {output}")
        sys.exit(EXIT_INTERRUPTED)


@main.command()
@_sweep_options
@click.option("--json", "as_json", is_flag=True, help="Print the indices as one JSON object.")
def sensitivity(
    config_path,
    output,
    workers,
    scheduler,
    scheduler_file,
    resume,
    force,
    quiet,
    overrides,
    as_json,
):
    """Global sensitivity indices of the config's [sensitivity] (SALib).

    Runs SALib's sample of the inputs' ranges as a sweep (the options of
    spinup sweep), writes the landings to the output with the indices in its
    metadata, and prints them per output: Sobol' S1 and ST with their 95 %
    intervals, or Morris's mu*, sigma and mu. Needs SALib: pip install
    'spinup-cli[sensitivity]'.

    Example: spinup sensitivity configs/sensitivity.toml --set sensitivity.samples=256
    """
    backend = _backend(workers, scheduler, scheduler_file)
    config = _load(config_path, overrides)
    if config.sensitivity is None:
        raise BadInput(
            f"{config_path}: [sensitivity] is missing; add it with its method, samples and "
            'inputs (docs/configuration.md, "Sensitivity analysis")'
        )
    from .sensitivity import MissingSALib, as_markdown, indices_metadata, require_salib
    from .sensitivity import sample_warnings as design_warnings

    try:
        require_salib()
    except MissingSALib as exc:
        raise BadInput(str(exc)) from None
    for warning in design_warnings(config.sensitivity):
        _say(f"warning: {warning}")
    annotate = indices_metadata(config.sensitivity)
    report = _run_sweep(config, config_path, output, backend, resume, force, quiet, annotate)
    _report(report, quiet)
    from .storage import read_metadata

    indices = json.loads(read_metadata(report.output)["sensitivity"])
    for entry in indices["results"]:
        for warning in entry["warnings"]:
            _say(f"warning: {warning}")
    if as_json:
        click.echo(json.dumps(indices, indent=2, allow_nan=False))
    else:
        click.echo(as_markdown(indices), nl=False)
    if report.failures:
        sys.exit(EXIT_FAILED_POINTS)


def _given(name):
    """Whether option ``name`` was given on the command line (not a default)."""
    from click.core import ParameterSource

    return click.get_current_context().get_parameter_source(name) is ParameterSource.COMMANDLINE


def _report(report, quiet):
    """The sweep's last line; failures are said even with --quiet."""
    bottomed = f", {report.bottomed} with the tire bottomed on its rim" if report.bottomed else ""
    if report.already_complete:
        line = (
            f"{report.output} is already complete: {report.points} points, "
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
            f"{report.points} points, {report.failures} failed{bottomed}, "
            f"{report.wall_time:.1f} s{compiled}, {speed} -> {report.output}"
        )
    if not quiet:
        _say(line)
    elif report.failures:
        _say(
            f"{report.failures} of {report.points} points failed (their status column says "
            f"why) -> {report.output}"
        )


MAX_SLICES = 20  # slices show prints before it asks for --where


def _read_sweep(path):
    """A sweep or campaign file: ``(frame, units, axes, compare key)`` as
    :func:`spinup_cli.storage.layout` gives them; BadInput if it is none."""
    from .grid import AXIS_NAMES
    from .storage import layout, read_frame

    try:
        frame = read_frame(path)
    except Exception as exc:  # noqa: BLE001 - any unreadable file is refused the same way
        raise BadInput(f"{path}: not a readable Parquet file ({exc})") from None
    metadata = frame.attrs["spinup"]
    if "config_hash" not in metadata or not set(AXIS_NAMES) <= set(frame.columns):
        raise BadInput(
            f"{path}: not a sweep file (no grid axes or spinup metadata; a `spinup run` "
            "history is shown by any Parquet or CSV reader)"
        )
    return (frame, *layout(metadata, frame.columns))


def _where(frame, axes, conditions):
    """Rows where each ``AXIS=VALUE`` of ``conditions`` holds; BadInput otherwise."""
    import numpy as np

    fixed = {}
    for condition in conditions:
        axis, sep, text = condition.partition("=")
        axis = axis.strip()
        if not sep or axis not in axes:
            raise BadInput(
                f"--where {condition}: give AXIS=VALUE with AXIS one of {', '.join(axes)}"
            )
        if axis in fixed:
            raise BadInput(f"--where {condition}: {axis} is fixed twice; give it once")
        present = np.unique(frame[axis].to_numpy())
        if present.dtype.kind not in "fiu":  # a switch: its values are names
            if text.strip() not in present:
                listed = ", ".join(str(v) for v in present)
                raise BadInput(f"--where {condition}: {axis} has no such value; it has {listed}")
            nearest = text.strip()
        else:
            try:
                value = float(text)
            except ValueError:
                raise BadInput(f"--where {condition}: {text!r} is not a number") from None
            with np.errstate(invalid="ignore"):
                gaps = np.where(present == value, 0.0, np.abs(present - value))
            nearest = present[np.argmin(gaps)]
            if not (nearest == value or np.isclose(nearest, value, rtol=1e-9, atol=1e-12)):
                listed = ", ".join(f"{v:g}" for v in present[:20])
                raise BadInput(f"--where {condition}: {axis} has no such value; it has {listed}")
        fixed[axis] = nearest
        frame = frame[frame[axis] == nearest]
    return frame, fixed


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
@WHERE
@click.option("--format", "fmt", default=".0f", show_default=True, help="Number format.")
def show(parquet_path, values, rows, columns_axis, conditions, fmt):
    """Print a sweep file as tables: one value, one axis down, one across.

    Every other axis is either fixed by the file, fixed by --where, or shown
    as one table per value (titled with it), up to 20 tables.

    Example: spinup show results/table3.parquet --values spinup_time --format .4f
    """
    from .storage import label

    frame, units, axes, _ = _read_sweep(parquet_path)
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
    frame, fixed = _where(frame, axes, conditions)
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


@main.command()
@click.argument(
    "parquet_path",
    metavar="FILE.parquet",
    type=click.Path(exists=True, dir_okay=False, path_type=Path),
)
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object instead.")
def summarize(parquet_path, as_json):
    """Statistics of a campaign or sweep file, as Markdown tables.

    A campaign: per compare level, the landings, failures, and each result
    column's mean with its 95 % confidence interval, sd and 5/50/95/99th
    percentiles, and the mean wear relative to the first level's, with a 95 %
    interval from the paired landings. A grid sweep: each result column's
    range and where its extremes lie.

    Example: spinup summarize results/campaign.parquet > results/CAMPAIGN.md
    """
    from .summary import as_markdown, strict_json
    from .summary import summarize as statistics

    frame, *_ = _read_sweep(parquet_path)  # a sweep file, or exit 2 saying what it is not
    summary = statistics(frame)
    if as_json:
        click.echo(json.dumps(strict_json(summary), indent=2, allow_nan=False))
    else:
        click.echo(as_markdown(summary, f"Summary of {parquet_path.name}"), nl=False)


def _read_history(path):
    """A `spinup run --output` history (Parquet or CSV) as a DataFrame, or None."""
    import pandas as pd

    from .landing import HISTORY_UNITS

    try:
        if path.suffix.lower() == ".csv":
            frame = pd.read_csv(path)
        else:
            frame = pd.read_parquet(path)
    except Exception:  # noqa: BLE001 - not a history; the caller says what it is not
        return None
    return frame if set(HISTORY_UNITS) <= set(frame.columns) else None


@main.command()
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

    output = _writable_target(output, "--output", (".png", ".svg", ".pdf"))
    try:
        from . import plots
    except ImportError:
        raise BadInput("spinup plot needs matplotlib: pip install 'spinup-cli[figures]'") from None
    history = _read_history(data_path)
    if history is not None:
        from .landing import HISTORY_UNITS

        if conditions or _given("value"):
            raise BadInput("--value and --where are for sweep files; a history is plotted whole")
        plots.save(plots.history_figure(history, HISTORY_UNITS), output)
        return
    frame, units, axes, compare = _read_sweep(data_path)
    indices = frame.attrs["spinup"].get("sensitivity")
    if indices is not None:  # an analysis: its indices, an output a panel
        if conditions:
            raise BadInput("--where is for grid sweeps; an analysis is plotted whole")
        indices = json.loads(indices)
        if _given("value"):
            chosen = [e for e in indices["results"] if e["output"] == value]
            if not chosen:
                outputs = ", ".join(dict.fromkeys(e["output"] for e in indices["results"]))
                raise BadInput(f"--value {value}: not an output of this analysis; it has {outputs}")
            indices["results"] = chosen
        plots.save(plots.sensitivity_figure(indices, units), output)
        return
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
        plots.save(plots.campaign_figure(frame, value, compare, units), output)
        return
    plottable = plots.value_columns(frame, axes)
    if value not in plottable:
        why = "not a number column" if value in frame.columns else "not a result column"
        why = "an axis, not a result column" if value in axes else why
        raise BadInput(f"--value {value}: {why}; plottable: {', '.join(plottable)}")
    frame, fixed = _where(frame, axes, conditions)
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
    plots.save(plots.sweep_figure(frame, value, varying, fixed, units), output)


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
    ours needs it. An interrupted or incomplete sweep (130, 3) leaves with
    ``os._exit`` once it has said what it kept: no thread is joined then.
    """
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    os.environ.setdefault("JE_ARROW_MALLOC_CONF", "background_thread:false")
    warnings.formatwarning = _format_warning
    try:
        main()
    except SystemExit as stop:
        if stop.code in (EXIT_INTERRUPTED, EXIT_INCOMPLETE):
            # The sweep has kept what it finished and said so. The executors'
            # threads are joined at the interpreter's exit, and one that an
            # interrupt caught inside a lock of concurrent.futures would be
            # waited on for ever: leave without joining them.
            sys.stdout.flush()
            sys.stderr.flush()
            os._exit(stop.code)
        raise
    finally:
        gc.freeze()
