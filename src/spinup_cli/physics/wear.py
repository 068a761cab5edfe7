"""Archard wear of the skid (docs/model.md eqs. 23-26)."""

#: The integrand of the model switch ``wear_slip``: F_R |λ|, F_R λ, F_R max(λ, 0).
WEAR_SLIP_MODES = ("abs", "signed", "positive")


def wear_rate(load, slip, mode):
    """Rate of the normalized wear ``dV_N/dt`` [N], eqs. 23-26.

    load: F_R [N]; slip: λ [-]; mode: index into :data:`WEAR_SLIP_MODES`.
    """
    if mode == 0:
        return load * abs(slip)
    if mode == 1:
        return load * slip
    return load * slip if slip > 0.0 else 0.0


def wear_volume(normalized_wear, speed, wear_coefficient, hardness):
    """Archard volume ``V = K/H ∫ F_R |λ| v dt`` [m^3].

    v is constant over the run, so the volume is ``K/H · v · V_N``.
    normalized_wear V_N [N s], speed [m/s], wear_coefficient K [-], hardness H [Pa].
    """
    return wear_coefficient / hardness * speed * normalized_wear
