"""Dormand-Prince 5(4), adaptive or fixed step, on lanes of landings.

The tableau, error estimate and step control follow scipy's RK45 and Hairer's
dopri5: local extrapolation (the 5th-order solution is kept), FSAL, an RMS
error norm scaled by ``atol + rtol max(|y_n|, |y_n+1|)``, and the step factor
``0.9 err^(-1/5)`` bounded to [0.2, 10]. No allocation in the step loop.

State lives in structure-of-arrays form, ``Y[component, lane]``: the stages
of all lanes are computed in loops over lanes that the compiler vectorises,
while step control is per lane (batch.py takes the common step of all lanes
in one vectorised pass, with the same expressions). ``integrate_landing`` is
the one-landing kernel (one lane, with a time history); batch.py drives many
lanes through the same functions, so both give the same results to the bit.
"""

import math

import numpy as np

from ._jit import inline, jit
from .lanes import lane_model
from .rhs import (
    FRICTION_ENERGY,
    ONE_MASS,
    RHS_INPUTS,
    TWO_MASS,
    UNSPRUNG,
    UNSPRUNG_RATE,
    WEAR,
    contact,
    friction_power,
    rates,
    state_rows,
    two_mass,
)
from .types import (
    HISTORY_COLUMNS,
    METHOD_FIXED,
    STATUS_FIXED_STEP_ERROR,
    STATUS_MAX_STEPS,
    STATUS_MIN_STEP,
    STATUS_NONFINITE,
    STATUS_OK,
)

# Dormand & Prince (1980), the tableau of scipy's RK45 (its nodes c_s are not
# needed: the landing's right-hand side does not depend on time). Row s of STAGES holds
# the weights a_sj of stage s; its last row is b, the 5th-order solution, whose
# derivative is stage 7 (FSAL: the next step's first stage).
A21 = 1 / 5
A31, A32 = 3 / 40, 9 / 40
A41, A42, A43 = 44 / 45, -56 / 15, 32 / 9
A51, A52, A53, A54 = 19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729
A61, A62, A63, A64, A65 = 9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656
B1, B3, B4, B5, B6 = 35 / 384, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84
STAGES = np.array(
    [
        [0, 0, 0, 0, 0, 0],
        [A21, 0, 0, 0, 0, 0],
        [A31, A32, 0, 0, 0, 0],
        [A41, A42, A43, 0, 0, 0],
        [A51, A52, A53, A54, 0, 0],
        [A61, A62, A63, A64, A65, 0],
        [B1, 0, B3, B4, B5, B6],
    ]
)
SOLUTION = 6  # the row of STAGES that gives y_n+1
# Error weights: 5th- minus 4th-order solution, per stage.
ERROR = np.array([-71 / 57600, 0, 71 / 16695, -71 / 1920, 17253 / 339200, -22 / 525, 1 / 40])
# Shampine's (1986) 4th-order dense output: y(t + θh) = y + h Σ_s K_s Σ_j P[s,j] θ^(j+1).
DENSE = np.array(
    [
        [1, -8048581381 / 2820520608, 8663915743 / 2820520608, -12715105075 / 11282082432],
        [0, 0, 0, 0],
        [
            0,
            131558114200 / 32700410799,
            -68118460800 / 10900136933,
            87487479700 / 32700410799,
        ],
        [
            0,
            -1754552775 / 470086768,
            14199869525 / 1410260304,
            -10690763975 / 1880347072,
        ],
        [
            0,
            127303824393 / 49829197408,
            -318862633887 / 49829197408,
            701980252875 / 199316789632,
        ],
        [0, -282668133 / 205662961, 2019193451 / 616988883, -1453857185 / 822651844],
        [0, 40617522 / 29380423, -110615467 / 29380423, 69997945 / 29380423],
    ]
)

SAFETY = 0.9
MIN_FACTOR = 0.2
MAX_FACTOR = 10.0
ERROR_EXPONENT = -1 / 5  # -1 / (order of the error estimator + 1)
# error_norms' fraction is exact to rounding for atol from this up: every row's
# squared scale is at least 2^-100, so that no product of up to 7 underflows.
FRACTION_ATOL_MIN = 2.0**-50  # 8.9e-16

SPINUP_SLIP = 0.01  # spin-up is the first time |λ| <= 0.01 (docs/output.md)
LOCATE_ITERATIONS = 60  # bisection on the dense output: 2^-60 of a step
# A peak's golden-section search on the dense output: 0.618^48 = 1e-10 of a step.
PEAK_ITERATIONS = 48
GOLDEN = (math.sqrt(5.0) - 1.0) / 2.0
# Whether a quantity still climbs at a step's end (or already falls at its
# start) is read on the dense output this fraction of the step inside it:
# small enough that a peak it misses lies within 1e-3 h of the node, where
# the peak exceeds the node's value by O((1e-3 h)^2), large enough to stay
# clear of rounding.
CLIMB_TEST = 1e-3


# Outcomes of one attempted step.
ACCEPT, REJECT, FAIL = 0, 1, 2

# Per-landing accumulators, a column per lane: stats (floats), counts
# (integers). Helpers take the whole array and the lane: a view per call costs
# more than the arithmetic it carries; lanes along the last axis let loops over
# lanes vectorise.
# The three peaks (F_R [N], |μ| [-], |F_x| [N]) are rows PEAK_LOAD + j, their
# values at the lane's last node rows LAST_LOAD + j, j = 0, 1, 2 (PEAKED).
PEAK_LOAD, PEAK_FRICTION, PEAK_DRAG = 0, 1, 2
SPINUP_TIME, PEAK_DRAG_TIME = 3, 4
LAST_LOAD, LAST_FRICTION, LAST_DRAG = 5, 6, 7
PEAKED = 3
REPORTED = 5  # rows 0-4 are results; the rest is bookkeeping
STATS = 8
STEPS, REJECTED, STATUS = 0, 1, 2
# Observables of the last evaluation, a column per lane (see rhs.rates).
OBS_LOAD, OBS_SLIP, OBS_MU = 0, 1, 2


@inline
def evaluate_lanes(S, speeds, p, out, observed, obs, first, stop, unsprung):
    """Derivatives at the states ``S[:, first:stop]`` into ``out``; observables too if ``observed``.

    The loop over lanes calls :func:`~.rhs.rates` on scalars: with no array
    passed per lane, it vectorises and needs no reference counting. Lanes
    that are idle compute on stale values, which is cheaper than asking.

    speeds: two rows of one value per lane, the touchdown speed v [m/s] and
    its reciprocal 1/v [s/m]. observed: a literal, true where the
    observables are read (at touchdown and at the end of a step, FSAL).
    unsprung: the kind of model (rhs.ONE_MASS or TWO_MASS: whether the state
    has the unsprung mass's rows).
    """
    for lane in range(first, stop):
        zu = S[UNSPRUNG, lane] if unsprung is not None else 0.0
        zudot = S[UNSPRUNG_RATE, lane] if unsprung is not None else 0.0
        d0, d1, d2, d3, d4, d5, d6, d7, load, slip, mu = rates(
            S[0, lane],
            S[1, lane],
            S[2, lane],
            S[3, lane],
            zu,
            zudot,
            speeds[0, lane],
            speeds[1, lane],
            lane_model(p, lane),
            unsprung,
        )
        out[0, lane] = d0
        out[1, lane] = d1
        out[2, lane] = d2
        out[3, lane] = d3
        out[4, lane] = d4
        out[5, lane] = d5
        if unsprung is not None:
            out[UNSPRUNG, lane] = d6
            out[UNSPRUNG_RATE, lane] = d7
        if observed:
            obs[OBS_LOAD, lane] = load
            obs[OBS_SLIP, lane] = slip
            obs[OBS_MU, lane] = mu


@inline
def stage_lanes(Y, K, h, stage, first, stop, out):
    """``out = Y + h Σ_j a_sj K_j`` in rows ``first:stop`` of every lane: stage ``stage``'s state.

    Called with a literal ``stage``: the sum over j unrolls, stays in a
    register and skips the zero weights (b_2 = 0), and the loop over lanes,
    innermost, vectorises.
    """
    for i in range(first, stop):
        for lane in range(Y.shape[1]):
            acc = STAGES[stage, 0] * K[0, i, lane]
            for j in range(1, stage):
                if STAGES[stage, j] != 0.0:
                    acc += STAGES[stage, j] * K[j, i, lane]
            out[i, lane] = Y[i, lane] + h[lane] * acc


@inline
def stage_inputs(Y, K, h, stage, rows, S):
    """Stage ``stage``'s state in the rows the right-hand side reads (of ``rows``) into ``S``."""
    stage_lanes(Y, K, h, stage, 0, RHS_INPUTS, S)
    stage_lanes(Y, K, h, stage, UNSPRUNG, rows, S)


@inline
def attempt_lanes(Y, Y_new, K, h, speeds, p, S, obs, unsprung):
    """Stages 2-7 of one step for every lane, ``K[0]`` known; ``Y_new`` the result.

    Written out so that each stage number is a constant where it is used.
    Stages 2-6 form only the rows the right-hand side reads.
    """
    lanes = Y.shape[1]
    rows = state_rows(unsprung)
    stage_inputs(Y, K, h, 1, rows, S)
    evaluate_lanes(S, speeds, p, K[1], False, obs, 0, lanes, unsprung)
    stage_inputs(Y, K, h, 2, rows, S)
    evaluate_lanes(S, speeds, p, K[2], False, obs, 0, lanes, unsprung)
    stage_inputs(Y, K, h, 3, rows, S)
    evaluate_lanes(S, speeds, p, K[3], False, obs, 0, lanes, unsprung)
    stage_inputs(Y, K, h, 4, rows, S)
    evaluate_lanes(S, speeds, p, K[4], False, obs, 0, lanes, unsprung)
    stage_inputs(Y, K, h, 5, rows, S)
    evaluate_lanes(S, speeds, p, K[5], False, obs, 0, lanes, unsprung)
    stage_lanes(Y, K, h, SOLUTION, 0, rows, Y_new)
    evaluate_lanes(Y_new, speeds, p, K[SOLUTION], True, obs, 0, lanes, unsprung)


@inline
def initial_step(Y, K, lane, speeds, p, s, S, obs, unsprung):
    """First step of the adaptive method (Hairer et al., II.4; scipy's choice).

    Uses ``S[:, lane]`` and ``K[1, :, lane]`` as scratch. Norms over the rows
    the error estimate weighs (:func:`error_norms`).
    """
    rows = state_rows(unsprung)
    d0 = 0.0
    d1 = 0.0
    for i in range(rows):
        if i != FRICTION_ENERGY:
            scale = s.atol + abs(Y[i, lane]) * s.rtol
            d0 += (Y[i, lane] / scale) ** 2
            d1 += (K[0, i, lane] / scale) ** 2
    d0 = math.sqrt(d0 / (rows - 1))
    d1 = math.sqrt(d1 / (rows - 1))
    h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    h0 = min(h0, s.duration)
    for i in range(rows):
        S[i, lane] = Y[i, lane] + h0 * K[0, i, lane]
    evaluate_lanes(S, speeds, p, K[1], False, obs, lane, lane + 1, unsprung)
    d2 = 0.0
    for i in range(rows):
        if i != FRICTION_ENERGY:
            scale = s.atol + abs(Y[i, lane]) * s.rtol
            d2 += ((K[1, i, lane] - K[0, i, lane]) / scale) ** 2
    d2 = math.sqrt(d2 / (rows - 1)) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = max(1e-6, h0 * 1e-3)
    else:
        h1 = (0.01 / max(d1, d2)) ** (1 / 5)
    return min(100 * h0, h1, s.duration)


@inline
def peak_values(load, mu):
    """The quantities whose peaks a landing reports: ``(F_R [N], |μ| [-], |F_x| [N])``."""
    return load, abs(mu), abs(mu) * load


@inline
def holds_peak(before, after, peak):
    """Whether a step from ``before`` to ``after`` may hold the running ``peak`` (scalars).

    Either it climbs to or past the peak (which may lie inside, or beyond, its
    end) or it starts at the peak and falls (the peak may lie just inside).
    Any other step ends at or below the peak (``before <= peak``) and leaves
    it: a larger value inside it would have to climb past the peak and fall
    back within the one step, so a peak level with an earlier one to within
    a step's change may be missed by that little.
    """
    return ((after > before) & (after >= peak)) | ((before == peak) & (after < before))


@inline
def peak_step(obs, lane, stats):
    """Whether the lane's step, its end observed in ``obs``, may hold any of its peaks."""
    load, friction, drag = peak_values(obs[OBS_LOAD, lane], obs[OBS_MU, lane])
    return (
        holds_peak(stats[LAST_LOAD, lane], load, stats[PEAK_LOAD, lane])
        | holds_peak(stats[LAST_FRICTION, lane], friction, stats[PEAK_FRICTION, lane])
        | holds_peak(stats[LAST_DRAG, lane], drag, stats[PEAK_DRAG, lane])
    )


@jit
def dense_peak_value(Y, K, lane, h, theta, speed, p, which, unsprung):
    """Peak quantity ``which`` (0 load, 1 friction, 2 drag) at ``t + θh`` on the dense output.

    Compiled once and called, not inlined at its five calls (record_peaks,
    locate_peak): inlined, it was a quarter to a third of a kernel's cold
    compile (the batched kernel's, spinup run's). The calls are rare, three
    a landing at the baseline: peaks are read only on steps that may hold one.
    """
    patch = dense_contact(Y, K, lane, h, theta, speed, lane_model(p, lane), unsprung)
    return peak_values(patch[1], patch[6])[which]


@inline
def locate_peak(Y, K, lane, h, speed, p, which, unsprung):
    """``(θ, value)`` of quantity ``which``'s largest value in the lane's step, θ in [0, 1].

    Golden-section search on the dense output (a peak of a step is one
    maximum: a smooth turn, or the kink where μ leaves its limit); the
    ends are the nodes, whose values the caller holds.
    """
    lo, hi = 0.0, 1.0
    x1 = hi - GOLDEN * (hi - lo)
    x2 = lo + GOLDEN * (hi - lo)
    f1 = dense_peak_value(Y, K, lane, h, x1, speed, p, which, unsprung)
    f2 = dense_peak_value(Y, K, lane, h, x2, speed, p, which, unsprung)
    for _ in range(PEAK_ITERATIONS):
        if f1 < f2:
            lo, x1, f1 = x1, x2, f2
            x2 = lo + GOLDEN * (hi - lo)
            f2 = dense_peak_value(Y, K, lane, h, x2, speed, p, which, unsprung)
        else:
            hi, x2, f2 = x2, x1, f1
            x1 = hi - GOLDEN * (hi - lo)
            f1 = dense_peak_value(Y, K, lane, h, x1, speed, p, which, unsprung)
    return (x1, f1) if f1 >= f2 else (x2, f2)


@jit
def record_peaks(Y, K, obs, lane, t, h, speed, p, stats, unsprung):
    """Fold the lane's step into its peaks, located on the dense output (before :func:`accept`).

    For each quantity whose peak the step may hold (:func:`holds_peak`), the
    dense output is read CLIMB_TEST of the step inside its end that moved:
    a step that climbs and still climbs at its end leaves the peak at its
    end, which the next step takes up, and a step that starts at the peak
    and falls from its start leaves the peak where it was. Only a step that
    turns inside is searched (:func:`locate_peak`). The peaks are then those
    of the continuous solution, wherever the steps fall. ``t`` [s] is the
    step's start. Every node's value is already within its peak, so the
    step's start needs no second look.
    """
    ends = peak_values(obs[OBS_LOAD, lane], obs[OBS_MU, lane])
    for which in range(PEAKED):
        before = stats[LAST_LOAD + which, lane]
        after = ends[which]
        peak = stats[PEAK_LOAD + which, lane]
        if not holds_peak(before, after, peak):
            continue
        if after > before:
            probe, edge = 1.0 - CLIMB_TEST, after
        else:
            probe, edge = CLIMB_TEST, before
        turns = dense_peak_value(Y, K, lane, h, probe, speed, p, which, unsprung) > edge
        theta, value = 1.0, after
        if turns:
            inside, found = locate_peak(Y, K, lane, h, speed, p, which, unsprung)
            if found > value:
                theta, value = inside, found
        if value > peak:
            stats[PEAK_LOAD + which, lane] = value
            if which == PEAK_DRAG - PEAK_LOAD:
                stats[PEAK_DRAG_TIME, lane] = t + theta * h


@inline
def last_node(obs, lane, stats):
    """Keep the quantities at the lane's newest node, which the next step starts from."""
    load, friction, drag = peak_values(obs[OBS_LOAD, lane], obs[OBS_MU, lane])
    stats[LAST_LOAD, lane] = load
    stats[LAST_FRICTION, lane] = friction
    stats[LAST_DRAG, lane] = drag


@jit
def begin(Y, K, obs, lane, speeds, sink_rate, omega0, p, s, stats, counts, S, unsprung):
    """Set up a landing at touchdown in ``lane``, at ``speeds[0, lane]``; return its first step.

    The step in [s]; speeds as :func:`evaluate_lanes` takes them.
    """
    for i in range(Y.shape[0]):
        Y[i, lane] = 0.0
    Y[1, lane] = sink_rate
    Y[2, lane] = omega0
    if unsprung is not None:
        Y[UNSPRUNG_RATE, lane] = sink_rate  # the unsprung mass lands with the aircraft
    evaluate_lanes(Y, speeds, p, K[0], True, obs, lane, lane + 1, unsprung)
    last_node(obs, lane, stats)
    for which in range(PEAKED):
        stats[PEAK_LOAD + which, lane] = stats[LAST_LOAD + which, lane]
    stats[PEAK_DRAG_TIME, lane] = 0.0
    stats[SPINUP_TIME, lane] = 0.0 if abs(obs[OBS_SLIP, lane]) <= SPINUP_SLIP else np.nan
    counts[STEPS, lane] = 0
    counts[REJECTED, lane] = 0
    counts[STATUS, lane] = STATUS_OK
    if s.method == METHOD_FIXED:
        return s.step
    h = initial_step(Y, K, lane, speeds, p, s, S, obs, unsprung)
    return min(max(h, s.min_step), s.max_step)


@inline
def row_error(K, i, lane):
    """Row ``i``'s 5th- minus 4th-order solution per unit of step, Σ_s ERROR_s K_s."""
    difference = ERROR[0] * K[0, i, lane]
    for j in range(1, 7):
        if ERROR[j] != 0.0:  # K_2's weight is zero
            difference += ERROR[j] * K[j, i, lane]
    return difference


@inline
def row_scale(Y, Y_new, i, lane, atol, rtol):
    """Row ``i``'s error scale ``atol + rtol max(|y_n|, |y_n+1|)`` [row's unit]."""
    return atol[lane] + rtol[lane] * max(abs(Y[i, lane]), abs(Y_new[i, lane]))


@inline
def error_norms(Y, Y_new, K, h, atol, rtol, err, check, unsprung):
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
                scale = row_scale(Y, Y_new, i, lane, atol, rtol)
                square = scale * scale
                # num/den + e^2/s^2 = (num s^2 + e^2 den) / (den s^2)
                num = num * square + difference * difference * den
                den *= square
        # A NaN fails these comparisons, too.
        exact = (atol[lane] >= FRACTION_ATOL_MIN) & (num < math.inf) & (den < math.inf)
        err[lane] = h[lane] * math.sqrt(num / (den * (rows - 1))) if exact else -math.inf
        far += 0 if exact else 1
    if far:
        for lane in range(Y.shape[1]):
            if err[lane] == -math.inf:
                err[lane] = divided_error_norm(Y, Y_new, K, h, atol, rtol, lane, rows)


@inline
def divided_error_norm(Y, Y_new, K, h, atol, rtol, lane, rows):
    """:func:`error_norms`' estimate of one lane, a division per row: for any scales."""
    sum_sq = 0.0
    for i in range(rows):
        if i != FRICTION_ENERGY:
            e = h[lane] * row_error(K, i, lane) / row_scale(Y, Y_new, i, lane, atol, rtol)
            sum_sq += e * e
    return math.sqrt(sum_sq / (rows - 1))


@inline
def reaches_max_step(err, h, max_step):
    """Whether a step of size ``h`` [s] with error ``err <= 1`` grows to ``max_step`` [s].

    The growth factor is cut to max_step whenever SAFETY err^(-1/5) >=
    max_step / h, i.e. err <= (SAFETY h / max_step)^5: that needs no pow,
    the costliest operation of the step, and at the paper's settings it is
    the common case. Needs MAX_FACTOR h >= max_step as well.
    """
    reach = SAFETY * h / max_step
    return (h * MAX_FACTOR >= max_step) & (err <= reach**5)


@inline
def control(err, finite, h, retried, s):
    """Judge a lane's attempted step: ``(outcome, next step [s], rejected, status)``.

    err: the lane's error estimate from :func:`error_norms`; finite: whether
    its new state and derivative are finite. ``rejected`` is 1 when the step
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
        if not retried and reaches_max_step(err, h, s.max_step):
            return ACCEPT, s.max_step, 0, STATUS_OK
        factor = MAX_FACTOR if err == 0.0 else min(MAX_FACTOR, SAFETY * err**ERROR_EXPONENT)
        if retried:
            factor = min(1.0, factor)  # no growth straight after a rejection
        return ACCEPT, min(h * factor, s.max_step), 0, STATUS_OK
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


@inline
def out_of_steps(steps, rejected, max_steps):
    """Whether a landing that has not ended has used its step budget (scalars)."""
    return steps + rejected >= max_steps


@inline
def dense_weights(theta):
    """The dense output's weights ``w_s(θ) = Σ_j P[s,j] θ^(j+1)``, s = 0..6 (Shampine)."""
    t2 = theta * theta
    t3 = t2 * theta
    t4 = t3 * theta
    return (
        DENSE[0, 0] * theta + DENSE[0, 1] * t2 + DENSE[0, 2] * t3 + DENSE[0, 3] * t4,
        DENSE[1, 0] * theta + DENSE[1, 1] * t2 + DENSE[1, 2] * t3 + DENSE[1, 3] * t4,
        DENSE[2, 0] * theta + DENSE[2, 1] * t2 + DENSE[2, 2] * t3 + DENSE[2, 3] * t4,
        DENSE[3, 0] * theta + DENSE[3, 1] * t2 + DENSE[3, 2] * t3 + DENSE[3, 3] * t4,
        DENSE[4, 0] * theta + DENSE[4, 1] * t2 + DENSE[4, 2] * t3 + DENSE[4, 3] * t4,
        DENSE[5, 0] * theta + DENSE[5, 1] * t2 + DENSE[5, 2] * t3 + DENSE[5, 3] * t4,
        DENSE[6, 0] * theta + DENSE[6, 1] * t2 + DENSE[6, 2] * t3 + DENSE[6, 3] * t4,
    )


@inline
def dense_row(Y, K, lane, h, weights, row):
    """Row ``row`` of the lane's state inside its last step, at the θ of ``weights``
    (:func:`dense_weights`): ``y + h Σ_s K_s w_s(θ)``."""
    acc = 0.0
    for st in range(7):
        acc += K[st, row, lane] * weights[st]
    return Y[row, lane] + h * acc


@jit
def contact_at(z, zdot, omega, bristle, zu, zudot, speed, p, unsprung):
    """:func:`~.rhs.contact` for a model of kind ``unsprung``, off the vectorised paths
    (the peak and spin-up searches, the history).

    Compiled once per kind of model rather than inlined at each, and on
    scalars only: an array argument would cost two atomic reference counts a
    call.
    """
    return contact(z, zdot, omega, bristle, zu, zudot, speed, 1.0 / speed, p, unsprung)


@inline
def dense_contact(Y, K, lane, h, theta, speed, p, unsprung):
    """:func:`contact_at` of the lane's state at ``t + θh`` on the dense output,
    forming only the rows the right-hand side reads."""
    w = dense_weights(theta)
    zu = dense_row(Y, K, lane, h, w, UNSPRUNG) if unsprung is not None else 0.0
    zudot = dense_row(Y, K, lane, h, w, UNSPRUNG_RATE) if unsprung is not None else 0.0
    return contact_at(
        dense_row(Y, K, lane, h, w, 0),
        dense_row(Y, K, lane, h, w, 1),
        dense_row(Y, K, lane, h, w, 2),
        dense_row(Y, K, lane, h, w, 3),
        zu,
        zudot,
        speed,
        p,
        unsprung,
    )


@inline
def locate_spinup(Y, K, lane, h, speed, p, unsprung):
    """θ in (0, 1] where |λ| first falls to SPINUP_SLIP within the step (bisection)."""
    lo, hi = 0.0, 1.0
    q = lane_model(p, lane)
    for _ in range(LOCATE_ITERATIONS):
        mid = 0.5 * (lo + hi)
        if abs(dense_contact(Y, K, lane, h, mid, speed, q, unsprung)[4]) <= SPINUP_SLIP:
            hi = mid
        else:
            lo = mid
    return hi


@inline
def spinup_crossed(spinup_time, slip):
    """Whether a step ending at slip ratio ``slip`` [-] is the first to reach |λ| <= SPINUP_SLIP.

    spinup_time [s]: the lane's spin-up time so far, NaN before spin-up.
    Scalars only: with arrays, numba would count references in every lane.
    """
    return np.isnan(spinup_time) & (abs(slip) <= SPINUP_SLIP)


@jit
def record_spinup(Y, K, lane, t, h, speed, p, stats, unsprung):
    """Locate the spin-up inside the lane's step, before :func:`accept` moves on."""
    stats[SPINUP_TIME, lane] = t + h * locate_spinup(Y, K, lane, h, speed, p, unsprung)


@inline
def accept(Y, Y_new, K, obs, lane, stats, counts):
    """Take the lane's step: ``Y = Y_new``, and its end the lane's last node.

    Straight-line on purpose, and the spin-up search kept out of it: numba
    counts references to every array an inlined helper takes, and only
    simple control flow lets it drop those atomic counts again. With the
    bisection loop inside, they cost more than the whole step.
    """
    counts[STEPS, lane] += 1
    last_node(obs, lane, stats)
    for i in range(Y.shape[0]):
        Y[i, lane] = Y_new[i, lane]
        K[0, i, lane] = K[SOLUTION, i, lane]


@inline
def record_row(history, row, t, Y, speed, p, unsprung):
    """Write the observables of lane 0 at time ``t``; grows by doubling."""
    if row >= history.shape[0]:
        grown = np.empty((2 * history.shape[0] + 16, history.shape[1]))
        grown[: history.shape[0]] = history
        history = grown
    zu = Y[UNSPRUNG, 0] if unsprung is not None else 0.0
    zudot = Y[UNSPRUNG_RATE, 0] if unsprung is not None else 0.0
    strut, load, radius, vr, slip, dbristle, mu, _ = contact_at(
        Y[0, 0], Y[1, 0], Y[2, 0], Y[3, 0], zu, zudot, speed, p, unsprung
    )
    history[row, 0] = t
    history[row, 1] = load
    history[row, 2] = mu * load
    history[row, 3] = slip
    history[row, 4] = mu
    history[row, 5] = Y[2, 0]
    history[row, 6] = radius
    history[row, 7] = Y[WEAR, 0]
    # The strut's own compression: of the aircraft against the unsprung mass
    # (rows zero but under vertical_load = "tire").
    history[row, 8] = Y[0, 0] - zu
    history[row, 9] = Y[1, 0] - zudot
    history[row, 10] = Y[3, 0]
    history[row, 11] = friction_power(mu * load, vr)
    history[row, 12] = load * (1.0 / p.tire_stiffness)  # δ = F_R / k_t (eq. 5)
    return history


@jit
def land(p, s, speed, sink_rate, omega0, record, abort, unsprung):
    """Integrate one landing from touchdown to ``s.duration``: :func:`integrate_landing`.

    unsprung: the kind of model ``p`` is (rhs.ONE_MASS or TWO_MASS), passed
    as a constant by the kernel of that kind.
    p: :class:`~.types.LandingModel`; s: :class:`~.types.SolverSettings`;
    speed v [m/s]; sink_rate ż(0) [m/s]; omega0 ω(0) [rad/s]; record: keep the
    time history of the accepted steps; abort: a one-element int64 array that
    another thread sets non-zero to stop the integration at the next step
    (the results are then incomplete, and the caller discards them).

    Returns ``(stats, counts, history, state)``: stats = (peak_load [N],
    peak_friction [-], peak_drag [N], spinup_time [s], peak_drag_time [s]),
    counts = (steps, rejected_steps, status), history with the columns of
    :data:`~.types.HISTORY_COLUMNS` (no rows unless record), state the final
    ``(z, ż, ω, z̃, V_N, E_f, z_u, ż_u)``. Peaks and the spin-up time are located on
    the dense output; the spin-up time is NaN if |λ| never falls to 0.01.
    """
    size = state_rows(unsprung)
    Y = np.empty((size, 1))
    Y_new = np.empty((size, 1))
    S = np.empty((size, 1))
    K = np.empty((7, size, 1))
    obs = np.empty((3, 1))
    h = np.empty(1)
    speeds = np.empty((2, 1))
    speeds[0, 0] = speed
    speeds[1, 0] = 1.0 / speed
    atol = np.full(1, s.atol)
    rtol = np.full(1, s.rtol)
    err = np.empty(1)
    check = np.empty(1)
    stats = np.empty((STATS, 1))
    counts = np.zeros((3, 1), dtype=np.int64)
    capacity = int(min(s.duration / min(s.max_step, s.step), 1e6)) + 2 if record else 0
    history = np.empty((capacity, len(HISTORY_COLUMNS)))
    rows = 0

    h[0] = begin(Y, K, obs, 0, speeds, sink_rate, omega0, p, s, stats, counts, S, unsprung)
    t = 0.0
    if record:
        history = record_row(history, rows, t, Y, speed, p, unsprung)
        rows += 1
    retried = False
    while t < s.duration:
        if abort[0] != 0:
            break
        last = t + h[0] >= s.duration
        if last:
            h[0] = s.duration - t
        attempt_lanes(Y, Y_new, K, h, speeds, p, S, obs, unsprung)
        error_norms(Y, Y_new, K, h, atol, rtol, err, check, unsprung)
        outcome, h_next, rejected, status = control(
            err[0], math.isfinite(check[0]), h[0], retried, s
        )
        tally(counts, 0, rejected, status)
        if outcome == FAIL:
            break
        retried = outcome == REJECT
        if outcome == ACCEPT:
            if spinup_crossed(stats[SPINUP_TIME, 0], obs[OBS_SLIP, 0]):
                record_spinup(Y, K, 0, t, h[0], speed, p, stats, unsprung)
            if peak_step(obs, 0, stats):
                record_peaks(Y, K, obs, 0, t, h[0], speed, p, stats, unsprung)
            t = s.duration if last else t + h[0]
            accept(Y, Y_new, K, obs, 0, stats, counts)
            if record:
                history = record_row(history, rows, t, Y, speed, p, unsprung)
                rows += 1
        h[0] = h_next
        if t < s.duration and out_of_steps(counts[STEPS, 0], counts[REJECTED, 0], s.max_steps):
            counts[STATUS, 0] = STATUS_MAX_STEPS
            break
    return stats[:REPORTED, 0].copy(), counts[:, 0].copy(), history[:rows], Y[:, 0].copy()


# One compiled kernel per kind of model: each passes its kind to land as a
# constant, for which numba compiles land with the other kind's code removed
# (rhs.ONE_MASS). A caller from Python could not pass the kind so.
@jit
def integrate_landing(p, s, speed, sink_rate, omega0, record, abort):
    """:func:`land` for a one-mass model (a :class:`~.types.LandingModel`)."""
    return land(p, s, speed, sink_rate, omega0, record, abort, ONE_MASS)


@jit
def integrate_landing_two_mass(p, s, speed, sink_rate, omega0, record, abort):
    """:func:`land` for the two-mass gear (a :class:`~.types.TwoMassModel`)."""
    return land(p, s, speed, sink_rate, omega0, record, abort, TWO_MASS)


def landing_kernel(p):
    """The one-landing kernel for model ``p``, called as :func:`land` without ``unsprung``."""
    return integrate_landing_two_mass if two_mass(p) else integrate_landing
