"""What a backend and a progress meter offer a sweep: the two interfaces it is handed.

:class:`~.local.LocalProcesses` and :class:`~.cluster.DaskCluster` are
backends; :mod:`.progress` holds the meters. A sweep takes any object that
offers these methods, so a test or a caller can hand in its own.
"""

from collections.abc import Iterable, Iterator, Sized
from typing import Any, Protocol, runtime_checkable


class ChunkQueue(Iterable[int], Sized, Protocol):
    """The chunks still to solve, in order, and how many points they hold
    (:class:`~.chunks.PendingChunks`)."""

    @property
    def points(self) -> int: ...


@runtime_checkable
class Backend(Protocol):
    """Where a sweep's chunks are solved.

    ``open`` raises :class:`~.chunks.BackendUnavailable` when it cannot take
    the sweep (nothing ran); ``solve`` raises :class:`~.chunks.ChunksLost`
    when it stops part-way (the chunks it already yielded are good). An
    interrupt (KeyboardInterrupt) stops every worker within about a second.
    ``str(backend)`` says where the chunks ran, in words.
    """

    def open(self) -> Any:
        """Connect or start, before any chunk."""
        ...

    def close(self) -> None:
        """Release what :meth:`open` took; safe to call after a failure."""
        ...

    def needs_compile(self, problem: Any) -> bool:
        """Whether :meth:`prepare` will compile kernels (a cold cache)."""
        ...

    def prepare(self, problem: Any, grid: Any) -> None:
        """Load what this process needs before any chunk (the kernels)."""
        ...

    def solve(
        self, problem: Any, grid: Any, plan: Any, chunks: ChunkQueue
    ) -> Iterator[tuple[int, dict]]:
        """Yield ``(chunk, columns)`` for each chunk of ``chunks``, in completion order."""
        ...


@runtime_checkable
class ProgressMeter(Protocol):
    """What is told of a sweep's progress (diffrax's injected meter)."""

    def start(self, done: int) -> None:
        """Computing begins; ``done`` points were already there (a resumed sweep)."""
        ...

    def update(self, points: int) -> None:
        """``points`` more points are done."""
        ...

    def close(self) -> None:
        """The sweep ended, finished or not."""
        ...
