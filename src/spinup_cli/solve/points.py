"""Solving points: the one entry point above the batched kernels.

``solve_points`` integrates any set of points in compiled code and returns
the output columns (docs/output.md). Failures are data: a point that cannot
be integrated gets a ``status`` message in its row, and nothing raises. The
one exception is an interrupt (:mod:`spinup_cli.cancel`): results cut short
are never returned.
"""

from dataclasses import dataclass, field

import numpy as np

from ..axes import AXES, PRESET_AXIS, SWITCH_AXES, axis_array, parameter_values
from ..cancel import AbortFlag
from ..columns import COLUMN_UNITS
from ..core.outputs import INT_OUTPUTS, REAL_OUTPUTS, IntSlot
from ..core.types import (
    DEFAULT_WIDTH,
    STATUS_BELOW_RIM,
    STATUS_MESSAGES,
    STATUS_OK,
    STATUS_THROUGH_TIRE,
    STATUS_WHEEL_BACKWARDS,
    solver_table,
)
from ..physics.certification import APPENDIX_D_CAP, appendix_d_spin_up_drag
from ..physics.energy import energy_wear_volume, rubber_mass, wheel_energy
from ..physics.tire import initial_wheel_speed
from ..physics.wear import wear_volume
from .model import (
    bottoming_load,
    least_rolling_radius,
    model_from_values,
    solver_settings,
    static_values,
    tire_deflection,
)


@dataclass(frozen=True)
class Problem:
    """A config turned into what the kernels take, computed once per sweep."""

    values: dict  # axes.parameter_values of the config
    model: tuple  # core.types.LandingModel of those values
    solver: tuple  # core.types.SolverSettings
    parameters: tuple = ()  # names of the grid's parameter axes, slowest first
    # Each parameter whose value differs among the presets of an aircraft.preset
    # axis or compare key -> {preset: its value}
    presets: dict = field(default_factory=dict)

    @classmethod
    def from_config(cls, config):
        values, presets = _split_presets(
            parameter_values(config), config.preset_levels, config.varied
        )
        return cls(
            values, model_from_values(values), solver_settings(config), config.varied, presets
        )


def _split_presets(values, levels, varied):
    """``(values, presets)``: the config's parameter ``values`` with those every
    preset of ``levels`` (designator -> its parameter values) shares, and the
    ones that differ among them -> {designator: value}. A parameter that is an
    axis or an input of its own (``varied``) is neither: the rows give it."""
    if not levels:
        return values, {}
    values, presets = dict(values), {}
    tables = list(levels.values())
    for name in tables[0]:
        if name == PRESET_AXIS or name in varied:
            continue
        if all(table[name] == tables[0][name] for table in tables):
            values[name] = tables[0][name]
        else:
            presets[name] = {level: table[name] for level, table in levels.items()}
    return values, presets


def _expand_presets(problem, points, values):
    """``(values, parameters)`` with the preset column of ``points`` turned
    into the values each preset stands for: each parameter that differs among
    the presets an array of one value per point, ``parameters`` naming them
    in place of the preset. The same floats as a config with that one preset,
    so the same bits."""
    levels = points[PRESET_AXIS]
    values = {
        **values,
        **{
            name: axis_array(name, [by_preset[level] for level in levels])
            for name, by_preset in problem.presets.items()
        },
    }
    parameters = (*(name for name in problem.parameters if name != PRESET_AXIS), *problem.presets)
    return values, parameters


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
    from ..core.types import every_field_per_lane

    uniform = all((values[name] == values[name][0]).all() for name in _per_landing(parameters))
    if uniform:
        values = {
            name: value[0] if isinstance(value, np.ndarray) else value
            for name, value in values.items()
        }
        return model_from_values(values)
    return every_field_per_lane(model_from_values(values), n)


def integrate_batch(model, solver, speeds, sinks, omega0, width, abort):
    """The batched kernel on these landings: ``(real, ints)`` as it writes them."""
    from ..core.aot import batch_kernel

    # Built, compiled or loaded on first use; a model with per-landing fields
    # has a kernel (and a module) of its own (core.lanes).
    integrate_points = batch_kernel(model)
    n = speeds.shape[0]
    real = np.empty((n, len(REAL_OUTPUTS)))
    ints = np.empty((n, len(INT_OUTPUTS)), dtype=np.int64)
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
    ``problem.parameters``, as :meth:`~spinup_cli.design.grid.Grid.points` gives them.
    Points of different switch values run in kernel calls of their own; the
    other parameters may differ from lane to lane of one batch.
    width: lanes of the batched kernel (results do not depend on it).
    abort: an :class:`~spinup_cli.cancel.AbortFlag` another thread may set to stop the
    kernel; :class:`~spinup_cli.cancel.Interrupted` is raised then.
    Returns a dict of numpy arrays keyed by the sweep column names.
    """
    flag = abort or AbortFlag()
    points = dict(points)
    for name in AXES:
        points[name] = np.ascontiguousarray(points[name], dtype=np.float64)
    speed, sink = points["touchdown_speed"], points["sink_rate"]
    values = {**problem.values, **{name: points[name] for name in problem.parameters}}
    parameters = problem.parameters
    if PRESET_AXIS in parameters:
        values, parameters = _expand_presets(problem, points, values)
    n = speed.shape[0]
    switches = [name for name in parameters if name in SWITCH_AXES]
    omega0 = np.empty(n)
    real = np.empty((n, len(REAL_OUTPUTS)))
    ints = np.empty((n, len(INT_OUTPUTS)), dtype=np.int64)
    for index in _switch_groups(points, switches):
        group = {
            name: value[index] if isinstance(value, np.ndarray) else value
            for name, value in values.items()
        }
        group.update({name: group[name][0] for name in switches})
        model = _kernel_model(group, parameters, len(speed[index]))
        omega0[index] = initial_wheel_speed(
            points["slip_ratio"][index], speed[index], model.static_radius
        )
        real[index], ints[index] = integrate_batch(
            model, problem.solver, speed[index], sink[index], omega0[index], width, flag
        )
        if flag.is_set():
            break
    if abort is not None:
        abort.raise_if_set()
    return output_columns_of(problem, points, values, omega0, real, ints)


def judge_validity(values, static_radius, real, ints):
    """Fail, in ``ints``' status column, each integrated landing the model
    cannot stand for (docs/model.md, "Where the model stops being valid"):
    its tire deflected past its free radius, its rolling radius below the
    rim, or its wheel turned backwards. A deflection past the section alone (the tire on its rim) is
    ``tire_bottomed``, not a failure: the paper's eq. 2 does it at every
    Table 3 point.

    The largest deflection is the peak load's (eqs. 3-8, the two-mass gear's
    F_R = k_t z_u alike) and the least rolling radius with it (eq. 8); the
    wheel's least speed is the kernel's, at its accepted steps.
    static_radius: the points' static rolling radius [m] (model.static_values).
    """
    out = dict(zip(REAL_OUTPUTS, real.T, strict=True))
    status = ints[:, IntSlot.STATUS]
    ok = status == STATUS_OK
    with np.errstate(invalid="ignore"):
        checks = (
            (
                tire_deflection(out["peak_load"], values) > values["tire.radius"],
                STATUS_THROUGH_TIRE,
            ),
            (
                least_rolling_radius(out["peak_load"], values, static_radius)
                < values["rim.radius"],
                STATUS_BELOW_RIM,
            ),
            (out["least_wheel_speed"] < 0.0, STATUS_WHEEL_BACKWARDS),
        )
    for failed, code in checks:
        failing = ok & failed
        status[failing] = code
        ok &= ~failing


def output_columns_of(problem, points, values, omega0, real, ints):
    _, radius, inertia = static_values(values)
    judge_validity(values, radius, real, ints)
    # A failed point keeps its row and its step counts, but no physical results
    # that a reader could average by mistake.
    status = ints[:, IntSlot.STATUS]
    real[status != STATUS_OK] = np.nan
    out = dict(zip(REAL_OUTPUTS, real.T.copy(), strict=True))
    ramp = np.asarray(values["model.vertical_load"]) == "ramp"  # which integrates no strut
    out["peak_strut_compression"] = np.where(ramp, np.nan, out["peak_strut_compression"])
    speed = points["touchdown_speed"]
    columns = {name: points[name] for name in ("landing", *problem.parameters) if name in points}
    columns.update(
        slip_ratio=points["slip_ratio"],
        touchdown_speed=speed,
        sink_rate=points["sink_rate"],
        initial_wheel_speed=omega0,
        **{name: out[name] for name in REAL_OUTPUTS if name in COLUMN_UNITS},
        **certification_columns(out, values, radius, inertia, points["slip_ratio"], speed),
        wheel_energy=wheel_energy(inertia, out["final_wheel_speed"], omega0),
        steps=ints[:, IntSlot.STEPS].copy(),
        rejected_steps=ints[:, IntSlot.REJECTED_STEPS].copy(),
        status=np.array([STATUS_MESSAGES[int(code)] for code in status], dtype=object),
        # Deflection F_R / k_t (eqs. 3-8) past the section R - rim radius, at
        # the largest load; false where the point failed (no peak load).
        tire_bottomed=out["peak_load"] > bottoming_load(values),
        strut_bottomed=strut_bottomed(out["peak_strut_compression"], values, problem.solver),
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


def strut_bottomed(compression, values, solver):
    """Whether each point's strut went past its stroke ``strut.stroke`` [m]:
    its largest ``compression`` [m] beyond the stroke by more than the
    solver's relative tolerance, within which a strut designed to use its
    whole stroke (a preset's, at its design landing) may read past it. False
    where no stroke is given, for a failed point and under the ramp (NaN)."""
    stroke = values["strut.stroke"]
    if stroke is None:
        return np.zeros(len(compression), dtype=bool)
    return compression > np.asarray(stroke) * (1.0 + solver.rtol)


def certification_columns(out, values, radius, inertia, slip_ratio, speed):
    """``drag_ratio`` and ``appendix_d_drag`` of each point (docs/output.md).

    F_Vmax and t_s are the point's own peak_load and peak_load_time, r_e its
    static rolling radius ``radius`` [m], I its wheel ``inertia`` [kg m^2], V_H - V_c = s0 V_H, n
    ``[model] appendix_d_friction``; the drag is capped at 0.8 F_Vmax, is the
    cap where the load peaks at touchdown (t_s = 0: the static load, and eq. 2
    wherever its damper's force falls from the start), and is 0 for a wheel
    pre-spun to the ground speed (s0 = 0), which needs no spin-up.
    """
    load, rise_time = out["peak_load"], out["peak_load_time"]
    # t_s = 0 divides by zero, and a huge n overflows: either drag is inf,
    # which the cap then bounds.
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        ratio = out["peak_drag"] / load
        friction = values["model.appendix_d_friction"]
        drag = appendix_d_spin_up_drag(
            inertia, radius, slip_ratio * speed, friction, load, rise_time
        )
    cap = APPENDIX_D_CAP * load
    capped = np.where(rise_time > 0.0, np.minimum(drag, cap), cap)
    # A wheel already at ground speed needs no spin-up: no drag, whatever t_s.
    spun = (slip_ratio == 0.0) & np.isfinite(load)  # a failed point stays NaN
    return {"drag_ratio": ratio, "appendix_d_drag": np.where(spun, 0.0, capped)}
