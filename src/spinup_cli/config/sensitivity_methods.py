"""The methods of [sensitivity]: each a class, looked up by name in :data:`METHODS`.

A method holds all that tells Sobol' indices from Morris's elementary
effects: the rows of its design (a group's size), SALib's sample of them and
its analysis of their outputs, the indices it gives and the one that ranks
the inputs, and how a check, a summary, a report and a figure word and draw
them. Designs (sampling) and analyses (indices) both reach it here, below
them. A new method is a new class here and nothing elsewhere.

SALib is an optional dependency, imported only where a method samples or
analyses: validating a config (``spinup check``) and ``--help`` import none of it.
"""

from __future__ import annotations

from typing import ClassVar


class SensitivityMethod:
    """What one method of [sensitivity] does, and how it is said and drawn."""

    name: ClassVar[str]  # [sensitivity] method
    title: ClassVar[str]  # what it computes, in words
    groups: ClassVar[str]  # what its rows come in, in words
    design_groups: ClassVar[str]  # the same, where the design is named
    extra_rows: ClassVar[int]  # a group's rows beyond one per input
    takes_levels: ClassVar[bool]  # whether [sensitivity] levels is its
    indices: ClassVar[tuple]  # per input, in the order the tables show them
    ranked_by: ClassVar[str]  # the index that ranks the inputs
    design: ClassVar[str]  # its rows in words, for summarize's caveat ({rows}: a group's)
    header: ClassVar[str]  # the head of a report's table of its indices
    #: The bars a figure draws per input: (index, its interval or None, legend).
    bars: ClassVar[tuple]

    def group(self, inputs):
        """Rows of one group of its design, for ``inputs`` inputs."""
        return inputs + self.extra_rows

    def described(self, spec):
        """Its design of ``spec`` in words, as ``spinup check`` lists it."""
        return f"{self.title}: {spec.samples} {self.design_groups}"

    def sample_warnings(self, samples):
        """Sentences on a design of ``samples`` groups worth a warning."""
        return []

    def formatted(self, value):
        """A finite index as a report's table shows it."""
        return f"{value:.4g}"

    def xlabel(self, unit):
        """A figure's axis of its indices, of an output in ``unit``."""
        raise NotImplementedError


class Sobol(SensitivityMethod):
    """Sobol' first and total order indices, from Saltelli's scheme: groups of
    D + 2 rows, the rows of two base matrices A and B and A with each input
    in turn taken from B."""

    name = "sobol"
    title = "Sobol' indices"
    groups = "groups"
    design_groups = "Saltelli groups"
    extra_rows = 2
    takes_levels = False
    indices = ("S1", "S1_conf", "ST", "ST_conf")
    ranked_by = "ST"
    design = (
        "SALib's Saltelli design for Sobol' indices: groups of D + 2 = {rows} rows "
        "that share their A and B points"
    )
    header = "| input | S1 | ±95 % | ST | ±95 % |"
    bars = (("S1", "S1_conf", "first order S1"), ("ST", "ST_conf", "total order ST"))

    def sample(self, problem, samples, seed, levels):
        from SALib.sample import sobol

        return sobol.sample(problem, samples, calc_second_order=False, seed=seed)

    def analyze(self, problem, inputs, outputs, spec, resamples, confidence):
        import numpy as np
        from SALib.analyze import sobol

        # A Generator, not the int: SALib's Sobol' analysis reads a seed of
        # 0 as none and draws its bootstrap from the global state.
        # default_rng(seed) passes through it unchanged.
        return sobol.analyze(
            problem, outputs, calc_second_order=False, num_resamples=resamples,
            conf_level=confidence, seed=np.random.default_rng(spec.seed),
        )  # fmt: skip

    def sample_warnings(self, samples):
        if not samples & (samples - 1):
            return []
        power = 1 << (samples - 1).bit_length()
        return [
            f"sensitivity.samples = {samples} is not a power of 2, where Sobol' sequences "
            f"are balanced; {power // 2} or {power} would be"
        ]

    def formatted(self, value):
        return f"{value:.3f}"

    def xlabel(self, unit):
        return "Sobol' index [-]"  # shares of a variance


class Morris(SensitivityMethod):
    """Morris's elementary effects: trajectories of D + 1 rows, one input
    moved at a time on a grid of ``levels``."""

    name = "morris"
    title = "Morris elementary effects"
    groups = "trajectories"
    design_groups = "trajectories"
    extra_rows = 1
    takes_levels = True
    indices = ("mu_star", "mu_star_conf", "sigma", "mu")
    ranked_by = "mu_star"
    design = (
        "SALib's Morris design: trajectories of D + 1 = {rows} rows, each one "
        "input's step from the last"
    )
    header = "| input | μ* | ±95 % | σ | μ |"
    bars = (
        ("mu_star", "mu_star_conf", "μ* (mean |elementary effect|)"),
        ("sigma", None, "σ (sd of the elementary effects)"),
    )

    def sample(self, problem, samples, seed, levels):
        from SALib.sample import morris

        return morris.sample(problem, samples, num_levels=levels, seed=seed)

    def analyze(self, problem, inputs, outputs, spec, resamples, confidence):
        from SALib.analyze import morris

        return morris.analyze(
            problem, inputs, outputs, num_resamples=resamples,
            conf_level=confidence, num_levels=spec.levels, seed=spec.seed,
        )  # fmt: skip

    def described(self, spec):
        return f"{self.title} on {spec.levels} levels: {spec.samples} {self.design_groups}"

    def xlabel(self, unit):
        return f"μ*, σ [{unit}]"  # in the output's unit per the input's whole range


#: Each method by its name, in the order messages list them.
METHODS = {method.name: method for method in (Sobol(), Morris())}
