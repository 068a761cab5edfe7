"""A config's points into one Parquet file, under its lock, resumable.

The parent process checkpoints each finished chunk and appends it to the
output in grid order as soon as the chunks before it are in; the file is
written beside the output and renamed into place only once its footer says
it is the whole sweep.
"""

from __future__ import annotations

import math
import os
import sys
import time
from collections.abc import Callable
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import pyarrow.parquet as pq

from ..columns import output_columns
from ..config.load import as_config
from ..design import design_of
from ..execution.chunks import BackendUnavailable, ChunkPlan, ChunksLost, PendingChunks
from ..execution.interface import Backend, ProgressMeter
from ..execution.local import LocalProcesses
from ..execution.progress import Silent
from ..output.checkpoints import add_metadata, check_complete
from ..output.files import (
    OutputInUse,
    is_disk_full,
    make_folders,
    output_problem,
    remove_folders,
    write_error,
)
from ..output.lock import SweepLock
from ..output.schema import count_bottomed, count_failures, schema, to_table
from ..output.writer import GridOrderWriter
from ..solve.points import Problem
from ..text import counted
from .errors import SweepError, SweepIncomplete, SweepInterrupted
from .metadata import file_metadata
from .resume import RESUME, kept, manifest, prepare, settle_checkpoints

if TYPE_CHECKING:
    from ..config.tables import Config


@dataclass(frozen=True)
class SweepReport:
    points: int
    failures: int
    wall_time: float  # s, all of it
    computed: int  # points integrated in this run (fewer after --resume)
    output: Path | None
    backend: str = ""  # where the chunks ran, in words
    compute_time: float = math.nan  # s, from the kernels loaded to the last chunk
    compile_time: float = 0.0  # s spent compiling the kernels (a cold cache), else 0
    bottomed: int = 0  # points whose tire bottomed on its rim
    already_complete: bool = False  # --resume found the output complete: nothing ran
    recomputed: tuple = ()  # chunks whose damaged checkpoints were recomputed

    @property
    def rate(self):
        """Landings per second of computing, compile time left out."""
        return self.computed / self.compute_time if self.compute_time > 0 else math.nan


def _stderr(line):
    print(f"spinup: {line}", file=sys.stderr, flush=True)


def _output_folder(output):
    """Create the output's folder; return the folders created (to undo on refusal)."""
    try:
        return make_folders(output)
    except OSError as exc:
        raise SweepError(
            f"cannot create the output folder {output.parent}: {exc.strerror}"
        ) from None


def sweep_to_file(
    config: Config | str | os.PathLike,
    output: str | os.PathLike,
    resume: bool = False,
    force: bool = False,
    progress: ProgressMeter | None = None,
    backend: Backend | None = None,
    log: Callable[[str], None] | None = None,
    annotate: Callable[[Path], dict | None] | None = None,
    quiet: bool = False,
) -> SweepReport:
    """Run a config's points into one Parquet file, resumable.

    Parameters
    ----------
    config : Config or path
        A validated config, or the path of a TOML file.
    output : path
        The Parquet file; it appears only when complete.
    resume : bool
        Keep the checkpoints of an earlier run of the same config.
    force : bool
        Replace an existing output (and checkpoints of another config).
    progress : meter, optional
        What is told of each finished chunk (default: nothing shown).
    backend : optional
        Where the chunks run (default ``LocalProcesses()``, 2 workers).
    log : callable, optional
        Takes one line for stderr (default: printed there).
    annotate : callable, optional
        Called with the complete file's path (also when ``resume`` finds it
        complete), still under its lock; the ``spinup.*`` metadata it returns
        (str -> str, or None for none) is added to the file (a sensitivity
        analysis adds its indices so).
    quiet : bool
        Leave out the lines that only say how the sweep goes (how much a
        resume takes from its checkpoints); what needs attention is still logged.

    Returns
    -------
    SweepReport
        Points, failures, time and the chunks reused.

    Raises
    ------
    SweepError
        Before anything runs, when the sweep may not start (another sweep
        holds the output, the backend cannot start).
    SweepIncomplete
        It stopped early; checkpoints kept for ``resume``.
    SweepInterrupted
        Ctrl-C or SIGTERM; checkpoints kept likewise.
    """
    started = time.monotonic()
    config = as_config(config)
    output = Path(output)
    problem = output_problem(output)
    if problem:
        raise SweepError(f"output {output}: {problem}")
    with _locked(output):
        report = _sweep_locked(
            config,
            output,
            resume,
            force,
            progress or Silent(),
            backend,
            log or _stderr,
            started,
            quiet,
        )
        _annotate(output, annotate)
        return report


@contextmanager
def _locked(output):
    """The output's folder made and its lock held; a refusal (SweepError) inside
    leaves nothing behind, the folders made for it included."""
    made = _output_folder(output)
    lock = SweepLock(output)
    try:
        lock.acquire()
    except OutputInUse as exc:
        remove_folders(made)
        raise SweepError(
            f"{output} is being written by {exc}; wait for it to finish or stop it "
            "(its completed chunks are kept for --resume), or choose another --output"
        ) from None
    except OSError as exc:
        remove_folders(made)
        # The lock is the first file made beside the output: where it cannot
        # be made, neither can the output (a read-only or pseudo file system).
        raise SweepError(
            f"cannot write beside {output}: its lock file {lock.path.name} cannot be "
            f"made ({exc.strerror or exc}); choose another --output"
        ) from None
    refused = False
    try:
        yield
    except SweepError:
        refused = True
        raise
    finally:
        lock.release()
        if refused:  # nothing written: the folders made for it go too
            remove_folders(made)


def _annotate(output, annotate):
    """Add the ``spinup.*`` metadata that ``annotate`` returns for the complete file."""
    extra = annotate(output) if annotate is not None else None
    if not extra:
        return
    try:
        add_metadata(output, extra)
    except OSError as exc:
        raise SweepIncomplete(
            f"{write_error(exc)}: {output} holds every row, without what is added "
            f"to its metadata; {RESUME} once that is fixed"
        ) from None


#: Said before a sweep compiles kernels that `spinup compile` has not built.
COMPILING = (
    "compiling the kernels for this machine, once (about a minute each); "
    "later sweeps load them in a fraction of a second, and `spinup compile` "
    "builds every kernel ahead"
)


def _sweep_locked(config, output, resume, force, progress, backend, log, started, quiet=False):
    grid = design_of(config)
    plan = ChunkPlan.for_grid(grid)
    checkpoints, complete = prepare(config, output, plan, resume, force)
    if complete:
        return _already_complete(checkpoints, config, output, grid.size, started, log, quiet)
    backend = backend or LocalProcesses()
    try:
        backend.open()
    except BackendUnavailable as exc:
        raise SweepError(str(exc)) from None
    table_schema = schema(output_columns(config))
    final_schema = table_schema.with_metadata(file_metadata(config))
    resumed = checkpoints.exists() and not force
    try:
        done, damaged = _reuse(checkpoints, config, plan, force, resumed, log, quiet)
        problem = Problem.from_config(config)
        compiling = backend.needs_compile(problem)
        if compiling:
            log(COMPILING)
        loading = time.monotonic()
        backend.prepare(problem, grid)  # here, where Ctrl-C reaches a compile
        computing = time.monotonic()
        pending = PendingChunks(plan, done)
        progress.start(plan.points - pending.points)
        tmp = checkpoints.assembling
        try:
            with pq.ParquetWriter(tmp, final_schema, write_page_checksum=True) as writer:
                in_order = GridOrderWriter(writer, checkpoints, table_schema, plan.count, done)
                computed = _run_chunks(backend, problem, grid, plan, pending, in_order, progress)
                in_order.finish()
            # Renamed into place only once its footer says it is the whole sweep.
            check_complete(tmp, grid.size, plan.count, config.digest())
            os.replace(tmp, output)
        finally:
            tmp.unlink(missing_ok=True)
        where = str(backend)  # where the chunks ran, known now (and before a Dask close)
    except KeyboardInterrupt:
        raise SweepInterrupted(kept(checkpoints, plan, resumed)) from None
    except OSError as exc:
        raise SweepIncomplete(_stopped_by(exc, checkpoints, plan)) from None
    finally:
        progress.close()
        backend.close()
    checkpoints.remove()
    finished = time.monotonic()
    return SweepReport(
        grid.size,
        in_order.failures,
        finished - started,
        computed,
        output,
        where,
        compute_time=finished - computing,
        compile_time=(computing - loading) if compiling else 0.0,
        bottomed=in_order.bottomed,
        recomputed=tuple(chunk for chunk, _ in damaged),
    )


def _already_complete(checkpoints, config, output, points, started, log, quiet):
    """The report of a --resume that finds the output complete: nothing runs."""
    if checkpoints.exists():
        settle_checkpoints(checkpoints, config, output, log, quiet)
    table = pq.read_table(output, columns=["status", "tire_bottomed"])
    return SweepReport(
        points,
        count_failures(table),
        time.monotonic() - started,
        0,
        output,
        bottomed=count_bottomed(table),
        already_complete=True,
    )


def _reuse(checkpoints, config, plan, force, resumed, log, quiet):
    """Start the checkpoint folder; return the chunks it already holds whole and
    the damaged ones (chunk, reason), each damaged one said in ``log``."""
    if force:
        checkpoints.remove()
    done, damaged = checkpoints.verify(plan.size) if resumed else (set(), [])
    for chunk, reason in damaged:
        log(f"the checkpoint of chunk {chunk} is damaged ({reason}); it is recomputed")
    if resumed and not quiet:
        # What the resume saves, before the progress of what is left.
        log(
            f"resuming: {len(done)} of {counted(plan.count, 'chunk')} already done "
            f"({sum(plan.size(c) for c in done)} of {counted(plan.points, 'point')})"
        )
    checkpoints.start(manifest(config, plan))
    return done, damaged


def _stopped_by(exc, checkpoints, plan):
    """The sentence of a sweep stopped by a failed write ``exc``: what failed, what is kept."""
    if is_disk_full(exc):
        then = "free some space, then rerun with --resume"
    else:
        then = f"{RESUME} once that is fixed"
    return f"{write_error(exc)}; {kept(checkpoints, plan, True, then)}"


def _run_chunks(backend, problem, grid, plan, pending, in_order, progress):
    """Solve every chunk of ``pending`` into ``in_order``; return the points computed."""
    computed = 0
    try:
        for chunk, columns in backend.solve(problem, grid, plan, pending):
            table = to_table(columns, in_order.schema)
            in_order.add(chunk, table)
            computed += table.num_rows
            progress.update(table.num_rows)
    except ChunksLost as exc:
        raise SweepIncomplete(f"{exc}; {kept(in_order.checkpoints, plan, True)}") from None
    return computed
