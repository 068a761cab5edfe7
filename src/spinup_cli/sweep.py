"""Sweep orchestration: chunks solved by :mod:`.chunks`, checkpointed, assembled.

Workers only compute; this parent process checkpoints each finished chunk and
appends it to the output in grid order as soon as the chunks before it are
in, so data flows one way: grid -> chunks -> checkpoints -> Parquet, and the
file is complete moments after the last chunk. Resuming skips the chunks
already checkpointed.
"""

import os
import time
from dataclasses import dataclass
from pathlib import Path

import pyarrow.parquet as pq

from . import __version__
from .chunks import BackendUnavailable, ChunkPlan, ChunksLost, LocalProcesses
from .grid import Grid
from .landing import Problem, output_columns
from .progress import Silent
from .storage import (
    Checkpoints,
    GridOrderWriter,
    atomic_path,
    count_failures,
    file_metadata,
    read_metadata,
    schema,
    to_table,
)


class SweepError(Exception):
    """A sweep that cannot start as asked; nothing was run or written."""


class SweepIncomplete(Exception):
    """A sweep stopped part-way; its completed chunks are kept for --resume."""


@dataclass(frozen=True)
class SweepReport:
    points: int
    failures: int
    wall_time: float  # s
    computed: int  # points integrated in this run (fewer after --resume)
    output: Path | None
    backend: str = ""  # where the chunks ran, in words

    @property
    def rate(self):
        return self.computed / self.wall_time if self.wall_time > 0 else float("nan")


def sweep(config, workers=2, progress=None, backend=None):
    """Run a config's grid in memory; return a pandas DataFrame in grid order.

    config: a :class:`~spinup_cli.config.Config` or the path of a TOML file.
    backend: where the chunks run (default ``LocalProcesses(workers)``; or a
    :class:`spinup_cli.cluster.DaskCluster`).
    The same chunks and kernels as ``spinup sweep``, without a file. Raises
    the backend's ``BackendUnavailable`` when it cannot start and
    ``ChunksLost`` when it stops part-way (:mod:`.chunks`).
    """
    import pandas as pd

    if not hasattr(config, "resolved"):
        from .config import load_config

        config, _ = load_config(config)
    progress = progress or Silent()
    grid = Grid.from_config(config)
    plan = ChunkPlan.for_grid(grid)
    problem = Problem.from_config(config)
    backend = backend or LocalProcesses(workers)
    results = {}
    backend.open()
    try:
        for chunk, columns in backend.solve(problem, grid, plan, range(plan.count)):
            results[chunk] = columns
            progress.update(len(columns["status"]))
    finally:
        progress.close()
        backend.close()
    names = output_columns(config)
    frames = [pd.DataFrame({n: results[c][n] for n in names}) for c in range(plan.count)]
    return pd.concat(frames, ignore_index=True)


def _manifest(config, plan):
    return {
        "config_hash": config.digest(),
        "points": plan.points,
        "chunk_points": plan.chunk_points,
        "version": __version__,
    }


def _prepare(config, output, plan, resume, force):
    """Decide what may run; raise SweepError (nothing touched) if it may not.

    Returns the checkpoints and whether the output is already complete.
    """
    checkpoints = Checkpoints(output)
    digest = config.digest()
    if output.exists() and not force:
        if not resume:
            raise SweepError(
                f"{output} exists; pass --force to replace it or --resume to finish it"
            )
        try:
            finished_hash = read_metadata(output).get("config_hash")
        except Exception as exc:  # noqa: BLE001 - any unreadable file is refused the same way
            raise SweepError(f"{output} exists and is not a readable sweep file ({exc})") from None
        if finished_hash != digest:
            raise SweepError(
                f"{output} holds a sweep of a different config; "
                "pass --force to replace it, or another --output"
            )
        return checkpoints, True
    if checkpoints.exists() and not force:
        if not resume:
            raise SweepError(
                f"{checkpoints.folder} holds an unfinished sweep; "
                "pass --resume to continue it or --force to start over"
            )
        try:
            manifest = checkpoints.read_manifest()
        except (OSError, ValueError):
            manifest = {}
        if manifest != _manifest(config, plan):
            if manifest.get("config_hash") == digest:
                raise SweepError(
                    f"{checkpoints.folder} holds an unfinished sweep of this config, cut "
                    f"into chunks of {manifest.get('chunk_points', '?')} points by spinup "
                    f"{manifest.get('version', '?')} (spinup {__version__} cuts "
                    f"{plan.chunk_points}); pass --force to start over"
                )
            raise SweepError(
                f"{checkpoints.folder} holds an unfinished sweep of a different config "
                f"(hash {manifest.get('config_hash', '?')[:12]}, this config "
                f"{digest[:12]}); resume with the config it was started with, "
                "or pass --force to start over"
            )
    parent = output.parent
    try:
        parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise SweepError(f"cannot create the output folder {parent}: {exc.strerror}") from None
    if not os.access(parent, os.W_OK | os.X_OK):
        raise SweepError(f"the output folder {parent} is not writable; choose another --output")
    return checkpoints, False


def sweep_to_file(
    config,
    config_text,
    output,
    resume=False,
    force=False,
    progress=None,
    backend=None,
):
    """Run a config's grid into one Parquet file; return a :class:`SweepReport`.

    backend: where the chunks run (default ``LocalProcesses()``, 2 workers).
    Raises :class:`SweepError` before anything runs when the sweep may not
    start (the backend included), and :class:`SweepIncomplete` (checkpoints
    kept) when it stops early. KeyboardInterrupt propagates, the checkpoints
    kept likewise.
    """
    started = time.monotonic()
    output = Path(output)
    grid = Grid.from_config(config)
    plan = ChunkPlan.for_grid(grid)
    checkpoints, complete = _prepare(config, output, plan, resume, force)
    progress = progress or Silent()
    if complete:
        failures = count_failures(pq.read_table(output, columns=["status"]))
        return SweepReport(grid.size, failures, time.monotonic() - started, 0, output)
    backend = backend or LocalProcesses()
    try:
        backend.open()
    except BackendUnavailable as exc:
        raise SweepError(str(exc)) from None
    table_schema = schema(output_columns(config))
    final_schema = table_schema.with_metadata(file_metadata(config, config_text))
    if force:
        checkpoints.remove()
    done = checkpoints.done() if checkpoints.exists() else set()
    checkpoints.start(_manifest(config, plan))
    try:
        with (
            atomic_path(output, checkpoints.assembling) as tmp,
            pq.ParquetWriter(tmp, final_schema) as writer,
        ):
            in_order = GridOrderWriter(writer, checkpoints, table_schema, plan.count, done)
            computed = _run_chunks(
                backend, Problem.from_config(config), grid, plan, done, in_order, progress
            )
            in_order.finish()
        where = str(backend)  # where the chunks ran, known now (and before a Dask close)
    finally:
        backend.close()
    checkpoints.remove()
    return SweepReport(
        grid.size, in_order.failures, time.monotonic() - started, computed, output, where
    )


def _run_chunks(backend, problem, grid, plan, done, in_order, progress):
    """Solve every chunk not ``done`` into ``in_order``; return the points computed."""
    for chunk in done:
        progress.update(plan.size(chunk))
    todo = [c for c in range(plan.count) if c not in done]
    computed = 0
    try:
        for chunk, columns in backend.solve(problem, grid, plan, todo):
            table = to_table(columns, in_order.schema)
            in_order.add(chunk, table)
            computed += table.num_rows
            progress.update(table.num_rows)
    except ChunksLost as exc:
        raise SweepIncomplete(
            f"{exc}; completed chunks are kept in {in_order.checkpoints.folder}: "
            "rerun with --resume"
        ) from None
    finally:
        progress.close()
    return computed
