"""Sweep orchestration: chunks solved by :mod:`..execution`, checkpointed, assembled.

Workers only compute; this parent process checkpoints each finished chunk and
appends it to the output in grid order as soon as the chunks before it are
in, so data flows one way: grid -> chunks -> checkpoints -> Parquet, and the
file is complete moments after the last chunk. Resuming verifies the
checkpoints, recomputes any that is damaged and skips the rest. One sweep
writes an output at a time (:class:`~..output.lock.SweepLock`).

- ``in_memory.py``: :func:`sweep`, the same chunks into a DataFrame, no file;
- ``to_file.py``: :func:`sweep_to_file`, the output under its lock, grown in
  grid order and renamed into place when complete;
- ``resume.py``: what may run beside what is already there (an output, the
  checkpoints of an earlier run), and what a stopped sweep leaves;
- ``metadata.py``: the file's key-value metadata, built from the config;
- ``errors.py``: a sweep refused, stopped early or interrupted.

May import every layer below it (output, execution, solve, design, config and
below); nothing here is imported by them.
"""

from .errors import SweepError, SweepIncomplete, SweepInterrupted
from .in_memory import sweep
from .metadata import file_metadata
from .to_file import SweepReport, sweep_to_file

__all__ = [
    "SweepError",
    "SweepIncomplete",
    "SweepInterrupted",
    "SweepReport",
    "file_metadata",
    "sweep",
    "sweep_to_file",
]
