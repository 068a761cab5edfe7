"""From a validated config to the kernels' plain data, and the derived values.

The boundary where named, unit-carrying config values become the unit-free
NamedTuples of :mod:`spinup_cli.core.types` (hapsira converts at the edge).
Importing this module does not import numba.
"""

import math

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
    """Values MODEL.md derives from the parameters, keyed by name.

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
    )
