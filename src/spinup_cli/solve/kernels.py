"""The compiled kernels, a set that does not grow, and building them once.

Every landing runs in one of six kernels (docs/architecture.md, "Compile
once"): for each kind of model, the one-mass gear and the two-mass gear
(``vertical_load = "tire"``),

- the batched kernel whose parameters are numbers: a grid without
  parameter axes, and every batch whose points share their parameters;
- the batched kernel whose every float parameter is an array of one value
  per lane (:func:`.core.types.every_field_per_lane`): any parameter axes,
  campaign inputs, analysis inputs or compare keys, in any combination;
- the one-landing kernel of ``spinup run`` and its time history.

The model switches are numbers of the model, read at run time, so they add
no kernel. ``spinup compile`` (:func:`build`) builds the six, each in a
process of its own, as many at a time as the machine has cores, so that a
command never waits for a compiler afterwards; a command that still would
says so first (:func:`missing`).

Every function takes ``base``, a model of numbers whose values the kernel's
types are taken with (a problem's model, or :func:`.build.baseline_model`).
"""

from dataclasses import dataclass

import numpy as np

from ..cancel import AbortFlag
from ..core.types import METHOD_ADAPTIVE, SolverSettings
from .points import integrate_batch

KINDS = ("one-mass", "two-mass")


LAYOUTS = ("numbers", "per lane", "one landing")


@dataclass(frozen=True)
class Kernel:
    """One compiled kernel: its kind of model and how it takes its parameters."""

    kind: str  # one of KINDS
    layout: str  # one of LAYOUTS

    def __str__(self):
        gear = "two-mass gear" if self.kind == "two-mass" else "one-mass gear"
        if self.layout == "one landing":
            return f"one-landing kernel, {gear}"
        if self.layout == "per lane":
            return f"batched kernel, {gear}, parameters per landing"
        return f"batched kernel, {gear}"


ALL = tuple(Kernel(kind, layout) for kind in KINDS for layout in LAYOUTS)


def model_for(kernel, base):
    """A model of the types ``kernel`` is compiled for, with ``base``'s values
    (a LandingModel or TwoMassModel of numbers); the two-mass gear's unsprung
    mass, where ``base`` has none, is a placeholder."""
    from ..core.types import LandingModel, every_field_per_lane, two_mass_model

    one_mass = LandingModel(*base[: len(LandingModel._fields)])
    if kernel.kind == "two-mass":
        unsprung = getattr(base, "unsprung_mass", 1.0)
        model = two_mass_model(one_mass, unsprung)
    else:
        model = one_mass
    return every_field_per_lane(model, 1) if kernel.layout == "per lane" else model


def is_built(kernel, base):
    """Whether ``kernel`` loads without compiling: built (prebuilt module) or
    in numba's cache. base: as :func:`model_for` takes it."""
    model = model_for(kernel, base)
    if kernel.layout == "one landing":
        return landing_kernel_cached(model)
    return batched_kernel_ready(model)


def needed(problem):
    """The batched kernels :func:`~.points.solve_points` may call for
    ``problem`` (a :class:`~.points.Problem`): those of its kind of model,
    of both kinds where ``model.vertical_load`` varies; of numbers, and per
    lane too where other parameters vary (a batch whose points share their
    parameters still runs on numbers)."""
    from ..core.types import TwoMassModel
    from .points import varies_by_landing

    kinds: tuple[str, ...]
    if "model.vertical_load" in problem.parameters:
        kinds = KINDS
    else:
        kinds = ("two-mass" if isinstance(problem.model, TwoMassModel) else "one-mass",)
    layouts = ("numbers", "per lane") if varies_by_landing(problem) else ("numbers",)
    return tuple(Kernel(kind, layout) for kind in kinds for layout in layouts)


def missing(kernels, base):
    """Those of ``kernels`` that a run would have to compile first."""
    return tuple(kernel for kernel in kernels if not is_built(kernel, base))


def load(kernel, base):
    """Load ``kernel`` into this process, compiling (and building) it if need be."""
    model = model_for(kernel, base)
    if kernel.layout == "one landing":
        load_landing_kernel(model)
    else:
        load_batched_kernel(model)


#: Solver settings of a landing of no duration: the types of every run's
#: settings, and no step taken, to load (or compile) a kernel.
NO_TIME = SolverSettings(
    method=METHOD_ADAPTIVE,
    duration=0.0,
    rtol=1e-3,
    atol=1e-3,
    min_step=1e-6,
    max_step=1e-3,
    step=1e-4,
    max_steps=1,
)


def load_batched_kernel(model):
    """Load the batched kernel of ``model``'s types into this process,
    compiling (and building) it if it is not built: by solving one landing
    for no time."""
    one = np.ones(1)
    integrate_batch(model, NO_TIME, one, one, one, None, AbortFlag())


def batched_kernel_ready(model):
    """Whether the batched kernel of ``model``'s types loads without compiling."""
    from ..core.aot import kernel_ready

    return kernel_ready(model)


def landing_kernel_cached(model):
    """Whether the one-landing kernel of ``model``'s kind is in numba's cache
    (loading compiles nothing)."""
    from ..core._jit import is_cached
    from ..core.dopri import landing_kernel

    return is_cached(landing_kernel(model))


def load_landing_kernel(model):
    """Load the one-landing kernel of ``model``'s kind, compiling it if need be:
    a landing of no duration has the same types and takes no step."""
    from ..core.dopri import landing_kernel

    landing_kernel(model)(model, NO_TIME, 1.0, 1.0, 0.0, False, AbortFlag().array)
