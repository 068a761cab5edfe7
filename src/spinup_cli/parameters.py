"""From a validated config to the kernels' plain data, and the derived values.

The boundary where named, unit-carrying config values become the unit-free
NamedTuples of :mod:`spinup_cli.core.types` (hapsira converts at the edge).
Importing this module does not import numba.
"""

import math

from .config import axis_extremes
from .core.types import (
    LOAD_GEAR,
    LOAD_STATIC,
    METHOD_ADAPTIVE,
    METHOD_FIXED,
    RADIUS_DYNAMIC,
    RADIUS_STATIC,
    LandingModel,
    SolverSettings,
)
from .physics import gear, tire, wheel
from .physics.wear import WEAR_SLIP_MODES


def derived_values(config):
    """Values docs/model.md derives from the parameters, keyed by name.

    static_load [N], static_rolling_radius [m], wheel_inertia [kg m^2],
    zero_slip_wheel_speed [rad/s] at the [landing] touchdown speed,
    touchdown_load [N] (eq. 2 at z = 0, ż = sink rate).
    """
    a, t, r = config.aircraft, config.tire, config.rim
    load = gear.static_tire_load(a.mass, a.gravity, a.main_gear_wheels)
    radius = tire.rolling_radius(load, t.radius, t.vertical_stiffness)
    inertia = config.wheel.inertia
    if inertia is None:
        inertia = wheel.wheel_inertia(t.mass, t.radius, r.mass, r.radius)
    touchdown = gear.tire_load(
        gear.strut_force(0.0, config.landing.sink_rate, a.gear_stiffness, a.gear_damping),
        a.main_gear_wheels,
    )
    return {
        "static_load": load,
        "static_rolling_radius": radius,
        "wheel_inertia": inertia,
        "zero_slip_wheel_speed": tire.initial_wheel_speed(
            0.0, config.landing.touchdown_speed, radius
        ),
        "touchdown_load": touchdown,
    }


def bottoming_load(config):
    """The load that deflects the tire by its whole section, ``k_t (R - r_rim)`` [N].

    Past it the linear tire of eqs. 3-8 would press through its rim, which
    the model does not know: the output marks such points ``tire_bottomed``.
    """
    return config.tire.vertical_stiffness * (config.tire.radius - config.rim.radius)


def validity_warnings(config):
    """Sentences on where the config takes the model past its validity.

    The static load, and the touchdown load (eq. 2 at z = 0 with the grid's
    largest sink rate, or the static load for vertical_load = "static"),
    against :func:`bottoming_load`. Warnings, not errors: the paper's own
    baseline touches down past it.
    """
    a, t, r = config.aircraft, config.tire, config.rim
    limit = bottoming_load(config)
    section = t.radius - r.radius
    static = gear.static_tire_load(a.mass, a.gravity, a.main_gear_wheels)
    sink = axis_extremes(config.axis("sink_rate"))[1]
    if config.model.vertical_load == "gear":
        strut = gear.strut_force(0.0, sink, a.gear_stiffness, a.gear_damping)
        touchdown = gear.tire_load(strut, a.main_gear_wheels)
    else:
        touchdown = static
    said = []
    for what, load in (
        ("static load m g / n", static),
        (f"touchdown load at a sink rate of {sink:g} m/s", touchdown),
    ):
        if load > limit:
            said.append(
                f"the {what} ({load:.4g} N) deflects the tire by "
                f"{load / t.vertical_stiffness:.3g} m, "
                f"more than its section of {section:.3g} m (tire.radius {t.radius:g} m less "
                f"rim.radius {r.radius:g} m): the tire would bottom on the rim, which the model "
                "does not know; such points are marked tire_bottomed"
            )
    return said


DERIVED_UNITS = {
    "static_load": "N",
    "static_rolling_radius": "m",
    "wheel_inertia": "kg m^2",
    "zero_slip_wheel_speed": "rad/s",
    "touchdown_load": "N",
}


def landing_model(config):
    """The :class:`LandingModel` of a config, SI units."""
    a, t, f, m = config.aircraft, config.tire, config.friction, config.model
    derived = derived_values(config)
    limit = math.inf if m.friction_limit == "none" else float(m.friction_limit)
    return LandingModel(
        mass=float(a.mass),
        wheels=float(a.main_gear_wheels),
        gear_stiffness=float(a.gear_stiffness),
        gear_damping=float(a.gear_damping),
        gravity=float(a.gravity),
        tire_radius=float(t.radius),
        tire_stiffness=float(t.vertical_stiffness),
        inertia=float(derived["wheel_inertia"]),
        sigma0=float(f.sigma0),
        sigma1=float(f.sigma1),
        sigma2=float(f.sigma2),
        mu_coulomb=float(f.mu_coulomb),
        mu_static=float(f.mu_static),
        stribeck_velocity=float(f.stribeck_velocity),
        friction_limit=limit,
        static_load=float(derived["static_load"]),
        static_radius=float(derived["static_rolling_radius"]),
        load_mode=LOAD_GEAR if m.vertical_load == "gear" else LOAD_STATIC,
        radius_mode=RADIUS_DYNAMIC if m.rolling_radius == "dynamic" else RADIUS_STATIC,
        wear_slip_mode=WEAR_SLIP_MODES.index(m.wear_slip),
    )


def solver_settings(config):
    """The :class:`SolverSettings` of a config."""
    s = config.solver
    return SolverSettings(
        method=METHOD_ADAPTIVE if s.method == "adaptive" else METHOD_FIXED,
        duration=float(s.duration),
        rtol=float(s.rtol),
        atol=float(s.atol),
        min_step=float(s.min_step),
        max_step=float(s.max_step),
        step=float(s.step),
        max_steps=int(s.max_steps),
    )
