"""Dormand-Prince 5(4) for many landings advanced together.

One landing alone is bound by the latency of its chain of right-hand-side
evaluations. Here a batch of lanes, each a landing with its own time, step,
accept/reject and failure, goes through every stage together in loops over
lanes that the compiler vectorises. A lane that finishes or fails takes the
next landing at once. The lanes run the functions of the one-landing kernel
(dopri.py) in the same order, so each result is that of ``integrate_landing``
to the bit, whatever the batch width.
"""

import math

import numpy as np

from ._jit import jit
from .dopri import (
    ACCEPT,
    FAIL,
    PEAK_FRICTION,
    PEAK_LOAD,
    REJECT,
    SPINUP_TIME,
    STATUS,
    accept,
    attempt_lanes,
    begin,
    control,
    error_norms,
    record_spinup,
    spinup_crossed,
    tally,
)
from .rhs import STATE_SIZE

DEFAULT_WIDTH = 32  # lanes; `make bench` measures the choice


@jit
def integrate_points(p, solvers, solver_of, speeds, sink_rates, omega0s, real_out, int_out, width):
    """Integrate landings ``k = 0..n-1`` in batches of ``width`` lanes.

    solvers: a tuple of :class:`~.types.SolverSettings`; landing k uses
    ``solvers[solver_of[k]]``, so fixed-step and adaptive lanes, or lanes of
    different tolerances, can run side by side (a sweep passes one).
    speeds [m/s], sink_rates [m/s], omega0s [rad/s]: 1-D arrays of length n.
    Writes ``real_out[k] = (wear, spinup_time, peak_load, peak_friction)`` and
    ``int_out[k] = (steps, rejected_steps, status)``.
    """
    n = speeds.shape[0]
    lanes = max(1, min(width, n))
    Y = np.zeros((STATE_SIZE, lanes))
    Y_new = np.zeros((STATE_SIZE, lanes))
    S = np.zeros((STATE_SIZE, lanes))
    K = np.zeros((7, STATE_SIZE, lanes))
    obs = np.zeros((3, lanes))
    stats = np.zeros((lanes, 3))
    counts = np.zeros((lanes, 3), dtype=np.int64)
    lane_speed = np.ones(lanes)
    lane_atol = np.ones(lanes)
    lane_rtol = np.ones(lanes)
    err = np.zeros(lanes)
    check = np.zeros(lanes)
    t = np.zeros(lanes)
    h = np.zeros(lanes)
    last = np.zeros(lanes, dtype=np.bool_)
    retried = np.zeros(lanes, dtype=np.bool_)
    point = np.full(lanes, -1, dtype=np.int64)

    queued = 0
    active = 0
    while True:
        # Refill: every idle lane takes the next landing in line.
        for lane in range(lanes):
            if point[lane] < 0 and queued < n:
                point[lane] = queued
                lane_speed[lane] = speeds[queued]
                lane_atol[lane] = solvers[solver_of[queued]].atol
                lane_rtol[lane] = solvers[solver_of[queued]].rtol
                t[lane] = 0.0
                retried[lane] = False
                h[lane] = begin(
                    Y,
                    K,
                    obs,
                    lane,
                    lane_speed,
                    sink_rates[queued],
                    omega0s[queued],
                    p,
                    solvers[solver_of[queued]],
                    stats,
                    counts,
                    S,
                )
                queued += 1
                active += 1
        if active == 0:
            break
        for lane in range(lanes):
            if point[lane] >= 0:
                duration = solvers[solver_of[point[lane]]].duration
                last[lane] = t[lane] + h[lane] >= duration
                if last[lane]:
                    h[lane] = duration - t[lane]
        attempt_lanes(Y, Y_new, K, h, lane_speed, p, S, obs)
        error_norms(Y, Y_new, K, h, lane_atol, lane_rtol, err, check)
        for lane in range(lanes):
            k = point[lane]
            if k < 0:
                continue
            s = solvers[solver_of[k]]
            outcome, h_next, rejected, status = control(
                err[lane], math.isfinite(check[lane]), h[lane], retried[lane], s
            )
            tally(counts, lane, rejected, status)
            finished = outcome == FAIL
            if not finished:
                retried[lane] = outcome == REJECT
                if outcome == ACCEPT:
                    if spinup_crossed(stats, obs, lane):
                        record_spinup(Y, K, lane, t[lane], h[lane], lane_speed[lane], p, stats, S)
                    accept(Y, Y_new, K, obs, lane, stats, counts)
                    t[lane] = s.duration if last[lane] else t[lane] + h[lane]
                    finished = not t[lane] < s.duration
                h[lane] = h_next
            if finished:
                real_out[k, 0] = Y[4, lane]
                real_out[k, 1] = stats[lane, SPINUP_TIME]
                real_out[k, 2] = stats[lane, PEAK_LOAD]
                real_out[k, 3] = stats[lane, PEAK_FRICTION]
                int_out[k, 0] = counts[lane, 0]
                int_out[k, 1] = counts[lane, 1]
                int_out[k, 2] = counts[lane, STATUS]
                point[lane] = -1
                active -= 1
