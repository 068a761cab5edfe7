"""What the commands share: options, usage errors, messages, interrupts, reading a file."""

import os
import signal
import sys
from contextlib import contextmanager
from pathlib import Path

import click

from ..errors import BadUsage, Incomplete
from .status_codes import EXIT_INTERRUPTED


class BadInput(BadUsage):
    """A bad argument of a command: exit status 2, nothing run or written."""


def load_config_or_exit(path, overrides=()):
    """The config at ``path`` with ``overrides``; a ConfigError (exit 2) if
    it cannot be used, and a line naming the keys that override its preset."""
    from ..config.load import load_config

    config = load_config(path, overrides)
    if config.preset_overridden:  # the rule, but a surprise on a config that writes every key
        say(f"{_overriders(path, config)}: those override the preset {config.aircraft.preset}")
    return config


def _overriders(path, config):
    """Who gives the keys of its preset that a config overrides: ``PATH gives
    KEYS itself``, ``--set gives KEYS``, or both."""
    from ..config.overrides import parse_override

    by_set = {".".join(parse_override(o)[:2]) for o in config.overrides}
    written = [k for k in config.preset_overridden if k not in by_set]
    set_keys = [k for k in config.preset_overridden if k in by_set]
    said = [f"{path} gives {', '.join(written)} itself"] if written else []
    said += [f"--set gives {', '.join(set_keys)}"] if set_keys else []
    return " and ".join(said)


def say(line):
    click.echo(f"spinup: {line}", err=True)


def terminate_as_interrupt(signum, frame):
    """The handler of SIGINT and SIGTERM alike: a KeyboardInterrupt, which the
    commands turn into exit 130 and a line on what was kept."""
    raise KeyboardInterrupt


@contextmanager
def interruptible():
    """Ctrl-C and SIGTERM both raise KeyboardInterrupt in the main thread meanwhile.

    Whatever the caller left them as: a background job of a non-interactive
    shell starts with SIGINT ignored.
    """
    previous = {
        signum: signal.signal(signum, terminate_as_interrupt)
        for signum in (signal.SIGINT, signal.SIGTERM)
    }
    try:
        yield
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)


def writable_target(path, option, suffixes=None):
    """``path`` as a file a command may write (BadInput if it may not): the
    name of a file, short enough for the temporary name it is written to
    first, under folders that exist or can be made (:func:`written`)."""
    from ..output.files import TMP_SUFFIX, name_problem

    path = Path(path)
    if suffixes and path.suffix.lower() not in suffixes:
        raise BadInput(f"{option} {path}: give a file ending in {' or '.join(suffixes)}")
    problem = name_problem(path, len(TMP_SUFFIX), "the temporary file it is written to first")
    if problem:
        raise BadInput(f"{option} {path}: {problem}")
    if path.is_dir():
        raise BadInput(f"{option} {path}: is a folder; give a file name")
    existing = path.parent
    while not existing.exists():
        existing = existing.parent
    if not existing.is_dir():
        raise BadInput(f"{option} {path}: {existing} is a file, not a folder")
    if not os.access(existing, os.W_OK | os.X_OK):
        raise BadInput(f"{option} {path}: the folder {existing} is not writable")
    return path


@contextmanager
def written(path, option):
    """Around the write of file ``path`` (given by ``option``), made with
    :func:`spinup_cli.output.files.new_file`: a write error is one line and
    exit 3 (:class:`~spinup_cli.errors.Incomplete`), an interrupt exit 130;
    either leaves nothing of the file."""
    from ..output.files import is_disk_full, write_error

    try:
        with interruptible():
            yield
    except OSError as exc:
        then = "free some space or choose another" if is_disk_full(exc) else "choose another"
        raise Incomplete(
            f"{option} {path}: {write_error(exc)}; nothing was written: {then} {option}"
        ) from None
    except KeyboardInterrupt:
        say(f"interrupted; {path} was not written")
        sys.exit(EXIT_INTERRUPTED)


def holds_sweep_results(path):
    """Whether ``path`` is the output of a sweep, a campaign or an analysis
    (its metadata has the config hash a resume checks): hours of work that a
    one-landing history would overwrite. A history, or a file
    that is not readable Parquet, is not."""
    if path.suffix.lower() != ".parquet" or not path.is_file():
        return False
    from ..output.reader import read_metadata

    try:
        return "config_hash" in read_metadata(path)
    except (OSError, ValueError):  # pyarrow's ArrowInvalid is a ValueError
        return False


CONFIG = click.argument(
    "config_path", metavar="CONFIG.toml", type=click.Path(dir_okay=False, path_type=Path)
)


WHERE = click.option(
    "--where",
    "conditions",
    multiple=True,
    metavar="AXIS=VALUE",
    help="Keep only the points of a sweep where AXIS has VALUE (repeatable).",
)


SET = click.option(
    "--set",
    "overrides",
    multiple=True,
    metavar="KEY=VALUE",
    help="Override a config key by its dotted name, the value as in TOML "
    "(repeatable), e.g. --set aircraft.mass=250000.0 --set model.vertical_load=static.",
)


def given_on_command_line(name):
    """Whether option ``name`` was given on the command line (not a default)."""
    from click.core import ParameterSource

    return click.get_current_context().get_parameter_source(name) is ParameterSource.COMMANDLINE


def read_sweep_file(path):
    """A sweep or campaign file: ``(frame, units, axes, compare key)`` as
    :func:`spinup_cli.output.schema.layout` gives them; BadInput if it is none."""
    from ..axes import AXIS_NAMES
    from ..output.reader import read_frame
    from ..output.schema import layout

    try:
        frame = read_frame(path)
    except Exception as exc:  # noqa: BLE001 - any unreadable file is refused the same way
        raise BadInput(f"{path}: not a readable Parquet file ({exc})") from None
    metadata = frame.attrs["spinup"]
    if "config_hash" not in metadata or not set(AXIS_NAMES) <= set(frame.columns):
        raise BadInput(
            f"{path}: not a sweep file (no grid axes or spinup metadata; a `spinup run` "
            "history is shown by any Parquet or CSV reader)"
        )
    return (frame, *layout(metadata, frame.columns))
