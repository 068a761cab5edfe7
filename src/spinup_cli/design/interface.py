"""What every design of points offers: the interface chunks, workers and files rely on."""

from typing import Protocol, runtime_checkable

import numpy as np


@runtime_checkable
class PointDesign(Protocol):
    """A design of points, addressed by index in its own order.

    A grid, a sampled campaign and a sensitivity analysis's sample all offer
    it, so that chunks, workers, checkpoints, resume and Dask run them alike.
    Any range of points can be generated on its own, from the design and the
    indices alone: results do not depend on how the points are cut into
    chunks or spread over workers.
    """

    @property
    def size(self) -> int:
        """Points in the design, a Python int."""
        ...

    @property
    def names(self) -> tuple[str, ...]:
        """The columns that say what each point ran, in the output's order."""
        ...

    @property
    def parameters(self) -> tuple[str, ...]:
        """The names among :attr:`names` that are parameters (dotted config keys)."""
        ...

    def points(self, start: int = 0, stop: int | None = None) -> dict[str, np.ndarray]:
        """Values of points ``start`` to ``stop`` (exclusive), as :meth:`points_at`."""
        ...

    def points_at(self, index: np.ndarray) -> dict[str, np.ndarray]:
        """Values of the points at indices ``index`` (an int64 array): name -> array,
        for every name of :attr:`names` and every landing axis (``axes.AXES``)."""
        ...
