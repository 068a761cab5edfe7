"""``spinup sensitivity``: run an analysis's sample and print its indices."""

import json
import sys

import click

from .common import BadInput, load_config_or_exit, say
from .status_codes import EXIT_FAILED_POINTS
from .sweep import backend_of, print_report, run_sweep, sweep_options


@click.command()
@sweep_options
@click.option("--json", "as_json", is_flag=True, help="Print the indices as one JSON object.")
def sensitivity(
    config_path,
    output,
    workers,
    scheduler,
    scheduler_file,
    resume,
    force,
    quiet,
    overrides,
    as_json,
):
    """Global sensitivity indices of the config's [sensitivity] (SALib).

    Runs SALib's sample of the inputs' ranges as a sweep (the options of
    spinup sweep), writes the landings to the output with the indices in its
    metadata, and prints them per output: Sobol' S1 and ST with their 95 %
    intervals, or Morris's mu*, sigma and mu. Needs SALib: pip install
    'spinup-cli[sensitivity]'.

    Example: spinup sensitivity configs/sensitivity.toml --set sensitivity.samples=256
    """
    backend = backend_of(workers, scheduler, scheduler_file)
    config = load_config_or_exit(config_path, overrides)
    if config.sensitivity is None:
        raise BadInput(
            f"{config_path}: [sensitivity] is missing; add it with its method, samples and "
            'inputs (docs/configuration.md, "Sensitivity analysis")'
        )
    from ..analysis.indices import indices_metadata
    from ..design.sensitivity import require_salib
    from ..design.sensitivity import sample_warnings as design_warnings
    from ..markdown import indices_markdown

    require_salib()
    for warning in design_warnings(config.sensitivity):
        say(f"warning: {warning}")
    annotate = indices_metadata(config.sensitivity)
    report = run_sweep(config, config_path, output, backend, resume, force, quiet, annotate)
    print_report(report, quiet)
    from ..output.reader import read_metadata

    indices = json.loads(read_metadata(report.output)["sensitivity"])
    for entry in indices["results"]:
        for warning in entry["warnings"]:
            say(f"warning: {warning}")
    if as_json:
        click.echo(json.dumps(indices, indent=2, allow_nan=False))
    else:
        click.echo(indices_markdown(indices), nl=False)
    if report.failures:
        sys.exit(EXIT_FAILED_POINTS)
