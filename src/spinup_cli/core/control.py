"""Step control: the error norm of a step, and whether to accept it and the next step's size.

As scipy's RK45 and Hairer's dopri5: an RMS error norm scaled by
``atol_i + rtol max(|y_n|, |y_n+1|)``, and the step factor
``0.9 err^(-1/5)`` bounded to [0.2, 10]. The absolute tolerance of each
row is [solver] atol in units of the row's natural size (docs/model.md,
"Tolerances"): the bristle deflection's is atol / σ0, since z̃ is of order
μ / σ0 (eq. 14); every other row's is atol in its SI unit. An adaptive
step is also held to a tenth of the period of the bristles' stick
oscillation against the wheel (:func:`stick_step`), the model's fastest
motion, which the embedded estimate does not see where the slip velocity's
sign change bends the right-hand side.
"""

import math

import numpy as np

from ._jit import inline, llvm_inline
from .layout import ACCEPT, FAIL, REJECT, REJECTED, STATUS
from .rhs import (
    BRISTLE,
    FRICTION_ENERGY,
    state_rows,
)
from .tableau import ERROR, SOLUTION
from .types import (
    METHOD_FIXED,
    STATUS_FIXED_STEP_ERROR,
    STATUS_MIN_STEP,
    STATUS_NONFINITE,
    STATUS_OK,
)

SAFETY = 0.9


MIN_FACTOR = 0.2


MAX_FACTOR = 10.0


ERROR_EXPONENT = -1 / 5  # -1 / (order of the error estimator + 1)


# error_norms' fraction is exact to rounding for atol from this up: every row's
# squared scale is at least 2^-100, so that no product of up to 7 underflows.
FRACTION_ATOL_MIN = 2.0**-50  # 8.9e-16


@inline
def row_error(K, i, lane):
    """Row ``i``'s 5th- minus 4th-order solution per unit of step, Σ_s ERROR_s K_s."""
    difference = ERROR[0] * K[0, i, lane]
    for j in range(1, 7):
        if ERROR[j] != 0.0:  # K_2's weight is zero
            difference += ERROR[j] * K[j, i, lane]
    return difference


@llvm_inline
def row_atol(i, atol, bristle_atol):
    """Row ``i``'s absolute tolerance [row's unit]: the bristle row's, or every other's."""
    return bristle_atol if i == BRISTLE else atol


@llvm_inline
def bristle_tolerance(atol, sigma0):
    """The bristle row's absolute tolerance ``atol / σ0`` [m] (σ0 [1/m]): z̃'s
    natural size is μ / σ0, so that atol weighs it as it weighs a row of
    order one; σ0 = 1 (the paper's) leaves atol as it is, to the bit."""
    return atol / sigma0


@inline
def row_scale(Y, Y_new, i, lane, atol, rtol, bristle_atol):
    """Row ``i``'s error scale ``atol_i + rtol max(|y_n|, |y_n+1|)`` [row's unit]."""
    a = row_atol(i, atol[lane], bristle_atol[lane])
    return a + rtol[lane] * max(abs(Y[i, lane]), abs(Y_new[i, lane]))


@inline
def error_norms(Y, Y_new, K, h, atol, rtol, bristle_atol, err, check, unsprung):
    """Every lane's RMS error estimate into ``err``, and ``check`` for finiteness.

    ``check[lane]`` sums the new state and its derivative: it is finite only if
    all of them are (NaN and inf propagate). The error weighs the rows the
    model integrates (:func:`~.rhs.state_rows`) but the friction energy E_f
    (rhs.py). One loop over lanes, the rows (a constant) and stages unrolled
    inside it.

    The sum of (e_i / s_i)^2 over the rows is built as one fraction, num/den,
    so that a lane divides once a step rather than once a row: the divider is
    a vector core's slowest unit, and with a division per row this loop alone
    issued as many as the step's six evaluations. From FRACTION_ATOL_MIN up
    den, a product of squared scales, cannot underflow, and an overflow
    leaves inf; a lane with a smaller atol, an infinite product or a NaN is
    computed again a division per row (:func:`divided_error_norm`).
    """
    rows = state_rows(unsprung)
    far = 0
    for lane in range(Y.shape[1]):
        total = 0.0
        for i in range(rows):
            total += Y_new[i, lane] + K[SOLUTION, i, lane]
        check[lane] = total
        num = 0.0
        den = 1.0
        for i in range(rows):
            if i != FRICTION_ENERGY:
                difference = row_error(K, i, lane)
                scale = row_scale(Y, Y_new, i, lane, atol, rtol, bristle_atol)
                square = scale * scale
                # num/den + e^2/s^2 = (num s^2 + e^2 den) / (den s^2)
                num = num * square + difference * difference * den
                den *= square
        # A NaN fails these comparisons, too.
        least = min(atol[lane], bristle_atol[lane])
        exact = (least >= FRACTION_ATOL_MIN) & (num < math.inf) & (den < math.inf)
        err[lane] = h[lane] * math.sqrt(num / (den * (rows - 1))) if exact else -math.inf
        far += 0 if exact else 1
    if far:
        for lane in range(Y.shape[1]):
            if err[lane] == -math.inf:
                err[lane] = divided_error_norm(Y, Y_new, K, h, atol, rtol, bristle_atol, lane, rows)


@inline
def divided_error_norm(Y, Y_new, K, h, atol, rtol, bristle_atol, lane, rows):
    """:func:`error_norms`' estimate of one lane, a division per row: for any scales."""
    sum_sq = 0.0
    for i in range(rows):
        if i != FRICTION_ENERGY:
            scale = row_scale(Y, Y_new, i, lane, atol, rtol, bristle_atol)
            e = h[lane] * row_error(K, i, lane) / scale
            sum_sq += e * e
    return math.sqrt(sum_sq / (rows - 1))


# Steps per period of the bristles' stick oscillation (stick_step): at ten,
# the dense output across the stick's kink keeps the peak drag of
# docs/model.md's Appendix D case to 0.4 % of its closed form (1 ms steps
# overshot it by 3 %).
STICK_STEPS = 10.0


@llvm_inline
def stick_step(load, p):
    """The longest adaptive step [s] under the load ``load`` [N per tire]: a
    tenth of the period ``2π / ω_b`` of the bristles' stick oscillation
    against the wheel, ``ω_b = R sqrt(σ0 F_R / I)`` (eqs. 14-15 and 21
    linearised at v_r = 0; docs/model.md, "Tolerances"). Infinite for an
    unloaded tire. p: the lane's model (numbers). At the paper's σ0 = 1 it is
    several times max_step, which then bounds the step alone, to the bit."""
    rate = p.tire_radius * math.sqrt(p.sigma0 * load * p.per_inertia)
    return (2.0 * math.pi / STICK_STEPS) / rate


@llvm_inline
def step_limit(max_step, load, p):
    """The adaptive step's bound [s]: [solver] max_step, or :func:`stick_step`
    where it binds (:func:`stick_binds`, the one test every pass makes)."""
    return min(stick_step(load, p), max_step) if stick_binds(max_step, load, p) else max_step


@llvm_inline
def stick_binds(max_step, load, p):
    """Whether :func:`stick_step` is below ``max_step`` [s] under ``load`` [N],
    ``(ω_b max_step)^2 > (2π / STICK_STEPS)^2``: by products alone, so that a
    vectorised pass that takes max_step where it does not bind needs no
    square root or division."""
    reach = p.tire_radius * max_step
    return p.sigma0 * load * p.per_inertia * reach * reach > (2.0 * math.pi / STICK_STEPS) ** 2


@llvm_inline
def reaches_max_step(err, h, max_step):
    """Whether a step of size ``h`` [s] with error ``err <= 1`` grows to ``max_step`` [s].

    The growth factor is cut to max_step whenever SAFETY err^(-1/5) >=
    max_step / h, i.e. err <= (SAFETY h / max_step)^5: that needs no pow,
    the costliest operation of the step, and at the paper's settings it is
    the common case. Needs MAX_FACTOR h >= max_step as well.
    """
    reach = SAFETY * h / max_step
    return (h * MAX_FACTOR >= max_step) & (err <= reach**5)


@llvm_inline
def control(err, finite, h, retried, s, max_step):
    """Judge a lane's attempted step: ``(outcome, next step [s], rejected, status)``.

    err: the lane's error estimate from :func:`error_norms`; finite: whether
    its new state and derivative are finite; max_step: the adaptive step's
    bound [s] (:func:`step_limit`). ``rejected`` is 1 when the step
    counts as rejected, ``status`` a failure code or STATUS_OK; :func:`tally`
    books both. Scalars only, so that numba adds no reference counting here.
    """
    if s.method == METHOD_FIXED:
        # The embedded estimate costs nothing more: a fixed step that cannot
        # meet the tolerances gives numbers no one should trust, so it fails.
        if not finite:
            return FAIL, h, 0, STATUS_NONFINITE
        if not err <= 1.0:
            return FAIL, h, 0, STATUS_FIXED_STEP_ERROR
        return ACCEPT, h, 0, STATUS_OK
    if not finite:
        err = np.inf
    if err <= 1.0:
        if not retried and reaches_max_step(err, h, max_step):
            return ACCEPT, max_step, 0, STATUS_OK
        factor = MAX_FACTOR if err == 0.0 else min(MAX_FACTOR, SAFETY * err**ERROR_EXPONENT)
        if retried:
            factor = min(1.0, factor)  # no growth straight after a rejection
        return ACCEPT, min(h * factor, max_step), 0, STATUS_OK
    if h <= s.min_step:
        return FAIL, h, 1, STATUS_MIN_STEP if finite else STATUS_NONFINITE
    shrink = max(MIN_FACTOR, SAFETY * err**ERROR_EXPONENT) if finite else MIN_FACTOR
    return REJECT, max(h * shrink, s.min_step), 1, STATUS_OK


@inline
def tally(counts, lane, rejected, status):
    """Book what :func:`control` judged into the lane's counts."""
    counts[REJECTED, lane] += rejected
    if status != STATUS_OK:
        counts[STATUS, lane] = status


@llvm_inline
def out_of_steps(steps, rejected, max_steps):
    """Whether a landing that has not ended has used its step budget (scalars)."""
    return steps + rejected >= max_steps
