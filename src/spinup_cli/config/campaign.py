"""[campaign]: sampled landings, validated into a :class:`CampaignSpec`."""

from __future__ import annotations

from ..axes import AXES, PARAMETERS, PRESET_AXIS
from .checks import dotted_entries, key_check, not_sweepable
from .distributions import input_ends, parse_distribution
from .sampled import (
    check_rows,
    check_sampled,
    parse_compare,
    refuse_unknown,
    table_width,
    whole_number,
)
from .specs import CampaignSpec

SAMPLERS = ("random", "sobol", "halton", "lhs")


def parse_campaign(raw, config, data, ctx):
    """Validate [campaign] into a :class:`CampaignSpec`; raise ConfigError.

    config: the config's tables validated; data: them as TOML gave them
    (a preset merged in); ctx: the :class:`~.errors.ConfigText` its
    messages name."""
    if not isinstance(raw, dict):
        raise ctx.error("campaign", "must be a table")
    refuse_unknown(raw, "campaign", ("landings", "seed", "sampler", "inputs", "compare"), ctx)
    landings = whole_number(raw, "campaign", "landings", 1, None, ctx)
    seed = whole_number(raw, "campaign", "seed", 0, 0, ctx)
    sampler = raw.get("sampler", "random")
    if sampler not in SAMPLERS:
        raise ctx.error(
            "campaign.sampler", f"must be one of {', '.join(SAMPLERS)}, got {sampler!r}",
            key="sampler",
        )  # fmt: skip
    inputs = _inputs(raw.get("inputs", {}), data, ctx)
    compare = parse_compare(raw.get("compare"), "campaign", inputs, data, ctx)
    ends = {name: input_ends(name, value) for name, value in inputs.items()}
    check_sampled(data, ends, compare, "campaign", ctx)
    levels = len(compare[1]) if compare else 1
    check_rows(
        f"{landings} landings", landings * levels, levels, table_width(config, inputs, compare),
        "campaign.landings", "spinup summarize", ctx,
    )  # fmt: skip
    return CampaignSpec(landings, seed, sampler, inputs, compare)


def _inputs(raw_inputs, data, ctx):
    """[campaign.inputs] validated: name -> a Distribution or a fixed value."""
    if not isinstance(raw_inputs, dict):
        raise ctx.error("campaign.inputs", "must be a table of inputs")
    inputs = {}
    for name, spec in dotted_entries(raw_inputs, lambda value: "distribution" in value):
        where = f'campaign.inputs."{name}"'
        if name not in AXES and name not in PARAMETERS:
            raise ctx.error(where, not_sweepable(name), "campaign.inputs", name)
        if name in inputs:
            raise ctx.error(where, "given twice; give each input once", "campaign.inputs", name)
        if name == PRESET_AXIS:
            raise ctx.error(
                where,
                "names an aircraft, it is not sampled: set [aircraft] preset, or compare "
                'presets in [campaign.compare] ("aircraft.preset" = ["A320", "B738"])',
                "campaign.inputs",
                name,
            )
        check = key_check(name, data, ctx)
        try:
            if isinstance(spec, dict):
                inputs[name] = parse_distribution(name, spec, check, ctx.source)
            else:
                inputs[name] = check(spec)
        except ValueError as exc:
            raise ctx.error(where, str(exc), "campaign.inputs", name) from None
    return inputs
