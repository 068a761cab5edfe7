"""The one numba decorator of the package, with a cache that cannot go stale.

numba's on-disk cache checks only the timestamp of the file that defines a
function, not of the files its callees come from: editing physics/tire.py would
leave dopri.py's cached kernel running the old tire. So the cache lives in a
folder named by a hash of every source file the kernels are built from; any
edit lands in a fresh folder. This must run before any function is decorated.
"""

from .target import interleave_loops, llvm_options, prefer_512_bit_vectors

prefer_512_bit_vectors()
interleave_loops()

import numba  # noqa: E402 - after the vector width is chosen
import numpy as np  # noqa: E402
from llvmlite import ir  # noqa: E402
from numba.extending import intrinsic, overload, register_jitable  # noqa: E402

from ..physics import elementary  # noqa: E402
from .sources import cache_root, kernel_sources_hash  # noqa: E402

_SALT = f"{numba.__version__} {' '.join(llvm_options())}"
CACHE_DIR = cache_root() / f"numba-{kernel_sources_hash(salt=_SALT)}"
numba.config.CACHE_DIR = str(CACHE_DIR)

# error_model="numpy": a division by zero gives inf/NaN, which the integrator
# reports as a failed point, instead of raising inside compiled code. No
# fastmath: it would let the compiler assume NaN away and hide failures.
# nogil: the kernels touch no Python object, so threads of one process (a Dask
# worker with several threads) can run chunks at the same time.
OPTIONS = {"error_model": "numpy", "nogil": True}
jit = numba.njit(cache=True, **OPTIONS)
# Helpers of the step loop that take arrays are inlined into their callers in
# numba's own IR, where numba then drops the (atomic) reference counts of
# those arrays, as far as the helper's control flow is simple: dopri.py keeps
# loops and rare branches out of them. numba's inlining copies the callee's IR
# and types it again at every call site, so it is the bulk of a kernel's
# compile time and memory.
inline = numba.njit(cache=True, inline="always", **OPTIONS)
# Helpers that take numbers only (and NamedTuples of numbers) are compiled
# once each and marked for LLVM to inline (`alwaysinline`): the same machine
# code after inlining, with nothing to count, at a fraction of the compile.
# So is a stage's loop over lanes (stages.rates_of_lanes), whose arrays are
# counted once a stage, outside the loop.
llvm_inline = numba.njit(cache=True, forceinline=True, **OPTIONS)


def is_cached(dispatcher, leading=None):
    """Whether numba's cache holds ``dispatcher``: loading it compiles nothing.

    leading: the first arguments of a call, when it matters which of the
    dispatcher's compiled types (a parameter sweep's model, core.lanes) is
    cached. numba writes its index once a compile has finished. False where
    numba's internals are not what this expects, so that callers take the
    careful path.
    """
    import os

    try:
        cache_file = dispatcher._cache._cache_file
        if not os.path.exists(cache_file._index_path):
            return False
        if leading is None:
            return True
        types = tuple(numba.typeof(value) for value in leading)
        return any(key[0][: len(types)] == types for key in cache_file._load_index())
    except (AttributeError, TypeError, OSError, IndexError):
        return False


@intrinsic
def _float_from_bits(typingctx, bits):
    """The float64 whose IEEE-754 bits are the int64 ``bits``."""

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], ir.DoubleType())

    return numba.float64(numba.int64), codegen


@intrinsic
def _bits_of_float(typingctx, value):
    """The int64 whose bits are those of the float64 ``value``."""

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], ir.IntType(64))

    return numba.int64(numba.float64), codegen


# 1.5 * 2^52: added to a whole number |k| < 2^51, it leaves k in the low bits
# of the sum's representation, with no float-to-integer conversion.
_SHIFTER = 6755399441055744.0


@overload(elementary.whole_floor, inline="always")
def _whole_floor(x):
    def build(x):
        return np.floor(x)

    return build


@overload(elementary.power_of_two, inline="always")
def _power_of_two(k):
    # Bit casts instead of libm's ldexp, which would stop vectorisation.
    def build(k):
        whole = _bits_of_float(k + _SHIFTER) - _bits_of_float(_SHIFTER)
        return _float_from_bits((whole + 1023) << 52)

    return build


# Compiled code calls elementary's exponential as written, with the power of two above.
register_jitable(elementary.exp_fraction)
register_jitable(elementary.exp)
