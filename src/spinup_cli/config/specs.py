"""The validated [campaign] and [sensitivity]: the types of :class:`~.tables.Config`'s
``campaign`` and ``sensitivity`` fields.

They are pydantic dataclasses, so a spec built in code is type-checked as
one parsed from TOML is; :mod:`.campaign` and :mod:`.sensitivity` validate a
table into one, with messages at its keys' lines. This module imports none
of the tables, so that :mod:`.tables` can type its fields with them.
"""

from __future__ import annotations

from pydantic import InstanceOf
from pydantic.dataclasses import dataclass

from .distributions.base import Distribution
from .sensitivity_methods import METHODS


@dataclass(frozen=True)
class CampaignSpec:
    """A validated [campaign]: inputs are name -> a :class:`~.distributions.Distribution`
    or a fixed value (a number, or a string of a switch)."""

    landings: int
    seed: int
    sampler: str
    inputs: dict[str, InstanceOf[Distribution] | float | int | str]
    compare: tuple  # (key, levels) or ()

    @property
    def names(self):
        return (*self.inputs, *self.compare[:1])

    def as_data(self):
        inputs = {}
        for name, value in self.inputs.items():
            if isinstance(value, Distribution):
                inputs[name] = value.as_data()
            else:
                inputs[name] = value
        data = {
            "landings": self.landings,
            "seed": self.seed,
            "sampler": self.sampler,
            "inputs": inputs,
        }
        if self.compare:
            data["compare"] = {self.compare[0]: list(self.compare[1])}
        return data


@dataclass(frozen=True)
class SensitivitySpec:
    """A validated [sensitivity]: inputs are name -> (min, max).

    Its rows are SALib's sample matrix, a row a landing, each at every
    compare level: Sobol' (Saltelli's scheme, first and total order)
    evaluates ``samples`` groups of D + 2 rows, Morris ``samples``
    trajectories of D + 1, D the number of inputs.
    """

    method: str
    samples: int
    seed: int
    levels: int  # Morris's grid levels p
    outputs: tuple[str, ...]
    inputs: dict[str, tuple[float, float]]
    compare: tuple  # (key, levels) or ()

    @property
    def group(self):
        """Rows of one Saltelli group or Morris trajectory."""
        return METHODS[self.method].group(len(self.inputs))

    @property
    def landings(self):
        return self.samples * self.group

    @property
    def names(self):
        return (*self.inputs, *self.compare[:1])

    def as_data(self):
        data = {
            "method": self.method,
            "samples": self.samples,
            "seed": self.seed,
            "outputs": list(self.outputs),
            "inputs": {name: {"min": lo, "max": hi} for name, (lo, hi) in self.inputs.items()},
            # The rows are SALib's: another version may sample other points.
            "sampler": f"SALib {_version_of('SALib')}",
        }
        if METHODS[self.method].takes_levels:
            data["levels"] = self.levels
        if self.compare:
            data["compare"] = {self.compare[0]: list(self.compare[1])}
        return data


def _version_of(distribution):
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version(distribution)
    except PackageNotFoundError:
        return "not installed"
