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

from ._jit import inline, jit
from .control import (
    bristle_tolerance,
    control,
    error_norms,
    out_of_steps,
    reaches_max_step,
    step_limit,
    stick_binds,
    tally,
)
from .dopri import accept, begin, node_extremes, record_events, step_events, write_results
from .events import peak_values
from .lanes import lane_model, lane_storage, store_lane
from .layout import (
    ACCEPT,
    COUNTS,
    FAIL,
    LAST_DRAG,
    LAST_FRICTION,
    LAST_LOAD,
    LAST_SLIP,
    LEAST_WHEEL_SPEED,
    OBS_LOAD,
    OBS_MU,
    OBS_SLIP,
    PEAK_STROKE,
    REJECT,
    REJECTED,
    STATS,
    STATUS,
    STEPS,
)
from .outputs import IntSlot
from .rhs import ONE_MASS, TWO_MASS, state_rows, two_mass
from .stages import attempt_lanes
from .tableau import SOLUTION
from .types import METHOD_FIXED, STATUS_MAX_STEPS, SolverSettings


@inline
def take_plain_steps(
    Y,
    Y_new,
    K,
    obs,
    err,
    check,
    h,
    t,
    last,
    retried,
    point,
    plain,
    lane_fixed,
    lane_max_step,
    lane_max_steps,
    stats,
    counts,
    rows,
    P,
    unsprung,
):
    """Take, in one vectorised pass, every lane's step that needs no decision.

    A plain step is accepted and is not the last, crosses no spin-up, may
    hold no peak (:func:`~.events.peak_step`) nor the strut's largest
    compression (:func:`~.events.strut_turns`), leaves
    the step size at max_step (fixed step: at h, within the tolerances) and
    leaves steps in the lane's budget: what
    :func:`~.control.control` and :func:`~.dopri.accept` would do, computed by
    the same expressions, as selects. At the paper's settings nearly every
    step is plain; ``plain[lane]`` tells the scalar pass to skip the lane.
    Returns how many busy lanes are not plain: when none, there is no
    scalar pass. rows: how many rows of the state the model integrates.
    """
    lanes = Y.shape[1]
    others = 0
    for lane in range(lanes):
        fixed = lane_fixed[lane]
        # max_step bounds the step unless the stick's does (control.step_limit).
        free = ~stick_binds(lane_max_step[lane], obs[OBS_LOAD, lane], lane_model(P, lane))
        grows = (~retried[lane]) & free & reaches_max_step(err[lane], h[lane], lane_max_step[lane])
        crossing, peaked, turns = step_events(Y, Y_new, obs, lane, stats, unsprung)
        spent = counts[STEPS, lane] + 1  # with this step
        budget = ~out_of_steps(spent, counts[REJECTED, lane], lane_max_steps[lane])
        plain[lane] = (
            (point[lane] >= 0)
            & (~last[lane])
            & math.isfinite(check[lane])
            & (~crossing)
            & (~peaked)
            & (~turns)
            & ((fixed & (err[lane] <= 1.0)) | ((~fixed) & grows))
            & budget
        )
        others += (point[lane] >= 0) & (~plain[lane])
    for lane in range(lanes):
        # What dopri.accept folds in: the node's compression and wheel speed.
        take = plain[lane]
        stroke, least = node_extremes(Y_new, lane, stats, unsprung)
        stats[PEAK_STROKE, lane] = stroke if take else stats[PEAK_STROKE, lane]
        stats[LEAST_WHEEL_SPEED, lane] = least if take else stats[LEAST_WHEEL_SPEED, lane]
    for i in range(rows):
        for lane in range(lanes):
            take = plain[lane]
            Y[i, lane] = Y_new[i, lane] if take else Y[i, lane]
            K[0, i, lane] = K[SOLUTION, i, lane] if take else K[0, i, lane]
    for lane in range(lanes):
        # A plain step holds no peak (peak_step): only its end becomes the last node.
        take = plain[lane]
        load, friction, drag = peak_values(obs[OBS_LOAD, lane], obs[OBS_MU, lane])
        stats[LAST_LOAD, lane] = load if take else stats[LAST_LOAD, lane]
        stats[LAST_FRICTION, lane] = friction if take else stats[LAST_FRICTION, lane]
        stats[LAST_DRAG, lane] = drag if take else stats[LAST_DRAG, lane]
        stats[LAST_SLIP, lane] = obs[OBS_SLIP, lane] if take else stats[LAST_SLIP, lane]
        counts[STEPS, lane] += 1 if take else 0
        t[lane] = t[lane] + h[lane] if take else t[lane]
        grown = h[lane] if lane_fixed[lane] else lane_max_step[lane]
        h[lane] = grown if take else h[lane]
    return others


@inline
def settings_at(solvers, k):
    """Row ``k`` of the table of solver settings, as :class:`~.types.SolverSettings`."""
    r = solvers[k]
    return SolverSettings(
        r.method, r.duration, r.rtol, r.atol, r.min_step, r.max_step, r.step, r.max_steps
    )


@jit
def land_points(
    p, solvers, solver_of, speeds, sink_rates, omega0s, real_out, int_out, width, abort, unsprung
):
    """Integrate landings ``k = 0..n-1`` in batches of ``width`` lanes: :func:`integrate_points`.

    unsprung: the kind of model ``p`` is (rhs.ONE_MASS or TWO_MASS), passed
    as a constant by the kernel of that kind.

    p: a :class:`~.types.LandingModel`; a float field may be an array of n
    values, one per landing (:mod:`.lanes`).
    solvers: a table of solver settings (:func:`~.types.solver_table`); landing k
    uses row ``solver_of[k]``, so fixed-step and adaptive lanes, or lanes of
    different tolerances, can run side by side (a sweep passes one).
    speeds [m/s], sink_rates [m/s], omega0s [rad/s]: 1-D arrays of length n.
    Writes ``real_out[k]``, the landing's results in the slots of
    :class:`~.outputs.RealSlot` (:func:`~.dopri.write_results`), and
    ``int_out[k]``, its steps, rejected steps and status in those of
    :class:`~.outputs.IntSlot`. abort: a one-element
    int64 array; another thread sets it non-zero to stop at the next step,
    the outputs then incomplete (the caller discards them).
    """
    n = speeds.shape[0]
    lanes = max(1, min(width, n))
    # The rows the model integrates only: two more for every model would
    # take the stages of 64 lanes out of a 32 KiB L1 cache.
    rows = state_rows(unsprung)
    Y = np.zeros((rows, lanes))
    Y_new = np.zeros((rows, lanes))
    S = np.zeros((rows, lanes))
    K = np.zeros((7, rows, lanes))
    obs = np.zeros((3, lanes))
    stats = np.zeros((STATS, lanes))
    counts = np.zeros((COUNTS, lanes), dtype=np.int64)
    # The solver settings of each lane's landing, as arrays the vectorised
    # passes can read.
    lane_speed = np.ones((2, lanes))  # v [m/s] and 1/v [s/m] (stages.evaluate_lanes)
    lane_atol = np.ones(lanes)
    lane_rtol = np.ones(lanes)
    lane_bristle_atol = np.ones(lanes)
    lane_duration = np.zeros(lanes)
    lane_max_step = np.ones(lanes)
    lane_max_steps = np.ones(lanes, dtype=np.int64)
    lane_fixed = np.zeros(lanes, dtype=np.bool_)
    err = np.zeros(lanes)
    check = np.zeros(lanes)
    t = np.zeros(lanes)
    h = np.zeros(lanes)
    last = np.zeros(lanes, dtype=np.bool_)
    retried = np.zeros(lanes, dtype=np.bool_)
    plain = np.zeros(lanes, dtype=np.bool_)
    point = np.full(lanes, -1, dtype=np.int64)
    # The model each lane runs: p itself, unless p varies by landing.
    P = lane_storage(p, lanes)

    queued = 0
    active = 0
    while True:
        if abort[0] != 0:
            break
        if active < lanes and queued < n:
            # Refill: every idle lane takes the next landing in line.
            for lane in range(lanes):
                if point[lane] < 0 and queued < n:
                    s = settings_at(solvers, solver_of[queued])
                    point[lane] = queued
                    store_lane(P, p, queued, lane)
                    lane_speed[0, lane] = speeds[queued]
                    lane_speed[1, lane] = 1.0 / speeds[queued]
                    lane_atol[lane] = s.atol
                    lane_bristle_atol[lane] = bristle_tolerance(s.atol, lane_model(P, lane).sigma0)
                    lane_rtol[lane] = s.rtol
                    lane_duration[lane] = s.duration
                    lane_max_step[lane] = s.max_step
                    lane_max_steps[lane] = s.max_steps
                    lane_fixed[lane] = s.method == METHOD_FIXED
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
                        P,
                        s,
                        stats,
                        counts,
                        S,
                        unsprung,
                    )
                    queued += 1
                    active += 1
        if active == 0:
            break
        # Idle lanes compute too, on stale values: cheaper than asking.
        for lane in range(lanes):
            ends = t[lane] + h[lane] >= lane_duration[lane]
            last[lane] = ends
            h[lane] = lane_duration[lane] - t[lane] if ends else h[lane]
        attempt_lanes(Y, Y_new, K, h, lane_speed, P, S, obs, unsprung)
        error_norms(Y, Y_new, K, h, lane_atol, lane_rtol, lane_bristle_atol, err, check, unsprung)
        if not take_plain_steps(
            Y,
            Y_new,
            K,
            obs,
            err,
            check,
            h,
            t,
            last,
            retried,
            point,
            plain,
            lane_fixed,
            lane_max_step,
            lane_max_steps,
            stats,
            counts,
            rows,
            P,
            unsprung,
        ):
            continue
        # The rest, lane by lane: rejections, failures, spin-up, last steps.
        for lane in range(lanes):
            k = point[lane]
            if k < 0 or plain[lane]:
                continue
            s = settings_at(solvers, solver_of[k])
            limit = step_limit(s.max_step, obs[OBS_LOAD, lane], lane_model(P, lane))
            outcome, h_next, rejected, status = control(
                err[lane], math.isfinite(check[lane]), h[lane], retried[lane], s, limit
            )
            tally(counts, lane, rejected, status)
            finished = outcome == FAIL
            if not finished:
                retried[lane] = outcome == REJECT
                if outcome == ACCEPT:
                    record_events(
                        Y,
                        Y_new,
                        K,
                        obs,
                        lane,
                        t[lane],
                        h[lane],
                        lane_speed[0, lane],
                        P,
                        stats,
                        unsprung,
                    )
                    t[lane] = s.duration if last[lane] else t[lane] + h[lane]
                    accept(Y, Y_new, K, obs, lane, stats, counts, unsprung)
                    finished = not t[lane] < s.duration
                h[lane] = h_next
                if not finished and out_of_steps(
                    counts[STEPS, lane], counts[REJECTED, lane], s.max_steps
                ):
                    counts[STATUS, lane] = STATUS_MAX_STEPS
                    finished = True
            if finished:
                write_results(real_out, k, Y, stats, lane)
                int_out[k, IntSlot.STEPS] = counts[STEPS, lane]
                int_out[k, IntSlot.REJECTED_STEPS] = counts[REJECTED, lane]
                int_out[k, IntSlot.STATUS] = counts[STATUS, lane]
                point[lane] = -1
                active -= 1


# One compiled kernel per kind of model, as dopri.integrate_landing.
@jit
def integrate_points(
    p, solvers, solver_of, speeds, sink_rates, omega0s, real_out, int_out, width, abort
):
    """:func:`land_points` for a one-mass model (a :class:`~.types.LandingModel`)."""
    land_points(
        p,
        solvers,
        solver_of,
        speeds,
        sink_rates,
        omega0s,
        real_out,
        int_out,
        width,
        abort,
        ONE_MASS,
    )


@jit
def integrate_points_two_mass(
    p, solvers, solver_of, speeds, sink_rates, omega0s, real_out, int_out, width, abort
):
    """:func:`land_points` for the two-mass gear (a :class:`~.types.TwoMassModel`)."""
    land_points(
        p,
        solvers,
        solver_of,
        speeds,
        sink_rates,
        omega0s,
        real_out,
        int_out,
        width,
        abort,
        TWO_MASS,
    )


def points_kernel(p):
    """The batched kernel for model ``p``, called as :func:`land_points` without ``unsprung``."""
    return integrate_points_two_mass if two_mass(p) else integrate_points
