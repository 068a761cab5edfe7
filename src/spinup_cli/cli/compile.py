"""``spinup compile``: build every kernel this machine needs, once."""

import os
import sys

import click

from .common import interruptible, say
from .status_codes import EXIT_INTERRUPTED


@click.command(name="compile")
@click.option(
    "--processes",
    type=click.IntRange(min=1),
    default=None,
    help="Build processes at a time [default: this machine's cores].",
)
def compile_kernels(processes):
    """Build every compiled kernel this machine needs, once.

    Six kernels, for the one-mass and the two-mass gear: the batched kernel of
    a grid, the batched kernel whose parameters vary by landing (any parameter
    axes, campaign or analysis inputs), and the one-landing kernel of `spinup
    run`. They go into the kernel cache (SPINUP_CACHE_DIR), where every later
    command loads them without compiling. `make run` and `make test` run this
    at set-up. Kernels already built are not built again. Exit status 4 if a
    kernel cannot be built (the message says which and why).

    Example: spinup compile --processes 1
    """
    from ..core.sources import cache_root
    from ..solve.build import baseline_model, build
    from ..solve.kernels import ALL, missing
    from ..text import counted

    todo = missing(ALL, baseline_model())
    if not todo:
        click.echo(f"all {len(ALL)} kernels are built, in {cache_root()}")
        return
    click.echo(f"building {len(todo)} of {counted(len(ALL), 'kernel')} into {cache_root()}:")
    for kernel in todo:
        click.echo(f"  {kernel}")

    def said(kernel, seconds, peak):
        click.echo(f"  {kernel}: {seconds:.1f} s, peak memory {peak / 2**20:.0f} MiB")

    try:
        with interruptible():
            report = build(todo, processes, on_built=said)
    except KeyboardInterrupt:
        say("interrupted; kernels built so far are kept")
        sys.exit(EXIT_INTERRUPTED)
    processes = min(len(report.built), processes or os.cpu_count() or 1)
    click.echo(
        f"built {counted(len(report.built), 'kernel')} in {report.wall_time:.1f} s, "
        f"{processes} at a time"
    )
