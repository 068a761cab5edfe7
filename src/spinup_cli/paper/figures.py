"""The paper's figures (Figs. 3, 6-10), and the report's own, drawn from the project's runs."""

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt
import numpy as np

from ..physics.friction import steady_state_coefficient
from ..plots import index_panel, input_order, panel_height, spaced, suptitle
from .analysis import SENSITIVITY_OUTPUTS, elasticity, pivot, quadratic_fit
from .certification import SINK_RATES
from .reference import TABLE3_WEAR

CASES = {"static wheel (s0 = 1)": 1.0, "pre-spun to zero slip (s0 = 0)": 0.0}
WINDOW = 0.2  # s of the spin-up shown in Figs. 6-8


def _save(fig, path):
    if fig.get_layout_engine() is None:  # a figure laid out as it was made keeps that layout
        fig.tight_layout()
    fig.savefig(path, format="png", dpi=120, metadata={"Software": None})  # no version stamp
    plt.close(fig)


def fig3(config, histories, path):
    """μ against slip ratio: steady state of the lumped LuGre model, and along a spin-up."""
    f, v = config.friction, config.landing.touchdown_speed
    slip = np.linspace(1e-3, 1.0, 500)  # at λ = 0 exactly, sgn(0) = 0
    mu = [
        steady_state_coefficient(s * v, f.sigma2, f.mu_coulomb, f.mu_static, f.stribeck_velocity)
        for s in slip
    ]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(slip, mu, label=f"steady state (dz̃/dt = 0), v = {v} m/s")
    h = histories["static wheel (s0 = 1)"]
    ax.plot(
        h["slip_ratio"], h["friction_coefficient"], "--", label="along the static wheel's spin-up"
    )
    limit = config.model.friction_limit
    if limit != "none":
        ax.axhline(limit, color="grey", lw=0.8, ls=":", label=f"friction limit {limit}")
    ax.set_xlabel("slip ratio λ [-]")
    ax.set_ylabel("friction coefficient μ [-]")
    ax.set_xlim(-0.1, 1.0)
    ax.legend()
    ax.set_title("Fig. 3: LuGre friction coefficient against slip ratio")
    _save(fig, path)


def _time_figure(histories, panels, title, path):
    fig, axes = plt.subplots(len(panels), 1, figsize=(6.5, 2.6 * len(panels)), sharex=True)
    axes = np.atleast_1d(axes)
    for ax, (column, label, scale) in zip(axes, panels, strict=True):
        for name, h in histories.items():
            shown = h[h["time"] <= WINDOW]
            ax.plot(shown["time"], shown[column] * scale, label=name)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].legend()
    axes[-1].set_xlabel("time from touchdown t [s]")
    axes[0].set_title(title)
    _save(fig, path)


def fig6(histories, path):
    _time_figure(
        histories,
        [
            ("vertical_load", "vertical load F_R [kN]", 1e-3),
            ("friction_force", "friction force F_x [kN]", 1e-3),
        ],
        "Fig. 6: loads on one main-gear wheel",
        path,
    )


def fig7(histories, path):
    _time_figure(
        histories,
        [
            ("slip_ratio", "slip ratio λ [-]", 1.0),
            ("friction_coefficient", "friction coefficient μ [-]", 1.0),
        ],
        "Fig. 7: slip ratio and friction coefficient",
        path,
    )


def fig8(histories, path):
    _time_figure(
        histories, [("wheel_speed", "wheel speed ω [rad/s]", 1.0)], "Fig. 8: wheel speed", path
    )


def fig9(table3, path):
    """Wear against initial wheel speed at 75.6 m/s, with a quadratic fit."""
    rows = table3[table3["touchdown_speed"] == table3["touchdown_speed"].min()]
    x, y = rows["initial_wheel_speed"].to_numpy(), rows["wear"].to_numpy()
    (a, b, c), r2 = quadratic_fit(x, y)
    grid = np.linspace(x.min(), x.max(), 200)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(x, y, "o", label="spinup, v = 75.6 m/s, sink 2 m/s")
    ax.plot(x, TABLE3_WEAR[:, 0], "x", color="black", label="the paper's Table 3")
    ax.plot(
        grid,
        np.polyval((a, b, c), grid),
        label=f"V = {a:.4g} ω² {b:+.4g} ω {c:+.4g}\nR² = {r2:.5f}",
    )
    ax.set_xlabel("initial wheel speed ω(0) [rad/s]")
    ax.set_ylabel("normalized wear V_N [N s]")
    ax.legend()
    ax.set_title("Fig. 9: wear against initial wheel speed")
    _save(fig, path)


def fig10(table3, table4, path):
    """d ln V / d ln v and d ln V / d ln ż(0) against initial slip ratio."""
    slips = np.sort(table3["slip_ratio"].unique())
    speed = elasticity(
        pivot(table3, "slip_ratio", "touchdown_speed"), np.sort(table3["touchdown_speed"].unique())
    )
    sink = elasticity(
        pivot(table4, "slip_ratio", "sink_rate"), np.sort(table4["sink_rate"].unique())
    )
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(slips, speed, "o-", label="touchdown speed (Table 3 grid)")
    ax.plot(slips, sink, "s-", label="sink rate (Table 4 grid)")
    ax.axhline(0, color="grey", lw=0.8)
    ax.set_xlabel("initial slip ratio s0 [-]")
    ax.set_ylabel("% change of wear per % change of input [-]")
    ax.legend()
    ax.set_title("Fig. 10: sensitivity of wear")
    _save(fig, path)


OUTPUT_TITLES = {
    "static": "static wheel's wear (s0 = 1)",
    "prespun": "pre-spun wheel's wear (s0 = 0)",
    "ratio": "pre-spun / static",
}


def sensitivity(cases, path):
    """Sobol' indices of configs/sensitivity.toml, a row per switch combination.

    cases: title -> paper.analysis.sensitivity_case of its file. Every panel
    lists the inputs in the order of the report's table: ranked by the first
    case's pre-spun / static ratio (its static wheel's where that has none).
    """
    first_case = next(iter(cases.values()))
    first = first_case["indices"]
    ranked = [first_case["outputs"]["ratio"]] if first_case["skids"] else []
    order = input_order("sobol", [*ranked, first_case["outputs"]["static"]], first["inputs"])
    fig, axes = plt.subplots(
        len(cases), 3, figsize=(15, panel_height(first) * len(cases)), squeeze=False,
        sharey=True, layout="constrained",
    )  # fmt: skip
    spaced(fig)
    for row, (title, case) in zip(axes, cases.items(), strict=True):
        for ax, output in zip(row, SENSITIVITY_OUTPUTS, strict=True):
            heading = f"{title}: {OUTPUT_TITLES[output]}"
            if output == "static" or case["skids"]:
                index_panel(ax, case["outputs"][output], case["indices"], order, title=heading)
            else:  # rounding's variance has indices too, and they mean nothing
                ax.set_title(heading, fontsize=9)
                ax.text(0.5, 0.5, f"no skid: wear at most {case['prespun_max']:.1g} N s\n"
                        "(rounding), so no indices", ha="center", va="center",
                        transform=ax.transAxes)  # fmt: skip
                ax.set_axis_off()
        row[0].set_ylabel("input")
    axes[0][0].legend(fontsize=8, frameon=False, loc="lower right")
    suptitle(
        fig,
        f"Sobol' indices, every physical parameter, touchdown speed and sink rate ±20 % "
        f"({first['samples']} Saltelli groups of {first['group']} landings)",
    )
    _save(fig, path)


def certification(cases, path):
    """Simulated peak drag and Appendix D's drag against the sink rate, per load model.

    cases: paper.certification.certification_cases (model label -> a summary
    per sink rate of SINK_RATES). The loads that peak at touchdown (eq. 2,
    the static load) and those that build up (the two-mass gear, the ramp)
    are drawn in panels of their own: their drags differ by a factor of four.
    """
    panels = (("eq. 2", "static load"), ("two-mass gear", "ramp"))
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), layout="constrained")
    for ax, labels in zip(axes, panels, strict=True):
        for label in labels:
            rows = cases[label]
            (line,) = ax.plot(
                SINK_RATES, [r["peak_drag"] / 1e3 for r in rows], "o-", label=f"{label}: simulated"
            )
            ax.plot(
                SINK_RATES,
                [r["appendix_d_drag"] / 1e3 for r in rows],
                "s--",
                color=line.get_color(),
                label=f"{label}: Appendix D",
            )
        ax.set_xlabel("sink rate [m/s]")
        ax.set_ylabel("spin-up drag per tire [kN]")
        ax.legend(fontsize=8, frameon=False)
    suptitle(fig, "Peak spin-up drag against 14 CFR 23 Appendix D, static wheel at 75.6 m/s")
    _save(fig, path)
