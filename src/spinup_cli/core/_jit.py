"""The one numba decorator of the package, with a cache that cannot go stale.

numba's on-disk cache checks only the timestamp of the file that defines a
function, not of the files its callees come from: editing physics/tire.py would
leave dopri.py's cached kernel running the old tire. So the cache lives in a
folder named by a hash of every source file the kernels are built from; any
edit lands in a fresh folder. This must run before any function is decorated.
"""

import os
import sys
from pathlib import Path


def prefer_512_bit_vectors():
    """Ask numba for 512-bit vectors on a CPU with AVX-512, before it first compiles.

    LLVM's default for such CPUs is to prefer 256-bit vectors (a guard
    against the frequency drop of early AVX-512 chips). The kernels are bound
    by the number of vector instructions: 512-bit vectors take half as many
    and made the batched kernel 1.06-1.21x faster on the machine of
    BENCHMARKS.md (its 256-bit row, five runs).
    Results do not change: without fastmath each lane computes the same
    operations at any vector width, and the tests compare both widths.

    Left alone when ``NUMBA_CPU_FEATURES`` is set, when
    ``SPINUP_PREFER_512_BIT=0``, or when numba has already compiled
    something in this process (its target machine is then fixed). The
    environment variable it sets is inherited by worker processes; numba's
    cache keys on the CPU features, so each choice has its own entries.
    """
    if os.environ.get("NUMBA_CPU_FEATURES") or os.environ.get("SPINUP_PREFER_512_BIT") == "0":
        return
    registry = sys.modules.get("numba.core.registry")
    if registry is not None and "_toplevel_target_context" in vars(registry.cpu_target):
        return  # numba's target machine exists already
    import llvmlite.binding as llvm

    llvm.initialize_native_target()
    features = llvm.get_host_cpu_features()
    if not all(features.get(name) for name in ("avx512f", "avx512dq", "avx512vl")):
        return
    os.environ["NUMBA_CPU_FEATURES"] = features.flatten() + ",-prefer-256-bit"
    config = sys.modules.get("numba.core.config")
    if config is not None:  # numba imported already: it read its environment then
        config.CPU_FEATURES = os.environ["NUMBA_CPU_FEATURES"]


prefer_512_bit_vectors()

import numba  # noqa: E402 - after the vector width is chosen
from llvmlite import ir  # noqa: E402
from numba.extending import intrinsic, overload, register_jitable  # noqa: E402

from ..physics import elementary  # noqa: E402
from .sources import kernel_sources_hash  # noqa: E402


def cache_root():
    """The folder that holds the kernels' numba cache.

    ``SPINUP_CACHE_DIR`` if set, else ``$XDG_CACHE_HOME/spinup_cli`` (default
    ``~/.cache/spinup_cli``).
    """
    explicit = os.environ.get("SPINUP_CACHE_DIR")
    if explicit:
        return Path(explicit)
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "spinup_cli"


CACHE_DIR = cache_root() / f"numba-{kernel_sources_hash(salt=numba.__version__)}"
numba.config.CACHE_DIR = str(CACHE_DIR)

# error_model="numpy": a division by zero gives inf/NaN, which the integrator
# reports as a failed point, instead of raising inside compiled code. No
# fastmath: it would let the compiler assume NaN away and hide failures.
# nogil: the kernels touch no Python object, so threads of one process (a Dask
# worker with several threads) can run chunks at the same time.
jit = numba.njit(cache=True, error_model="numpy", nogil=True)
# Helpers of the step loop are inlined into their callers in numba's own IR.
# Arrays they take are still reference-counted (atomically) unless the helper's
# control flow is simple: dopri.py keeps loops and rare branches out of them.
inline = numba.njit(cache=True, error_model="numpy", nogil=True, inline="always")


@intrinsic
def _float_from_bits(typingctx, bits):
    """The float64 whose IEEE-754 bits are the int64 ``bits``."""

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], ir.DoubleType())

    return numba.float64(numba.int64), codegen


@overload(elementary.power_of_two, inline="always")
def _power_of_two(k):
    # A bit cast instead of libm's ldexp, which would stop vectorisation.
    def build(k):
        return _float_from_bits((k + 1023) << 52)

    return build


# Compiled code calls elementary.exp as written, with the power of two above.
register_jitable(elementary.exp)
