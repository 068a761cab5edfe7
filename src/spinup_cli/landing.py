"""Solving landings: the one entry point above the compiled kernels.

``solve_points`` integrates any set of grid points in compiled code and returns
the sweep columns (docs/output.md); ``run_landing`` is one point, with its time
history on request. Failures are data: a point that cannot be integrated gets
a ``status`` message in its row, and nothing raises. The one exception is an
interrupt (:mod:`.cancel`): results cut short are never returned.
"""

from dataclasses import dataclass

import numpy as np

from .cancel import AbortFlag, call_interruptibly
from .core.types import DEFAULT_WIDTH, HISTORY_COLUMNS, STATUS_MESSAGES, STATUS_OK
from .parameters import bottoming_load, derived_values, landing_model, solver_settings
from .physics.tire import initial_wheel_speed
from .physics.wear import wear_volume

#: Sweep output columns and their units, in file order (docs/output.md).
COLUMN_UNITS = {
    "slip_ratio": "-",
    "touchdown_speed": "m/s",
    "sink_rate": "m/s",
    "initial_wheel_speed": "rad/s",
    "wear": "N s",
    "wear_volume": "m^3",
    "spinup_time": "s",
    "peak_load": "N",
    "peak_friction": "-",
    "steps": "-",
    "rejected_steps": "-",
    "status": "-",
    "tire_bottomed": "-",
}

#: What each sweep column means; the Parquet file carries it in the field's metadata.
COLUMN_DESCRIPTIONS = {
    "slip_ratio": "initial slip ratio s0 = 1 - r_e omega(0) / v",
    "touchdown_speed": "horizontal speed v at touchdown",
    "sink_rate": "vertical speed at touchdown, the strut's initial compression rate",
    "initial_wheel_speed": "wheel speed omega(0) = (1 - s0) v / r_e,static",
    "wear": "normalized Archard wear V_N: the integral of F_R |lambda| over the run",
    "wear_volume": "Archard wear volume K V_N v / H",
    "spinup_time": "first time |lambda| <= 0.01; NaN with status ok when the wheel has "
    "not spun up within [solver] duration",
    "peak_load": "largest vertical tire load F_R over the accepted steps",
    "peak_friction": "largest |mu| over the accepted steps",
    "steps": "accepted integration steps",
    "rejected_steps": "rejected integration steps",
    "status": '"ok", or why the point failed (its physical results are then NaN)',
    "tire_bottomed": "the deflection F_R / k_t exceeded the tire's section (tire radius less "
    "rim radius) at the peak load: past the model's validity; false for a failed point",
}
assert COLUMN_DESCRIPTIONS.keys() == COLUMN_UNITS.keys()

HISTORY_UNITS = {
    "time": "s",
    "vertical_load": "N",
    "friction_force": "N",
    "slip_ratio": "-",
    "friction_coefficient": "-",
    "wheel_speed": "rad/s",
    "rolling_radius": "m",
    "wear": "N s",
    "strut_compression": "m",
    "strut_velocity": "m/s",
    "bristle_deflection": "m",
}
assert tuple(HISTORY_UNITS) == HISTORY_COLUMNS


def output_columns(config):
    """The sweep columns this config produces (wear_volume only with K and H)."""
    has_volume = config.model.wear_coefficient is not None
    return [c for c in COLUMN_UNITS if c != "wear_volume" or has_volume]


@dataclass(frozen=True)
class Problem:
    """A config turned into what the kernels take, computed once per sweep."""

    model: tuple  # core.types.LandingModel
    solver: tuple  # core.types.SolverSettings
    wear_coefficient: float | None
    hardness: float | None
    bottoming_load: float  # [N] the load that deflects the tire onto its rim

    @classmethod
    def from_config(cls, config):
        return cls(
            landing_model(config),
            solver_settings(config),
            config.model.wear_coefficient,
            config.model.hardness,
            bottoming_load(config),
        )


def solve_points(problem, slip_ratio, touchdown_speed, sink_rate, width=None, abort=None):
    """Integrate the landings given by three equal-length arrays of axis values.

    width: lanes of the batched kernel (results do not depend on it).
    abort: an :class:`~.cancel.AbortFlag` another thread may set to stop the
    kernel; :class:`~.cancel.Interrupted` is raised then.
    Returns a dict of numpy arrays keyed by the sweep column names.
    """
    from .core.aot import batch_kernel

    integrate_points = batch_kernel()  # built, compiled or loaded on first use
    slip_ratio = np.ascontiguousarray(slip_ratio, dtype=np.float64)
    touchdown_speed = np.ascontiguousarray(touchdown_speed, dtype=np.float64)
    sink_rate = np.ascontiguousarray(sink_rate, dtype=np.float64)
    omega0 = initial_wheel_speed(slip_ratio, touchdown_speed, problem.model.static_radius)
    n = slip_ratio.shape[0]
    real = np.empty((n, 4))
    ints = np.empty((n, 3), dtype=np.int64)
    integrate_points(
        problem.model,
        (problem.solver,),
        np.zeros(n, dtype=np.int64),  # every point uses the one solver setting
        touchdown_speed,
        sink_rate,
        omega0,
        real,
        ints,
        DEFAULT_WIDTH if width is None else int(width),
        (abort or AbortFlag()).array,
    )
    if abort is not None:
        abort.raise_if_set()
    return _columns(problem, slip_ratio, touchdown_speed, sink_rate, omega0, real, ints)


def kernels_cached():
    """Whether the batched kernel is built or cached: loading it compiles nothing."""
    from .core.aot import kernel_ready

    return kernel_ready()


def _columns(problem, slip_ratio, touchdown_speed, sink_rate, omega0, real, ints):
    # A failed point keeps its row and its step counts, but no physical results
    # that a reader could average by mistake.
    real[ints[:, 2] != STATUS_OK] = np.nan
    columns = {
        "slip_ratio": slip_ratio,
        "touchdown_speed": touchdown_speed,
        "sink_rate": sink_rate,
        "initial_wheel_speed": omega0,
        "wear": real[:, 0].copy(),
    }
    if problem.wear_coefficient is not None:
        columns["wear_volume"] = wear_volume(
            real[:, 0], touchdown_speed, problem.wear_coefficient, problem.hardness
        )
    columns.update(
        spinup_time=real[:, 1].copy(),
        peak_load=real[:, 2].copy(),
        peak_friction=real[:, 3].copy(),
        steps=ints[:, 0].copy(),
        rejected_steps=ints[:, 1].copy(),
        status=np.array([STATUS_MESSAGES[int(code)] for code in ints[:, 2]], dtype=object),
        # Deflection F_R / k_t (eqs. 3-8) past the section R - rim radius, at
        # the largest load; false where the point failed (no peak load).
        tire_bottomed=real[:, 2] > problem.bottoming_load,
    )
    return columns


@dataclass(frozen=True)
class LandingResult:
    summary: dict  # sweep column name -> Python scalar
    history: object  # pandas.DataFrame of HISTORY_COLUMNS on the accepted steps, or None
    derived: dict  # parameters.derived_values of the config


def landing_kernel_cached():
    """Whether the one-landing kernel is in numba's cache (loading compiles nothing)."""
    from .core._jit import is_cached
    from .core.dopri import integrate_landing

    return is_cached(integrate_landing)


def run_landing(
    config, slip_ratio=None, touchdown_speed=None, sink_rate=None, history=False, abort=None
):
    """One landing: the config's [landing] point unless values are given.

    config: a :class:`~spinup_cli.config.Config` or the path of a TOML file;
    slip_ratio s0 [-], touchdown_speed [m/s], sink_rate [m/s]; history: also
    return the time history of the accepted steps. Ctrl-C stops it at the
    next step (KeyboardInterrupt), however long the landing.
    """
    from .config import as_config
    from .core.dopri import integrate_landing  # compiled on first use

    config = as_config(config)
    abort = abort or AbortFlag()

    point = config.landing.model_copy(
        update={
            k: v
            for k, v in dict(
                slip_ratio=slip_ratio, touchdown_speed=touchdown_speed, sink_rate=sink_rate
            ).items()
            if v is not None
        }
    )
    problem = Problem.from_config(config)
    omega0 = initial_wheel_speed(
        point.slip_ratio, point.touchdown_speed, problem.model.static_radius
    )
    arguments = (problem.model, problem.solver, point.touchdown_speed, point.sink_rate, omega0)
    # Compiled (or loaded) here, where Ctrl-C reaches the compiler: a landing
    # of no duration has the same types and takes no step.
    nothing = problem.solver._replace(duration=0.0)
    integrate_landing(problem.model, nothing, *arguments[2:], False, abort.array)
    stats, counts, rows, wear = call_interruptibly(
        integrate_landing, abort, *arguments, history, abort.array
    )
    abort.raise_if_set()
    peak_load, peak_mu, spin = stats
    columns = _columns(
        problem,
        np.array([point.slip_ratio]),
        np.array([point.touchdown_speed]),
        np.array([point.sink_rate]),
        np.array([omega0]),
        np.array([[wear, spin, peak_load, peak_mu]]),
        counts.reshape(1, 3).copy(),
    )
    summary = {
        name: values[0].item() if hasattr(values[0], "item") else values[0]
        for name, values in columns.items()
    }
    frame = None
    if history:
        import pandas as pd

        frame = pd.DataFrame(rows, columns=list(HISTORY_COLUMNS))
    return LandingResult(summary, frame, derived_values(config))
