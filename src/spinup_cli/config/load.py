"""Reading a config: TOML text, overrides, validation, one ConfigError for any problem."""

from __future__ import annotations

import os
import tomllib
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from ..axes import parameter_values
from .campaign import parse_campaign
from .checks import check_grid, parameter_axes, split_sweep
from .errors import ConfigError, ConfigText, find_line
from .locate import describe_error
from .overrides import apply_overrides
from .preset import merge_preset, overridden_keys, preset_levels_written
from .sensitivity import parse_sensitivity
from .tables import Config


def parse_config(text: str, source: str = "<config>", overrides: Iterable[str] = ()) -> Config:
    """Validate TOML text into a :class:`Config`.

    Parameters
    ----------
    text : str
        The TOML of a config (docs/configuration.md lists every key).
    source : str
        What errors name as the config's place: a file name.
    overrides : iterable of str
        ``KEY=VALUE`` strings, as ``--set`` gives them, applied over the text
        before validation: the config is the text with them.

    Returns
    -------
    Config
        Every table validated, its missing keys at the baseline's values.

    Raises
    ------
    ConfigError
        The first problem found: the file or the ``--set``, the key, its
        line where it can be found, and what to change.
    """
    text = text.removeprefix("\ufeff")  # a byte-order mark, as some editors write
    data, given = apply_overrides(_toml(text, source), overrides)
    written = _Written.split(data, ConfigText(text, str(source), given))
    config = _with_presets(written)
    config._text, config._source, config._overrides = text, str(source), tuple(overrides)
    if config.aircraft.preset is not None:
        config._preset_overridden = overridden_keys(written.data, config.aircraft.preset)
    return config


def _toml(text, source):
    """The TOML ``text`` parsed; a ConfigError where it is not TOML."""
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(source, None, f"not valid TOML: {exc}") from None


@dataclass(frozen=True)
class _Written:
    """A config as written, its --set applied, in the parts validated apart:
    its tables (``data``), the parameter axes of [sweep], its [campaign] and
    [sensitivity] tables (None where absent), and its text for messages."""

    data: dict
    parameters: list
    campaign: Any
    sensitivity: Any
    ctx: ConfigText

    @classmethod
    def split(cls, data, ctx):
        """``data`` in its parts; a ConfigError where it is more than one kind of run."""
        data, parameters = split_sweep(data)
        campaign, sensitivity = data.pop("campaign", None), data.pop("sensitivity", None)
        written = cls(data, parameters, campaign, sensitivity, ctx)
        present = {
            "sweep": "sweep" in data,
            "campaign": written.campaign is not None,
            "sensitivity": written.sensitivity is not None,
        }
        kinds = [name for name, given in present.items() if given]
        if len(kinds) > 1:
            raise ConfigError(
                ctx.source,
                None,
                "a config has [sweep] (a grid), [campaign] (sampled landings) or [sensitivity] "
                f"(an analysis), not both: this one has [{kinds[0]}] and [{kinds[1]}]",
                find_line(ctx.text, kinds[1], None),
            )
        return written


def _with_presets(written):
    """The config validated: each preset of a fleet is checked as its own
    sweep would be, corners and all; one without a preset of its own then
    takes its first level's values as its tables' (its rows take the levels'
    values, never the baseline's)."""
    aircraft = written.data.get("aircraft")
    own = isinstance(aircraft, dict) and aircraft.get("preset") is not None
    levels, where = preset_levels_written(
        written.parameters, written.campaign, written.sensitivity, written.ctx
    )
    variants = {}
    for level in levels:
        try:
            variants[level] = _validated(written, level)
        except ConfigError as exc:
            raise ConfigError(
                exc.source,
                exc.key,
                f"with the preset {level} (of {where}): {exc.message}",
                exc.line,
            ) from None
    config = _validated(written, None) if own or not levels else variants[levels[0]]
    config._preset_levels = {level: parameter_values(v) for level, v in variants.items()}
    return config


def _validated(written, preset):
    """The config with ``preset`` (None: its own, if any) under its keys."""
    ctx = written.ctx
    merged = merge_preset(written.data, ctx, preset)
    try:
        config = Config.model_validate(merged)
    except ValidationError as exc:
        raise describe_error(exc.errors()[0], ctx) from None
    sampled = {}
    if written.campaign is not None:
        sampled["campaign"] = parse_campaign(written.campaign, config, merged, ctx)
    if written.sensitivity is not None:
        sampled["sensitivity"] = parse_sensitivity(written.sensitivity, config, merged, ctx)
    if sampled:  # each spec validated from its table: the tables need no second pass
        config = config.model_copy(update=sampled)
    axes = parameter_axes(written.parameters, merged, ctx)
    check_grid(config, merged, axes, ctx)
    config._parameters = axes
    return config


def load_config(path: str | os.PathLike, overrides: Iterable[str] = ()) -> Config:
    """Read and validate a TOML config file.

    Parameters
    ----------
    path : str or path-like
        The config file (UTF-8, a byte-order mark allowed).
    overrides : iterable of str
        ``KEY=VALUE`` strings applied over the file, as ``--set`` gives them.

    Returns
    -------
    Config
        The validated config. Its text is kept (``config.text``): a sweep
        writes it, and the overrides, into its output's metadata.

    Raises
    ------
    ConfigError
        The file cannot be read, or is not a valid config (:func:`parse_config`).
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError(path, None, f"cannot read the config: {exc}") from None
    return parse_config(text, str(path), overrides)


def as_config(config_or_path: Config | str | os.PathLike) -> Config:
    """A :class:`Config` as given, or loaded from the path given."""
    return config_or_path if isinstance(config_or_path, Config) else load_config(config_or_path)
