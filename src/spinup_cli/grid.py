"""The sweep grid: the full product of the axes, slip_ratio slowest (INTERFACE.md).

Points are addressed by their index in grid order, so any range of them can be
generated on its own, without building the whole grid in memory.
"""

from dataclasses import dataclass

import numpy as np

from .config import AXES

AXIS_NAMES = tuple(AXES)  # slip_ratio, touchdown_speed, sink_rate: slowest first


@dataclass(frozen=True)
class Grid:
    slip_ratio: tuple
    touchdown_speed: tuple
    sink_rate: tuple

    @classmethod
    def from_config(cls, config):
        return cls(*(tuple(config.axis(name)) for name in AXIS_NAMES))

    @property
    def shape(self):
        return tuple(len(getattr(self, name)) for name in AXIS_NAMES)

    @property
    def size(self):
        return int(np.prod(self.shape, dtype=np.int64))

    def points(self, start=0, stop=None):
        """Axis values of points ``start`` to ``stop`` (exclusive), as float64 arrays.

        Returns ``(slip_ratio, touchdown_speed, sink_rate)``.
        """
        stop = self.size if stop is None else min(stop, self.size)
        index = np.arange(start, stop, dtype=np.int64)
        coords = np.unravel_index(index, self.shape)
        return tuple(
            np.asarray(getattr(self, name), dtype=np.float64)[c]
            for name, c in zip(AXIS_NAMES, coords, strict=True)
        )
