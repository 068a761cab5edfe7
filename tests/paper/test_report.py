"""The report and figures come from the package's own runs."""

import json
import re

import numpy as np
import pytest

from spinup_cli.analysis.indices import indices_metadata
from spinup_cli.config.load import load_config
from spinup_cli.orchestration import sweep, sweep_to_file
from spinup_cli.output.reader import read_frame
from spinup_cli.paper import figures
from spinup_cli.paper.analysis import sensitivity_case, table3_config
from spinup_cli.paper.reference import TABLE3_WEAR
from spinup_cli.paper.report import build
from spinup_cli.solve.landing import run_landing


def sensitivity_files(tmp_path):
    """configs/sensitivity.toml at 32 samples, as the Makefile runs it: default, closest."""
    frames = []
    for name, extra in (("default", []), ("closest", ["model.vertical_load=static"])):
        config = load_config("configs/sensitivity.toml", ["sensitivity.samples=32", *extra])
        path = tmp_path / f"{name}.parquet"
        sweep_to_file(config, path, annotate=indices_metadata(config.sensitivity))
        frames.append(read_frame(path))
    return frames


def test_report_numbers_match_the_sweeps(tmp_path):
    config = load_config("configs/table3.toml")
    table3 = sweep(config, workers=1)
    table4 = sweep(load_config("configs/table4.toml"), workers=1)
    static = run_landing(config, slip_ratio=1.0)
    prespun = run_landing(config, slip_ratio=0.0, history=True)
    frames = sensitivity_files(tmp_path)
    cases = [sensitivity_case(frame) for frame in frames]
    text = build(table3, table4, static, prespun, 684125.0, cases, "configs/baseline.toml")
    ours = table3.pivot_table(index="slip_ratio", columns="touchdown_speed", values="wear")
    mean = np.abs(ours.to_numpy() / TABLE3_WEAR - 1).mean()
    headline = re.search(r"default switches .*?mean \|relative error\| ([\d.]+)%", text)
    assert float(headline.group(1)) == round(100 * mean, 1)
    ratio = re.search(r"Pre-spun .*?: ([\d.]+)%", text)
    assert float(ratio.group(1)) == round(100 * prespun.summary["wear"] / static.summary["wear"], 2)
    bottomed = re.search(r"Tire bottomed on its rim .*?: (\d+) of (\d+) Table 3 points", text)
    assert bottomed.groups() == (str(int(table3.tire_bottomed.sum())), str(len(table3)))
    # The default switches' row in the ranking is the Table 3 sweep itself.
    assert table3_config({}).digest() == config.digest()
    first_row = "| 0.0 | " + " | ".join(f"{w:.0f}" for w in ours.iloc[0]) + " |"
    assert first_row in text
    # The sensitivity section: the ratio's spread and the indices of the files.
    default = frames[0]
    ratio = (
        default.loc[default.slip_ratio == 0.0, "wear"].to_numpy()
        / default.loc[default.slip_ratio == 1.0, "wear"].to_numpy()
    )
    assert f"runs from {np.nanmin(ratio):.2%} to {np.nanmax(ratio):.2%}" in text
    failed = int((default.status != "ok").to_numpy().reshape(-1, 2).any(axis=1).sum())
    assert (f"{failed} of the {len(default) // 2} sampled landings fail" in text) == (failed > 0)
    indices = json.loads(default.attrs["spinup"]["sensitivity"])["results"]
    sink = [entry["indices"]["sink_rate"]["ST"] for entry in indices]
    assert f"| sink_rate | {sink[0]:.3f} | {sink[1]:.3f} | {sink[2]:.3f} | " in text
    # The loads section's first column is the default static wheel.
    assert f"| peak drag F_x [kN] | {static.summary['peak_drag'] / 1e3:.1f} |" in text
    heat = f"| friction energy (heat) [kJ] | {static.summary['friction_energy'] / 1e3:.2f} |"
    assert heat in text
    # ... and the two-mass gear's paragraph is its own run's.
    tire = load_config("configs/baseline.toml", ['model.vertical_load="tire"'])
    two_mass = run_landing(tire, slip_ratio=1.0).summary
    assert (
        f"the static wheel's drag peaks at {two_mass['peak_drag'] / 1e3:.0f} kN at "
        f"{two_mass['peak_drag_time']:.3f} s" in text
    )
    with pytest.raises(ValueError, match="set CLOSEST in the Makefile"):
        build(table3, table4, static, prespun, 684125.0, cases[::-1], "configs/baseline.toml")
    figure = tmp_path / "sensitivity.png"
    figures.sensitivity({"default": cases[0], "closest": cases[1]}, figure)
    assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and figure.stat().st_size > 10_000


def test_figures_are_pngs(tmp_path):
    config = load_config("configs/baseline.toml")
    histories = {
        name: run_landing(config, slip_ratio=s0, history=True).history
        for name, s0 in figures.CASES.items()
    }
    for name in ("fig6", "fig7", "fig8"):
        path = tmp_path / f"{name}.png"
        getattr(figures, name)(histories, path)
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and path.stat().st_size > 10_000
