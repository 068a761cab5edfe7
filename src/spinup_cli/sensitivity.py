"""Global sensitivity analysis with SALib: the rows an analysis runs, and its indices.

A ``[sensitivity]`` (:class:`~spinup_cli.config.SensitivitySpec`) varies its
inputs over their ranges on SALib's sample matrix: Sobol' indices from
Saltelli's scheme (``samples`` groups of D + 2 rows: the rows of two base
matrices A and B, and A with each input in turn taken from B), or Morris's
elementary effects (``samples`` trajectories of D + 1 rows, one input moved
at a time on a grid of ``levels``). :class:`Design` gives those rows the
interface of a :class:`~spinup_cli.grid.Grid`, a row a landing and each
landing at every compare level, so chunks, workers, checkpoints, resume and
Dask run it as they run a campaign. :func:`analyze` computes the indices of
each output from the finished file; a failed landing (or an output that is
NaN) takes its whole group or trajectory out of the analysis, since each
index is a difference within one.

SALib is an optional dependency (``spinup-cli[sensitivity]``): this module
imports it only where it samples or analyses, so validating a config
(``spinup check``) needs none of it.
"""

import functools
import json
import math
import warnings

import numpy as np

from .campaign import Campaign, Distribution
from .config import AXES, CampaignSpec
from .grid import axis_array

INSTALL = "pip install 'spinup-cli[sensitivity]'"
CONFIDENCE = 0.95
RESAMPLES = 100  # bootstrap resamples behind SALib's confidence intervals
#: The indices each method gives, per input, in the order the tables show them.
INDICES = {
    "sobol": ("S1", "S1_conf", "ST", "ST_conf"),
    "morris": ("mu_star", "mu_star_conf", "sigma", "mu"),
}
RANKED_BY = {"sobol": "ST", "morris": "mu_star"}
#: What each method computes, and what its rows come in, in words.
METHOD_NAMES = {"sobol": "Sobol' indices", "morris": "Morris elementary effects"}
GROUP_NAMES = {"sobol": "groups", "morris": "trajectories"}


class MissingSALib(ImportError):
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
        if method == "sobol":
            from SALib.sample import sobol

            matrix = sobol.sample(problem, samples, calc_second_order=False, seed=seed)
        else:
            from SALib.sample import morris

            matrix = morris.sample(problem, samples, num_levels=levels, seed=seed)
    matrix = np.ascontiguousarray(matrix, dtype=np.float64)
    matrix.setflags(write=False)
    return matrix


def sample_warnings(spec):
    """Sentences on an analysis's design worth a warning (none for a sound one)."""
    said = []
    samples = spec.samples
    if spec.method == "sobol" and samples & (samples - 1):
        power = 1 << (samples - 1).bit_length()
        said.append(
            f"sensitivity.samples = {samples} is not a power of 2, where Sobol' sequences "
            f"are balanced; {power // 2} or {power} would be"
        )
    return said


class Design(Campaign):
    """The rows of a sensitivity analysis; the interface of a
    :class:`~spinup_cli.grid.Grid`, laid out as a campaign's (``spec`` is a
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
        inputs = {
            name: Distribution("uniform", (("min", low), ("max", high)))
            for name, (low, high) in self.spec.inputs.items()
        }
        spec = CampaignSpec(self.spec.landings, self.spec.seed, "random", inputs, self.spec.compare)
        return Campaign(spec, self.landing)


def _targets(spec):
    """What is analysed: (label, output, level index, level index divided by or None)."""
    from .storage import label

    if not spec.compare:
        return [(output, output, 0, None) for output in spec.outputs]
    key, levels = spec.compare
    named = [label(key, {}, v) for v in levels]
    targets = [
        (f"{output} at {named[k]}", output, k, None)
        for output in spec.outputs
        for k in range(len(levels))
    ]
    # Each level's wear relative to the first level's, paired at the same inputs.
    targets += [
        (f"wear at {named[k]} / at {named[0]}", "wear", k, 0) for k in range(1, len(levels))
    ]
    return targets


def analyze(frame, spec):
    """The indices of every output, from an analysis's rows (a DataFrame in file order).

    Returns plain data: the method and design, how many landings failed, and
    per output (each compare level's, and each level's wear relative to the
    first's) the groups analysed and each input's indices (:data:`INDICES`),
    ranked by ST (Morris: mu*), with a warning for every group left out.
    """
    require_salib()
    from SALib.analyze import morris, sobol

    levels = len(spec.compare[1]) if spec.compare else 1
    rows = spec.landings * levels
    if len(frame) != rows:
        raise ValueError(f"an analysis of {rows} rows was given {len(frame)}")
    problem = salib_problem(spec.inputs)
    ok = (frame["status"].to_numpy() == "ok").reshape(spec.landings, levels).all(axis=1)
    first = frame.iloc[::levels]  # a landing's inputs, at its first level
    inputs = np.column_stack([first[name].to_numpy(np.float64) for name in spec.inputs])
    unit = GROUP_NAMES[spec.method]
    results = []
    for label, output, level, divisor in _targets(spec):
        values = frame[output].to_numpy(np.float64).reshape(spec.landings, levels)
        with np.errstate(divide="ignore", invalid="ignore"):
            y = values[:, level] / values[:, divisor] if divisor is not None else values[:, level]
        usable = (ok & np.isfinite(y)).reshape(spec.samples, spec.group).all(axis=1)
        kept = int(usable.sum())
        entry = {"label": label, "output": output, "groups": kept, "warnings": []}
        left = spec.samples - kept
        if left:
            failed = int((~ok).sum())
            nan = int((ok & ~np.isfinite(y)).sum())
            why = ", ".join(
                part
                for part in (
                    f"{failed} landings failed" if failed else "",
                    f"{nan} landings give no finite value" if nan else "",
                )
                if part
            )
            entry["warnings"].append(
                f"{label}: {why}; their {left} of {spec.samples} {unit} are left out of "
                "the analysis"
            )
        names = INDICES[spec.method]
        if kept < 2:
            entry["warnings"].append(f"{label}: fewer than 2 {unit} left; no indices")
            indices = {name: dict.fromkeys(names, math.nan) for name in spec.inputs}
        else:
            keep = np.repeat(usable, spec.group)
            with warnings.catch_warnings(), np.errstate(divide="ignore", invalid="ignore"):
                warnings.simplefilter("ignore")  # a constant output: NaN indices, said below
                if spec.method == "sobol":
                    # A Generator, not the int: SALib's Sobol' analysis reads a
                    # seed of 0 as none and draws its bootstrap from the global
                    # state. default_rng(seed) passes through it unchanged.
                    found = sobol.analyze(
                        problem, y[keep], calc_second_order=False, num_resamples=RESAMPLES,
                        conf_level=CONFIDENCE, seed=np.random.default_rng(spec.seed),
                    )  # fmt: skip
                else:
                    found = morris.analyze(
                        problem, inputs[keep], y[keep], num_resamples=RESAMPLES,
                        conf_level=CONFIDENCE, num_levels=spec.levels, seed=spec.seed,
                    )  # fmt: skip
            indices = {
                name: {index: float(found[index][j]) for index in names}
                for j, name in enumerate(spec.inputs)
            }
            if np.ptp(y[keep]) == 0:  # finite: groups with a NaN were left out
                entry["warnings"].append(f"{label}: the output does not vary; no indices")
        ranked = RANKED_BY[spec.method]
        order = sorted(indices, key=lambda n: -_or_low(indices[n][ranked]))
        entry["indices"] = {name: indices[name] for name in order}
        results.append(entry)
    from .landing import column_unit

    return {
        "method": spec.method,
        "inputs": {
            name: {"min": low, "max": high, "unit": column_unit(name)}
            for name, (low, high) in spec.inputs.items()
        },
        "compare": {spec.compare[0]: list(spec.compare[1])} if spec.compare else {},
        "samples": spec.samples,
        "group": spec.group,
        "landings": spec.landings,
        "levels": levels,
        "failed_landings": int((~ok).sum()),
        "confidence": CONFIDENCE,
        "results": results,
    }


def _or_low(value):
    return value if math.isfinite(value) else -math.inf


def indices_metadata(spec):
    """``annotate`` for :func:`~spinup_cli.orchestration.sweep_to_file`: the
    file's indices as its ``spinup.sensitivity`` metadata (None if it has them)."""

    def annotate(path):
        from .storage import read_metadata

        if "sensitivity" in read_metadata(path):
            return None
        import pandas as pd

        from .summary import strict_json

        columns = dict.fromkeys(["status", *spec.inputs, *spec.outputs, "wear"])
        frame = pd.read_parquet(path, columns=list(columns))
        return {"sensitivity": json.dumps(strict_json(analyze(frame, spec)), allow_nan=False)}

    return annotate


def design_words(indices, groups=None):
    """E.g. "Sobol' indices, 2048 of 2048 groups of 18 landings" (``groups``
    those analysed; without it, the design alone)."""
    method = indices["method"]
    counted = indices["samples"] if groups is None else f"{groups} of {indices['samples']}"
    return f"{METHOD_NAMES[method]}, {counted} {GROUP_NAMES[method]} of {indices['group']} landings"


def as_markdown(indices):
    """The indices as Markdown tables, one per output, inputs ranked."""
    units = {name: given["unit"] for name, given in indices["inputs"].items()}
    method = indices["method"]
    header = (
        "| input | S1 | ±95 % | ST | ±95 % |"
        if method == "sobol"
        else "| input | μ* | ±95 % | σ | μ |"
    )
    out = []
    for entry in indices["results"]:
        out += [
            f"### {entry['label']}",
            "",
            f"{design_words(indices, entry['groups'])}.",
            "",
            header,
            "|---|---|---|---|---|",
        ]
        for name, values in entry["indices"].items():
            shown = name + (f" [{units[name]}]" if units.get(name, "-") != "-" else "")
            cells = [_or_dash(values[k], method) for k in INDICES[method]]
            out.append(f"| {shown} | " + " | ".join(cells) + " |")
        out += [*(f"Warning: {w}" for w in entry["warnings"]), ""]
    return "\n".join(out) + "\n"


def _or_dash(value, method):
    if value is None or not math.isfinite(value):
        return "-"
    return f"{value:.3f}" if method == "sobol" else f"{value:.4g}"
