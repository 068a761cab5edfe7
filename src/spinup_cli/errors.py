"""The errors spinup raises on purpose: one base, :class:`SpinupError`, and
its kinds, each carrying the exit status the command line leaves with
(README.md, "Exit status"; :mod:`spinup_cli.cli` says each as one line).

Every exception class of the package derives from a kind below, and may
derive from a builtin too (a bad config is a ``ValueError``, a missing file
a ``FileNotFoundError``) so that code catching those still does. An
interrupt is not an error: it stays a ``KeyboardInterrupt`` (exit 130).

Imports nothing of the package; every layer may import it.
"""

EXIT_DONE = 0

#: A sweep, an analysis or ``spinup run`` finished, but some points failed
#: (they are in the output): a result, not an error.
EXIT_FAILED_POINTS = 1

EXIT_USAGE = 2

EXIT_INCOMPLETE = 3

EXIT_BUILD_FAILED = 4

#: Ctrl-C or SIGTERM.
EXIT_INTERRUPTED = 130


class SpinupError(Exception):
    """The base of every error spinup raises on purpose; its message is one
    sentence, and ``exit_code`` is its kind's exit status."""

    exit_code = EXIT_USAGE


class BadUsage(SpinupError):
    """Bad usage or a bad config: the message names the file, the key or the
    option and what to change; nothing was run or written."""

    exit_code = EXIT_USAGE


class Incomplete(SpinupError):
    """A command stopped part-way (a worker died, the scheduler went away,
    a write failed): what it completed is kept for ``--resume``."""

    exit_code = EXIT_INCOMPLETE


class BuildError(SpinupError):
    """A compiled kernel could not be built; those built before it are kept."""

    exit_code = EXIT_BUILD_FAILED

    def __str__(self):
        return f"could not build a kernel: {super().__str__()}"
