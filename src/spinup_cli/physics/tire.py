"""Tire deflection, rolling radius and slip (docs/model.md eqs. 3-8, 10, 12)."""


def spring_load(deflection, vertical_stiffness):
    """Load of a tire deflected by δ, ``F_R = k_t max(δ, 0)`` [N].

    A tire off the ground (δ < 0) carries nothing. deflection [m],
    vertical_stiffness [N/m]. The tire of vertical_load = "tire", where δ is
    the unsprung mass's displacement z_u.
    """
    return vertical_stiffness * deflection if deflection > 0.0 else 0.0


def rolling_compliance(vertical_stiffness):
    """``1 / (3 k_t)`` [m/N]: how much the rolling radius shrinks per newton of
    load (eq. 8). vertical_stiffness k_t [N/m]."""
    return 1.0 / (3.0 * vertical_stiffness)


def rolling_radius(load, radius, compliance):
    """Effective rolling radius ``r_e = R - δ/3`` with ``δ = F_R / k_t`` [m].

    The linear approximation of eq. 6 (Milwitzky et al. 1955), eqs. 3-8.
    load [N], radius: unloaded tire radius [m], compliance: 1/(3 k_t) [m/N]
    (:func:`rolling_compliance`), taken once.
    """
    return radius - load * compliance


def slip_velocity(speed, radius, wheel_speed):
    """Slip velocity of the contact patch, eq. 10, ``v_r = v - r_e ω`` [m/s].

    speed: horizontal touchdown speed [m/s]; radius: rolling radius [m];
    wheel_speed [rad/s].
    """
    return speed - radius * wheel_speed


def slip_ratio(slip_vel, per_speed):
    """Slip ratio, eq. 12, ``λ = v_r / v`` [-]; 1 for a locked wheel.

    slip_vel v_r [m/s]; per_speed: the reciprocal of the speed, 1/v [s/m],
    taken once a landing: a product costs less than a division.
    """
    return slip_vel * per_speed


def initial_wheel_speed(initial_slip, speed, static_radius):
    """``ω(0) = (1 - s0) v / r_e,static`` [rad/s] (docs/model.md).

    initial_slip s0 [-], speed [m/s], static_radius [m]. Works on scalars and
    numpy arrays alike.
    """
    return (1.0 - initial_slip) * speed / static_radius
