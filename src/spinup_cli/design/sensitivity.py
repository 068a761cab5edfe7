"""The sample of a ``[sensitivity]`` analysis: SALib's matrix as rows of landings.

Sobol' indices from Saltelli's scheme (``samples`` groups of D + 2 rows: the
rows of two base matrices A and B, and A with each input in turn taken from
B), or Morris's elementary effects (``samples`` trajectories of D + 1 rows,
one input moved at a time on a grid of ``levels``). :class:`SensitivityDesign` gives
those rows the interface of a :class:`~.grid.Grid`, a row a landing and each
landing at every compare level, so chunks, workers, checkpoints, resume and
Dask run it as they run a campaign. SALib is an optional dependency
(``spinup-cli[sensitivity]``), imported only where the sample is made.
"""

import functools
import warnings

import numpy as np

from ..axes import AXES, axis_array
from ..config.distributions import Distribution
from ..config.sensitivity_methods import METHODS
from ..config.specs import CampaignSpec
from ..errors import BadUsage
from .campaign import Campaign

INSTALL = "pip install 'spinup-cli[sensitivity]'"


class MissingSALib(BadUsage, ImportError):
    """SALib is not installed; the message says how to install it."""


def require_salib():
    """Raise :class:`MissingSALib` unless SALib can be imported."""
    try:
        import SALib  # noqa: F401
    except ImportError:
        raise MissingSALib(f"spinup sensitivity needs SALib: {INSTALL}") from None


def salib_problem(inputs):
    """Inputs (name -> (min, max)) as SALib's problem dict."""
    return {
        "num_vars": len(inputs),
        "names": list(inputs),
        "bounds": [list(bounds) for bounds in inputs.values()],
    }


def sample_matrix(spec):
    """SALib's sample of the inputs, a row a landing: (landings, D), read-only."""
    return _sample(spec.method, tuple(spec.inputs.items()), spec.samples, spec.seed, spec.levels)


@functools.cache
def _sample(method, inputs, samples, seed, levels):
    # Once per process: every chunk a worker solves indexes the same matrix.
    require_salib()
    problem = salib_problem(dict(inputs))
    with warnings.catch_warnings():
        # Sobol's balance warning for a sample that is not a power of 2:
        # spinup check says it in words (sample_warnings).
        warnings.simplefilter("ignore")
        matrix = METHODS[method].sample(problem, samples, seed, levels)
    matrix = np.ascontiguousarray(matrix, dtype=np.float64)
    matrix.setflags(write=False)
    return matrix


def sample_warnings(spec):
    """Sentences on an analysis's design worth a warning (none for a sound one)."""
    return METHODS[spec.method].sample_warnings(spec.samples)


class SensitivityDesign(Campaign):
    """The rows of a sensitivity analysis; the interface of a
    :class:`~spinup_cli.design.grid.Grid`, laid out as a campaign's (``spec`` is a
    :class:`~spinup_cli.config.SensitivitySpec`)."""

    @classmethod
    def from_config(cls, config):
        return cls(config.sensitivity, {name: getattr(config.landing, name) for name in AXES})

    def inputs_at(self, landing):
        rows = sample_matrix(self.spec)[landing]
        return {name: axis_array(name, rows[:, j]) for j, name in enumerate(self.spec.inputs)}

    def stand_in(self):
        """A campaign of as many rows, its inputs uniform over the same ranges:
        what ``spinup check`` times in place of the design, without SALib."""
        inputs: dict[str, Distribution | float | int | str] = {
            name: Distribution("uniform", (("min", low), ("max", high)))
            for name, (low, high) in self.spec.inputs.items()
        }
        spec = CampaignSpec(self.spec.landings, self.spec.seed, "random", inputs, self.spec.compare)
        return Campaign(spec, self.landing)
