"""``python -m spinup_cli.paper TARGET OUT [INPUTS...]``: one table, figure or report.

Targets: fig3, fig6, fig7, fig8 (need no inputs), fig9 TABLE3, fig10 TABLE3 TABLE4,
report TABLE3 TABLE4. Inputs are the Parquet files of `spinup sweep`.
"""

import sys
from pathlib import Path

import pandas as pd

from ..config import load_config
from ..landing import run_landing
from ..parameters import derived_values
from ..storage import atomic_path
from . import figures, report
from .figures import CASES

BASELINE = Path(__file__).resolve().parents[3] / "configs" / "baseline.toml"


def _histories(config):
    return {
        name: run_landing(config, slip_ratio=s0, history=True).history for name, s0 in CASES.items()
    }


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    target, out, *inputs = argv
    frames = [pd.read_parquet(p) for p in inputs]
    config = load_config(BASELINE)
    out = Path(out)
    with atomic_path(out) as tmp:
        if target == "fig3":
            figures.fig3(config, _histories(config), tmp)
        elif target in ("fig6", "fig7", "fig8"):
            getattr(figures, target)(_histories(config), tmp)
        elif target == "fig9":
            figures.fig9(frames[0], tmp)
        elif target == "fig10":
            figures.fig10(frames[0], frames[1], tmp)
        elif target == "report":
            static = run_landing(config, slip_ratio=1.0)
            prespun = run_landing(config, slip_ratio=0.0, history=True)
            load = derived_values(config)["touchdown_load"]
            tmp.write_text(report.build(frames[0], frames[1], static, prespun, load))
        else:
            sys.exit(f"unknown target {target!r}; see the module's docstring")


if __name__ == "__main__":
    main(sys.argv[1:])
