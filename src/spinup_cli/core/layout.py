"""The rows of the per-lane arrays the step loops share: results, counts, observations.

``stats[row, lane]`` holds a landing's results (rows 0-7, which
dopri.write_results reports) and the bookkeeping of its peaks; ``counts[row, lane]``
its steps, rejected steps and status, a row per slot of the kernel's integer
outputs (:class:`~.outputs.IntSlot`); ``obs[row, lane]`` what the last
evaluation of the right-hand side saw at the step's end.
"""

from .outputs import INT_OUTPUTS, IntSlot

# Outcomes of one attempted step.
ACCEPT, REJECT, FAIL = 0, 1, 2


# Per-landing accumulators, a column per lane: stats (floats), counts
# (integers). Helpers take the whole array and the lane: a view per call costs
# more than the arithmetic it carries; lanes along the last axis let loops over
# lanes vectorise.
# The three peaks (F_R [N], |μ| [-], |F_x| [N]) are rows PEAK_LOAD + j, their
# values at the lane's last node rows LAST_LOAD + j, j = 0, 1, 2 (PEAKED).
# PEAK_STROKE is the strut's largest compression [m], LEAST_WHEEL_SPEED the
# wheel's least speed at the accepted steps [rad/s] (what the checks of a
# landing's validity read, solve.points); LAST_SLIP the slip ratio at the
# last node, from which a step that crosses the spin-up band whole is told.
PEAK_LOAD, PEAK_FRICTION, PEAK_DRAG = 0, 1, 2
SPINUP_TIME, PEAK_DRAG_TIME, PEAK_LOAD_TIME = 3, 4, 5
PEAK_STROKE, LEAST_WHEEL_SPEED = 6, 7
LAST_LOAD, LAST_FRICTION, LAST_DRAG = 8, 9, 10
LAST_SLIP = 11
PEAKED = 3
STATS = 12

# The counts a landing ends with are its integer outputs: a row per slot.
STEPS, REJECTED, STATUS = IntSlot.STEPS, IntSlot.REJECTED_STEPS, IntSlot.STATUS
COUNTS = len(INT_OUTPUTS)

# Observables of the last evaluation, a column per lane (see rhs.rates).
OBS_LOAD, OBS_SLIP, OBS_MU = 0, 1, 2
