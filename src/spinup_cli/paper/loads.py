"""The report's section "Spin-up loads and energy": the baseline's drag, heat and wheel energy.

The baseline landing of one main-gear tire, static and pre-spun, under the
default switches, under them with the two-mass gear, and under the closest
combination: the spin-up drag at its peak, the vertical load then, the heat
of the skid and the wheel's energy, set beside 14 CFR 25.479(d)(1) and
25.473(e).
"""

from .analysis import SWITCHES

#: The loads section's run under the default switches but vertical_load = "tire".
TWO_MASS = "two-mass gear"

#: 14 CFR 25.479(d)(1): the drag of the level landing with the largest vertical
#: reaction is at least this fraction of it; 25.473(e): μ need not exceed 0.8.
CFR_DRAG_RATIO, CFR_MU = 0.25, 0.8


def switches_text(row):
    """A switch combination in words: ``vertical_load = gear, ...``."""
    return ", ".join(f"{k} = {row[k]}" for k in SWITCHES)


def agreement(archard, heat):
    """Whether Archard's and the energy measure agree on a pre-spun to static ratio."""
    if abs(heat / archard - 1) < 0.1:
        return "the two wear measures agree within a tenth."
    return (
        f"the two wear measures differ by a factor {max(heat, archard) / min(heat, archard):.2f}."
    )


def loads_section(runs, best):
    """The section's lines: ``runs`` maps "default", :data:`TWO_MASS` and "closest"
    to {s0: run_landing summary} at s0 = 1 and 0; ``best`` the closest switches."""
    default = runs["default"]
    return [
        "## Spin-up loads and energy",
        "",
        "The baseline landing (75.6 m/s, 2 m/s) of one main-gear tire under the default "
        "switches, under them with the two-mass gear, and under the closest combination "
        f"({switches_text(best)}): the spin-up drag "
        "F_x = μ F_R at its peak (located on the dense output) and the vertical load then, the "
        "friction energy ∫ F_x v_r dt (the heat of the skid) and the wheel's kinetic energy "
        "½ I (ω(T)² − ω(0)²), whose sum is the drag's work on the aircraft.",
        "",
        *_loads_table(runs),
        "",
        " ".join(_eq2_text(default[1.0], default[0.0])),
        "",
        " ".join(_two_mass_text(runs[TWO_MASS], default[1.0])),
        "",
    ]


def _loads_table(runs):
    columns = [(label, s0) for label in runs for s0 in (1.0, 0.0)]
    names = {1.0: "static wheel", 0.0: "pre-spun"}
    header = ["", *(f"{label}: {names[s0]}" for label, s0 in columns)]

    def row(title, value, fmt):
        cells = [format(value(runs[label][s0]), fmt) for label, s0 in columns]
        return f"| {title} | " + " | ".join(cells) + " |"

    return [
        "| " + " | ".join(header) + " |",
        "|" + "---|" * len(header),
        row("peak drag F_x [kN]", lambda r: r["peak_drag"] / 1e3, ".1f"),
        row("when [s]", lambda r: r["peak_drag_time"], ".4f"),
        row("vertical load F_R then [kN]", lambda r: r["vertical_load_at_peak_drag"] / 1e3, ".1f"),
        row(
            "drag / vertical [-]", lambda r: r["peak_drag"] / r["vertical_load_at_peak_drag"], ".3f"
        ),
        row("friction energy (heat) [kJ]", lambda r: r["friction_energy"] / 1e3, ".2f"),
        row("wheel energy [kJ]", lambda r: r["wheel_energy"] / 1e3, ".2f"),
        row("peak vertical load [kN]", lambda r: r["peak_load"] / 1e3, ".1f"),
    ]


def _eq2_text(static, prespun):
    """The default switches' static and pre-spun wheels, against the regulations."""
    ratio = static["peak_drag"] / static["vertical_load_at_peak_drag"]
    at_touchdown = static["peak_drag_time"] == 0.0
    archard = prespun["wear"] / static["wear"]
    heat = prespun["friction_energy"] / static["friction_energy"]
    return [
        f"Under the default switches the static wheel's spin-up drag peaks at "
        f"{static['peak_drag'] / 1e3:.0f} kN, {ratio:.0%} of the vertical load at that moment"
        + (
            ", at touchdown itself: eq. 2 puts the damper's full force on the tire at t = 0, "
            "where a real tire carries nothing yet, so this peak overstates the load."
            if at_touchdown
            else "."
        ),
        f"14 CFR 25.479(d)(1) asks for a drag of at least {CFR_DRAG_RATIO:.0%} of the largest "
        f"vertical reaction, and 25.473(e) need not take μ above {CFR_MU}: the model's μ "
        "saturates at its friction limit, so its drag-to-vertical ratio is that limit while "
        "the tire slides.",
        f"The pre-spun wheel's peak drag is {prespun['peak_drag'] / 1e3:.0f} kN "
        f"({prespun['peak_drag'] / static['peak_drag']:.0%} of the static wheel's), and it "
        f"turns {prespun['friction_energy'] / 1e3:.1f} kJ into heat against "
        f"{static['friction_energy'] / 1e3:.1f} kJ; spinning it up takes "
        f"{static['wheel_energy'] / 1e3:.1f} kJ, what a pre-spin device must supply instead.",
        f"Pre-spun to static, Archard's V_N gives {archard:.2%} and the friction energy "
        f"{heat:.2%}: {agreement(archard, heat)}",
    ]


def _two_mass_text(two, static):
    """The two-mass gear's static and pre-spun wheels, beside eq. 2's static one."""
    two_static, two_prespun = two[1.0], two[0.0]
    two_ratio = two_static["peak_drag"] / two_static["vertical_load_at_peak_drag"]
    two_archard = two_prespun["wear"] / two_static["wear"]
    two_heat = two_prespun["friction_energy"] / two_static["friction_energy"]
    return [
        f'With the two-mass gear (vertical_load = "tire": an unsprung mass between strut '
        "and tires, the tire starting unloaded) the static wheel's drag peaks at "
        f"{two_static['peak_drag'] / 1e3:.0f} kN at {two_static['peak_drag_time']:.3f} s, "
        f"{two_ratio:.0%} of the vertical load then, against {static['peak_drag'] / 1e3:.0f} kN "
        f"at {static['peak_drag_time']:.3f} s under eq. 2; the tire's load climbs to its peak "
        f"of {two_static['peak_load'] / 1e3:.0f} kN (eq. 2: {static['peak_load'] / 1e3:.0f} kN) "
        f"and the wheel spins up in {two_static['spinup_time']:.3f} s "
        f"(eq. 2: {static['spinup_time']:.3f} s). Its peak drag is "
        f"{two_static['peak_drag'] / two_static['peak_load']:.0%} of the largest vertical "
        f"reaction (25.479(d)(1): at least {CFR_DRAG_RATIO:.0%}).",
        f"The pre-spun wheel's drag peaks at {two_prespun['peak_drag'] / 1e3:.1f} kN; pre-spun "
        f"to static, Archard's V_N gives {two_archard:.2%} and the friction energy "
        f"{two_heat:.2%}: {agreement(two_archard, two_heat)}",
    ]
