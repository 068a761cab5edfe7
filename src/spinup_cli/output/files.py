"""Output paths: what may be written, the folders made for it, atomic replacement,
and a write error in words (a full disk told apart)."""

import errno
import os
from contextlib import contextmanager
from pathlib import Path

from ..errors import BadUsage

SIDE_SUFFIXES = (".partial", ".lock")  # names made beside an output


DISK_FULL = {errno.ENOSPC, errno.EDQUOT}


class OutputInUse(BadUsage):
    """Another sweep holds the output's lock."""


def output_problem(path):
    """Why ``path`` cannot be a sweep's output, in words; None if it can.

    A name short enough for the names made beside it, not a folder, and
    ending in ``.parquet``.
    """
    path = Path(path)
    longest = max(map(len, SIDE_SUFFIXES))
    problem = name_problem(path, longest, "the checkpoint folder beside it")
    if problem:
        return problem
    if path.is_dir():
        return "is a folder; give a file name"
    if path.suffix.lower() != ".parquet":
        return f"a sweep writes Parquet: give a file name ending in .parquet, not {path.name!r}"
    return None


def name_problem(path, extra, what):
    """Why ``path``'s file name is too long for its file system once ``extra``
    bytes are added to it for ``what`` (a name made from it), in words; None
    if it fits."""
    path = Path(path)
    try:
        limit = os.pathconf(path.parent if path.parent.is_dir() else ".", "PC_NAME_MAX")
    except (OSError, ValueError):
        limit = 255
    length = len(os.fsencode(path.name))
    if length + extra > limit:
        return (
            f"the file name is {length} bytes long; with {extra} more for {what}, "
            f"at most {limit - extra} fit here"
        )
    return None


def is_disk_full(exc):
    """Whether an OSError (pyarrow's included, which may lack errno) is a full disk."""
    return getattr(exc, "errno", None) in DISK_FULL or any(
        os.strerror(code) in str(exc) for code in DISK_FULL
    )


def write_error(exc):
    """What an OSError of a write was, in words: a full disk, or the system's reason."""
    if is_disk_full(exc):
        return "the disk is full"
    return "writing failed (" + " ".join(str(exc).split()) + ")"


TMP_SUFFIX = ".tmp"  # of the name a file is written to before it is renamed into place


@contextmanager
def atomic_path(path, tmp=None):
    """Yield a temporary name (``tmp``, default beside ``path``); rename it
    into place on success.

    A reader never sees a half-written file, and a failure leaves nothing.
    """
    path = Path(path)
    tmp = Path(tmp) if tmp is not None else path.with_name(path.name + TMP_SUFFIX)
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def make_folders(path):
    """Create the missing folders above file ``path``; return those made,
    innermost first (for :func:`remove_folders`). OSError where one cannot be."""
    made = []
    folder = Path(path).parent
    while not folder.exists():
        made.append(folder)
        folder = folder.parent
    try:
        Path(path).parent.mkdir(parents=True, exist_ok=True)
    except OSError:
        remove_folders(made)  # those made before the one that could not be
        raise
    return made


def remove_folders(made):
    """Remove the folders :func:`make_folders` made, innermost first, while empty."""
    for folder in made:
        try:
            folder.rmdir()
        except FileNotFoundError:
            continue  # never made: the one that could not be
        except OSError:
            return  # not empty: it, and so the folders above it, hold more than ours


@contextmanager
def new_file(path):
    """Yield the temporary name to write file ``path`` to (:func:`atomic_path`),
    the missing folders above it made first.

    A failure leaves neither the file nor the folders made for it: what was
    at ``path`` before stays as it was.
    """
    made = make_folders(path)
    try:
        with atomic_path(path) as tmp:
            yield tmp
    except BaseException:
        remove_folders(made)
        raise
