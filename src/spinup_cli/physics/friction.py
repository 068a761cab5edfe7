"""Lumped LuGre tire friction (docs/model.md eqs. 11, 13-15)."""

import math

from .elementary import exp_fraction


def stribeck_fraction(slip_vel, mu_coulomb, mu_static, per_stribeck_velocity):
    """``(n, d)`` [-, -] with the Stribeck curve ``g(v_r) = n / d`` (:func:`stribeck`).

    The bristle rate (eq. 14) divides by g: as a fraction, its division and
    the exponential's are one (elementary.exp_fraction). per_stribeck_velocity:
    1/v_s [s/m], taken once.
    """
    # elementary's exponential, not math.exp: it lets the kernels vectorise over lanes.
    n, d = exp_fraction(-math.sqrt(abs(slip_vel) * per_stribeck_velocity))
    return mu_coulomb * d + (mu_static - mu_coulomb) * n, d


def stribeck(slip_vel, mu_coulomb, mu_static, stribeck_velocity):
    """Stribeck curve ``g(v_r) = μ_C + (μ_S - μ_C) exp(-|v_r / v_s|^0.5)`` [-].

    slip_vel [m/s], stribeck_velocity [m/s].
    """
    n, d = stribeck_fraction(slip_vel, mu_coulomb, mu_static, 1.0 / stribeck_velocity)
    return n / d


def bristle_rate(slip_vel, bristle, sigma0, stribeck_numerator, stribeck_denominator):
    """``dz̃/dt = v_r - σ0 |v_r| z̃ / g(v_r)`` [m/s], g given as the fraction
    ``stribeck_numerator / stribeck_denominator`` (:func:`stribeck_fraction`).

    slip_vel [m/s], bristle: the internal state z̃ [m], sigma0 [1/m].
    """
    return slip_vel - sigma0 * abs(slip_vel) * bristle * stribeck_denominator / stribeck_numerator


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
