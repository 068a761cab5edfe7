"""Sampled landing campaigns and their statistics."""

import json
import math

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from spinup_cli import summarize
from spinup_cli.analysis.summary import paired_ratio
from spinup_cli.config.load import parse_config
from spinup_cli.design.campaign import Campaign
from spinup_cli.execution.local import LocalProcesses
from spinup_cli.orchestration import sweep_to_file
from spinup_cli.solve.landing import run_landing

from processes import invoke, kill_after_chunks

SOLVER = "[solver]\nmax_step = 2e-3\n"
INPUTS = """
[campaign.inputs]
touchdown_speed = { distribution = "normal", mean = 77.96, sd = 4.85, min = 71.0, max = 84.9 }
sink_rate = { distribution = "lognormal", median = 0.6, sigma = 0.5, max = 3.05 }
"aircraft.mass" = { distribution = "uniform", min = 200000.0, max = 285763.0 }
"friction.mu_static" = { distribution = "choice", values = [0.9, 0.6], weights = [0.8, 0.2] }
"friction.sigma0" = { distribution = "triangular", min = 0.5, mode = 1.0, max = 2.0 }
"aircraft.gear_damping" = { distribution = "weibull", shape = 2.0, scale = 5.0e6, min = 1.0e6 }
"""
COMPARE = "\n[campaign.compare]\nslip_ratio = [1.0, 0.5, 0.0]\n"


def campaign_text(landings, sampler="random", seed=2015, inputs=INPUTS, compare=COMPARE):
    return (
        f"{SOLVER}[campaign]\nlandings = {landings}\nseed = {seed}\n"
        f'sampler = "{sampler}"\n{inputs}{compare}'
    )


def truncated(dist, low=-np.inf, high=np.inf):
    """The CDF of ``dist`` truncated to [low, high], written here, not taken from the code."""
    lo, hi = dist.cdf(low), dist.cdf(high)
    return lambda x: (dist.cdf(np.clip(x, low, high)) - lo) / (hi - lo)


EXPECTED = {
    "touchdown_speed": (
        stats.truncnorm((71.0 - 77.96) / 4.85, (84.9 - 77.96) / 4.85, loc=77.96, scale=4.85).cdf,
        71.0,
        84.9,
    ),  # fmt: skip
    "sink_rate": (truncated(stats.lognorm(0.5, scale=0.6), high=3.05), 0.0, 3.05),
    "aircraft.mass": (stats.uniform(200000.0, 85763.0).cdf, 200000.0, 285763.0),
    "friction.sigma0": (stats.triang(0.5 / 1.5, loc=0.5, scale=1.5).cdf, 0.5, 2.0),
    "aircraft.gear_damping": (
        truncated(stats.weibull_min(2.0, scale=5.0e6), low=1.0e6),
        1.0e6,
        np.inf,
    ),
}


@pytest.mark.parametrize("sampler", ["random", "sobol", "halton", "lhs"])
def test_inputs_follow_their_distributions(sampler):
    landings = 4000
    campaign = Campaign.from_config(parse_config(campaign_text(landings, sampler, compare="")))
    points = campaign.points()
    assert (points["landing"] == np.arange(landings)).all()
    for name, (cdf, low, high) in EXPECTED.items():
        values = points[name]
        assert low <= values.min() and values.max() <= high, name
        assert stats.kstest(values, cdf).pvalue > 0.01, name
    wet = np.mean(points["friction.mu_static"] == 0.6)
    assert abs(wet - 0.2) < 4 * math.sqrt(0.2 * 0.8 / landings)
    assert set(np.unique(points["friction.mu_static"])) == {0.6, 0.9}


@pytest.mark.parametrize("sampler", ["random", "sobol", "halton", "lhs"])
def test_a_landings_inputs_depend_on_the_config_and_its_index_alone(sampler):
    campaign = Campaign.from_config(parse_config(campaign_text(3000, sampler)))
    whole = campaign.points()
    rows = np.array([8999, 3, 4, 5, 2500, 1024 * 3 - 1, 1024 * 3], dtype=np.int64)
    some = campaign.points_at(rows)
    for name, values in whole.items():
        assert np.array_equal(values[rows], some[name]), name
    # Row order: landing-major, the compare level fastest, the inputs paired.
    assert list(whole["slip_ratio"][:6]) == [1.0, 0.5, 0.0, 1.0, 0.5, 0.0]
    assert len(set(whole["touchdown_speed"][:3])) == 1
    other_seed = Campaign.from_config(parse_config(campaign_text(3000, sampler, seed=7)))
    assert not np.array_equal(other_seed.points()["touchdown_speed"], whole["touchdown_speed"])


def test_a_campaign_row_is_the_landing_of_its_inputs(tmp_path):
    config = parse_config(campaign_text(40))
    out = tmp_path / "c.parquet"
    sweep_to_file(config, out, backend=LocalProcesses(1))
    frame = pd.read_parquet(out)
    assert list(frame.columns[:8]) == [
        "landing", "touchdown_speed", "sink_rate", "aircraft.mass", "friction.mu_static",
        "friction.sigma0", "aircraft.gear_damping", "slip_ratio",
    ]  # fmt: skip
    assert len(frame) == 120 and (frame["status"] == "ok").all()
    for i in (0, 61, 119):
        row = frame.iloc[i].to_dict()
        row = {k: v.item() if hasattr(v, "item") else v for k, v in row.items()}
        one = parse_config(
            f"{SOLVER}[aircraft]\nmass = {row['aircraft.mass']!r}\n"
            f"gear_damping = {row['aircraft.gear_damping']!r}\n"
            f"[friction]\nmu_static = {row['friction.mu_static']!r}\n"
            f"sigma0 = {row['friction.sigma0']!r}\n"
        )
        summary = run_landing(
            one, row["slip_ratio"], row["touchdown_speed"], row["sink_rate"]
        ).summary
        for name in ("wear", "spinup_time", "peak_load", "steps"):
            assert summary[name] == row[name], (i, name)


RESUMABLE = campaign_text(1800, "sobol")  # 5400 rows in 85 chunks: worker processes start


def test_workers_kill_9_and_resume_give_the_same_file(write_config, tmp_path):
    config = write_config(RESUMABLE)
    clean = tmp_path / "clean.parquet"
    # Exit 1: a few of the Weibull's dampers put the tire through the runway,
    # failures that each file must hold alike.
    first = invoke("sweep", config, "--output", clean, "--workers", 1, "--quiet")
    assert first.exit_code in (0, 1), first.output
    loaded = parse_config(RESUMABLE)
    for workers in (2, 3):
        out = tmp_path / f"w{workers}.parquet"
        backend = LocalProcesses(workers, in_process_points=0, start_method="spawn")
        sweep_to_file(loaded, out, backend=backend)
        assert out.read_bytes() == clean.read_bytes(), workers
    out, partial = tmp_path / "r.parquet", tmp_path / "r.parquet.partial"
    kill_after_chunks(partial, 10, "sweep", config, "--output", out, "--workers", 2, "--quiet")
    assert not out.exists()
    changed = write_config(RESUMABLE.replace("seed = 2015", "seed = 2016"), "changed.toml")
    refused = invoke("sweep", changed, "--output", out, "--resume")
    assert refused.exit_code == 2 and "different config" in refused.output
    resumed = invoke("sweep", config, "--output", out, "--resume", "--quiet")
    assert resumed.exit_code == first.exit_code, resumed.output
    assert out.read_bytes() == clean.read_bytes()


def test_the_paired_ratio_and_its_interval(tmp_path):
    config = parse_config(campaign_text(300))
    out = tmp_path / "c.parquet"
    sweep_to_file(config, out, backend=LocalProcesses(1))
    frame = pd.read_parquet(out)
    summary = summarize(out)
    assert summary["kind"] == "campaign" and summary["compare"] == "slip_ratio"
    static = frame[frame.slip_ratio == 1.0].set_index("landing")["wear"]
    for entry in summary["levels"][1:]:
        level = frame[frame.slip_ratio == entry["level"]].set_index("landing")["wear"]
        # Written independently: sums, and the linearised variance of a ratio.
        x, y = level.loc[static.index].to_numpy(), static.to_numpy()
        n = len(x)
        ratio = x.sum() / y.sum()
        residual = x - ratio * y
        se = math.sqrt((residual**2).sum() / (n - 1) / n) / y.mean()
        half = stats.t.ppf(0.975, n - 1) * se
        got = entry["wear_relative"]
        assert got["pairs"] == n == 300
        assert math.isclose(got["ratio"], ratio, rel_tol=1e-12)
        assert math.isclose(got["ci95"][0], ratio - half, rel_tol=1e-9)
        assert math.isclose(got["ci95"][1], ratio + half, rel_tol=1e-9)
        assert got["ci95"][0] < got["ratio"] < got["ci95"][1]
    wear = summary["levels"][0]["columns"]["wear"]
    assert math.isclose(wear["mean"], static.mean(), rel_tol=1e-12)
    assert math.isclose(wear["p95"], np.percentile(static, 95), rel_tol=1e-12)
    assert summary["levels"][2]["wear_relative"]["ratio"] < 0.05  # pre-spun: little skid


def test_paired_ratio_on_known_numbers():
    x, y = np.array([1.0, 2.0, 3.0, 4.0]), np.array([2.0, 4.0, 6.0, 8.0])
    exact = paired_ratio(x, y)
    assert exact["ratio"] == 0.5 and exact["ci95"] == [0.5, 0.5]  # no scatter about it


def test_summarize_command_and_json(tmp_path, write_config):
    out = tmp_path / "c.parquet"
    sweep_to_file(parse_config(campaign_text(50)), out, backend=LocalProcesses(1))
    text = invoke("summarize", out)
    assert text.exit_code == 0, text.output
    assert "## slip_ratio = 0.5" in text.output and "Mean wear relative to" in text.output
    as_json = invoke("summarize", out, "--json")
    assert json.loads(as_json.output)["levels"][0]["landings"] == 50
    grid = tmp_path / "g.parquet"
    config = write_config(f"{SOLVER}[sweep]\nslip_ratio = [0.0, 1.0]\nsink_rate = [1.0, 2.0]\n")
    assert invoke("sweep", config, "--output", grid, "--quiet").exit_code == 0
    ranges = summarize(grid)
    frame = pd.read_parquet(grid)
    assert ranges["columns"]["wear"]["max"] == frame["wear"].max()
    assert ranges["columns"]["wear"]["max_at"]["slip_ratio"] == 1.0


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (('"normal"', '"gaussian"'), "distribution must be one of"),
        (("sd = 4.85", "sd = 4.85, spread = 1.0"), "unknown: spread"),
        (("sd = 4.85", "sd = 0.0"), "sd must be > 0"),
        (("min = 71.0, max = 84.9", "min = 85.0, max = 84.9"), "must be below max"),
        (("weights = [0.8, 0.2]", "weights = [1.0]"), "weights must be a list of 2 numbers"),
        (("weights = [0.8, 0.2]", "weights = [0.0, 0.0]"), "not all 0"),
        (("min = 71.0, max = 84.9", "max = 84.9"), "reaches -inf"),
        (("landings = 30", "landings = 0"), "must be a whole number >= 1"),
        (('sampler = "random"', 'sampler = "grid"'), "must be one of random, sobol"),
        (("slip_ratio = [", "touchdown_speed = ["), "is also an input"),
        (("[campaign.compare]", "[sweep]\nsink_rate = 2.0\n[campaign.compare]"), "not both"),
        (('"aircraft.mass" = {', '"aircraft.mas" = {'), "did you mean 'aircraft.mass'"),
        (("max = 285763.0 }", "max = 285763.0, mode = 1.0 }"), "unknown: mode"),
    ],
)
def test_bad_campaigns_exit_2_and_write_nothing(write_config, refused, change, message):
    text = campaign_text(30)
    assert change[0] in text, change
    assert message in refused("sweep", write_config(text.replace(change[0], change[1], 1)))


def test_empirical_inputs_are_resampled_from_their_file(write_config, tmp_path):
    (tmp_path / "sinks.csv").write_text("flight,sink\n1,0.4\n2,0.9\n3,1.2\n")
    inputs = '[campaign.inputs]\nsink_rate = { distribution = "empirical", path = "sinks.csv", '
    config = write_config(campaign_text(200, inputs=inputs + 'column = "sink" }\n', compare=""))
    from spinup_cli.config.load import load_config

    points = Campaign.from_config(load_config(config)).points()
    assert set(np.unique(points["sink_rate"])) == {0.4, 0.9, 1.2}
    for column, message in (('"speed"', "has no column 'speed'"),):
        bad = write_config(campaign_text(5, inputs=inputs + f"column = {column} }}\n"), "b.toml")
        result = invoke("check", bad)
        assert result.exit_code == 2 and message in result.output
    missing = inputs.replace("sinks.csv", "nowhere.csv") + 'column = "sink" }\n'
    result = invoke("check", write_config(campaign_text(5, inputs=missing), "m.toml"))
    assert result.exit_code == 2 and "cannot read" in result.output


def test_show_refuses_a_campaign_and_plot_draws_its_levels(tmp_path):
    out = tmp_path / "c.parquet"
    sweep_to_file(parse_config(campaign_text(40)), out, backend=LocalProcesses(1))
    shown = invoke("show", out)
    assert shown.exit_code == 2 and "spinup summarize" in shown.output
    figure = tmp_path / "c.png"
    assert invoke("plot", out, "--output", figure).exit_code == 0
    assert figure.read_bytes()[:4] == b"\x89PNG"
