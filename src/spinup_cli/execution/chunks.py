"""A sweep's points cut into chunks, and one chunk solved.

Chunk boundaries depend on the grid alone, so the results are the same to the
bit for any number of workers and however a sweep was interrupted. Each chunk
is one call into compiled code. The backends (:mod:`.local`, :mod:`.cluster`)
solve these chunks; this module only computes: it imports no Parquet, pandas
or config code, so that each worker process stays small.
"""

import math
from dataclasses import dataclass

from ..core.types import DEFAULT_WIDTH
from ..errors import BadUsage, Incomplete
from ..solve.kernels import load as load_kernel
from ..solve.kernels import needed
from ..solve.points import solve_points

# Chunk sizes are whole batches of the kernel's lanes: at the paper's settings
# all lanes finish together, so a chunk's last, partly filled batch would cost
# as much as a full one.
MAX_CHUNK_POINTS = 64 * DEFAULT_WIDTH
MIN_CHUNK_POINTS = DEFAULT_WIDTH
TARGET_CHUNKS = 256


@dataclass(frozen=True)
class ChunkPlan:
    """Fixed-size chunks of grid indices, sized from the grid alone."""

    points: int
    chunk_points: int

    @classmethod
    def for_grid(cls, grid):
        size = math.ceil(grid.size / TARGET_CHUNKS / DEFAULT_WIDTH) * DEFAULT_WIDTH
        return cls(grid.size, min(MAX_CHUNK_POINTS, max(MIN_CHUNK_POINTS, size)))

    @property
    def count(self):
        return math.ceil(self.points / self.chunk_points)

    def bounds(self, chunk):
        start = chunk * self.chunk_points
        return start, min(start + self.chunk_points, self.points)

    def size(self, chunk):
        start, stop = self.bounds(chunk)
        return stop - start


class PendingChunks:
    """The chunks of a plan still to solve, in order, without a list of them.

    A grid of 10^18 points has 10^14 chunks: this is a range less the few
    already done, so memory does not grow with the grid.
    """

    def __init__(self, plan, done=()):
        self.plan, self.done = plan, frozenset(done)

    def __iter__(self):
        return (c for c in range(self.plan.count) if c not in self.done)

    def __len__(self):
        return self.plan.count - len(self.done)

    @property
    def points(self):
        return self.plan.points - sum(self.plan.size(c) for c in self.done)


def load_kernels(problem):
    """Load every batched kernel ``problem``'s points may need (solve.kernels.needed);
    compiles those that are not built.

    In the main thread, before any worker starts: Ctrl-C reaches a compile
    there (a landing would not let it go), and every worker then finds the
    kernels cached (a forked one has them already).
    """
    for kernel in needed(problem):
        load_kernel(kernel, problem.model)


def solve_chunk(problem, grid, plan, chunk, abort=None):
    """The sweep columns of one chunk; ``abort`` (a :class:`~spinup_cli.cancel.AbortFlag`)
    stops it."""
    return solve_points(problem, grid.points(*plan.bounds(chunk)), abort=abort)


class BackendUnavailable(BadUsage):
    """A backend that cannot take this sweep (unreachable, mismatched); nothing ran."""


class ChunksLost(Incomplete):
    """A backend that stopped part-way; the chunks it already yielded are good."""
