"""Dormand-Prince 5(4) for many landings advanced together.

One landing alone is bound by the latency of its chain of right-hand-side
evaluations. Here a batch of lanes, each a landing with its own time, step,
accept/reject and failure, goes through every stage together, so that the
chains of different lanes overlap in the processor. A lane that finishes or
fails is refilled with the next landing at once. Each lane runs the helpers of
the one-landing kernel (dopri.py) in the same order, so its results are those
of ``integrate_landing`` to the bit, whatever the batch width.
"""

import numpy as np

from ._jit import jit
from .dopri import (
    ACCEPT,
    FAIL,
    REJECT,
    SOLUTION,
    STATUS,
    accept,
    begin,
    control,
    evaluate,
    stage_state,
)
from .rhs import STATE_SIZE

DEFAULT_WIDTH = 8  # lanes; see `make bench` for the choice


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
    y = np.empty((lanes, STATE_SIZE))
    y_new = np.empty((lanes, STATE_SIZE))
    scratch = np.empty((lanes, STATE_SIZE))
    K = np.empty((lanes, 7, STATE_SIZE))
    stats = np.empty((lanes, 3))
    counts = np.zeros((lanes, 3), dtype=np.int64)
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
                t[lane] = 0.0
                retried[lane] = False
                h[lane] = begin(
                    y[lane],
                    K[lane],
                    speeds[queued],
                    sink_rates[queued],
                    omega0s[queued],
                    p,
                    solvers[solver_of[queued]],
                    stats[lane],
                    counts[lane],
                    scratch[lane],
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
        for stage in range(1, SOLUTION + 1):
            for lane in range(lanes):
                k = point[lane]
                if k >= 0:
                    target = y_new[lane] if stage == SOLUTION else scratch[lane]
                    stage_state(y[lane], K[lane], h[lane], stage, target)
                    evaluate(target, speeds[k], p, K[lane, stage])
        for lane in range(lanes):
            k = point[lane]
            if k < 0:
                continue
            s = solvers[solver_of[k]]
            outcome, h_next = control(
                y[lane],
                y_new[lane],
                K[lane],
                h[lane],
                retried[lane],
                s,
                counts[lane],
                scratch[lane],
            )
            finished = outcome == FAIL
            if not finished:
                retried[lane] = outcome == REJECT
                if outcome == ACCEPT:
                    accept(
                        y[lane],
                        y_new[lane],
                        K[lane],
                        t[lane],
                        h[lane],
                        speeds[k],
                        p,
                        stats[lane],
                        counts[lane],
                        scratch[lane],
                    )
                    t[lane] = s.duration if last[lane] else t[lane] + h[lane]
                    finished = not t[lane] < s.duration
                h[lane] = h_next
            if finished:
                real_out[k, 0] = y[lane, 4]
                real_out[k, 1] = stats[lane, 2]
                real_out[k, 2] = stats[lane, 0]
                real_out[k, 3] = stats[lane, 1]
                int_out[k, 0] = counts[lane, 0]
                int_out[k, 1] = counts[lane, 1]
                int_out[k, 2] = counts[lane, STATUS]
                point[lane] = -1
                active -= 1
