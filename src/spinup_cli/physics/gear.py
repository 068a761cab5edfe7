"""Main-gear strut dynamics and the vertical load on one tire (docs/model.md
eqs. 1-2, the two-mass gear of vertical_load = "tire", and the ramp of
vertical_load = "ramp")."""


def strut_force(compression, compression_rate, stiffness, damping):
    """Force of all main-gear struts together, ``c ż + k z`` [N].

    compression [m], compression_rate [m/s], stiffness [N/m], damping [N s/m].
    """
    return damping * compression_rate + stiffness * compression


def strut_acceleration(strut, per_mass, gravity):
    """``z̈`` of eq. 1 with the wing lift, ``m z̈ = m g (1 - L/W) - F_s`` [m/s^2].

    strut: the strut force F_s [N]; per_mass: 1/m [1/kg], taken once (a
    product costs less than a division, and a lane of its own mass would
    otherwise divide at every evaluation); gravity: the weight less the lift
    per unit mass, ``g (1 - L/W)`` [m/s^2] (docs/model.md, "Wing lift").
    """
    return gravity - strut * per_mass


def tire_load(strut, per_wheels):
    """Vertical load on one tire, eq. 2, ``F_R = (c ż + k z) / n`` [N].

    A tire cannot pull the runway up, so the load is clamped at zero (docs/model.md).
    strut: the strut force [N]; per_wheels: 1/n, the reciprocal of the number
    of main-gear wheels [-], taken once.
    """
    load = strut * per_wheels
    return load if load > 0.0 else 0.0


def static_tire_load(mass, gravity, wheels):
    """Static load on one tire, ``m g / n`` [N]: mass [kg], gravity [m/s^2]."""
    return mass * gravity / wheels


def unsprung_acceleration(strut, tire_load_, wheels, per_unsprung_mass, gravity):
    """``z̈_u`` of the two-mass gear, ``m_u z̈_u = m_u g + F_s - n F_R`` [m/s^2].

    The axles, wheels and brakes between strut and tires (docs/model.md,
    "The two-mass gear"; Milwitzky & Cook 1953). strut: F_s [N]; tire_load_:
    F_R on one tire [N]; wheels n [-]; per_unsprung_mass: 1/m_u, m_u the
    unsprung mass of all legs [1/kg], taken once; gravity [m/s^2].
    """
    return gravity + (strut - wheels * tire_load_) * per_unsprung_mass


def ramp_tire_load(time, peak_load, per_rise_time):
    """Vertical load on one tire rising linearly to its peak, then held [N].

    ``F_R = F_Vmax min(t / t_s, 1)``: the load history 14 CFR Part 23
    Appendix D (and CS-23 Appendix D) assumes for the spin-up drag, from NACA
    TN 863. time: since touchdown [s]; peak_load: F_Vmax [N]; per_rise_time:
    1/t_s [1/s], taken once.
    """
    fraction = time * per_rise_time
    return peak_load * (fraction if fraction < 1.0 else 1.0)
