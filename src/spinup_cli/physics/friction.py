"""Lumped LuGre tire friction (docs/model.md eqs. 11, 13-15)."""

import math

from .elementary import exp


def stribeck(slip_vel, mu_coulomb, mu_static, stribeck_velocity):
    """Stribeck curve ``g(v_r) = μ_C + (μ_S - μ_C) exp(-|v_r / v_s|^0.5)`` [-].

    slip_vel [m/s], stribeck_velocity [m/s].
    """
    # elementary.exp, not math.exp: it lets the kernels vectorise over lanes.
    return mu_coulomb + (mu_static - mu_coulomb) * exp(
        -math.sqrt(abs(slip_vel) * (1.0 / stribeck_velocity))
    )


def bristle_rate(slip_vel, bristle, sigma0, stribeck_value):
    """``dz̃/dt = v_r - σ0 |v_r| z̃ / g(v_r)`` [m/s].

    slip_vel [m/s], bristle: the internal state z̃ [m], sigma0 [1/m].
    """
    return slip_vel - sigma0 * abs(slip_vel) * bristle / stribeck_value


def friction_coefficient(bristle, bristle_rate_, slip_vel, sigma0, sigma1, sigma2, limit):
    """``μ = σ0 z̃ + σ1 dz̃/dt + σ2 v_r``, saturated at ``|μ| <= limit`` [-].

    sigma0 [1/m], sigma1 [s/m], sigma2 [s/m]; limit: the friction limit of the
    model switch ``friction_limit`` (``math.inf`` for "none"). The paper's μ
    "saturated at a maximum value of 1.0" (docs/model.md, item 5).
    """
    mu = sigma0 * bristle + sigma1 * bristle_rate_ + sigma2 * slip_vel
    if mu > limit:
        return limit
    if mu < -limit:
        return -limit
    return mu


def steady_state_coefficient(slip_vel, sigma2, mu_coulomb, mu_static, stribeck_velocity):
    """μ of the lumped model once ``dz̃/dt = 0``: ``g(v_r) sgn(v_r) + σ2 v_r`` [-].

    With ``dz̃/dt = 0`` the bristle sits at ``z̃ = g sgn(v_r) / σ0``, so σ0
    cancels. The curve of the paper's Fig. 3 (μ against slip), slip_vel [m/s].
    """
    g = stribeck(slip_vel, mu_coulomb, mu_static, stribeck_velocity)
    sign = 1.0 if slip_vel > 0.0 else (-1.0 if slip_vel < 0.0 else 0.0)
    return g * sign + sigma2 * slip_vel
