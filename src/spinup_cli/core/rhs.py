"""The landing's right-hand side, assembled from the physics modules.

State ``y = (z, ż, ω, z̃, V_N, E_f)``: strut compression [m], its rate [m/s],
wheel speed [rad/s], LuGre bristle deflection [m], normalized wear [N s],
friction energy ∫ F_x v_r dt [J].
"""

from ..physics import energy, friction, gear, tire, wear, wheel
from ._jit import inline
from .types import LOAD_GEAR, RADIUS_DYNAMIC

STATE_SIZE = 6
RHS_INPUTS = 4  # the wear V_N and the friction energy E_f are no inputs of the right-hand side
# The components the step control weighs: all but E_f. The friction energy is
# a quadrature of the state the step control already holds to its tolerances;
# weighing it too would change every step, and so every other result.
CONTROLLED = 5

strut_force = inline(gear.strut_force)
strut_acceleration = inline(gear.strut_acceleration)
tire_load = inline(gear.tire_load)
rolling_radius = inline(tire.rolling_radius)
slip_velocity = inline(tire.slip_velocity)
slip_ratio = inline(tire.slip_ratio)
stribeck = inline(friction.stribeck)
bristle_rate = inline(friction.bristle_rate)
friction_coefficient = inline(friction.friction_coefficient)
wheel_acceleration = inline(wheel.wheel_acceleration)
wear_rate = inline(wear.wear_rate)
friction_power = inline(energy.friction_power)


@inline
def contact(z, zdot, omega, bristle, speed, p):
    """Everything at the contact patch for one state.

    Returns ``(strut, load, radius, slip_vel, slip, bristle_rate, mu)`` in
    [N, N, m, m/s, -, m/s, -]; p is a :class:`~.types.LandingModel`.
    """
    strut = strut_force(z, zdot, p.gear_stiffness, p.gear_damping)
    if p.load_mode == LOAD_GEAR:
        load = tire_load(strut, p.wheels)  # eq. 2
    else:
        load = p.static_load
    if p.radius_mode == RADIUS_DYNAMIC:
        radius = rolling_radius(load, p.tire_radius, p.tire_stiffness)  # eq. 8
    else:
        radius = p.static_radius
    vr = slip_velocity(speed, radius, omega)  # eq. 10
    g = stribeck(vr, p.mu_coulomb, p.mu_static, p.stribeck_velocity)  # eq. 13
    dbristle = bristle_rate(vr, bristle, p.sigma0, g)  # eq. 14
    mu = friction_coefficient(
        bristle, dbristle, vr, p.sigma0, p.sigma1, p.sigma2, p.friction_limit
    )  # eq. 15
    return strut, load, radius, vr, slip_ratio(vr, speed), dbristle, mu


@inline
def rates(z, zdot, omega, bristle, speed, p):
    """Time derivatives of the state and what the integrator observes there.

    Returns ``(ż, z̈, dω/dt, dz̃/dt, dV_N/dt, dE_f/dt, load [N], slip [-], mu [-])``:
    the observables come free with the derivatives, so the FSAL stage at the
    end of a step also gives that step's peaks and slip.
    """
    strut, load, radius, vr, slip, dbristle, mu = contact(z, zdot, omega, bristle, speed, p)
    drag = mu * load  # F_x
    return (
        zdot,
        strut_acceleration(strut, p.mass, p.gravity),  # eq. 1
        wheel_acceleration(drag, radius, p.inertia),  # eqs. 21-22
        dbristle,
        wear_rate(load, slip, p.wear_slip_mode),  # eqs. 23-26
        friction_power(drag, vr),
        load,
        slip,
        mu,
    )
