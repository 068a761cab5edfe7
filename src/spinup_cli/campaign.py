"""Sampled landing campaigns: the rows a ``[campaign]`` runs, in the grid's interface.

A campaign is ``landings`` sampled touchdowns, each run at every level of an
optional compare key (paired: the same landing at each level). Its rows are
landing-major, the compare level fastest. :class:`Campaign` offers what
:class:`~spinup_cli.grid.Grid` does (``size``, ``points``, ``points_at``,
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
import math
import warnings
from dataclasses import dataclass

import numpy as np

from .config import AXES
from .grid import axis_array

BLOCK = 1024  # landings whose random numbers one generator draws
EDGE = 2.0**-53  # uniforms are kept in [EDGE, 1 - EDGE]: no inverse CDF meets an end


@dataclass(frozen=True)
class Distribution:
    """One input's distribution, as [campaign.inputs] gives it (validated by config.py)."""

    kind: str  # normal | lognormal | uniform | triangular | weibull | choice | empirical
    parameters: tuple  # (name, value) pairs, as written
    values: tuple = ()  # choice and empirical: the values to draw from
    weights: tuple = ()  # choice: their weights (empty: equal)

    def get(self, name, default=None):
        return dict(self.parameters).get(name, default)

    def cdf(self, x):
        """The untruncated CDF of a continuous kind at ``x`` (a number).

        In the math module (erfc keeps both tails accurate), so that
        validating a config (``spinup check``) imports no scipy.
        """
        get = self.get
        if self.kind == "normal":
            return 0.5 * math.erfc(-(x - get("mean")) / (get("sd") * math.sqrt(2.0)))
        if self.kind == "lognormal":
            if x <= 0.0:
                return 0.0
            return 0.5 * math.erfc(-math.log(x / get("median")) / (get("sigma") * math.sqrt(2.0)))
        if self.kind == "weibull":
            return 0.0 if x <= 0.0 else -math.expm1(-((x / get("scale")) ** get("shape")))
        return min(max((x - get("min")) / (get("max") - get("min")), 0.0), 1.0)  # no truncation

    def ppf(self, p, ndtri=None):
        """The untruncated inverse CDF of a continuous kind at probabilities ``p`` (an array).

        Closed forms over scipy.special's ``ndtri`` (on which scipy.stats's
        normal is built): importing scipy.stats would cost each worker 0.6 s.
        ndtri: the standard normal's inverse CDF to use instead (a scalar
        ``p`` may take the standard library's, as :meth:`quantile` does).
        """
        if ndtri is None:
            from scipy.special import ndtri

        get = self.get
        if self.kind == "normal":
            return get("mean") + get("sd") * ndtri(p)
        if self.kind == "lognormal":
            return get("median") * np.exp(get("sigma") * ndtri(p))
        if self.kind == "weibull":
            return get("scale") * (-np.log1p(-p)) ** (1.0 / get("shape"))
        low, high = get("min"), get("max")
        if self.kind == "uniform":
            return low + p * (high - low)
        mode = get("mode")  # triangular
        split = (mode - low) / (high - low)
        rising = low + np.sqrt(p * (high - low) * (mode - low))
        falling = high - np.sqrt((1.0 - p) * (high - low) * (high - mode))
        return np.where(p < split, rising, falling)

    def quantile(self, q):
        """The ``q`` quantile (0 < q < 1, a number) of a continuous kind after its
        truncation, in the standard library alone: ``spinup check`` imports no scipy."""
        from statistics import NormalDist

        low, high = self.window()
        return float(self.ppf(low + q * (high - low), NormalDist().inv_cdf))

    def window(self):
        """``(F(min), F(max))``: the part of the CDF the truncation keeps."""
        if self.kind in ("uniform", "triangular"):
            return 0.0, 1.0
        low, high = self.get("min"), self.get("max")
        return (0.0 if low is None else self.cdf(low)), (1.0 if high is None else self.cdf(high))

    def sample(self, uniforms):
        """Values at uniform numbers in (0, 1): inverse CDF, or the values' index."""
        if self.kind == "choice":
            weights = np.asarray(self.weights or [1.0] * len(self.values), dtype=np.float64)
            edges = np.cumsum(weights) / weights.sum()
            index = np.minimum(np.searchsorted(edges, uniforms, side="right"), len(edges) - 1)
            return np.asarray(self.values, dtype=object)[index]  # grid.axis_array types them
        if self.kind == "empirical":
            values = np.asarray(self.values, dtype=np.float64)
            index = np.minimum((uniforms * len(values)).astype(np.int64), len(values) - 1)
            return values[index]
        low, high = self.window()
        return self.ppf(low + uniforms * (high - low))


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
    """The rows of a campaign; the same interface as :class:`~spinup_cli.grid.Grid`."""

    spec: object  # config.CampaignSpec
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


def describe(distribution):
    """A distribution in words, for ``spinup check``."""
    if not isinstance(distribution, Distribution):
        return f"fixed at {distribution}"
    if distribution.kind == "choice":
        weights = distribution.weights or [1.0] * len(distribution.values)
        total = math.fsum(weights)
        return "choice of " + ", ".join(
            f"{v} ({w / total:.0%})" for v, w in zip(distribution.values, weights, strict=True)
        )
    if distribution.kind == "empirical":
        return f"empirical, {len(distribution.values)} values resampled"
    written = ", ".join(f"{k} = {v:g}" for k, v in distribution.parameters)
    return f"{distribution.kind} ({written})"
