"""Global sensitivity analysis: SALib's sample through the sweep
machinery, and its indices held against closed forms and written-out estimators."""

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from spinup_cli.analysis.indices import analyze, indices_metadata
from spinup_cli.config.load import load_config, parse_config
from spinup_cli.config.sensitivity import SensitivitySpec
from spinup_cli.design.sensitivity import sample_matrix
from spinup_cli.execution.local import LocalProcesses
from spinup_cli.orchestration import sweep, sweep_to_file
from spinup_cli.output.reader import read_frame, read_metadata

from processes import invoke, kill_after_chunks

ROOT = Path(__file__).resolve().parents[2]
SOLVER = "[solver]\nmax_step = 2e-3\n"


def analysis_text(samples=64, method="sobol", inputs=None, compare="", extra=""):
    inputs = inputs or (
        'slip_ratio = { min = 0.0, max = 1.0 }\n"rim.mass" = { min = 50.0, max = 100.0 }\n'
        "touchdown_speed = { min = 70.0, max = 85.0 }\n"
    )
    return (
        f'{SOLVER}{extra}[sensitivity]\nmethod = "{method}"\nsamples = {samples}\nseed = 7\n'
        f'outputs = ["wear", "spinup_time"]\n[sensitivity.inputs]\n{inputs}{compare}'
    )


def run_to_file(config, path, backend=None):
    sweep_to_file(config, path, backend=backend, annotate=indices_metadata(config.sensitivity))
    return json.loads(read_metadata(path)["sensitivity"])


def by_label(indices):
    return {entry["label"]: entry for entry in indices["results"]}


def test_saltelli_rows_and_the_indices_of_the_landing_model(tmp_path):
    """Inputs that cannot matter get nothing, the initial slip dominates, and the
    file's indices are Saltelli's estimators written out here on its rows."""
    inputs = (
        'slip_ratio = { min = 0.0, max = 1.0 }\n"rim.mass" = { min = 50.0, max = 100.0 }\n'
        '"aircraft.gear_damping" = { min = 4.0e6, max = 7.0e6 }\n'
        "touchdown_speed = { min = 70.0, max = 85.0 }\n"
    )
    # The rim's mass is unused when wheel.inertia is given, the gear's damping
    # under vertical_load = "static".
    extra = '[wheel]\ninertia = 46.2\n[model]\nvertical_load = "static"\n'
    config = parse_config(analysis_text(256, inputs=inputs, extra=extra))
    indices = run_to_file(config, tmp_path / "s.parquet")
    frame = read_frame(tmp_path / "s.parquet")
    names = list(config.sensitivity.inputs)
    d = len(names)
    x = frame[names].to_numpy().reshape(256, d + 2, d)
    a, b = x[:, 0], x[:, -1]
    for i in range(d):  # row 1 + i is A with input i taken from B
        expected = a.copy()
        expected[:, i] = b[:, i]
        assert (x[:, 1 + i] == expected).all()
    for output in ("wear", "spinup_time"):
        found = by_label(indices)[output]["indices"]
        assert found["slip_ratio"]["ST"] > 0.5, output
        for unused in ("rim.mass", "aircraft.gear_damping"):
            assert abs(found[unused]["ST"]) < 0.02 and abs(found[unused]["S1"]) < 0.02, unused
        y = frame[output].to_numpy()
        y = ((y - y.mean()) / y.std()).reshape(256, d + 2)  # SALib centres and scales first
        fa, fb = y[:, 0], y[:, -1]
        variance = np.r_[fa, fb].var()
        for i, name in enumerate(names):
            fab = y[:, 1 + i]
            s1 = np.mean(fb * (fab - fa)) / variance  # Saltelli et al. 2010
            st = 0.5 * np.mean((fa - fab) ** 2) / variance  # Jansen 1999
            assert found[name]["S1"] == pytest.approx(s1, rel=1e-9, abs=1e-12), name
            assert found[name]["ST"] == pytest.approx(st, rel=1e-9, abs=1e-12), name
    ranked = list(by_label(indices)["wear"]["indices"])
    assert ranked[0] == "slip_ratio"  # ranked by ST


# Stand-ins for x1, x2, x3 (any input names do; these give the tables units).
NAMES = ("tire.mass", "rim.mass", "friction.sigma0")


def ishigami(x, a=7.0, b=0.1):
    return np.sin(x[:, 0]) + a * np.sin(x[:, 1]) ** 2 + b * x[:, 2] ** 4 * np.sin(x[:, 0])


def ishigami_indices(a=7.0, b=0.1):
    """The Ishigami function's Sobol' indices in closed form (Ishigami & Homma 1990)."""
    v1 = 0.5 * (1 + b * math.pi**4 / 5) ** 2
    v2 = a**2 / 8
    v13 = b**2 * math.pi**8 * (1 / 18 - 1 / 50)
    total = v1 + v2 + v13
    return dict(zip(NAMES, ((v1 / total, (v1 + v13) / total), (v2 / total, v2 / total),
                            (0.0, v13 / total)), strict=True))  # fmt: skip


def synthetic(spec, function, failed=()):
    """An analysis's rows as a file holds them, the outputs from ``function``."""
    x = sample_matrix(spec)
    frame = pd.DataFrame({name: x[:, j] for j, name in enumerate(spec.inputs)})
    frame["wear"] = function(x)
    frame["status"] = "ok"
    frame.loc[list(failed), "status"] = "the state became non-finite (NaN or inf)"
    frame.loc[list(failed), "wear"] = np.nan
    return frame


def test_sobol_indices_of_the_ishigami_function_and_failed_landings_left_out():
    bounds = (-math.pi, math.pi)
    spec = SensitivitySpec("sobol", 8192, 3, 4, ("wear",), dict.fromkeys(NAMES, bounds), ())
    exact = ishigami_indices()
    rng = np.random.default_rng(1)
    failed = rng.choice(spec.landings, 300, replace=False)
    for lost in ((), failed):
        result = analyze(synthetic(spec, ishigami, lost), spec)
        (entry,) = result["results"]
        groups = spec.samples - len(np.unique(np.asarray(lost, dtype=int) // spec.group))
        assert entry["groups"] == groups and result["failed_landings"] == len(lost)
        for name, (s1, st) in exact.items():
            assert entry["indices"][name]["S1"] == pytest.approx(s1, abs=0.03), name
            assert entry["indices"][name]["ST"] == pytest.approx(st, abs=0.03), name
        if len(lost):
            (warning,) = entry["warnings"]
            assert f"300 landings failed; their {spec.samples - groups} of 8192" in warning


def test_morris_effects_of_a_linear_function():
    """f = sum c_i x_i: each elementary effect is c_i times its input's range (SALib
    scales steps to the unit cube), so mu* = |c_i| (max - min) and sigma = 0."""
    inputs = dict(zip(NAMES, ((0.0, 1.0), (10.0, 30.0), (-1.0, 1.0)), strict=True))
    spec = SensitivitySpec("morris", 20, 5, 4, ("wear",), inputs, ())
    c = np.array([3.0, -0.5, 0.0])
    (entry,) = analyze(synthetic(spec, lambda x: x @ c), spec)["results"]
    for (name, (low, high)), ci in zip(inputs.items(), c, strict=True):
        assert entry["indices"][name]["mu_star"] == pytest.approx(abs(ci) * (high - low))
        assert entry["indices"][name]["sigma"] == pytest.approx(0.0, abs=1e-9)
    assert list(entry["indices"]) == [NAMES[1], NAMES[0], NAMES[2]]  # ranked by mu*


RESUMABLE = analysis_text(
    512,
    inputs='"friction.sigma0" = { min = 0.5, max = 2.0 }\n'
    '"rim.mass" = { min = 50.0, max = 100.0 }\ntouchdown_speed = { min = 70.0, max = 85.0 }\n',
    compare="[sensitivity.compare]\nslip_ratio = [1.0, 0.0]\n",
)  # 512 groups of 5 landings at 2 slips: 5120 rows, worker processes start


def test_workers_resume_and_indices_give_the_same_file(write_config, tmp_path):
    config = write_config(RESUMABLE)
    clean = tmp_path / "clean.parquet"
    result = invoke("sensitivity", config, "--output", clean, "--workers", 1, "--quiet", "--json")
    assert result.exit_code == 0, result.output
    printed = json.loads(result.stdout)
    assert printed == json.loads(read_metadata(clean)["sensitivity"])
    assert "wear at slip_ratio = 0 / at slip_ratio = 1" in by_label(printed)
    loaded = load_config(config)
    spawned = tmp_path / "w2.parquet"
    run_to_file(loaded, spawned, LocalProcesses(2, in_process_points=0, start_method="spawn"))
    assert spawned.read_bytes() == clean.read_bytes()
    # Killed part-way, resumed: the same file.
    out, partial = tmp_path / "r.parquet", tmp_path / "r.parquet.partial"
    kill_after_chunks(
        partial, 10, "sensitivity", config, "--output", out, "--workers", 2, "--quiet"
    )
    assert not out.exists()
    resumed = invoke("sensitivity", config, "--output", out, "--resume", "--quiet")
    assert resumed.exit_code == 0, resumed.output
    assert out.read_bytes() == clean.read_bytes()
    # Complete but stopped before its indices were added: --resume adds them.
    bare = tmp_path / "bare.parquet"
    sweep_to_file(loaded, bare)
    assert "sensitivity" not in read_metadata(bare)
    assert invoke("sensitivity", config, "--output", bare, "--resume", "--quiet").exit_code == 0
    assert bare.read_bytes() == clean.read_bytes()


def test_summarize_and_plot_an_analysis(tmp_path, write_config):
    config = write_config(analysis_text(32))
    out = tmp_path / "s.parquet"
    assert invoke("sensitivity", config, "--output", out, "--quiet").exit_code == 0
    text = invoke("summarize", out).output
    assert "## Sensitivity indices" in text and "### spinup_time" in text
    assert "| touchdown_speed [m/s] |" in text
    summary = json.loads(invoke("summarize", out, "--json").stdout)
    assert summary["sensitivity"] == json.loads(read_metadata(out)["sensitivity"])
    for suffix in (".png", ".svg"):
        figure = tmp_path / f"s{suffix}"
        result = invoke("plot", out, "--output", figure)
        assert result.exit_code == 0, result.output
        assert figure.stat().st_size > 1000
    svg = (tmp_path / "s.svg").read_text()
    for text in ("rim.mass", "touchdown_speed", "total order ST", "spinup_time"):
        assert text in svg
    only = invoke("plot", out, "--output", tmp_path / "w.svg", "--value", "wear")
    assert only.exit_code == 0 and "spinup_time" not in (tmp_path / "w.svg").read_text()
    bad = invoke("plot", out, "--output", tmp_path / "x.png", "--value", "peak_load")
    assert bad.exit_code == 2 and "not an output of this analysis" in bad.output


@pytest.mark.parametrize(
    "change, message",
    [
        (('method = "sobol"', 'method = "fast"'), "must be one of sobol, morris"),
        (('"rim.mass" = {', '"rim.mas" = {'), "did you mean 'rim.mass'"),
        (("min = 50.0, max = 100.0", "min = 100.0, max = 100.0"), "must be below max"),
        (("min = 50.0, max = 100.0", "min = -5.0, max = 100.0"), "greater than or equal to 0"),
        (("min = 50.0, max = 100.0", "max = 100.0"), "give its range as { min = ..., max = ... }"),
        (("samples = 64", "samples = 1"), "must be a whole number >= 2"),
        (("samples = 64", "samples = 2.5"), "must be a whole number >= 2"),
        (('"wear", "spinup_time"', '"wear", "weer"'), "'weer' is not a result column"),
        (('"wear", "spinup_time"', '"wear", "status"'), "'status' is not a result column"),
        (("seed = 7", "seed = 7\nlevels = 4"), "give it with method"),
        (("seed = 7", "seed = 7\nsteps = 4"), "unknown key in [sensitivity]"),
        (('"rim.mass" = {', '"model.vertical_load" = {'), "no continuous range"),
        (("[sensitivity.inputs]", "[sweep]\nsink_rate = 2.0\n[sensitivity.inputs]"), "not both"),
        (
            (
                "[sensitivity.inputs]",
                "[sensitivity.compare]\ntouchdown_speed = [70.0, 80.0]\n[sensitivity.inputs]",
            ),
            "is also an input",
        ),  # fmt: skip
    ],
)
def test_bad_analyses_exit_2_and_write_nothing(write_config, refused, change, message):
    text = analysis_text()
    assert change[0] in text, change
    assert message in refused("sensitivity", write_config(text.replace(change[0], change[1], 1)))


def test_the_commands_refuse_each_others_configs_and_a_missing_salib(
    write_config, refused, monkeypatch
):
    analysis = write_config(analysis_text())
    grid = write_config("[sweep]\nslip_ratio = [0.0, 1.0]\n", "grid.toml")
    assert "spinup sensitivity" in refused("sweep", analysis)
    assert "[sensitivity] is missing" in refused("sensitivity", grid)
    monkeypatch.setitem(sys.modules, "SALib", None)  # import SALib raises ImportError
    assert "needs SALib: pip install 'spinup-cli[sensitivity]'" in refused("sensitivity", analysis)


def test_failed_landings_are_counted_and_left_out(write_config, tmp_path):
    extra = (
        '[model]\nvertical_load = "static"\nrolling_radius = "static"\nfriction_limit = "none"\n'
        '[solver]\nmethod = "fixed"\nstep = 0.005\n'  # too long a step above s0 = 0.3 or so
    )
    text = analysis_text(16, extra=extra).replace(SOLVER, "")
    config = write_config(text.replace("min = 0.0, max = 1.0", "min = 0.0, max = 0.6"))
    out = tmp_path / "f.parquet"
    result = invoke("sensitivity", config, "--output", out, "--quiet")
    assert result.exit_code == 1, result.output
    frame = pd.read_parquet(out)
    failed = frame["status"] != "ok"
    assert 0 < failed.sum() < len(frame)
    left = len(np.unique(np.flatnonzero(failed) // 5))
    assert f"{failed.sum()} landings failed; their {left} of 16 groups" in result.output


def test_check_describes_an_analysis_without_importing_salib(write_config):
    config = write_config(analysis_text(100))
    code = (
        "import sys\nfrom spinup_cli.cli import main\n"
        f"main(['check', {str(config)!r}], standalone_mode=False)\n"
        "assert 'SALib' not in sys.modules, 'check imported SALib'\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "[sensitivity] Sobol' indices: 100 Saltelli groups of 5 landings" in done.stdout
    assert "rim.mass [kg]: 50 to 100" in done.stdout
    assert "not a power of 2" in done.stderr


def test_morris_and_sobol_name_the_same_most_influential_input_in_the_report_case():
    path = ROOT / "configs" / "sensitivity.toml"
    sobol = load_config(path)
    morris = load_config(path, ["sensitivity.method=morris", "sensitivity.samples=64"])
    ranked = {}
    for config in (sobol, morris):
        indices = analyze(sweep(config), config.sensitivity)
        ranked[config.sensitivity.method] = {e["label"]: e["indices"] for e in indices["results"]}
    assert len(ranked["sobol"]) == 3  # the static wheel's wear, the pre-spun's, their ratio
    for label, indices in ranked["sobol"].items():
        # Morris's first input is Sobol's first, or one whose total index
        # Sobol cannot tell from it: their 95 % intervals overlap (the damper
        # and the sink rate enter eq. 2's touchdown load as one product).
        top = next(iter(indices.values()))
        named = indices[next(iter(ranked["morris"][label]))]
        assert named["ST"] + named["ST_conf"] >= top["ST"] - top["ST_conf"], label
