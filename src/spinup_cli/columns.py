"""The output columns as a config gives them, in file order (docs/output.md).

The vocabulary of results, below the config. Each result column's name, unit,
description and storage kind is an entry of :data:`~.core.outputs.OUTPUT_COLUMNS`,
the one table the kernels take their slots from; here are the columns a config
gives, and those of its parameter axes. Imports :mod:`.axes` and :mod:`.core.outputs`.
"""

from .axes import INTEGER_AXES, PARAMETERS, STRING_AXES, parameter_values
from .core.outputs import HISTORY, OUTPUT_COLUMNS

#: The columns a sweep stores, each with its entry of core.outputs' table.
STORED = {c.name: c for c in OUTPUT_COLUMNS if c.stored}

#: Sweep output columns and their units, in file order (docs/output.md).
COLUMN_UNITS = {name: c.unit for name, c in STORED.items()}

#: What each sweep column means; the Parquet file carries it in the field's metadata.
COLUMN_DESCRIPTIONS = {name: c.description for name, c in STORED.items()}

#: The columns of a time history and their units, in the kernel's order.
HISTORY_UNITS = {c.name: c.unit for c in HISTORY}


#: Columns given only with the parameters they need: column -> groups of
#: parameter names, each group met when one of its names is set or varied.
OPTIONAL_COLUMNS = {
    "wear_volume": (("model.wear_coefficient", "model.hardness"),),
    "rubber_mass": (("model.wear_coefficient", "model.hardness"), ("tire.tread_density",)),
    "energy_wear_volume": (("model.energy_wear_coefficient",),),
    "energy_rubber_mass": (("model.energy_wear_coefficient",), ("tire.tread_density",)),
}


def result_columns(config, varied=None):
    """The columns of COLUMN_UNITS this config gives, in file order: the
    optional ones (:data:`OPTIONAL_COLUMNS`) where their parameters are set in
    its tables or ``varied`` (default: the parameters its rows vary)."""
    values = parameter_values(config)
    varied = config.varied if varied is None else varied

    def met(group):
        return any(values[name] is not None or name in varied for name in group)

    return [c for c in COLUMN_UNITS if all(map(met, OPTIONAL_COLUMNS.get(c, ())))]


def output_columns(config):
    """The sweep columns this config produces, in file order: its parameter
    axes first, then :func:`result_columns`."""
    base = result_columns(config)
    if config.sampled is None:
        return [*config.parameter_axes, *base]
    # A campaign or an analysis: which landing, its inputs and compare key, then the rest.
    first = ["landing", *config.sampled.names]
    return [*first, *(c for c in base if c not in first)]


LANDING_UNIT, LANDING_DESCRIPTION = (
    "-",
    (
        "the sampled landing (a campaign's draw, or a row of a sensitivity analysis's sample "
        "matrix), numbered from 0"
    ),
)


def column_unit(name):
    """The unit of a sweep column, a parameter axis's included."""
    if name == "landing":
        return LANDING_UNIT
    return COLUMN_UNITS[name] if name in COLUMN_UNITS else PARAMETERS[name][0]


def column_description(name):
    """What a sweep column holds, a parameter axis's included."""
    if name == "landing":
        return LANDING_DESCRIPTION
    if name in COLUMN_DESCRIPTIONS:
        return COLUMN_DESCRIPTIONS[name]
    return f"parameter: {PARAMETERS[name][1]}"


def column_kind(name):
    """``"string"``, ``"bool"``, ``"int"`` or ``"float"``: how a column is stored."""
    if name in STORED:
        return STORED[name].kind
    if name in STRING_AXES:
        return "string"
    if name == "landing" or name in INTEGER_AXES:
        return "int"
    return "float"
