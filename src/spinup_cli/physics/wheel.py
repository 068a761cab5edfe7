"""Wheel inertia and spin-up (docs/model.md eqs. 16-22)."""


def wheel_inertia(tire_mass, tire_radius, rim_mass, rim_radius):
    """Moment of inertia of tire and rim [kg m^2], eqs. 16-20.

    The tire is a thin ring, ``I_t = m_t R^2``; the rim half a ring and half a
    flat disc of radius r_r, ``I_r = (m_r/2) r_r^2 + (m_r/2) r_r^2 / 2``.
    Masses [kg], radii [m].
    """
    # Products, not **2: Python's pow and numpy's square differ in the last
    # bit for some radii, and a swept radius (numpy) must give the bits of
    # the same radius set in a config (Python).
    tire = tire_mass * (tire_radius * tire_radius)
    rim_squared = rim_radius * rim_radius
    rim = 0.5 * rim_mass * rim_squared + 0.5 * rim_mass * rim_squared / 2.0
    return tire + rim


def wheel_acceleration(friction_force, radius, per_inertia):
    """``dω/dt = F_x r_e / I`` [rad/s^2], eqs. 21-22.

    friction_force [N], radius: rolling radius [m], per_inertia: 1/I
    [1/(kg m^2)], taken once.
    """
    return friction_force * radius * per_inertia
