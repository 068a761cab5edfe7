"""Solving landings: the one entry point above the compiled kernels.

``solve_points`` integrates any set of grid points in compiled code and returns
the sweep columns (docs/output.md); ``run_landing`` is one point, with its time
history on request. Failures are data: a point that cannot be integrated gets
a ``status`` message in its row, and nothing raises. The one exception is an
interrupt (:mod:`.cancel`): results cut short are never returned.
"""

import dataclasses
from dataclasses import dataclass

import numpy as np

from .cancel import AbortFlag, call_interruptibly
from .config import AXES, INTEGER_AXES, PARAMETERS, SWITCH_AXES
from .core.types import (
    DEFAULT_WIDTH,
    HISTORY_COLUMNS,
    STATUS_MESSAGES,
    STATUS_OK,
    solver_table,
)
from .parameters import (
    bottoming_load,
    derived_values,
    model_from_values,
    parameter_values,
    solver_settings,
    static_values,
)
from .physics.energy import energy_wear_volume, rubber_mass, wheel_energy
from .physics.tire import initial_wheel_speed
from .physics.wear import wear_volume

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
    "friction_energy": "J",
    "wheel_energy": "J",
    "steps": "-",
    "rejected_steps": "-",
    "status": "-",
    "tire_bottomed": "-",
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
    "friction_energy": "the integral of F_x v_r: friction work the wheel does not take, heat at "
    "the contact patch",
    "wheel_energy": "kinetic energy the wheel gained, I (omega(T)^2 - omega(0)^2) / 2",
    "steps": "accepted integration steps",
    "rejected_steps": "rejected integration steps",
    "status": '"ok", or why the point failed (its physical results are then NaN)',
    "tire_bottomed": "the deflection F_R / k_t exceeded the tire's section (tire radius less "
    "rim radius) at the peak load: past the model's validity; false for a failed point",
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
#: The kernel's real outputs per landing, in the order it writes them (core.batch).
REAL_OUTPUTS = (
    "wear",
    "spinup_time",
    "peak_load",
    "peak_friction",
    "peak_drag",
    "peak_drag_time",
    "friction_energy",
    "final_wheel_speed",
)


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
    if name == "status" or name in SWITCH_AXES:
        return "string"
    if name == "tire_bottomed":
        return "bool"
    if name in ("steps", "rejected_steps", "landing") or name in INTEGER_AXES:
        return "int"
    return "float"


@dataclass(frozen=True)
class Problem:
    """A config turned into what the kernels take, computed once per sweep."""

    values: dict  # parameters.parameter_values of the config
    model: tuple  # core.types.LandingModel of those values
    solver: tuple  # core.types.SolverSettings
    parameters: tuple = ()  # names of the grid's parameter axes, slowest first

    @classmethod
    def from_config(cls, config):
        values = parameter_values(config)
        return cls(values, model_from_values(values), solver_settings(config), config.varied)


def _switch_groups(points, switches):
    """Indices of the points that share their switch values, one array per
    combination; all the points at once (a slice) without a switch axis."""
    if not switches:
        return [slice(None)]
    keys = np.stack([np.unique(points[name], return_inverse=True)[1] for name in switches])
    _, group = np.unique(keys, axis=1, return_inverse=True)
    return [np.flatnonzero(group == g) for g in range(group.max() + 1)]


def _per_landing(parameters):
    """The parameters that may differ from lane to lane: all but the switches."""
    return [name for name in parameters if name not in SWITCH_AXES]


def varies_by_landing(problem):
    """Whether ``problem``'s parameters may differ from lane to lane (any but
    the switches): its batches may then need the per-lane kernel."""
    return bool(_per_landing(problem.parameters))


def _kernel_model(values, parameters, n):
    """The model of a group of ``n`` points: numbers where its parameters take
    one value (the kernel of a sweep without parameter axes), else every
    float field an array of one value per point (core.lanes), whichever
    parameters vary: one kernel for all of them."""
    from .core.types import every_field_per_lane

    uniform = all((values[name] == values[name][0]).all() for name in _per_landing(parameters))
    if uniform:
        values = {
            name: value[0] if isinstance(value, np.ndarray) else value
            for name, value in values.items()
        }
        return model_from_values(values)
    return every_field_per_lane(model_from_values(values), n)


def _integrate(model, solver, speeds, sinks, omega0, width, abort):
    """The batched kernel on these landings: ``(real, ints)`` as it writes them."""
    from .core.aot import batch_kernel

    # Built, compiled or loaded on first use; a model with per-landing fields
    # has a kernel (and a module) of its own (core.lanes).
    integrate_points = batch_kernel(model)
    n = speeds.shape[0]
    real = np.empty((n, len(REAL_OUTPUTS)))
    ints = np.empty((n, 3), dtype=np.int64)
    integrate_points(
        model,
        solver_table([solver]),
        np.zeros(n, dtype=np.int64),  # every point uses the one solver setting
        speeds,
        sinks,
        omega0,
        real,
        ints,
        DEFAULT_WIDTH if width is None else int(width),
        abort.array,
    )
    return real, ints


def solve_points(problem, points, width=None, abort=None):
    """Integrate the landings at ``points``: axis name -> equal-length array.

    points: the landing axes (slip_ratio, touchdown_speed, sink_rate) and
    ``problem.parameters``, as :meth:`~spinup_cli.grid.Grid.points` gives them.
    Points of different switch values run in kernel calls of their own; the
    other parameters may differ from lane to lane of one batch.
    width: lanes of the batched kernel (results do not depend on it).
    abort: an :class:`~.cancel.AbortFlag` another thread may set to stop the
    kernel; :class:`~.cancel.Interrupted` is raised then.
    Returns a dict of numpy arrays keyed by the sweep column names.
    """
    flag = abort or AbortFlag()
    points = dict(points)
    for name in AXES:
        points[name] = np.ascontiguousarray(points[name], dtype=np.float64)
    speed, sink = points["touchdown_speed"], points["sink_rate"]
    values = {**problem.values, **{name: points[name] for name in problem.parameters}}
    n = speed.shape[0]
    switches = [name for name in problem.parameters if name in SWITCH_AXES]
    omega0 = np.empty(n)
    real = np.empty((n, len(REAL_OUTPUTS)))
    ints = np.empty((n, 3), dtype=np.int64)
    for index in _switch_groups(points, switches):
        group = {
            name: value[index] if isinstance(value, np.ndarray) else value
            for name, value in values.items()
        }
        group.update({name: group[name][0] for name in switches})
        model = _kernel_model(group, problem.parameters, len(speed[index]))
        omega0[index] = initial_wheel_speed(
            points["slip_ratio"][index], speed[index], model.static_radius
        )
        real[index], ints[index] = _integrate(
            model, problem.solver, speed[index], sink[index], omega0[index], width, flag
        )
        if flag.is_set():
            break
    if abort is not None:
        abort.raise_if_set()
    return _columns(problem, points, values, omega0, real, ints)


def _no_time():
    """Solver settings of a landing of no duration: the types of every run's
    settings, and no step taken, to load (or compile) a kernel."""
    from .config import Config

    return solver_settings(Config())._replace(duration=0.0)


def load_batched_kernel(model):
    """Load the batched kernel of ``model``'s types into this process,
    compiling (and building) it if it is not built: by solving one landing
    for no time."""
    one = np.ones(1)
    _integrate(model, _no_time(), one, one, one, None, AbortFlag())


def batched_kernel_ready(model):
    """Whether the batched kernel of ``model``'s types loads without compiling."""
    from .core.aot import kernel_ready

    return kernel_ready(model)


def _columns(problem, points, values, omega0, real, ints):
    # A failed point keeps its row and its step counts, but no physical results
    # that a reader could average by mistake.
    real[ints[:, 2] != STATUS_OK] = np.nan
    out = dict(zip(REAL_OUTPUTS, real.T.copy(), strict=True))
    speed = points["touchdown_speed"]
    columns = {name: points[name] for name in ("landing", *problem.parameters) if name in points}
    columns.update(
        slip_ratio=points["slip_ratio"],
        touchdown_speed=speed,
        sink_rate=points["sink_rate"],
        initial_wheel_speed=omega0,
        **{name: out[name] for name in REAL_OUTPUTS[:6]},
        friction_energy=out["friction_energy"],
        wheel_energy=wheel_energy(static_values(values)[2], out["final_wheel_speed"], omega0),
        steps=ints[:, 0].copy(),
        rejected_steps=ints[:, 1].copy(),
        status=np.array([STATUS_MESSAGES[int(code)] for code in ints[:, 2]], dtype=object),
        # Deflection F_R / k_t (eqs. 3-8) past the section R - rim radius, at
        # the largest load; false where the point failed (no peak load).
        tire_bottomed=out["peak_load"] > bottoming_load(values),
    )
    coefficient, density = values["model.wear_coefficient"], values["tire.tread_density"]
    if coefficient is not None:
        volume = wear_volume(out["wear"], speed, coefficient, values["model.hardness"])
        columns["wear_volume"] = volume
        if density is not None:
            columns["rubber_mass"] = rubber_mass(volume, density)
    if values["model.energy_wear_coefficient"] is not None:
        volume = energy_wear_volume(out["friction_energy"], values["model.energy_wear_coefficient"])
        columns["energy_wear_volume"] = volume
        if density is not None:
            columns["energy_rubber_mass"] = rubber_mass(volume, density)
    # In file order: the columns that say what ran, then COLUMN_UNITS's.
    order = [name for name in columns if name not in COLUMN_UNITS] + list(COLUMN_UNITS)
    return {name: columns[name] for name in order if name in columns}


@dataclass(frozen=True)
class LandingResult:
    summary: dict  # sweep column name -> Python scalar
    history: object  # pandas.DataFrame of HISTORY_COLUMNS on the accepted steps, or None
    derived: dict  # parameters.derived_values of the config


def landing_kernel_cached(model):
    """Whether the one-landing kernel of ``model``'s kind is in numba's cache
    (loading compiles nothing)."""
    from .core._jit import is_cached
    from .core.dopri import landing_kernel

    return is_cached(landing_kernel(model))


def load_landing_kernel(model):
    """Load the one-landing kernel of ``model``'s kind, compiling it if need be:
    a landing of no duration has the same types and takes no step."""
    from .core.dopri import landing_kernel

    landing_kernel(model)(model, _no_time(), 1.0, 1.0, 0.0, False, AbortFlag().array)


def run_landing(
    config, slip_ratio=None, touchdown_speed=None, sink_rate=None, history=False, abort=None
):
    """One landing: the config's [landing] point unless values are given.

    config: a :class:`~spinup_cli.config.Config` or the path of a TOML file;
    slip_ratio s0 [-], touchdown_speed [m/s], sink_rate [m/s]; history: also
    return the time history of the accepted steps. Ctrl-C stops it at the
    next step (KeyboardInterrupt), however long the landing.
    """
    from .config import as_config
    from .core.dopri import landing_kernel  # compiled on first use

    config = as_config(config)
    abort = abort or AbortFlag()

    point = config.landing.model_copy(
        update={
            k: v
            for k, v in dict(
                slip_ratio=slip_ratio, touchdown_speed=touchdown_speed, sink_rate=sink_rate
            ).items()
            if v is not None
        }
    )
    problem = Problem.from_config(config)
    omega0 = initial_wheel_speed(
        point.slip_ratio, point.touchdown_speed, problem.model.static_radius
    )
    arguments = (problem.model, problem.solver, point.touchdown_speed, point.sink_rate, omega0)
    # Compiled (or loaded) here, where Ctrl-C reaches the compiler.
    load_landing_kernel(problem.model)
    integrate_landing = landing_kernel(problem.model)
    stats, counts, rows, state = call_interruptibly(
        integrate_landing, abort, *arguments, history, abort.array
    )
    abort.raise_if_set()
    peak_load, peak_mu, peak_drag, spin, drag_time = stats
    landing = {name: np.array([getattr(point, name)]) for name in AXES}
    columns = _columns(
        dataclasses.replace(problem, parameters=()),
        landing,
        problem.values,
        np.array([omega0]),
        # As the batched kernel writes them (REAL_OUTPUTS): V_N, E_f and ω(T) from the state.
        np.array([[state[4], spin, peak_load, peak_mu, peak_drag, drag_time, state[5], state[2]]]),
        counts.reshape(1, 3).copy(),
    )
    summary = {
        name: values[0].item() if hasattr(values[0], "item") else values[0]
        for name, values in columns.items()
    }
    frame = None
    if history:
        import pandas as pd

        frame = pd.DataFrame(rows, columns=list(HISTORY_COLUMNS))
    return LandingResult(summary, frame, derived_values(config))
