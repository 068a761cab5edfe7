"""The output columns: their names, units, descriptions and storage kinds (docs/output.md).

The vocabulary of results, below the config: which columns a config gives,
in file order. Imports :mod:`.axes` and :mod:`.core.types` (the kernel's own column names).
"""

from .axes import INTEGER_AXES, PARAMETERS, STRING_AXES, parameter_values
from .core.types import (
    HISTORY_COLUMNS,
)

#: Sweep output columns and their units, in file order (docs/output.md).
COLUMN_UNITS = {
    "slip_ratio": "-",
    "touchdown_speed": "m/s",
    "sink_rate": "m/s",
    "initial_wheel_speed": "rad/s",
    "wear": "N s",
    "wear_volume": "m^3",
    "rubber_mass": "kg",
    "energy_wear_volume": "m^3",
    "energy_rubber_mass": "kg",
    "spinup_time": "s",
    "peak_load": "N",
    "peak_friction": "-",
    "peak_drag": "N",
    "peak_drag_time": "s",
    "peak_load_time": "s",
    "peak_strut_compression": "m",
    "drag_ratio": "-",
    "appendix_d_drag": "N",
    "friction_energy": "J",
    "wheel_energy": "J",
    "steps": "-",
    "rejected_steps": "-",
    "status": "-",
    "tire_bottomed": "-",
    "strut_bottomed": "-",
}


#: What each sweep column means; the Parquet file carries it in the field's metadata.
COLUMN_DESCRIPTIONS = {
    "slip_ratio": "initial slip ratio s0 = 1 - r_e omega(0) / v",
    "touchdown_speed": "horizontal speed v at touchdown",
    "sink_rate": "vertical speed at touchdown, the strut's initial compression rate",
    "initial_wheel_speed": "wheel speed omega(0) = (1 - s0) v / r_e,static",
    "wear": "normalized Archard wear V_N: the integral of F_R |lambda| over the run",
    "wear_volume": "Archard wear volume K V_N v / H",
    "rubber_mass": "tread mass worn away, wear_volume times [tire] tread_density",
    "energy_wear_volume": "wear volume from the friction energy, k_E friction_energy",
    "energy_rubber_mass": "tread mass worn away, energy_wear_volume times [tire] tread_density",
    "spinup_time": "first time |lambda| <= 0.01; NaN with status ok when the wheel has "
    "not spun up within [solver] duration",
    "peak_load": "largest vertical tire load F_R of the solution",
    "peak_friction": "largest |mu| of the solution",
    "peak_drag": "largest drag |F_x| = |mu| F_R of the solution",
    "peak_drag_time": "when peak_drag occurs, from touchdown",
    "peak_load_time": "when the vertical load first reaches peak_load, from touchdown",
    "peak_strut_compression": "largest compression of the strut (of the aircraft against the "
    "unsprung mass on the two-mass gear); NaN under vertical_load = ramp, which has no strut",
    "drag_ratio": "peak_drag / peak_load",
    "appendix_d_drag": "the spin-up drag of 14 CFR 23 Appendix D, (1/r_e) sqrt(2 I (V_H - V_c) "
    "n F_Vmax / t_s) from this row's peak_load and peak_load_time, capped at 0.8 F_Vmax",
    "friction_energy": "the integral of F_x v_r: friction work the wheel does not take, heat at "
    "the contact patch",
    "wheel_energy": "kinetic energy the wheel gained, I (omega(T)^2 - omega(0)^2) / 2",
    "steps": "accepted integration steps",
    "rejected_steps": "rejected integration steps",
    "status": '"ok", or why the point failed (its physical results are then NaN)',
    "tire_bottomed": "the deflection F_R / k_t exceeded the tire's section (tire radius less "
    "rim radius) at the peak load: past the model's validity; false for a failed point",
    "strut_bottomed": "the strut's compression went past its stroke (strut.stroke, more than "
    "the solver's rtol of it): false where no stroke is given, and for a failed point",
}


assert COLUMN_DESCRIPTIONS.keys() == COLUMN_UNITS.keys()


HISTORY_UNITS = {
    "time": "s",
    "vertical_load": "N",
    "friction_force": "N",
    "slip_ratio": "-",
    "friction_coefficient": "-",
    "wheel_speed": "rad/s",
    "rolling_radius": "m",
    "wear": "N s",
    "strut_compression": "m",
    "strut_velocity": "m/s",
    "bristle_deflection": "m",
    "friction_power": "W",
    "tire_deflection": "m",
}


assert tuple(HISTORY_UNITS) == HISTORY_COLUMNS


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
    if name == "status" or name in STRING_AXES:
        return "string"
    if name in ("tire_bottomed", "strut_bottomed"):
        return "bool"
    if name in ("steps", "rejected_steps", "landing") or name in INTEGER_AXES:
        return "int"
    return "float"
