"""Instructions counted in a compiled function's assembly (x86 names)."""

import platform
import re

import numba
import pytest

from spinup_cli.core._jit import OPTIONS

# The package's decorator without its cache: numba shows no assembly for a
# function it loads from the cache, only for one it compiles.
compiled = numba.njit(**OPTIONS)

x86_only = pytest.mark.skipif(
    not platform.machine().lower().startswith(("x86", "amd64")), reason="x86 instruction names"
)


def packed(dispatcher, operation):
    """How many vector (4 or 8 lane) ``operation``pd instructions, e.g. "div",
    the compiled ``dispatcher`` holds, over every signature it has: those with a
    256- or 512-bit register among their operands, whether the first operand
    is a register or memory (a divisor read from a lane's array)."""
    assembly = "\n".join(dispatcher.inspect_asm().values())
    return len(re.findall(rf"\s(v?{operation}pd)\s[^\n]*%[yz]mm", assembly))
