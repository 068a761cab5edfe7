"""``spinup compile``: every kernel built once, each in a process of its own.

:func:`build` builds the kernels of :mod:`.kernels` as many at a time as
the machine has cores, so that a command never waits for a compiler
afterwards. The baseline config's model gives the kernels their types.
"""

import os
import signal
import sys
import time
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass
from multiprocessing import get_context

from ..errors import BuildError
from .kernels import ALL, load, missing


def baseline_model():
    """The model of the baseline config (configs/baseline.toml's values)."""
    from ..config.tables import Config
    from .model import landing_model

    return landing_model(Config())


def _ignore_interrupts():
    # In a build process: the parent decides when to stop (Ctrl-C reaches the
    # whole process group) and kills the builds it no longer wants.
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _build_one(kernel):
    """In a worker process of its own: load ``kernel``, timed; ``(s, peak
    resident memory of the process [bytes])``."""
    import resource

    start = time.perf_counter()
    load(kernel, baseline_model())
    seconds = time.perf_counter() - start
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return seconds, peak if sys.platform == "darwin" else peak * 1024  # Linux: KiB


class BuildFailed(BuildError, RuntimeError):
    """A kernel could not be built: the message names it and the reason."""


@dataclass(frozen=True)
class BuildReport:
    built: tuple  # (Kernel, seconds, peak memory [bytes]) of each kernel built
    wall_time: float  # s, the whole build


# The longest first, so that the last to start is a short one.
_ORDER = ("per lane", "numbers", "one landing")


def build(kernels=ALL, processes=None, on_built=None):
    """Build those of ``kernels`` that are not built yet, each in a spawned
    process of its own, at most ``processes`` (default: the CPU count) at a
    time. Raises :class:`BuildFailed`; an interrupt kills the builds.
    ``on_built(kernel, seconds, peak_bytes)``, if given, is called as each
    build finishes, so that a caller can say so at once.

    A process per kernel keeps each build's memory to one kernel's: numba
    holds every library it compiled until its process ends. Callees the
    kernels share are compiled by whichever needs them first and saved to
    numba's cache, where later builds may load them. Builds at the same time
    write the index of a function they share without a lock, so an entry can
    be lost: a kernel still missing afterwards is built once more, alone.
    """
    start = time.perf_counter()
    base = baseline_model()
    todo = sorted(missing(kernels, base), key=lambda k: _ORDER.index(k.layout))
    built = _build_in_processes(todo, processes, on_built)
    again = missing(todo, base)
    if again:
        built += _build_in_processes(again, 1, on_built)
    left = missing(todo, base)
    if left:
        raise BuildFailed(
            f"{', '.join(map(str, left))}: built, but not found in the kernel cache "
            "afterwards; check that the cache folder (SPINUP_CACHE_DIR) keeps its files"
        )
    return BuildReport(built, time.perf_counter() - start)


def _build_in_processes(todo, processes, on_built=None):
    """``((kernel, s, peak bytes), ...)`` of ``todo``, each built in a process."""
    from concurrent.futures.process import BrokenProcessPool

    from ..cancel import POLL, deferred_signals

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
                        if on_built is not None:
                            on_built(kernel, *results[kernel])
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
