"""The sweep grid: the full product of the axes, slip_ratio slowest.

Points are addressed by their index in grid order, so any range of them can be
generated on its own, without building the whole grid in memory: a range axis
is kept as its three numbers (:class:`~spinup_cli.config.AxisRange`).
"""

import math
from dataclasses import dataclass

import numpy as np

from .config import AXES, AxisRange, axis_at

AXIS_NAMES = tuple(AXES)  # slip_ratio, touchdown_speed, sink_rate: slowest first


def _compact(values):
    # Lists become arrays once, here: a chunk then indexes them without
    # converting a tuple every time.
    return values if isinstance(values, AxisRange) else np.asarray(values, dtype=np.float64)


@dataclass(frozen=True, eq=False)
class Grid:
    slip_ratio: object  # each axis: a float64 array or an AxisRange
    touchdown_speed: object
    sink_rate: object

    @classmethod
    def from_config(cls, config):
        return cls(*(_compact(config.axis(name)) for name in AXIS_NAMES))

    @property
    def shape(self):
        return tuple(len(getattr(self, name)) for name in AXIS_NAMES)

    @property
    def size(self):
        """Points in the grid, a Python int (no int64 overflow)."""
        return math.prod(self.shape)

    def points(self, start=0, stop=None):
        """Axis values of points ``start`` to ``stop`` (exclusive), as float64 arrays.

        Returns ``(slip_ratio, touchdown_speed, sink_rate)``.
        """
        stop = self.size if stop is None else min(stop, self.size)
        return self.points_at(np.arange(start, stop, dtype=np.int64))

    def points_at(self, index):
        """Axis values of the points at grid indices ``index`` (int64 array)."""
        coords = np.unravel_index(index, self.shape)
        return tuple(
            axis_at(getattr(self, name), c) for name, c in zip(AXIS_NAMES, coords, strict=True)
        )
