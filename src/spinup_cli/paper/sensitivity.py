"""The report's section "Which parameters decide the wear": Sobol' indices.

configs/sensitivity.toml's analysis under the default switches and under the
closest combination (paper.analysis.sensitivity_case gives each), its total
indices by input, and what they say of the pre-spun to static ratio.
"""

from .analysis import SENSITIVITY_OUTPUTS
from .loads import switches_text
from .reference import PRESPUN_RATIO

#: The inputs of configs/sensitivity.toml by what they describe, for the plain words.
FRICTION = "friction."
VERTICAL = ("aircraft.gear_stiffness", "aircraft.gear_damping", "tire.vertical_stiffness",
            "tire.radius", "sink_rate")  # fmt: skip


def sensitivity_headline(case):
    """The headline's line on the default switches' analysis."""
    ranked = case["outputs"]["ratio"]["indices"]
    top = ", ".join(f"{name} {values['ST']:.2f}" for name, values in list(ranked.items())[:4])
    ratio = case["ratio"]
    return (
        f"- Under the default switches with every physical parameter, the touchdown speed and "
        f"the sink rate ±20 %, that "
        f"ratio spans {ratio['p5']:.2%} to {ratio['p95']:.2%} (5th to 95th percentile); its "
        f"largest total Sobol' indices: {top}."
    )


def sensitivity_section(cases, best):
    """The section's lines: ``cases`` the (default, closest) analyses, ``best`` the
    closest switches."""
    default, _ = cases
    first = default["indices"]
    inputs = list(default["outputs"]["ratio"]["indices"])  # ranked by the ratio's ST
    half = max(
        entry["indices"][name]["ST_conf"] or 0.0
        for case in cases
        for output, entry in case["outputs"].items()
        if output == "static" or case["skids"]
        for name in inputs
    )
    return [
        "## Which parameters decide the wear: Sobol' indices",
        "",
        "configs/sensitivity.toml varies each physical parameter of the baseline (aircraft "
        "mass, gear stiffness and damping; tire radius, mass and vertical stiffness; rim "
        "radius and mass; the six friction parameters) and the touchdown speed and sink "
        "rate, each uniform over ±20 % of its baseline value; the number of wheels (a whole "
        f"number) and g are held. Saltelli's sample of {first['samples']} groups of "
        f"{first['group']} ({first['landings']} landings, `spinup sensitivity` with SALib), "
        "each landing run as a static wheel (s0 = 1) and pre-spun (s0 = 0), under the default "
        f"switches and under the closest combination ({switches_text(best)}). The table gives "
        "the total-order index ST of each output: the share of its variance that the input "
        "explains, alone and with the others (first-order S1 and the intervals: `spinup "
        f"summarize` of the files); the 95 % bootstrap half-widths are at most {half:.3f}. "
        "Rows are ranked by the default ratio's ST; results/sensitivity.png shows both "
        "indices."
        + "".join(
            _failures_sentence(name, case)
            for name, case in zip(("default", "closest"), cases, strict=True)
        ),
        "",
        *_indices_table(cases, inputs),
        "",
        " ".join(_meaning(cases)),
        "",
    ]


def _indices_table(cases, inputs):
    """ST of each input (rows) for each analysis and output; – where an output has none."""
    header = ["input", *(f"{w}: {o}" for w in ("default", "closest")
                         for o in ("static", "pre-spun", "ratio"))]  # fmt: skip
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for name in inputs:
        cells = []
        for case in cases:
            for output in SENSITIVITY_OUTPUTS:
                shown = output == "static" or case["skids"]
                value = case["outputs"][output]["indices"][name]["ST"] if shown else None
                cells.append("–" if value is None else f"{value:.3f}")
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    return lines


def _meaning(cases):
    """What the indices say of the pre-spun to static ratio, in sentences."""
    default, closest = cases
    ratio = default["ratio"]
    st = default["outputs"]["ratio"]["indices"]
    friction = sum(v["ST"] for n, v in st.items() if n.startswith(FRICTION))
    vertical = sum(v["ST"] for n, v in st.items() if n in VERTICAL)
    where = (
        "below every sample"
        if ratio["min"] > PRESPUN_RATIO
        else "above every sample"
        if ratio["max"] < PRESPUN_RATIO
        else "inside that range"
    )
    meaning = [
        f"Under the default switches the pre-spun to static ratio runs from {ratio['min']:.2%} "
        f"to {ratio['max']:.2%} over these ranges (5th to 95th percentile {ratio['p5']:.2%} to "
        f"{ratio['p95']:.2%}, median {ratio['p50']:.2%}), so the paper's 1.07 % lies {where}; "
        f"the total indices of the gear, the tire's radius and stiffness and the sink rate "
        f"sum to {vertical:.2f} (an interaction counts in each of its inputs), the six "
        f"friction parameters' to {friction:.3f}, so the ratio is decided by how the vertical "
        "load builds at "
        "touchdown (eq. 2), not by the LuGre coefficients the paper took from an anti-skid "
        "braking study.",
    ]
    if closest["skids"]:
        r = closest["ratio"]
        meaning.append(
            f"Under the closest combination the ratio runs from {r['min']:.2%} to "
            f"{r['max']:.2%} (median {r['p50']:.2%})."
        )
    else:
        meaning.append(
            "Under the closest combination the pre-spun wheel does not skid in any sample (its "
            f"wear is at most {closest['prespun_max']:.1g} N·s, rounding in λ(0)), so the ratio "
            "is 0 whatever the parameters and has no indices: the paper's 1.07 % is a skid of "
            "a size neither combination gives, and measuring its friction parameters better "
            "would not bring it back."
        )
    return meaning


def _failures_sentence(name, case):
    """What the landings the model cannot stand for take out of one analysis."""
    indices = case["indices"]
    failed = indices["failed_landings"]
    if not failed:
        return ""
    kept = min(entry["groups"] for entry in indices["results"])
    why = "; ".join(f"{rows} rows: {reason}" for reason, rows in case["failures"].items())
    return (
        f" Under the {name} switches {failed} of the {indices['landings']} sampled landings "
        f'fail at one slip or both ({why}; docs/model.md, "Where the model stops being '
        f'valid"): {indices["samples"] - kept} of the {indices["samples"]} groups are left '
        "out, so the indices describe the landings the model can stand for."
    )
