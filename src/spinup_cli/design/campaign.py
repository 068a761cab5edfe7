"""Sampled landing campaigns: the rows a ``[campaign]`` runs, in the grid's interface.

A campaign is ``landings`` sampled touchdowns, each run at every level of an
optional compare key (paired: the same landing at each level). Its rows are
landing-major, the compare level fastest. :class:`Campaign` offers what
:class:`~spinup_cli.design.grid.Grid` does (``size``, ``points``, ``points_at``,
``parameters``), so chunks, workers, checkpoints, resume and Dask run it
unchanged.

The inputs of landing i depend on the config and i alone: uniform numbers
in (0, 1) per landing and input, from the sampler, mapped through each
input's inverse CDF (closed forms over scipy.special), truncated to ``[min, max]`` by inverse
CDF on the truncated range. The random sampler draws its numbers in blocks
of :data:`BLOCK` landings, block b from a generator seeded with (seed, b);
Sobol' and Halton (scipy.stats.qmc) skip to landing i; a Latin hypercube is
one design of all the landings, made once per process.
"""

import functools
import warnings
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..axes import AXES, axis_array
from ..config.distributions import Distribution

BLOCK = 1024  # landings whose random numbers one generator draws


EDGE = 2.0**-53  # uniforms are kept in [EDGE, 1 - EDGE]: no inverse CDF meets an end


@functools.cache
def _latin_hypercube(dimensions, seed, landings):
    from scipy.stats import qmc

    return qmc.LatinHypercube(d=dimensions, seed=seed).random(landings)


def uniforms(sampler, seed, dimensions, landings, index):
    """The uniform numbers of the landings at ``index`` (int64 array): shape (n, dimensions)."""
    index = np.asarray(index, dtype=np.int64)
    if dimensions == 0 or index.size == 0:
        return np.empty((index.size, dimensions))
    if sampler == "random":
        out = np.empty((index.size, dimensions))
        blocks = index // BLOCK
        for block in np.unique(blocks):
            rows = blocks == block
            numbers = np.random.default_rng([seed, int(block)]).random((BLOCK, dimensions))
            out[rows] = numbers[index[rows] - block * BLOCK]
    elif sampler == "lhs":
        out = _latin_hypercube(dimensions, seed, landings)[index]
    else:
        from scipy.stats import qmc

        first, last = int(index.min()), int(index.max())
        engine = (qmc.Sobol if sampler == "sobol" else qmc.Halton)(
            d=dimensions, scramble=True, seed=seed
        )
        if first:
            engine.fast_forward(first)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # Sobol' balance: n need not be a power of 2
            out = engine.random(last - first + 1)[index - first]
    return np.clip(out, EDGE, 1.0 - EDGE)


@dataclass(frozen=True, eq=False)
class Campaign:
    """The rows of a campaign; the same interface as :class:`~spinup_cli.design.grid.Grid`."""

    spec: Any  # a config.CampaignSpec (a SensitivitySpec in design.sensitivity)
    landing: dict  # the [landing] values of the landing axes

    @classmethod
    def from_config(cls, config):
        return cls(config.campaign, {name: getattr(config.landing, name) for name in AXES})

    @property
    def levels(self):
        return self.spec.compare[1] if self.spec.compare else (None,)

    @property
    def names(self):
        """The columns that say what each row ran: landing, inputs, compare key."""
        return ("landing", *self.spec.names)

    @property
    def parameters(self):
        """The dotted names among the inputs and the compare key (core.lanes)."""
        return tuple(name for name in self.spec.names if name not in AXES)

    @property
    def size(self):
        return self.spec.landings * len(self.levels)

    @property
    def shape(self):
        return (self.spec.landings, len(self.levels))

    def points(self, start=0, stop=None):
        stop = self.size if stop is None else min(stop, self.size)
        return self.points_at(np.arange(start, stop, dtype=np.int64))

    def points_at(self, index):
        """Row values at row indices ``index``: name -> array, the landing axes always."""
        spec = self.spec
        index = np.asarray(index, dtype=np.int64)
        landing, level = np.divmod(index, len(self.levels))
        points = {"landing": landing, **self.inputs_at(landing)}
        if spec.compare:
            key, levels = spec.compare
            points[key] = axis_array(key, levels)[level]
        for name in AXES:
            points.setdefault(name, np.full(index.size, self.landing[name]))
        return points

    def inputs_at(self, landing):
        """The inputs of landings ``landing`` (int64 array): name -> array."""
        spec = self.spec
        sampled = [name for name, value in spec.inputs.items() if isinstance(value, Distribution)]
        numbers = uniforms(spec.sampler, spec.seed, len(sampled), spec.landings, landing)
        inputs = {}
        for name, value in spec.inputs.items():
            if isinstance(value, Distribution):
                inputs[name] = axis_array(name, value.sample(numbers[:, sampled.index(name)]))
            else:
                inputs[name] = axis_array(name, [value]).repeat(landing.size)
        return inputs
