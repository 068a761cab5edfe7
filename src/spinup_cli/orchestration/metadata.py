"""The file's key-value metadata: config, overrides, resolved parameters, hash."""

import json

from .. import __version__
from ..columns import COLUMN_UNITS, column_unit, output_columns
from ..output.schema import META_PREFIX
from ..solve.model import DERIVED_UNITS, derived_values


def file_metadata(config, config_text=None):
    """Key-value metadata of a sweep file: config, its --set overrides, resolved
    parameters, hash, version.

    config_text: the TOML it came from (default ``config.text``; empty if it
    was built in code, the resolved parameters say all).
    """
    values = {
        "config": (config.text if config_text is None else config_text) or "",
        "overrides": json.dumps(list(config.overrides)),
        "resolved": json.dumps(config.resolved(), sort_keys=True),
        "derived": json.dumps(derived_values(config), sort_keys=True),
        "derived_units": json.dumps(DERIVED_UNITS),
        "config_hash": config.digest(),
        "version": __version__,
        **({"presets": json.dumps(used)} if (used := config.presets_used()) else {}),
        # The parameter axes' units first: a sweep without any keeps its bytes.
        "units": json.dumps(
            {
                **{n: column_unit(n) for n in output_columns(config) if n not in COLUMN_UNITS},
                **COLUMN_UNITS,
            }
        ),
    }
    return {META_PREFIX + k: v for k, v in values.items()}
