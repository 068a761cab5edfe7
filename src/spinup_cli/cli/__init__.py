"""The ``spinup`` command line (README.md, "The commands"): one module per command.

Exit status (:mod:`.status_codes`): 0 done; 1 the sweep ran but some points
failed (marked in the output); 2 bad usage or a bad config, nothing run and
nothing written; 3 a sweep stopped early (a worker died, the Dask scheduler
went away, the disk is full), completed chunks kept for --resume; 4 ``spinup
compile`` could not build a kernel, those built before it kept; 130
interrupted (Ctrl-C or SIGTERM), completed chunks kept for --resume. Every
error a command raises on purpose is a :class:`~spinup_cli.errors.SpinupError`
whose kind carries its status; :meth:`LazyCommands.invoke` alone turns one
into its line on stderr and that status.

A command's module is imported only when that command runs or ``--help``
lists it, and each imports the heavy modules (numba, pandas, pyarrow) inside
its function, so ``spinup --help`` and ``spinup check`` start quickly.

May import every layer below; nothing imports it.
"""

import gc
import importlib
import os
import signal
import sys
import warnings

import click

from .. import __version__
from ..errors import SpinupError
from .common import say, terminate_as_interrupt
from .status_codes import EXIT_INCOMPLETE, EXIT_INTERRUPTED, error_line

#: Each command and the module (of this package) and function that define it.
COMMANDS = {
    "aircraft": ("aircraft", "aircraft"),
    "check": ("check", "check"),
    "compile": ("compile", "compile_kernels"),
    "plot": ("plot", "plot"),
    "run": ("run", "run"),
    "sensitivity": ("sensitivity", "sensitivity"),
    "show": ("show", "show"),
    "summarize": ("summarize", "summarize"),
    "sweep": ("sweep", "sweep"),
}


class LazyCommands(click.Group):
    """A group that imports a command's module when the command is asked for."""

    def list_commands(self, ctx):
        return sorted(COMMANDS)

    def invoke(self, ctx):
        # A command says what an interrupt left where it handles one; one that
        # comes before (its imports, its config read) or after is said here.
        try:
            return super().invoke(ctx)
        except KeyboardInterrupt:
            say("interrupted")
            ctx.exit(EXIT_INTERRUPTED)
        except SpinupError as error:
            click.echo(error_line(error), err=True)
            ctx.exit(error.exit_code)

    def get_command(self, ctx, name):
        if name not in COMMANDS:
            return None
        module, function = COMMANDS[name]
        return getattr(importlib.import_module(f".{module}", __name__), function)


@click.group(cls=LazyCommands, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="spinup")
def main():
    """Simulate an airliner's main-gear wheel at touchdown and the tire wear of its
    spin-up skid (Alroqi & Wang 2015)."""


_python_format_warning = warnings.formatwarning


def _format_warning(message, category, filename, lineno, line=None):
    # Ours say what to do in words ("spinup: ..."); a source line would add nothing.
    if str(message).startswith("spinup: "):
        return f"{message}\n"
    return _python_format_warning(message, category, filename, lineno, line)


def entry_point():
    """The ``spinup`` executable: the command, then a quick exit.

    Two libraries would start idle threads at import that this process does
    not need (spinup does no linear algebra, and pyarrow's jemalloc purges
    without a thread too); without them a sweep can fork its workers
    (:func:`spinup_cli.execution.local.start_method`). A value the user set is kept.

    The interpreter's last garbage collection walks every object numba made
    where the kernels ran from its cache; freezing
    them first skips that walk. Files are all closed by then, and nothing of
    ours needs it. An interrupted or incomplete sweep (130, 3) leaves with
    ``os._exit`` once it has said what it kept: no thread is joined then.
    """
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    os.environ.setdefault("JE_ARROW_MALLOC_CONF", "background_thread:false")
    warnings.formatwarning = _format_warning
    # From the start, not only once a command's work begins: SIGTERM would
    # otherwise end the process silently (143), and SIGINT be lost where the
    # caller ignores it (a background job of a non-interactive shell).
    for signum in (signal.SIGINT, signal.SIGTERM):
        signal.signal(signum, terminate_as_interrupt)
    try:
        main()
    except SystemExit as stop:
        if stop.code in (EXIT_INTERRUPTED, EXIT_INCOMPLETE):
            # The sweep has kept what it finished and said so. The executors'
            # threads are joined at the interpreter's exit, and one that an
            # interrupt caught inside a lock of concurrent.futures would be
            # waited on for ever: leave without joining them.
            sys.stdout.flush()
            sys.stderr.flush()
            os._exit(stop.code)
        raise
    finally:
        gc.freeze()
