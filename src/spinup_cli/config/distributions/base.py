"""What every kind of distribution is: a pydantic model of its table, and the
validated input (:class:`Distribution`) that carries its kind's name."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import ClassVar, get_args

from pydantic import BaseModel, ConfigDict, PrivateAttr, model_validator

from ...axes import axis_extremes


@dataclass(frozen=True)
class Distribution:
    """One input's distribution, as [campaign.inputs] gives it, validated.

    What it does is its kind's (:attr:`law`, a class of
    :data:`~spinup_cli.config.distributions.DISTRIBUTIONS`), looked up by name.
    """

    kind: str  # a name of DISTRIBUTIONS
    parameters: tuple  # (name, value) pairs, as written
    values: tuple = ()  # choice and empirical: the values to draw from
    weights: tuple = ()  # choice: their weights (empty: equal)

    def get(self, name, default=None):
        return dict(self.parameters).get(name, default)

    @cached_property
    def law(self):
        """This input's kind, holding its parameters: what each method below asks."""
        from . import DISTRIBUTIONS

        return DISTRIBUTIONS[self.kind].of(self)

    def window(self):
        return self.law.window()

    def sample(self, uniforms):
        return self.law.sample(uniforms)

    def support(self):
        return self.law.support()

    def median(self):
        return self.law.median()

    def reach(self, far_quantile):
        return self.law.reach(far_quantile)

    def ends(self, name):
        return self.law.ends(name)

    def describe(self):
        return self.law.describe()

    def as_data(self):
        """The input as the file's resolved config records it."""
        return {"distribution": self.kind, **dict(self.parameters), **self.law.recorded()}


class Table(BaseModel):
    """An input's table as TOML writes it: its keys, no others; a min below its max."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True, allow_inf_nan=False)

    @model_validator(mode="after")
    def _ordered(self):
        low, high = getattr(self, "min", None), getattr(self, "max", None)
        if low is not None and high is not None and low >= high:
            raise ValueError(f"min ({low:g}) must be below max ({high:g})")
        return self


class RangeSpec(Table):
    """An analysis input's range, ``{ min = ..., max = ... }`` [the input's unit]."""

    min: float
    max: float


class Kind(Table):
    """One kind of distribution, as [campaign.inputs] writes it and as it draws.

    A subclass is a kind of :data:`~spinup_cli.config.distributions.DISTRIBUTIONS`:
    its fields validate its table, :meth:`validated` makes the input of one,
    and the rest answer for a :class:`Distribution` of it (:meth:`of`).
    """

    # The validated input this instance answers for (set by of, not by a table).
    _given: Distribution | None = PrivateAttr(None)

    @classmethod
    def name(cls):
        """Its name, its table's ``distribution``: a key of DISTRIBUTIONS."""
        return get_args(cls.model_fields["distribution"].annotation)[0]

    @classmethod
    def keys(cls):
        """``(required, optional)``: the keys its table takes, in the order of its fields."""
        fields = {f.alias or n: f for n, f in cls.model_fields.items() if n != "distribution"}
        required = tuple(key for key, field in fields.items() if field.is_required())
        return required, tuple(key for key in fields if key not in required)

    @classmethod
    def of(cls, distribution):
        """The kind holding ``distribution``'s parameters (validated where it was made)."""
        law = cls.model_construct(**dict(distribution.parameters))
        law._given = distribution
        return law

    @property
    def given(self):
        return self._given

    def recorded(self):
        """What the resolved config records beyond the parameters as written."""
        return {}


class Discrete(Kind):
    """A kind that draws from a list of values: its smallest and largest are its ends."""

    #: How :func:`~spinup_cli.config.distributions.input_ends` names its ends.
    ENDS: ClassVar[str]

    def drawn(self):
        """The values a landing can draw."""
        return self.given.values

    def support(self):
        """``(smallest, largest)`` of the values a landing can draw."""
        low, high = axis_extremes(self.drawn())
        return tuple(v.item() if hasattr(v, "item") else v for v in (low, high))

    def ends(self, name):
        low, high = self.support()
        ends = [(low, f"{name} = {low:g} ({self.ENDS.format('smallest')})")]
        return ends + (
            [(high, f"{name} = {high:g} ({self.ENDS.format('largest')})")] if high != low else []
        )
