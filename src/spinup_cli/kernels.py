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
"""

import os
import signal
import sys
import time
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass
from multiprocessing import get_context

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


def baseline_model():
    """The model of the baseline config (configs/baseline.toml's values)."""
    from .config import Config
    from .parameters import landing_model

    return landing_model(Config())


def model_for(kernel, base):
    """A model of the types ``kernel`` is compiled for, with ``base``'s values
    (a LandingModel or TwoMassModel of numbers); the two-mass gear's unsprung
    mass, where ``base`` has none, is a placeholder."""
    from .core.types import LandingModel, every_field_per_lane, two_mass_model

    one_mass = LandingModel(*base[: len(LandingModel._fields)])
    if kernel.kind == "two-mass":
        unsprung = getattr(base, "unsprung_mass", 1.0)
        model = two_mass_model(one_mass, unsprung)
    else:
        model = one_mass
    return every_field_per_lane(model, 1) if kernel.layout == "per lane" else model


def is_built(kernel, base=None):
    """Whether ``kernel`` loads without compiling: built (prebuilt module) or
    in numba's cache. base: as :func:`model_for` takes it (default: the
    baseline's)."""
    from .landing import batched_kernel_ready, landing_kernel_cached

    model = model_for(kernel, base if base is not None else baseline_model())
    if kernel.layout == "one landing":
        return landing_kernel_cached(model)
    return batched_kernel_ready(model)


def needed(problem):
    """The batched kernels :func:`~.landing.solve_points` may call for
    ``problem`` (a :class:`~.landing.Problem`): those of its kind of model,
    of both kinds where ``model.vertical_load`` varies; of numbers, and per
    lane too where other parameters vary (a batch whose points share their
    parameters still runs on numbers)."""
    from .core.types import TwoMassModel
    from .landing import varies_by_landing

    if "model.vertical_load" in problem.parameters:
        kinds = KINDS
    else:
        kinds = ("two-mass" if isinstance(problem.model, TwoMassModel) else "one-mass",)
    layouts = ("numbers", "per lane") if varies_by_landing(problem) else ("numbers",)
    return tuple(Kernel(kind, layout) for kind in kinds for layout in layouts)


def missing(kernels=ALL, base=None):
    """Those of ``kernels`` that a run would have to compile first."""
    base = base if base is not None else baseline_model()
    return tuple(kernel for kernel in kernels if not is_built(kernel, base))


def load(kernel, base=None):
    """Load ``kernel`` into this process, compiling (and building) it if need be."""
    from .landing import load_batched_kernel, load_landing_kernel

    model = model_for(kernel, base if base is not None else baseline_model())
    if kernel.layout == "one landing":
        load_landing_kernel(model)
    else:
        load_batched_kernel(model)


def _ignore_interrupts():
    # In a build process: the parent decides when to stop (Ctrl-C reaches the
    # whole process group) and kills the builds it no longer wants.
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _build_one(kernel):
    """In a worker process of its own: load ``kernel``, timed; ``(s, peak
    resident memory of the process [bytes])``."""
    import resource

    start = time.perf_counter()
    load(kernel)
    seconds = time.perf_counter() - start
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return seconds, peak if sys.platform == "darwin" else peak * 1024  # Linux: KiB


class BuildFailed(RuntimeError):
    """A kernel could not be built: the message names it and the reason."""


@dataclass(frozen=True)
class BuildReport:
    built: tuple  # (Kernel, seconds, peak memory [bytes]) of each kernel built
    wall_time: float  # s, the whole build


# The longest first, so that the last to start is a short one.
_ORDER = ("per lane", "numbers", "one landing")


def build(kernels=ALL, processes=None):
    """Build those of ``kernels`` that are not built yet, each in a spawned
    process of its own, at most ``processes`` (default: the CPU count) at a
    time. Raises :class:`BuildFailed`; an interrupt kills the builds.

    A process per kernel keeps each build's memory to one kernel's: numba
    holds every library it compiled until its process ends. Callees the
    kernels share are compiled by whichever needs them first and saved to
    numba's cache, where later builds may load them. Builds at the same time
    write the index of a function they share without a lock, so an entry can
    be lost: a kernel still missing afterwards is built once more, alone.
    """
    start = time.perf_counter()
    todo = sorted(missing(kernels), key=lambda k: _ORDER.index(k.layout))
    built = _build_in_processes(todo, processes)
    again = missing(todo)
    if again:
        built += _build_in_processes(again, 1)
    left = missing(todo)
    if left:
        raise BuildFailed(
            f"{', '.join(map(str, left))}: built, but not found in the kernel cache "
            "afterwards; check that the cache folder (SPINUP_CACHE_DIR) keeps its files"
        )
    return BuildReport(built, time.perf_counter() - start)


def _build_in_processes(todo, processes):
    """``((kernel, s, peak bytes), ...)`` of ``todo``, each built in a process."""
    from concurrent.futures.process import BrokenProcessPool

    from .cancel import POLL, deferred_signals

    if not todo:
        return ()
    workers = max(1, min(len(todo), processes or os.cpu_count() or 1))
    pool = ProcessPoolExecutor(
        workers,
        mp_context=get_context("spawn"),
        max_tasks_per_child=1,
        initializer=_ignore_interrupts,
    )
    futures = {pool.submit(_build_one, kernel): kernel for kernel in todo}
    results = {}
    finished = False
    try:
        # Ctrl-C and SIGTERM act only between waits (cancel.deferred_signals).
        with deferred_signals() as deliver:
            pending = set(futures)
            while pending:
                done, pending = wait(pending, timeout=POLL, return_when=FIRST_COMPLETED)
                deliver()
                for future in done:
                    kernel = futures[future]
                    try:
                        results[kernel] = future.result()
                    except BrokenProcessPool:
                        raise BuildFailed(
                            f"{kernel}: its build process died (out of memory?); "
                            "try spinup compile --processes 1"
                        ) from None
                    except Exception as exc:  # noqa: BLE001 - any failure, said as one line
                        reason = " ".join(f"{type(exc).__name__}: {exc}".split())
                        raise BuildFailed(f"{kernel}: {reason}") from None
        finished = True
    finally:
        if not finished:
            for process in list((getattr(pool, "_processes", None) or {}).values()):
                process.kill()
        pool.shutdown(wait=finished, cancel_futures=True)
    return tuple((kernel, *results[kernel]) for kernel in todo)
