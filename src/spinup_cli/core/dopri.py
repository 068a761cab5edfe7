"""Dormand-Prince 5(4) for one landing, adaptive or fixed step.

The tableau, error estimate and step control follow scipy's RK45 and Hairer's
dopri5: local extrapolation (the 5th-order solution is kept), FSAL, an RMS
error norm scaled by ``atol + rtol max(|y_n|, |y_n+1|)``, and the step factor
``0.9 err^(-1/5)`` bounded to [0.2, 10]. No allocation in the step loop.
"""

import math

import numpy as np

from ._jit import inline, jit
from .rhs import STATE_SIZE, contact, rates
from .types import HISTORY_COLUMNS, METHOD_FIXED, STATUS_MIN_STEP, STATUS_NONFINITE, STATUS_OK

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

SPINUP_SLIP = 0.01  # spin-up is the first time |λ| <= 0.01 (INTERFACE.md)
LOCATE_ITERATIONS = 60  # bisection on the dense output: 2^-60 of a step


# Outcomes of one attempted step.
ACCEPT, REJECT, FAIL = 0, 1, 2

# Per-landing accumulators, one small array each so that a batch keeps a row
# per lane: STATS (floats) and COUNTS (integers).
PEAK_LOAD, PEAK_FRICTION, SPINUP_TIME = 0, 1, 2
STEPS, REJECTED, STATUS = 0, 1, 2


@inline
def evaluate(y, speed, p, out):
    """Write the state derivatives at ``y`` into ``out``."""
    d0, d1, d2, d3, d4 = rates(y[0], y[1], y[2], y[3], speed, p)
    out[0] = d0
    out[1] = d1
    out[2] = d2
    out[3] = d3
    out[4] = d4


@inline
def slip_at(y, speed, p):
    """Slip ratio λ [-] of state ``y``."""
    return contact(y[0], y[1], y[2], y[3], speed, p)[4]


@inline
def rms_norm(x, scale):
    total = 0.0
    for i in range(STATE_SIZE):
        total += (x[i] / scale[i]) ** 2
    return math.sqrt(total / STATE_SIZE)


@inline
def stage_state(y, K, h, stage, out):
    """``out = y + h Σ_j a_sj K_j``: the state at which stage ``stage`` is evaluated."""
    for i in range(STATE_SIZE):
        acc = 0.0
        for j in range(stage):
            acc += STAGES[stage, j] * K[j, i]
        out[i] = y[i] + h * acc


@inline
def initial_step(y, f, speed, p, s, scratch, f1):
    """First step of the adaptive method (Hairer et al., II.4; scipy's choice)."""
    for i in range(STATE_SIZE):
        scratch[i] = s.atol + abs(y[i]) * s.rtol
    d0 = rms_norm(y, scratch)
    d1 = rms_norm(f, scratch)
    h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    h0 = min(h0, s.duration)
    for i in range(STATE_SIZE):
        f1[i] = y[i] + h0 * f[i]
    evaluate(f1, speed, p, f1)
    total = 0.0
    for i in range(STATE_SIZE):
        total += ((f1[i] - f[i]) / scratch[i]) ** 2
    d2 = math.sqrt(total / STATE_SIZE) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = max(1e-6, h0 * 1e-3)
    else:
        h1 = (0.01 / max(d1, d2)) ** (1 / 5)
    return min(100 * h0, h1, s.duration)


@inline
def dense_state(y, K, h, theta, out):
    """State at ``t + θh`` inside the last step, from Shampine's interpolant."""
    t2 = theta * theta
    t3 = t2 * theta
    t4 = t3 * theta
    for i in range(STATE_SIZE):
        acc = 0.0
        for st in range(7):
            w = DENSE[st, 0] * theta + DENSE[st, 1] * t2 + DENSE[st, 2] * t3 + DENSE[st, 3] * t4
            acc += K[st, i] * w
        out[i] = y[i] + h * acc


@inline
def locate_spinup(y, K, h, speed, p, scratch):
    """θ in (0, 1] where |λ| first falls to SPINUP_SLIP within the step (bisection)."""
    lo, hi = 0.0, 1.0
    for _ in range(LOCATE_ITERATIONS):
        mid = 0.5 * (lo + hi)
        dense_state(y, K, h, mid, scratch)
        if abs(slip_at(scratch, speed, p)) <= SPINUP_SLIP:
            hi = mid
        else:
            lo = mid
    return hi


@inline
def observe(y, speed, p, stats):
    """Fold the peaks of state ``y`` into ``stats``; return its slip ratio λ [-]."""
    _, load, _, _, slip, _, mu = contact(y[0], y[1], y[2], y[3], speed, p)
    stats[PEAK_LOAD] = max(stats[PEAK_LOAD], load)
    stats[PEAK_FRICTION] = max(stats[PEAK_FRICTION], abs(mu))
    return slip


@inline
def begin(y, K, speed, sink_rate, omega0, p, s, stats, counts, scratch):
    """Set up a landing at touchdown; return the first step [s]."""
    for i in range(STATE_SIZE):
        y[i] = 0.0
    y[1] = sink_rate
    y[2] = omega0
    evaluate(y, speed, p, K[0])
    stats[PEAK_LOAD] = -np.inf
    stats[PEAK_FRICTION] = -np.inf
    slip = observe(y, speed, p, stats)
    stats[SPINUP_TIME] = 0.0 if abs(slip) <= SPINUP_SLIP else np.nan
    counts[STEPS] = 0
    counts[REJECTED] = 0
    counts[STATUS] = STATUS_OK
    if s.method == METHOD_FIXED:
        return s.step
    h = initial_step(y, K[0], speed, p, s, scratch, K[1])
    return min(max(h, s.min_step), s.max_step)


@inline
def attempt(y, y_new, K, h, speed, p, scratch):
    """Stages 2-7 of one step from ``y`` with ``K[0]`` known; ``y_new`` is the result."""
    for stage in range(1, SOLUTION):
        stage_state(y, K, h, stage, scratch)
        evaluate(scratch, speed, p, K[stage])
    stage_state(y, K, h, SOLUTION, y_new)
    evaluate(y_new, speed, p, K[SOLUTION])


@inline
def control(y, y_new, K, h, retried, s, counts, scratch):
    """Judge an attempted step: ``(outcome, next step [s])``; marks failures in counts."""
    finite = True
    for i in range(STATE_SIZE):
        if not (math.isfinite(y_new[i]) and math.isfinite(K[SOLUTION, i])):
            finite = False
    if s.method == METHOD_FIXED:
        if finite:
            return ACCEPT, h
        counts[STATUS] = STATUS_NONFINITE
        return FAIL, h
    err = np.inf
    if finite:
        for i in range(STATE_SIZE):
            acc = 0.0
            for j in range(7):
                acc += ERROR[j] * K[j, i]
            scratch[i] = h * acc / (s.atol + s.rtol * max(abs(y[i]), abs(y_new[i])))
        total = 0.0
        for i in range(STATE_SIZE):
            total += scratch[i] * scratch[i]
        err = math.sqrt(total / STATE_SIZE)
    if err <= 1.0:
        factor = MAX_FACTOR if err == 0.0 else min(MAX_FACTOR, SAFETY * err**ERROR_EXPONENT)
        if retried:
            factor = min(1.0, factor)  # no growth straight after a rejection
        return ACCEPT, min(h * factor, s.max_step)
    counts[REJECTED] += 1
    if h <= s.min_step:
        counts[STATUS] = STATUS_MIN_STEP if finite else STATUS_NONFINITE
        return FAIL, h
    shrink = max(MIN_FACTOR, SAFETY * err**ERROR_EXPONENT) if finite else MIN_FACTOR
    return REJECT, max(h * shrink, s.min_step)


@inline
def accept(y, y_new, K, t, h, speed, p, stats, counts, scratch):
    """Take the step: peaks, spin-up on the dense output, FSAL; y becomes y_new."""
    counts[STEPS] += 1
    slip = observe(y_new, speed, p, stats)
    if np.isnan(stats[SPINUP_TIME]) and abs(slip) <= SPINUP_SLIP:
        stats[SPINUP_TIME] = t + h * locate_spinup(y, K, h, speed, p, scratch)
    for i in range(STATE_SIZE):
        y[i] = y_new[i]
        K[0, i] = K[SOLUTION, i]


@inline
def record_row(history, row, t, y, speed, p):
    """Write the observables of state ``y`` at time ``t``; grows by doubling."""
    if row >= history.shape[0]:
        grown = np.empty((2 * history.shape[0] + 16, history.shape[1]))
        grown[: history.shape[0]] = history
        history = grown
    strut, load, radius, vr, slip, dbristle, mu = contact(y[0], y[1], y[2], y[3], speed, p)
    history[row, 0] = t
    history[row, 1] = load
    history[row, 2] = mu * load
    history[row, 3] = slip
    history[row, 4] = mu
    history[row, 5] = y[2]
    history[row, 6] = radius
    history[row, 7] = y[4]
    history[row, 8] = y[0]
    history[row, 9] = y[1]
    history[row, 10] = y[3]
    return history


@jit
def integrate_landing(p, s, speed, sink_rate, omega0, record):
    """Integrate one landing from touchdown to ``s.duration``.

    p: :class:`~.types.LandingModel`; s: :class:`~.types.SolverSettings`;
    speed v [m/s]; sink_rate ż(0) [m/s]; omega0 ω(0) [rad/s]; record: keep the
    time history of the accepted steps.

    Returns ``(stats, counts, history)``: stats = (peak_load [N], peak_friction
    [-], spinup_time [s]), counts = (steps, rejected_steps, status), history
    with the columns of :data:`~.types.HISTORY_COLUMNS` (no rows unless
    record). Peaks are over the accepted steps; the spin-up time is located on
    the dense output, NaN if |λ| never falls to 0.01. The wear is ``y[4]``,
    returned as the fourth element.
    """
    y = np.empty(STATE_SIZE)
    y_new = np.empty(STATE_SIZE)
    scratch = np.empty(STATE_SIZE)
    K = np.empty((7, STATE_SIZE))
    stats = np.empty(3)
    counts = np.zeros(3, dtype=np.int64)
    capacity = int(min(s.duration / min(s.max_step, s.step), 1e6)) + 2 if record else 0
    history = np.empty((capacity, len(HISTORY_COLUMNS)))
    rows = 0

    h = begin(y, K, speed, sink_rate, omega0, p, s, stats, counts, scratch)
    t = 0.0
    if record:
        history = record_row(history, rows, t, y, speed, p)
        rows += 1
    retried = False
    while t < s.duration:
        last = t + h >= s.duration
        if last:
            h = s.duration - t
        attempt(y, y_new, K, h, speed, p, scratch)
        outcome, h_next = control(y, y_new, K, h, retried, s, counts, scratch)
        if outcome == FAIL:
            break
        retried = outcome == REJECT
        if outcome == ACCEPT:
            accept(y, y_new, K, t, h, speed, p, stats, counts, scratch)
            t = s.duration if last else t + h
            if record:
                history = record_row(history, rows, t, y, speed, p)
                rows += 1
        h = h_next
    return stats, counts, history[:rows], y[4]
