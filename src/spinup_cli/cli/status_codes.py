"""The exit status of every command (the module docstring of :mod:`spinup_cli.cli`).

Each error's kind carries its status (:mod:`spinup_cli.errors`), so that the
command line turns any of them into its line and status in one place
(:meth:`spinup_cli.cli.LazyCommands.invoke`).
"""

from ..errors import EXIT_FAILED_POINTS, EXIT_INCOMPLETE, EXIT_INTERRUPTED, BadUsage

__all__ = ["error_line", "EXIT_FAILED_POINTS", "EXIT_INCOMPLETE", "EXIT_INTERRUPTED"]


def error_line(error):
    """The one line on stderr that :class:`~spinup_cli.errors.SpinupError`
    ``error`` is said as: bad usage as click says its own usage errors, any
    other kind as spinup's other messages begin."""
    if isinstance(error, BadUsage):
        return f"Error: {error}"
    return f"spinup: {error}"
