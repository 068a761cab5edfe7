"""What a sweep may do beside what is already there, and what a stopped one leaves.

An output and its checkpoint folder may hold a finished sweep, an interrupted
one, or another config's: :func:`prepare` decides, before anything runs,
whether this sweep may start, resume or must be refused (a :class:`SweepError`
that says what to pass instead). :func:`kept` says, when a sweep stops early,
what is left for ``--resume``.
"""

import json
import os

from .. import __version__
from ..output.checkpoints import Checkpoints
from ..output.reader import read_metadata
from ..text import counted
from .errors import SweepError

RESUME = "rerun with --resume"


def manifest(config, plan):
    """What a checkpoint folder records of its sweep: config hash, points, chunking, version."""
    values = {
        "config_hash": config.digest(),
        "points": plan.points,
        "chunk_points": plan.chunk_points,
        "version": __version__,
    }
    used = config.presets_used()
    if used:
        values["presets"] = used
    return values


def _changed_presets(held, config):
    """The sentence that says which presets changed since ``held`` (designator
    -> content hash, as a sweep recorded them), or None where none did."""
    now = config.presets_used()
    changed = [name for name in now if name in (held or {}) and held[name] != now[name]]
    if not changed:
        return None
    return "; ".join(
        f"the preset {name} changed since (sha256 {held[name][:12]}, now {now[name][:12]}: "
        "its data file or the methods that complete it)"
        for name in changed
    )


def held_manifest(checkpoints):
    """The manifest of the checkpoints there, or {} where it cannot be read."""
    try:
        return checkpoints.read_manifest()
    except (OSError, ValueError):
        return {}


def prepare(config, output, plan, resume, force):
    """Decide what may run, under the output's lock; raise SweepError if it may not.

    Returns the checkpoints and whether the output is already complete.
    """
    checkpoints = Checkpoints(output)
    digest = config.digest()
    if checkpoints.folder.exists() and not checkpoints.folder.is_dir():
        raise SweepError(
            f"{checkpoints.folder} is a file, not a sweep's checkpoint folder; "
            "move it away or choose another --output"
        )
    if output.exists() and not force:
        if not resume:
            raise SweepError(
                f"{output} exists; pass --force to replace it or --resume to finish it"
            )
        # Checkpoints of this config beside a file of another are an
        # interrupted --force, whose interrupt says to rerun with --resume:
        # resumed below, its file then replaces the one there.
        replacing = checkpoints.exists() and held_manifest(checkpoints) == manifest(config, plan)
        try:
            finished = read_metadata(output)
        except Exception as exc:  # noqa: BLE001 - any unreadable file is refused the same way
            if not replacing:
                raise SweepError(
                    f"{output} exists and is not a readable sweep file ({exc})"
                ) from None
            finished = {}
        if finished.get("config_hash") == digest:
            return checkpoints, True
        if not replacing:
            changed = _changed_presets(json.loads(finished.get("presets", "{}")), config)
            if changed:
                raise SweepError(
                    f"{output}: {changed}; pass --force to replace it, or another --output"
                )
            raise SweepError(
                f"{output} holds a sweep of a different config; "
                "pass --force to replace it, or another --output"
            )
    if checkpoints.exists() and not force:
        if not resume:
            raise SweepError(
                f"{checkpoints.folder} holds an unfinished sweep; "
                "pass --resume to continue it or --force to start over"
            )
        held = held_manifest(checkpoints)
        if held != manifest(config, plan):
            changed = _changed_presets(held.get("presets"), config)
            if changed:
                raise SweepError(
                    f"{checkpoints.folder} holds an unfinished sweep, but {changed}; "
                    "pass --force to start over with the preset as it is now"
                )
            if held.get("config_hash") == digest:
                raise SweepError(
                    f"{checkpoints.folder} holds an unfinished sweep of this config, cut "
                    f"into chunks of {held.get('chunk_points', '?')} points by spinup "
                    f"{held.get('version', '?')} (spinup {__version__} cuts "
                    f"{plan.chunk_points}); pass --force to start over"
                )
            raise SweepError(
                f"{checkpoints.folder} holds an unfinished sweep of a different config "
                f"(hash {str(held.get('config_hash', '?'))[:12]}, this config "
                f"{digest[:12]}); resume with the config it was started with, "
                "or pass --force to start over"
            )
    if not os.access(output.parent, os.W_OK | os.X_OK):
        raise SweepError(
            f"the output folder {output.parent} is not writable; choose another --output"
        )
    return checkpoints, False


def settle_checkpoints(checkpoints, config, output, log, quiet):
    """Checkpoints beside a complete output of the same config: an interrupted
    rerun of it, whose every row the file holds, goes; another config's is
    left for its own --resume. Either is said, unless ``quiet``."""
    held = held_manifest(checkpoints).get("config_hash")
    if held == config.digest():
        checkpoints.remove()
        said = f"removed {checkpoints.folder}, an interrupted rerun of the sweep {output} holds"
    else:
        of = f" (hash {held[:12]})" if isinstance(held, str) else ""
        said = (
            f"{checkpoints.folder} holds an unfinished sweep of another config{of}, left "
            "for that config's --resume"
        )
    if not quiet:
        log(said)


def kept(checkpoints, plan, keep_empty, then=RESUME):
    """What a sweep stopped early leaves for --resume, and ``then`` what to do, in words.

    With nothing computed, and nothing that was there before (``keep_empty``
    false), the checkpoint folder goes: there is nothing to resume.
    """
    chunks = checkpoints.done() if checkpoints.folder.is_dir() else set()
    if not chunks and not keep_empty:
        checkpoints.remove()
        return "no chunk was complete, so nothing is kept"
    points = sum(plan.size(c) for c in chunks)
    return (
        f"{len(chunks)} of {counted(plan.count, 'chunk')} ({points} of "
        f"{counted(plan.points, 'point')}) are kept "
        f"in {checkpoints.folder}: {then}"
    )
