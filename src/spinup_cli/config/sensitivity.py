"""[sensitivity]: a Sobol' or Morris analysis, validated into a :class:`SensitivitySpec`."""

from __future__ import annotations

from pydantic import ValidationError

from ..axes import AXES, INTEGER_AXES, PARAMETERS, STRING_AXES
from ..text import did_you_mean, in_bytes
from . import sampled
from .checks import dotted_entries, key_check, not_sweepable
from .cross import CROSS_CHECKED
from .distributions import RangeSpec
from .sampled import (
    check_rows,
    check_sampled,
    parse_compare,
    refuse_unknown,
    table_width,
    whole_number,
)
from .sensitivity_methods import METHODS
from .specs import SensitivitySpec


def parse_sensitivity(raw, config, data, ctx):
    """Validate [sensitivity] into a :class:`SensitivitySpec`; raise ConfigError.

    config: the config's tables validated; data: them as TOML gave them
    (a preset merged in); ctx: the :class:`~.errors.ConfigText` its
    messages name."""
    if not isinstance(raw, dict):
        raise ctx.error("sensitivity", "must be a table")
    valid = ("method", "samples", "seed", "levels", "outputs", "inputs", "compare")
    refuse_unknown(raw, "sensitivity", valid, ctx)
    method, samples, seed, levels = _design(raw, ctx)
    inputs = _inputs(raw.get("inputs"), data, ctx)
    compare = parse_compare(raw.get("compare"), "sensitivity", inputs, data, ctx)
    outputs = _outputs(raw.get("outputs", ["wear"]), config, (*inputs, *compare[:1]), ctx)
    ends = {
        name: [(low, f"{name} = {low:g} (the min of its range)"),
               (high, f"{name} = {high:g} (the max of its range)")]
        for name, (low, high) in inputs.items()
        if name in CROSS_CHECKED
    }  # fmt: skip
    check_sampled(data, ends, compare, "sensitivity", ctx)
    spec = SensitivitySpec(method, samples, seed, levels, tuple(outputs), inputs, compare)
    _check_size(spec, config, ctx)
    return spec


def _design(raw, ctx):
    """``(method, samples, seed, levels)`` of [sensitivity], each validated."""
    method = raw.get("method", "sobol")
    if method not in METHODS:
        raise ctx.error(
            "sensitivity.method",
            f"must be one of {', '.join(METHODS)} (Sobol' indices or Morris's elementary "
            f"effects), got {method!r}",
            key="method",
        )
    samples = whole_number(raw, "sensitivity", "samples", 2, 1024, ctx)
    seed = whole_number(raw, "sensitivity", "seed", 0, 0, ctx)
    if "levels" in raw and not METHODS[method].takes_levels:
        raise ctx.error("sensitivity.levels", "is Morris's grid levels; give it with method = "
                        '"morris"', key="levels")  # fmt: skip
    levels = whole_number(raw, "sensitivity", "levels", 2, 4, ctx)
    return method, samples, seed, levels


def _inputs(raw_inputs, data, ctx):
    """[sensitivity.inputs] validated: name -> (min, max)."""
    if not isinstance(raw_inputs, dict) or not raw_inputs:
        raise ctx.error(
            "sensitivity.inputs",
            'give the inputs to vary, each with its range: "friction.sigma0" = '
            "{ min = 0.5, max = 2.0 }",
            key=None if raw_inputs is None else "inputs",
        )
    inputs = {}
    section = "sensitivity.inputs"
    for name, spec in dotted_entries(raw_inputs, lambda value: set(value) <= {"min", "max"}):
        where = f'{section}."{name}"'
        if name not in AXES and name not in PARAMETERS:
            raise ctx.error(where, not_sweepable(name), section, name)
        if name in STRING_AXES or name in INTEGER_AXES or name == "model.friction_limit":
            raise ctx.error(
                where,
                "has no continuous range to sample; compare its values in "
                "[sensitivity.compare], or run one analysis per value with --set",
                section,
                name,
            )
        check = key_check(name, data, ctx)
        try:
            low, high = _input_range(spec)
            inputs[name] = (check(low), check(high))
        except ValueError as exc:
            raise ctx.error(where, str(exc), section, name) from None
    return inputs


def _outputs(outputs, config, varied, ctx):
    """[sensitivity] outputs validated: result columns of this config, each once."""
    if not isinstance(outputs, list) or not outputs:
        raise ctx.error("sensitivity.outputs", "give a list of result columns, e.g. "
                        '["wear", "spinup_time"]', key="outputs")  # fmt: skip
    results = _result_columns(config, varied)
    for output in outputs:
        if output not in results:
            raise ctx.error(
                "sensitivity.outputs",
                f"{output!r} is not a result column of this config; give some of "
                f"{', '.join(results)}",
                key="outputs",
            )
    if len(set(outputs)) < len(outputs):
        raise ctx.error("sensitivity.outputs", "names a column twice; each once", key="outputs")
    return outputs


def _check_size(spec, config, ctx):
    """Refuse an analysis whose rows, or Morris's grid of levels, this
    machine cannot hold (:func:`~.sampled.check_rows`)."""
    compared = len(spec.compare[1]) if spec.compare else 1
    group = METHODS[spec.method].design_groups
    check_rows(
        f"{spec.samples} {group} of {spec.group} landings = {spec.landings} landings",
        spec.landings * compared, compared, table_width(config, spec.inputs, spec.compare),
        "sensitivity.samples", "the analysis", ctx,
    )  # fmt: skip
    memory, grid = sampled.physical_memory(), spec.levels // 2 * 8
    if METHODS[spec.method].takes_levels and memory is not None and grid > memory:
        raise ctx.error(
            "sensitivity.levels",
            f"{spec.levels} levels: SALib draws each trajectory's start from a grid of "
            f"levels / 2 numbers, {in_bytes(grid)}, more than this machine's memory "
            f"({in_bytes(memory)}); lower levels",
            key="levels",
        )


def _result_columns(config, varied):
    """The number columns of results an analysis can take as outputs."""
    from ..columns import column_kind, result_columns

    return [
        name
        for name in result_columns(config, varied)
        if name not in AXES and column_kind(name) in ("float", "int")
    ]


def _input_range(spec):
    """``(min, max)`` of an analysis input's ``{ min = ..., max = ... }``; ValueError otherwise."""
    if not isinstance(spec, dict) or set(spec) != {"min", "max"}:
        unknown = sorted(set(spec) - {"min", "max"}) if isinstance(spec, dict) else []
        hint = did_you_mean(unknown[0], ("min", "max")) if unknown else ""
        hint = f"; {hint}" if hint else ""
        extra = f" (unknown: {', '.join(unknown)}{hint})" if unknown else ""
        raise ValueError("give its range as { min = ..., max = ... }" + extra)
    try:
        given = RangeSpec.model_validate(spec)
    except ValidationError as exc:
        error = exc.errors()[0]
        if error["type"] == "value_error":
            raise ValueError(error["msg"].removeprefix("Value error, ")) from None
        key = error["loc"][-1]
        raise ValueError(f"{key} must be a finite number, got {error['input']!r}") from None
    return float(given.min), float(given.max)
