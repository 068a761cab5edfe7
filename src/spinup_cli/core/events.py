"""Events located on the dense output: the spin-up time and the peaks (docs/model.md, "Peaks").

The spin-up time is found by bisection where the slip ratio first enters
the band |λ| <= :data:`SPINUP_SLIP`, from whichever edge the step starts
beyond: a step may cross the band whole (λ from above +0.01 to below
-0.01), which its ends alone would not show. A peak of the load, the
friction, the drag or the strut's compression is found by golden section
inside the step that climbs past it.
"""

import math

import numpy as np

from ._jit import inline, jit, llvm_inline
from .dense import dense_contact, dense_strut
from .lanes import lane_model
from .layout import (
    LAST_DRAG,
    LAST_FRICTION,
    LAST_LOAD,
    LAST_SLIP,
    OBS_LOAD,
    OBS_MU,
    OBS_SLIP,
    PEAK_DRAG,
    PEAK_DRAG_TIME,
    PEAK_FRICTION,
    PEAK_LOAD,
    PEAK_LOAD_TIME,
    PEAK_STROKE,
    PEAKED,
    SPINUP_TIME,
)

SPINUP_SLIP = 0.01  # spin-up is the first time |λ| <= 0.01 (docs/output.md)


LOCATE_ITERATIONS = 60  # bisection on the dense output: 2^-60 of a step


# A peak's golden-section search on the dense output: 0.618^48 = 1e-10 of a step.
PEAK_ITERATIONS = 48


GOLDEN = (math.sqrt(5.0) - 1.0) / 2.0


# The quantity of dense_peak_value after the three of peak_values: the strut's
# compression [m].
STROKE = PEAKED


# Whether a quantity still climbs at a step's end (or already falls at its
# start) is read on the dense output this fraction of the step inside it:
# small enough that a peak it misses lies within 1e-3 h of the node, where
# the peak exceeds the node's value by O((1e-3 h)^2), large enough to stay
# clear of rounding.
CLIMB_TEST = 1e-3


@llvm_inline
def peak_values(load, mu):
    """The quantities whose peaks a landing reports: ``(F_R [N], |μ| [-], |F_x| [N])``."""
    return load, abs(mu), abs(mu) * load


@llvm_inline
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
    """Peak quantity ``which`` (0 load, 1 friction, 2 drag, :data:`STROKE` the
    strut's compression) at ``t + θh`` on the dense output.

    Compiled once and called, not inlined at its calls (record_peaks,
    locate_peak, locate_reach): numba's inlining costs compile time that
    grows with the square of the code inlined, and the calls are rare: peaks
    are read only on steps that may hold one.
    """
    if which == STROKE:
        return dense_strut(Y, K, lane, h, theta, unsprung)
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


@inline
def locate_reach(Y, K, lane, h, speed, p, which, level, unsprung):
    """θ in (0, 1] where quantity ``which`` first reaches ``level`` in the lane's
    step (bisection on the dense output, :data:`LOCATE_ITERATIONS` halvings)."""
    lo, hi = 0.0, 1.0
    for _ in range(LOCATE_ITERATIONS):
        mid = 0.5 * (lo + hi)
        if dense_peak_value(Y, K, lane, h, mid, speed, p, which, unsprung) >= level:
            hi = mid
        else:
            lo = mid
    return hi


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
    step's start needs no second look. A load that climbs to a plateau (the
    ramp's, held from t_s) peaks where it first reaches it: a step that
    climbs and reads the same value inside its end as at it is searched for
    that first time (:func:`locate_reach`).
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
        inside_end = dense_peak_value(Y, K, lane, h, probe, speed, p, which, unsprung)
        turns = inside_end > edge
        theta, value = 1.0, after
        if turns:
            inside, found = locate_peak(Y, K, lane, h, speed, p, which, unsprung)
            if found > value:
                theta, value = inside, found
        if value > peak:
            stats[PEAK_LOAD + which, lane] = value
            if which == PEAK_DRAG - PEAK_LOAD:
                stats[PEAK_DRAG_TIME, lane] = t + theta * h
            elif which == 0:
                if not turns and after > before and inside_end == after:
                    theta = locate_reach(Y, K, lane, h, speed, p, which, after, unsprung)
                stats[PEAK_LOAD_TIME, lane] = t + theta * h


@jit
def record_stroke(Y, K, lane, h, speed, p, stats, unsprung):
    """Fold the strut's largest compression inside the lane's step into its peak.

    Called for a step whose compression rate turns from closing to opening
    (:func:`strut_turns`), the one step that holds the maximum inside; the
    nodes' values are folded in as the steps are taken (dopri.accept).
    """
    found = locate_peak(Y, K, lane, h, speed, p, STROKE, unsprung)[1]
    stats[PEAK_STROKE, lane] = max(stats[PEAK_STROKE, lane], found)


@llvm_inline
def strut_turns(rate_before, rate_after):
    """Whether a step turns the strut from compressing to extending (rates [m/s],
    scalars): its largest compression then lies inside it."""
    return (rate_before > 0.0) & (rate_after <= 0.0)


@inline
def last_node(obs, lane, stats):
    """Keep the quantities at the lane's newest node, which the next step starts from."""
    load, friction, drag = peak_values(obs[OBS_LOAD, lane], obs[OBS_MU, lane])
    stats[LAST_LOAD, lane] = load
    stats[LAST_FRICTION, lane] = friction
    stats[LAST_DRAG, lane] = drag
    stats[LAST_SLIP, lane] = obs[OBS_SLIP, lane]


@inline
def locate_spinup(Y, K, lane, h, speed, p, before, unsprung):
    """θ in (0, 1] where λ first enters the band |λ| <= SPINUP_SLIP within the step.

    before: λ at the step's start, outside the band. The step enters it
    through the edge on that side, +SPINUP_SLIP from above or -SPINUP_SLIP
    from below, whether it ends inside the band or beyond its other edge;
    bisection on ``sign(before) λ(θ) <= SPINUP_SLIP``, true at θ = 1 in both.
    """
    side = 1.0 if before > 0.0 else -1.0
    lo, hi = 0.0, 1.0
    q = lane_model(p, lane)
    for _ in range(LOCATE_ITERATIONS):
        mid = 0.5 * (lo + hi)
        if side * dense_contact(Y, K, lane, h, mid, speed, q, unsprung)[4] <= SPINUP_SLIP:
            hi = mid
        else:
            lo = mid
    return hi


@llvm_inline
def spinup_crossed(spinup_time, before, after):
    """Whether a step from slip ratio ``before`` to ``after`` [-] is the first to
    enter the band |λ| <= SPINUP_SLIP: it ends inside, or crosses it whole.

    spinup_time [s]: the lane's spin-up time so far, NaN before spin-up.
    Scalars only: with arrays, numba would count references in every lane.
    """
    through = ((before > SPINUP_SLIP) & (after < -SPINUP_SLIP)) | (
        (before < -SPINUP_SLIP) & (after > SPINUP_SLIP)
    )
    return np.isnan(spinup_time) & ((abs(after) <= SPINUP_SLIP) | through)


@jit
def record_spinup(Y, K, lane, t, h, speed, p, stats, unsprung):
    """Locate the spin-up inside the lane's step, before :func:`accept` moves on."""
    before = stats[LAST_SLIP, lane]
    stats[SPINUP_TIME, lane] = t + h * locate_spinup(Y, K, lane, h, speed, p, before, unsprung)
