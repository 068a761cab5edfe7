"""The report and figures come from the package's own runs (issue 4)."""

import re

import numpy as np

from spinup_cli.config import load_config
from spinup_cli.landing import run_landing
from spinup_cli.orchestration import sweep
from spinup_cli.paper import figures
from spinup_cli.paper.analysis import table3_config
from spinup_cli.paper.reference import TABLE3_WEAR
from spinup_cli.paper.report import build


def test_report_numbers_match_the_sweeps(tmp_path):
    config = load_config("configs/table3.toml")
    table3 = sweep(config, workers=1)
    table4 = sweep(load_config("configs/table4.toml"), workers=1)
    static = run_landing(config, slip_ratio=1.0)
    prespun = run_landing(config, slip_ratio=0.0, history=True)
    text = build(table3, table4, static, prespun, 684125.0)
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
