"""Main-gear strut dynamics and the vertical load on one tire (docs/model.md eqs. 1-2)."""


def strut_force(compression, compression_rate, stiffness, damping):
    """Force of all main-gear struts together, ``c ż + k z`` [N].

    compression [m], compression_rate [m/s], stiffness [N/m], damping [N s/m].
    """
    return damping * compression_rate + stiffness * compression


def strut_acceleration(strut, mass, gravity):
    """``z̈`` of eq. 1, ``m z̈ + c ż + k z = m g``, with zero lift [m/s^2].

    strut: the strut force [N]; mass [kg]; gravity [m/s^2].
    """
    return gravity - strut * (1.0 / mass)


def tire_load(strut, wheels):
    """Vertical load on one tire, eq. 2, ``F_R = (c ż + k z) / n`` [N].

    A tire cannot pull the runway up, so the load is clamped at zero (docs/model.md).
    strut: the strut force [N]; wheels: the number of main-gear wheels [-].
    """
    load = strut * (1.0 / wheels)
    return load if load > 0.0 else 0.0


def static_tire_load(mass, gravity, wheels):
    """Static load on one tire, ``m g / n`` [N]: mass [kg], gravity [m/s^2]."""
    return mass * gravity / wheels
