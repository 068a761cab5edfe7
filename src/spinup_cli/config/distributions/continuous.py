"""The continuous kinds: sampled by inverse CDF, truncated to ``[min, max]``.

The CDFs are in the math module (erfc keeps both tails accurate) and the
inverse CDFs closed forms over scipy.special's ``ndtri`` (on which
scipy.stats's normal is built): validating a config (``spinup check``)
imports no scipy, and a worker not the whole of scipy.stats.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, ClassVar, Literal

import numpy as np
from pydantic import Field, model_validator

from .base import Distribution, Kind

FAR = 1e300  # where an unbounded end is checked: any value beyond is as bad


OPEN_END = 5e-324  # where an open end at 0 is checked: the values above it


class Continuous(Kind):
    """A kind with a density; min and max, where it has them, bound its support."""

    #: Where it reaches without min and max: ``(lowest, highest)``.
    NATURAL: ClassVar[tuple] = (-math.inf, math.inf)
    #: Whether min and max truncate it, so that an end at 0 is an open one.
    TRUNCATED: ClassVar[bool] = False

    if TYPE_CHECKING:  # what every kind of it defines, declared for the type checker
        min: float | None
        max: float | None

        def cdf(self, x): ...

        def inverse(self, p, ndtri): ...

    @classmethod
    def validated(cls, name, model, spec, check, base):
        """The input of ``model`` (its table ``spec``), each end of its support
        checked by ``check`` as the input's own table checks a value."""
        given = model.model_dump(by_alias=True)
        numbers = {
            key: float(given[key])
            for key in spec
            if key != "distribution" and given[key] is not None
        }
        distribution = Distribution(cls.name(), tuple(numbers.items()))
        for end, side, at in distribution.law.checked_ends():
            if math.isinf(end):
                try:
                    check(at)
                except ValueError:
                    raise ValueError(
                        f"a {cls.name()} distribution reaches {end:g}, where {name} is not "
                        f"valid: give {side}"
                    ) from None
            else:
                check(at)
        window = distribution.window()
        if not window[1] > window[0]:
            raise ValueError(
                "min and max leave no probability to draw from: widen them towards the "
                "distribution's centre"
            )
        return distribution

    def support(self):
        """``(lowest, highest)`` it reaches after truncation."""
        low, high = self.NATURAL
        low = low if self.min is None else max(low, self.min)
        return low, high if self.max is None else min(high, self.max)

    def checked_ends(self):
        """Each end of the support as the checks take it: ``(end, side, checked at)``,
        an infinite end at :data:`FAR`, an open end at 0 at :data:`OPEN_END`."""
        low, high = self.support()
        for end, side in ((low, "min"), (high, "max")):
            if math.isinf(end):
                yield end, side, math.copysign(FAR, end)
            elif end == 0.0 and side == "min" and self.TRUNCATED:
                yield end, side, OPEN_END
            else:
                yield end, side, end

    def ends(self, name):
        """The ends :func:`~spinup_cli.config.checks.check_corners` takes, in words."""
        ends, kind = [], self.name()
        for end, side, at in self.checked_ends():
            unbounded = f"{name} -> {end:g} (its {kind} distribution has no {side}: give one)"
            if math.isinf(end):
                ends.append((at, unbounded))
            elif at == OPEN_END:
                written = f"{name} = 0 (its distribution's min)"
                ends.append((at, written if self.min is not None else unbounded))
            else:
                ends.append((at, f"{name} = {end:g} (its distribution's {side})"))
        return ends

    def reach(self, far_quantile):
        """``(values, far)``: its lowest and highest value after truncation, an
        end that no min or max bounds its ``far_quantile`` (or 1 less it)
        quantile; far maps those ends to their quantile."""
        ends, far = [], {}
        quantiles = (far_quantile, 1.0 - far_quantile)
        for side, end, q in zip(("min", "max"), self.support(), quantiles, strict=True):
            if getattr(self, side) is None:
                end = self.quantile(q)
                far[end] = q
            ends.append(end)
        return tuple(ends), far

    def ppf(self, p, ndtri=None):
        """The untruncated inverse CDF at probabilities ``p`` (an array).

        ndtri: the standard normal's inverse CDF to use instead of
        scipy.special's (a scalar ``p`` may take the standard library's, as
        :meth:`quantile` does).
        """
        if ndtri is None:
            from scipy.special import ndtri as scipy_ndtri

            ndtri = scipy_ndtri
        return self.inverse(p, ndtri)

    def window(self):
        """``(F(min), F(max))``: the part of the CDF the truncation keeps."""
        return 0.0, 1.0

    def quantile(self, q):
        """The ``q`` quantile (0 < q < 1, a number) after truncation, in the
        standard library alone: ``spinup check`` imports no scipy."""
        from statistics import NormalDist

        low, high = self.window()
        return float(self.ppf(low + q * (high - low), NormalDist().inv_cdf))

    def median(self):
        return self.quantile(0.5)

    def sample(self, uniforms):
        """Values at uniform numbers in (0, 1): the inverse CDF on the truncated range."""
        low, high = self.window()
        return self.ppf(low + uniforms * (high - low))

    def describe(self):
        written = ", ".join(f"{k} = {v:g}" for k, v in self.given.parameters)
        return f"{self.name()} ({written})"


class Truncated(Continuous):
    """A kind min and max only truncate, each optional."""

    TRUNCATED: ClassVar[bool] = True

    min: float | None = None  # truncation [the input's unit]
    max: float | None = None

    def window(self):
        low, high = self.min, self.max
        return (0.0 if low is None else self.cdf(low)), (1.0 if high is None else self.cdf(high))


class Normal(Truncated):
    distribution: Literal["normal"]
    mean: float
    sd: float = Field(gt=0)

    def cdf(self, x):
        return 0.5 * math.erfc(-(x - self.mean) / (self.sd * math.sqrt(2.0)))

    def inverse(self, p, ndtri):
        return self.mean + self.sd * ndtri(p)


class Lognormal(Truncated):
    NATURAL: ClassVar[tuple] = (0.0, math.inf)

    distribution: Literal["lognormal"]
    median_: float = Field(gt=0, alias="median")
    sigma: float = Field(gt=0)  # of the logarithm [-]

    def cdf(self, x):
        if x <= 0.0:
            return 0.0
        return 0.5 * math.erfc(-math.log(x / self.median_) / (self.sigma * math.sqrt(2.0)))

    def inverse(self, p, ndtri):
        return self.median_ * np.exp(self.sigma * ndtri(p))


class Weibull(Truncated):
    NATURAL: ClassVar[tuple] = (0.0, math.inf)

    distribution: Literal["weibull"]
    shape: float = Field(gt=0)  # [-]
    scale: float = Field(gt=0)

    def cdf(self, x):
        return 0.0 if x <= 0.0 else -math.expm1(-((x / self.scale) ** self.shape))

    def inverse(self, p, ndtri):
        return self.scale * (-np.log1p(-p)) ** (1.0 / self.shape)


class Uniform(Continuous):
    distribution: Literal["uniform"]
    min: float
    max: float

    def cdf(self, x):
        return min(max((x - self.min) / (self.max - self.min), 0.0), 1.0)

    def inverse(self, p, ndtri):
        return self.min + p * (self.max - self.min)


class Triangular(Continuous):
    distribution: Literal["triangular"]
    min: float
    mode: float
    max: float

    @model_validator(mode="after")
    def _mode_inside(self):
        if not self.min <= self.mode <= self.max:
            raise ValueError("mode must lie between min and max")
        return self

    def cdf(self, x):
        low, mode, high = self.min, self.mode, self.max
        if x <= low:
            return 0.0
        if x >= high:
            return 1.0
        if x < mode:
            return (x - low) ** 2 / ((high - low) * (mode - low))
        return 1.0 - (high - x) ** 2 / ((high - low) * (high - mode))

    def inverse(self, p, ndtri):
        low, mode, high = self.min, self.mode, self.max
        split = (mode - low) / (high - low)
        rising = low + np.sqrt(p * (high - low) * (mode - low))
        falling = high - np.sqrt((1.0 - p) * (high - low) * (high - mode))
        return np.where(p < split, rising, falling)
