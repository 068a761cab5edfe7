"""``spinup summarize``: statistics of a campaign or sweep file, Markdown or JSON."""

import json
from pathlib import Path

import click

from .common import read_sweep_file


@click.command()
@click.argument(
    "parquet_path",
    metavar="FILE.parquet",
    type=click.Path(exists=True, dir_okay=False, path_type=Path),
)
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object instead.")
def summarize(parquet_path, as_json):
    """Statistics of a campaign or sweep file, as Markdown tables.

    A campaign: per compare level, the landings, failures, and each result
    column's mean with its 95 % confidence interval, sd and 5/50/95/99th
    percentiles, and the mean wear relative to the first level's, with a 95 %
    interval from the paired landings. A grid sweep: each result column's
    range and where its extremes lie.

    Example: spinup summarize results/campaign.parquet > results/CAMPAIGN.md
    """
    from ..analysis.summary import summarize as statistics
    from ..markdown import summary_markdown
    from ..output.schema import strict_json

    frame, *_ = read_sweep_file(parquet_path)  # a sweep file, or exit 2 saying what it is not
    summary = statistics(frame)
    if as_json:
        click.echo(json.dumps(strict_json(summary), indent=2, allow_nan=False))
    else:
        click.echo(summary_markdown(summary, f"Summary of {parquet_path.name}"), nl=False)
