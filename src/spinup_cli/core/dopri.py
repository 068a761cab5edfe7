"""Dormand-Prince 5(4) for one landing, adaptive or fixed step.

The tableau, error estimate and step control follow scipy's RK45 and Hairer's
dopri5: local extrapolation (the 5th-order solution is kept), FSAL, an RMS
error norm scaled by ``atol + rtol max(|y_n|, |y_n+1|)``, and the step factor
``0.9 err^(-1/5)`` bounded to [0.2, 10]. No allocation in the step loop.
"""

import math

import numpy as np

from ._jit import jit
from .rhs import STATE_SIZE, contact, rates
from .types import HISTORY_COLUMNS, METHOD_FIXED, STATUS_MIN_STEP, STATUS_NONFINITE, STATUS_OK

# Dormand & Prince (1980), the tableau of scipy's RK45.
C2, C3, C4, C5 = 1 / 5, 3 / 10, 4 / 5, 8 / 9
A21 = 1 / 5
A31, A32 = 3 / 40, 9 / 40
A41, A42, A43 = 44 / 45, -56 / 15, 32 / 9
A51, A52, A53, A54 = 19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729
A61, A62, A63, A64, A65 = 9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656
B1, B3, B4, B5, B6 = 35 / 384, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84
# Error weights: 5th- minus 4th-order solution, per stage (stage 7 is FSAL).
E1, E3, E4, E5, E6, E7 = (
    -71 / 57600,
    71 / 16695,
    -71 / 1920,
    17253 / 339200,
    -22 / 525,
    1 / 40,
)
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


@jit
def evaluate(y, speed, p, out):
    """Write the state derivatives at ``y`` into ``out``."""
    d0, d1, d2, d3, d4 = rates(y[0], y[1], y[2], y[3], speed, p)
    out[0] = d0
    out[1] = d1
    out[2] = d2
    out[3] = d3
    out[4] = d4


@jit
def slip_at(y, speed, p):
    """Slip ratio λ [-] of state ``y``."""
    return contact(y[0], y[1], y[2], y[3], speed, p)[4]


@jit
def rms_norm(x, scale):
    total = 0.0
    for i in range(STATE_SIZE):
        total += (x[i] / scale[i]) ** 2
    return math.sqrt(total / STATE_SIZE)


@jit
def initial_step(y, f, speed, p, s, scratch, f1):
    """First step of the adaptive method (Hairer et al., II.4; scipy's choice)."""
    for i in range(STATE_SIZE):
        scratch[i] = s.atol + abs(y[i]) * s.rtol
    d0 = rms_norm(y, scratch)
    d1 = rms_norm(f, scratch)
    h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    h0 = min(h0, s.duration)
    scale = scratch.copy()
    for i in range(STATE_SIZE):
        scratch[i] = y[i] + h0 * f[i]
    evaluate(scratch, speed, p, f1)
    for i in range(STATE_SIZE):
        scratch[i] = f1[i] - f[i]
    d2 = rms_norm(scratch, scale) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = max(1e-6, h0 * 1e-3)
    else:
        h1 = (0.01 / max(d1, d2)) ** (1 / 5)
    return min(100 * h0, h1, s.duration)


@jit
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


@jit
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


@jit
def record_row(history, row, t, y, speed, p):
    """Append the observables of state ``y`` at time ``t``; grows by doubling."""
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

    Returns ``(status, wear [N s], spinup_time [s], peak_load [N],
    peak_friction [-], steps, rejected_steps, t_end [s], history)``; history
    has the columns of :data:`~.types.HISTORY_COLUMNS` (no rows unless record).
    Peaks are taken over the accepted steps; the spin-up time is located on the
    dense output, NaN if |λ| never falls to 0.01.
    """
    n = STATE_SIZE
    y = np.zeros(n)
    y[1] = sink_rate
    y[2] = omega0
    y_new = np.empty(n)
    stage = np.empty(n)
    scale = np.empty(n)
    K = np.empty((7, n))
    history = np.empty(
        (int(min(s.duration / s.max_step, 1e6)) + 2 if record else 0, len(HISTORY_COLUMNS))
    )
    rows = 0

    t = 0.0
    evaluate(y, speed, p, K[0])
    strut, load, radius, vr, slip, dbristle, mu = contact(y[0], y[1], y[2], y[3], speed, p)
    peak_load = load
    peak_friction = abs(mu)
    spinup_time = 0.0 if abs(slip) <= SPINUP_SLIP else np.nan
    if record:
        history = record_row(history, rows, t, y, speed, p)
        rows += 1

    fixed = s.method == METHOD_FIXED
    if fixed:
        h = s.step
    else:
        h = min(max(initial_step(y, K[0], speed, p, s, stage, K[1]), s.min_step), s.max_step)
    steps = 0
    rejected = 0
    status = STATUS_OK
    rejected_now = False

    while t < s.duration:
        last = t + h >= s.duration
        if last:
            h = s.duration - t
        for i in range(n):
            stage[i] = y[i] + h * A21 * K[0, i]
        evaluate(stage, speed, p, K[1])
        for i in range(n):
            stage[i] = y[i] + h * (A31 * K[0, i] + A32 * K[1, i])
        evaluate(stage, speed, p, K[2])
        for i in range(n):
            stage[i] = y[i] + h * (A41 * K[0, i] + A42 * K[1, i] + A43 * K[2, i])
        evaluate(stage, speed, p, K[3])
        for i in range(n):
            stage[i] = y[i] + h * (A51 * K[0, i] + A52 * K[1, i] + A53 * K[2, i] + A54 * K[3, i])
        evaluate(stage, speed, p, K[4])
        for i in range(n):
            stage[i] = y[i] + h * (
                A61 * K[0, i] + A62 * K[1, i] + A63 * K[2, i] + A64 * K[3, i] + A65 * K[4, i]
            )
        evaluate(stage, speed, p, K[5])
        for i in range(n):
            y_new[i] = y[i] + h * (
                B1 * K[0, i] + B3 * K[2, i] + B4 * K[3, i] + B5 * K[4, i] + B6 * K[5, i]
            )
        evaluate(y_new, speed, p, K[6])  # FSAL: the next step's first stage

        finite = True
        for i in range(n):
            if not (math.isfinite(y_new[i]) and math.isfinite(K[6, i])):
                finite = False
        if fixed:
            if not finite:
                status = STATUS_NONFINITE
                break
            factor = 1.0
        else:
            for i in range(n):
                err_i = h * (
                    E1 * K[0, i]
                    + E3 * K[2, i]
                    + E4 * K[3, i]
                    + E5 * K[4, i]
                    + E6 * K[5, i]
                    + E7 * K[6, i]
                )
                scale[i] = s.atol + s.rtol * max(abs(y[i]), abs(y_new[i]))
                stage[i] = err_i
            err = rms_norm(stage, scale) if finite else np.inf
            if not err <= 1.0:
                # Rejected: shrink, and give up once the floor is reached.
                rejected += 1
                rejected_now = True
                if h <= s.min_step:
                    status = STATUS_MIN_STEP if finite else STATUS_NONFINITE
                    break
                shrink = MIN_FACTOR if not finite else max(MIN_FACTOR, SAFETY * err**ERROR_EXPONENT)
                h = max(h * shrink, s.min_step)
                continue
            factor = MAX_FACTOR if err == 0.0 else min(MAX_FACTOR, SAFETY * err**ERROR_EXPONENT)
            if rejected_now:
                factor = min(1.0, factor)
            rejected_now = False

        # Accepted.
        steps += 1
        slip_new = slip_at(y_new, speed, p)
        if np.isnan(spinup_time) and abs(slip_new) <= SPINUP_SLIP:
            spinup_time = t + h * locate_spinup(y, K, h, speed, p, stage)
        t = s.duration if last else t + h
        for i in range(n):
            y[i] = y_new[i]
            K[0, i] = K[6, i]
        strut, load, radius, vr, slip, dbristle, mu = contact(y[0], y[1], y[2], y[3], speed, p)
        peak_load = max(peak_load, load)
        peak_friction = max(peak_friction, abs(mu))
        if record:
            history = record_row(history, rows, t, y, speed, p)
            rows += 1
        if not fixed:
            h = min(h * factor, s.max_step)

    return (
        status,
        y[4],
        spinup_time,
        peak_load,
        peak_friction,
        steps,
        rejected,
        t,
        history[:rows],
    )


@jit
def integrate_points(p, s, speeds, sink_rates, omega0s, real_out, int_out):
    """Integrate many landings in compiled code (no Python call per landing).

    speeds, sink_rates, omega0s: 1-D arrays of equal length n. Writes
    ``real_out[:, :4] = wear, spinup_time, peak_load, peak_friction`` and
    ``int_out[:, :3] = steps, rejected_steps, status``.
    """
    for k in range(speeds.shape[0]):
        status, wear, spin, pl, pf, steps, rej, _, _ = integrate_landing(
            p, s, speeds[k], sink_rates[k], omega0s[k], False
        )
        real_out[k, 0] = wear
        real_out[k, 1] = spin
        real_out[k, 2] = pl
        real_out[k, 3] = pf
        int_out[k, 0] = steps
        int_out[k, 1] = rej
        int_out[k, 2] = status
