"""TOML configs: reading, validation, overrides, and the validated :class:`Config`.

Validation is pydantic's for the tables (:mod:`.tables`); the campaign and
sensitivity specs (:mod:`.specs`, read by :mod:`.campaign` and
:mod:`.sensitivity`) and the checks of a whole config at the corners of what
its rows take (:mod:`.checks`) are validated here too. Any problem becomes
one :class:`ConfigError` naming the
file (or the ``--set``), the key, its line where it can be found, and what to
change (:mod:`.errors`, :mod:`.locate`).

May import: :mod:`spinup_cli.axes`, :mod:`spinup_cli.columns`,
:mod:`spinup_cli.aircraft` (the presets, the baseline's defaults),
:mod:`spinup_cli.physics`, :mod:`spinup_cli.text`, :mod:`spinup_cli.errors`,
pydantic, numpy; pyarrow or pandas only to read an
empirical input's file, scipy.special only where a distribution is sampled,
SALib only where a sensitivity method samples or analyses. Nothing of
designs, solving, execution, output or the command line.
"""

from .distributions import Distribution
from .errors import DOCS, ConfigError
from .load import as_config, load_config, parse_config
from .overrides import apply_overrides, parse_override
from .specs import CampaignSpec, SensitivitySpec
from .tables import Config

__all__ = [
    "DOCS",
    "CampaignSpec",
    "Config",
    "ConfigError",
    "Distribution",
    "SensitivitySpec",
    "apply_overrides",
    "as_config",
    "load_config",
    "parse_config",
    "parse_override",
]
