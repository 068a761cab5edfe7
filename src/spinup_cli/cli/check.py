"""``spinup check``: validate a config and print what it would run, and its cost."""

import json
import sys

import click

from ..preflight import (
    campaign_warnings,
    config_at_point,
    corner_landing_warnings,
    corner_warnings,
    derived_point,
    estimate_time,
    format_axis_value,
    point_text,
    tolerance_warnings,
)
from .common import CONFIG, SET, interruptible, load_config_or_exit, say
from .status_codes import EXIT_INTERRUPTED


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


@click.command()
@CONFIG
@SET
@click.option(
    "--points",
    type=click.IntRange(min=0),
    default=5,
    show_default=True,
    help="Grid points to list (0: none).",
)
def check(config_path, overrides, points):
    """Validate a config; print its parameters, derived values, grid and its cost. Runs nothing.

    Example: spinup check configs/table3.toml --set aircraft.mass=250000.0
    """
    from ..columns import output_columns
    from ..design import SensitivityDesign, design_of
    from ..output.schema import row_bytes
    from ..solve.model import DERIVED_UNITS, derived_values
    from ..solve.validity import validity_warnings
    from ..text import counted, in_bytes

    config = load_config_or_exit(config_path, overrides)
    click.echo(f"{config_path}: valid" + "".join(f" --set {o}" for o in overrides))
    _echo_resolved(config)
    point, where = derived_point(config)
    click.echo(f"[derived] {where}: {point_text(point)}")
    for key, value in derived_values(config_at_point(config, point)).items():
        click.echo(f"  {key} = {value:.6g} {DERIVED_UNITS[key]}")
    grid = design_of(config)
    if config.sensitivity is not None:
        # SALib makes its rows when it runs; check imports none of it and
        # times a stand-in of as many rows over the same ranges.
        _echo_sensitivity(grid)
        assert isinstance(grid, SensitivityDesign)  # design_of's for an analysis
        timed = grid.stand_in()
    else:
        _echo_campaign(grid) if config.campaign is not None else _echo_grid(grid)
        _echo_points(grid, points)
        timed = grid
    try:
        with interruptible():
            estimate = estimate_time(config, timed)
            corners = corner_landing_warnings(config)
    except KeyboardInterrupt:
        say("interrupted")
        sys.exit(EXIT_INTERRUPTED)
    click.echo(f"[cost] run time: {estimate}")
    size = grid.size * row_bytes(output_columns(config))
    click.echo(
        f"[cost] output: at most {in_bytes(size)} ({counted(grid.size, 'row')}, before compression)"
    )
    # A grid's worst corner is its axes'; a campaign's or an analysis's, its inputs'.
    bottoming = validity_warnings(config) if config.sampled is None else corner_warnings(config)
    tolerances = tolerance_warnings(config, point)
    for warning in (*bottoming, *corners, *tolerances, *campaign_warnings(config)):
        say(f"warning: {warning}")
    if config.sensitivity is not None:
        from importlib.util import find_spec

        from ..design.sensitivity import INSTALL, sample_warnings

        for warning in sample_warnings(config.sensitivity):
            say(f"warning: {warning}")
        if find_spec("SALib") is None:
            say(f"warning: SALib is not installed; spinup sensitivity needs it: {INSTALL}")


def _echo_resolved(config):
    """Every resolved parameter as TOML, a table at a time, saying which a
    grid's axes, a campaign's or an analysis's inputs, or a preset choose."""
    # What a campaign or an analysis varies is not read from its table: say so.
    roles = {}
    if config.sampled is not None:
        kind = "[campaign]" if config.campaign is not None else "[sensitivity]"
        roles = {name: f"an input of {kind}" for name in config.sampled.inputs}
        if config.sampled.compare:
            roles[config.sampled.compare[0]] = f"the compare key of {kind}"
    # What a preset chooses beyond the aircraft: the gear it lands on.
    preset_given = {}
    if config.presets_used() and "model.vertical_load" not in config.preset_overridden:
        preset_given["model.vertical_load"] = (
            "the presets' gear: the two-mass gear their struts are designed on (docs/aircraft.md)"
        )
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
            elif f"{table}.{key}" in preset_given:
                click.echo(f"  {key} = {_toml_value(value)}  # {preset_given[f'{table}.{key}']}")
            else:
                click.echo(f"  {key} = {_toml_value(value)}")


def _echo_points(grid, points):
    from ..axes import AXIS_NAMES

    listed = grid.points(0, points)
    names = [*grid.names, *(n for n in AXIS_NAMES if n not in grid.names)]
    for i in range(len(listed["slip_ratio"])):
        values = " ".join(f"{name}={format_axis_value(listed[name][i])}" for name in names)
        click.echo(f"  {i}: {values}")
    if grid.size > points:
        click.echo(f"  ... {grid.size - points} more")


def _echo_sensitivity(design):
    from ..columns import column_unit
    from ..config.sensitivity_methods import METHODS
    from ..text import counted

    spec = design.spec
    levels = len(design.levels)
    what = METHODS[spec.method].described(spec)
    click.echo(
        f"[sensitivity] {what} of {spec.group} landings, {counted(spec.landings, 'landing')} x "
        f"{counted(levels, 'compare level')} = {counted(design.size, 'row')}, seed {spec.seed}"
    )
    for name, (low, high) in spec.inputs.items():
        click.echo(f"  {name} [{column_unit(name)}]: {low:g} to {high:g}")
    outputs = ", ".join(spec.outputs)
    _echo_compare(spec.compare)
    if spec.compare:
        key, values = spec.compare
        first = format_axis_value(values[0])
        outputs += f" at each level, and wear at each level relative to {key} = {first}"
    click.echo(f"  outputs: {outputs}")
    click.echo("  rows: SALib's sample of these ranges, made when spinup sensitivity runs")


def _echo_campaign(campaign):
    from ..columns import column_unit
    from ..config.distributions import describe
    from ..text import counted

    spec = campaign.spec
    levels = len(campaign.levels)
    click.echo(
        f"[campaign] {counted(campaign.size, 'row')} ({counted(spec.landings, 'landing')} x "
        f"{counted(levels, 'compare level')}), sampler {spec.sampler}, seed {spec.seed}"
    )
    for name, value in spec.inputs.items():
        click.echo(f"  {name} [{column_unit(name)}]: {describe(value)}")
    _echo_compare(spec.compare)


def _echo_compare(compare):
    """A campaign's or an analysis's compare key and its levels, if it has one."""
    from ..columns import column_unit

    if compare:
        key, values = compare
        listed = ", ".join(format_axis_value(v) for v in values)
        click.echo(f"  compare {key} [{column_unit(key)}]: {listed}")


def _echo_grid(grid):
    import numpy as np

    from ..axes import STRING_AXES, axis_at
    from ..columns import column_unit
    from ..text import counted

    shape = " x ".join(f"{n} {name}" for n, name in zip(grid.shape, grid.names, strict=True))
    click.echo(f"[grid] {counted(grid.size, 'point')} ({shape})")
    for (name, values), count in zip(grid.axes.items(), grid.shape, strict=True):
        if name in STRING_AXES:  # names, not a span
            span = ", ".join(str(v) for v in values)
        else:
            ends = [format_axis_value(v) for v in axis_at(values, np.array([0, count - 1]))]
            span = ends[0] if count == 1 else f"{ends[0]} to {ends[1]}"
        unit = column_unit(name)
        click.echo(f"  {name} [{unit}]: {counted(count, 'value')}, {span}")
