"""``[aircraft] preset``: a preset's values under the file's and the ``--set``'s.

The order is the preset, then the file, then ``--set`` (docs/aircraft.md):
the file and the overrides are merged first (:mod:`.overrides`), so the
preset fills only the keys neither gives.
"""

from __future__ import annotations

from ..aircraft import presets
from ..axes import PRESET_AXIS


def merge_preset(data, ctx, name=None):
    """``data`` with the values of its [aircraft] preset (or of ``name``)
    under its own, and the preset kept as its designator; ``data`` itself
    where it names none. Raise ConfigError for an unknown name (exit 2)."""
    aircraft = data.get("aircraft")
    if name is None:
        name = aircraft.get("preset") if isinstance(aircraft, dict) else None
    if name is None or not isinstance(name, str):
        return data  # none, or not a string: the table's validation says so
    try:
        preset = presets.load(name)
    except presets.UnknownPreset as exc:
        raise ctx.error("aircraft.preset", str(exc), "aircraft", "preset") from None
    merged = dict(data)
    for table, values in preset.config_values().items():
        own = merged.get(table, {})
        if isinstance(own, dict):  # else its validation names the table
            merged[table] = {**values, **own}
    if isinstance(merged["aircraft"], dict):  # the preset fills [aircraft], so it is there
        merged["aircraft"] = {**merged["aircraft"], "preset": preset.designator}
    return merged


def overridden_keys(data, name):
    """The dotted keys of preset ``name`` that ``data`` (the file with its
    --set, before the preset) gives itself, which so override it; a given
    ``wheel.inertia`` too, which overrides the inertia of its tire and rim."""
    tables = {**presets.load(name).config_values(), "wheel": {"inertia": None}}
    return tuple(
        f"{table}.{key}"
        for table, values in tables.items()
        for key in values
        if isinstance(data.get(table), dict) and key in data[table] and key != "name"
    )


def preset_levels_written(parameters, raw_campaign, raw_sensitivity, ctx):
    """``(levels, where)``: the presets of an aircraft.preset axis (among
    ``parameters``, the [sweep]'s (name, value) pairs) or compare key, as
    designators in the order written, and that key's dotted place; ((), None)
    without either. An unknown name is a ConfigError at the axis or the
    compare key, naming the nearest (exit 2)."""
    section, levels = "sweep", dict(parameters).get(PRESET_AXIS)
    for kind, raw in (("campaign", raw_campaign), ("sensitivity", raw_sensitivity)):
        compare = raw.get("compare") if isinstance(raw, dict) else None
        if isinstance(compare, dict):
            nested = compare.get("aircraft")
            nested = nested.get("preset") if isinstance(nested, dict) else None
            section, levels = f"{kind}.compare", compare.get(PRESET_AXIS, nested)
    if not isinstance(levels, list) or not all(isinstance(v, str) for v in levels):
        return (), None  # none, or not names: the axis's own validation says what is wrong
    where = f'{section}."{PRESET_AXIS}"'
    try:
        return tuple(presets.find(level) for level in levels), where
    except presets.UnknownPreset as exc:
        raise ctx.error(where, str(exc), section, PRESET_AXIS) from None
