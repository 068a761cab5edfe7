"""Energy of the spin-up: the friction's heat, the wheel's kinetic energy, and
wear from dissipated energy (docs/model.md, "Loads and energy").

The drag F_x = μ F_R does work F_x v on the aircraft. The part F_x r_e ω
spins the wheel up (``I ω dω/dt``, eqs. 21-22); the rest, ``F_x v_r``, slides
the tread over the runway and turns into heat at the contact patch.
"""


def friction_power(friction_force, slip_velocity):
    """Power dissipated at the contact patch, ``F_x v_r`` [W].

    friction_force F_x [N], slip_velocity v_r [m/s] (eq. 10).
    """
    return friction_force * slip_velocity


def wheel_energy(inertia, final_speed, initial_speed):
    """Kinetic energy the wheel gained, ``½ I (ω(T)² − ω(0)²)`` [J].

    inertia I [kg m^2], wheel speeds ω [rad/s]; numbers or numpy arrays.
    """
    return 0.5 * inertia * (final_speed * final_speed - initial_speed * initial_speed)


def energy_wear_volume(friction_energy, energy_wear_coefficient):
    """Wear volume proportional to the frictional energy [m^3].

    Abrasion of rubber grows with the energy dissipated in sliding (Schallamach
    1958; Grosch 1996, "abrasion against frictional energy"): ``V = k_E E_f``,
    friction_energy E_f [J], energy_wear_coefficient k_E [m^3/J].
    """
    return energy_wear_coefficient * friction_energy


def rubber_mass(volume, tread_density):
    """Mass of tread worn away [kg]: a wear volume [m^3] times the tread's density [kg/m^3]."""
    return tread_density * volume
