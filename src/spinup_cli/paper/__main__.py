"""One table, figure or report of the paper, from the command line.

``python -m spinup_cli.paper --baseline CONFIG TARGET OUT [INPUTS...]``

CONFIG is the paper's baseline landing (configs/baseline.toml in a checkout):
every figure and the report's own landings start from it. Targets: fig3, fig6,
fig7, fig8, certification (need no inputs), fig9 TABLE3, fig10 TABLE3 TABLE4,
sensitivity DEFAULT CLOSEST, report TABLE3 TABLE4 DEFAULT CLOSEST [FLEET...].
Inputs are the Parquet files of `spinup sweep` (tables; FLEET: the campaigns
of configs/campaigns/) and `spinup sensitivity` (DEFAULT, CLOSEST:
configs/sensitivity.toml under the default and the closest switches).
"""

import sys
from pathlib import Path

from ..config.load import load_config
from ..output.files import atomic_path
from ..output.reader import read_frame
from ..solve.landing import run_landing
from ..solve.model import derived_values
from . import figures, report
from .analysis import sensitivity_case
from .certification import certification_cases
from .figures import CASES

SWITCH_SETS = ("default switches", "closest to the paper")


def _histories(config):
    return {
        name: run_landing(config, slip_ratio=s0, history=True).history for name, s0 in CASES.items()
    }


def _report(baseline, config, frames, out):
    static = run_landing(config, slip_ratio=1.0)
    prespun = run_landing(config, slip_ratio=0.0, history=True)
    load = derived_values(config)["touchdown_load"]
    cases = [sensitivity_case(frame) for frame in frames[2:4]]
    text = report.build(frames[0], frames[1], static, prespun, load, cases, baseline, frames[4:])
    out.write_text(text)


def _sensitivity(frames, out):
    cases = [sensitivity_case(frame) for frame in frames]
    figures.sensitivity(dict(zip(SWITCH_SETS, cases, strict=True)), out)


#: target -> what writes it, from (baseline path, its config, input frames, output path).
TARGETS = {
    "fig3": lambda baseline, config, frames, out: figures.fig3(config, _histories(config), out),
    "fig6": lambda baseline, config, frames, out: figures.fig6(_histories(config), out),
    "fig7": lambda baseline, config, frames, out: figures.fig7(_histories(config), out),
    "fig8": lambda baseline, config, frames, out: figures.fig8(_histories(config), out),
    "fig9": lambda baseline, config, frames, out: figures.fig9(frames[0], out),
    "fig10": lambda baseline, config, frames, out: figures.fig10(frames[0], frames[1], out),
    "sensitivity": lambda baseline, config, frames, out: _sensitivity(frames, out),
    "certification": lambda baseline, config, frames, out: figures.certification(
        certification_cases(baseline), out
    ),
    "report": _report,
}


def main(argv):
    if len(argv) < 4 or argv[0] != "--baseline":
        sys.exit(__doc__)
    baseline, target, out, *inputs = argv[1:]
    if target not in TARGETS:
        sys.exit(f"unknown target {target!r}; see the module's docstring")
    baseline = Path(baseline)
    config = load_config(baseline)
    frames = [read_frame(p) for p in inputs]
    out = Path(out)
    with atomic_path(out) as tmp:
        TARGETS[target](baseline, config, frames, tmp)


if __name__ == "__main__":
    main(sys.argv[1:])
