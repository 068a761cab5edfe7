"""The batched kernel prebuilt into an extension module, loaded without numba.

A process that runs the kernels from numba's cache first imports numba and
loads its registries: about half a second before its first landing, paid by
every ``spinup sweep`` and every worker it spawns, and the part of a 2-worker
sweep that cannot run in parallel (BENCHMARKS.md). numba's ahead-of-time
compiler (``numba.pycc``) links the very code of the cached kernel, numba's
runtime with it, into an extension module that imports in a millisecond and
computes the same bits (tests/core/test_aot.py).

The module is built once, by ``spinup compile`` (solve/build.py) or else by the
first sweep that needs it, into a folder named by everything its machine
code depends on (:func:`build_key`). It needs
a C compiler and Python's headers; where it cannot be built, the reason is
written into that folder, once, and the kernels run from numba's cache as
before. ``SPINUP_AOT=0`` keeps to numba's cache.
"""

import functools
import hashlib
import importlib.machinery
import importlib.util
import os
import shutil
import tempfile
import threading
import warnings
from contextlib import contextmanager
from pathlib import Path

from .. import settings
from .sources import cache_root, kernel_sources_hash
from .target import host_target, llvm_options

MODULE = "spinup_batch"  # the extension's name: its init function is PyInit_<MODULE>
FAILED = "build-failed.txt"
_KERNEL = {}  # this process's batched kernel, once chosen
_CHOOSING = threading.Lock()  # threads of one process (a Dask worker's) build once


def enabled():
    """Whether the prebuilt module may be used (``SPINUP_AOT`` is not ``0``)."""
    return settings.prebuilt_kernels()


@functools.cache
def build_key():
    """16 hex digits over what the module's machine code depends on.

    The kernel sources; the numba that compiles them and the numpy whose C
    API its runtime is built against (where each is installed and when, read
    without importing them); the CPU target of :func:`.target.host_target`;
    the Python ABI of the extension. Read once per process, like the sources.
    """
    salt = []
    for package in ("numba", "numpy"):
        origin = importlib.util.find_spec(package).origin
        stat = os.stat(origin)
        salt += [origin, str(stat.st_mtime_ns), str(stat.st_size)]
    salt += [*host_target(), importlib.machinery.EXTENSION_SUFFIXES[0]]
    salt.extend(llvm_options())
    return hashlib.sha256(kernel_sources_hash(salt="\n".join(salt)).encode()).hexdigest()[:16]


def varying(model):
    """The fields of a model that hold one value per landing (core.lanes), after
    the model's class where it is not a LandingModel (a TwoMassModel).

    Each key is a kernel of its own and a module of its own; the models the
    package passes (solve/kernels.py) have four: none or every float field per
    lane, for each kind of model.
    """
    if model is None:
        return ()
    fields = tuple(
        n for n, v in zip(model._fields, model, strict=True) if getattr(v, "ndim", 0) > 0
    )
    kind = type(model).__name__
    return fields if kind == "LandingModel" else (kind, *fields)


def _module_name(fields):
    if not fields:
        return MODULE
    return f"{MODULE}_{hashlib.sha256(','.join(fields).encode()).hexdigest()[:12]}"


def module_path(fields=()):
    """Where the module of the kernel for ``fields`` (:func:`varying`) lives;
    the failure record goes beside it."""
    name = _module_name(fields) + importlib.machinery.EXTENSION_SUFFIXES[0]
    return cache_root() / f"aot-{build_key()}" / name


def _failed_path(path, fields):
    return path.parent / (FAILED if not fields else f"{_module_name(fields)}-{FAILED}")


def status(fields=()):
    """``"built"``, ``"failed: <reason>"``, ``"not built"`` or ``"off"``."""
    if not enabled():
        return "off"
    path = module_path(fields)
    if path.exists():
        return "built"
    failed = _failed_path(path, fields)
    if failed.exists():
        return "failed: " + failed.read_text().strip()
    return "not built"


def batch_kernel(model=None):
    """``integrate_points`` of :mod:`.batch` for ``model``'s types: the prebuilt
    module's, else numba's.

    model: the LandingModel it will be called with (None: one of numbers).
    Builds the module if this machine has none yet (numba compiles the kernel
    first if its cache is cold). Same arguments and results either way.
    """
    fields = varying(model)
    with _CHOOSING:
        if fields not in _KERNEL:
            _KERNEL[fields] = _prebuilt(fields, model) or _jitted(model)
    return _KERNEL[fields]


def kernel_ready(model=None):
    """Whether :func:`batch_kernel` would load, not compile or build."""
    fields = varying(model)
    if fields in _KERNEL:
        return True
    state = status(fields)
    if state == "built":
        return True
    if state == "not built":
        return False
    return _jit_cached(model)


def _jit_cached(model=None):
    from ._jit import is_cached
    from .batch import integrate_points, points_kernel

    if model is None:
        return is_cached(integrate_points)
    return is_cached(points_kernel(model), (model,))


def _jitted(model=None):
    from .batch import integrate_points, points_kernel

    return integrate_points if model is None else points_kernel(model)


def _prebuilt(fields=(), model=None):
    if not enabled():
        return None
    path = module_path(fields)
    failed = _failed_path(path, fields)
    if not path.exists():
        if failed.exists():
            return None
        try:
            _build(path, _module_name(fields), model)
        except Exception as exc:  # noqa: BLE001 - any failure falls back the same way
            reason = " ".join(f"{type(exc).__name__}: {exc}".split())  # one line
            try:
                path.parent.mkdir(parents=True, exist_ok=True)
                failed.write_text(reason + "\n")  # so that later runs do not try again
            except OSError:
                pass
            _warn(f"could not be built ({reason})", path.parent)
            return None
    try:
        spec = importlib.util.spec_from_file_location(_module_name(fields), path)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        return module.integrate_points
    except (ImportError, OSError, AttributeError) as exc:
        _warn(f"could not be loaded ({type(exc).__name__}: {exc})", path.parent)
        return None


def _warn(what, where):
    warnings.warn(
        f"spinup: the kernels' prebuilt module {what}; they run from numba's cache, "
        f"with half a second more start-up per process. Delete {where} to build it again.",
        RuntimeWarning,
        stacklevel=4,
    )


def _build(path, name=MODULE, model=None):
    """Compile the extension ``name`` into a temporary folder, then move it to ``path``.

    model: a LandingModel of the types it will take (None: numbers only).

    The move is atomic: processes building at once each write their own
    file, and a reader sees a whole module or none.
    """
    import numba
    import numpy as np

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # pycc's pending-deprecation notice
        from numba.pycc import CC

    from .batch import points_kernel
    from .types import LandingModel, SolverSettings, solver_table

    if model is None:  # of the field types LandingModel declares: the switches are ints
        model = LandingModel(*(kind() for kind in LandingModel.__annotations__.values()))
    kernel = points_kernel(model)

    def exported(p, solvers, solver_of, speeds, sinks, omega0s, real_out, int_out, width, abort):
        # A call into the cached kernel, which keeps its own options
        # (error_model="numpy", see _jit.py); its code is linked in.
        kernel(p, solvers, solver_of, speeds, sinks, omega0s, real_out, int_out, width, abort)

    # Arguments of the types solve.points.solve_points passes.
    arguments = (
        model,
        solver_table([SolverSettings(0, *[0.0] * 6, 0)]),
        np.zeros(1, dtype=np.int64),  # solver_of
        *[np.zeros(1)] * 3,  # speeds, sinks, omega0s
        np.zeros((1, 4)),
        np.zeros((1, 3), dtype=np.int64),
        64,  # width
        np.zeros(1, dtype=np.int64),  # abort
    )
    signature = numba.void(*map(numba.typeof, arguments))
    cpu, features = host_target()
    path.parent.mkdir(parents=True, exist_ok=True)
    scratch = Path(tempfile.mkdtemp(prefix="build-", dir=path.parent))
    try:
        compiler = CC(name, source_module=__name__)
        compiler.output_dir = str(scratch)
        compiler.target_cpu = cpu
        compiler.export("integrate_points", signature)(exported)
        with _pycc_options(features, scratch):
            compiler.compile()
        os.replace(scratch / compiler.output_file, path)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


@contextmanager
def _pycc_options(features, scratch):
    """Three options numba's pycc does not take, set for one build.

    The exported function releases the GIL around the kernel, as numba's
    ``nogil=True`` does (a thread of the parent solves chunks while its main
    thread writes them); the CPU features are the JIT's, so that both builds
    use the same vector width; and pycc's temporary folder, which it leaves
    behind when the C compiler fails, is made in ``scratch`` (so would other
    threads' temporary files, for the seconds of the build: spinup has none
    then).
    """
    from numba.core.codegen import AOTCPUCodegen
    from numba.pycc import compiler

    class ReleasingGil(compiler.Flags):
        def __init__(self, *args, **kwargs):
            super().__init__(*args, **kwargs)
            self.release_gil = True

    saved = compiler.Flags, AOTCPUCodegen._customize_tm_features, tempfile.tempdir
    compiler.Flags = ReleasingGil
    AOTCPUCodegen._customize_tm_features = lambda self: features
    tempfile.tempdir = str(scratch)
    try:
        yield
    finally:
        compiler.Flags, AOTCPUCodegen._customize_tm_features, tempfile.tempdir = saved
