"""The designs of points a config runs: a grid, a sampled campaign, an analysis's sample.

Each design offers one interface, :class:`~.interface.PointDesign` (``size``,
``names``, ``parameters``, ``points``, ``points_at``), so chunks, workers,
checkpoints, resume and Dask run them alike; :func:`design_of` picks a
config's.

May import: :mod:`spinup_cli.axes`, :mod:`spinup_cli.config` (distributions
and specs), numpy and scipy; SALib only where an analysis samples. Nothing of
solving, execution, output or the command line.
"""

from .campaign import Campaign
from .grid import Grid
from .interface import PointDesign
from .sensitivity import SensitivityDesign


def design_of(config) -> PointDesign:
    """The rows a config runs: its :class:`Grid`, its sampled :class:`Campaign`,
    or its sensitivity analysis's sample (:class:`SensitivityDesign`)."""
    if config.campaign is not None:
        return Campaign.from_config(config)
    if config.sensitivity is not None:
        return SensitivityDesign.from_config(config)
    return Grid.from_config(config)


__all__ = ["Campaign", "Grid", "PointDesign", "SensitivityDesign", "design_of"]
