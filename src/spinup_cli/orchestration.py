"""Sweep orchestration: chunks solved by :mod:`.chunks`, checkpointed, assembled.

Workers only compute; this parent process checkpoints each finished chunk and
appends it to the output in grid order as soon as the chunks before it are
in, so data flows one way: grid -> chunks -> checkpoints -> Parquet, and the
file is complete moments after the last chunk. Resuming verifies the
checkpoints, recomputes any that is damaged and skips the rest. One sweep
writes an output at a time (:class:`~.output.lock.SweepLock`).
"""

from __future__ import annotations

import json
import math
import os
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import pyarrow.parquet as pq

from . import __version__
from .columns import COLUMN_UNITS, column_unit, output_columns
from .config.load import as_config
from .design import design_of
from .execution.chunks import (
    BackendUnavailable,
    ChunkPlan,
    ChunksLost,
    LocalProcesses,
    PendingChunks,
)
from .execution.progress import Silent
from .output.checkpoints import Checkpoints, add_metadata, check_complete
from .output.files import (
    OutputInUse,
    is_disk_full,
    make_folders,
    output_problem,
    remove_folders,
    write_error,
)
from .output.lock import SweepLock
from .output.reader import read_metadata
from .output.schema import (
    META_PREFIX,
    count_bottomed,
    count_failures,
    counted,
    schema,
    to_table,
)
from .output.writer import GridOrderWriter
from .solve.points import Problem

if TYPE_CHECKING:
    import pandas as pd

    from .config.tables import Config


class SweepError(Exception):
    """A sweep that cannot start as asked; nothing was run or written."""


class SweepIncomplete(Exception):
    """A sweep stopped part-way; its completed chunks are kept for --resume."""


class SweepInterrupted(KeyboardInterrupt):
    """Ctrl-C or SIGTERM during a sweep; ``kept`` says what is kept for --resume."""

    def __init__(self, kept):
        super().__init__(kept)
        self.kept = kept  # one sentence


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


def sweep(
    config: Config | str | os.PathLike,
    workers: int = 2,
    progress: object | None = None,
    backend: object | None = None,
) -> pd.DataFrame:
    """Run a config's points in memory: the same chunks and kernels as
    ``spinup sweep``, without a file.

    Parameters
    ----------
    config : Config or path
        A validated config, or the path of a TOML file.
    workers : int
        Processes of the default backend, this one among them.
    progress : meter, optional
        What is told of each finished chunk (:mod:`spinup_cli.execution.progress`;
        default: nothing shown).
    backend : optional
        Where the chunks run: ``LocalProcesses(workers)`` by default, or a
        :class:`spinup_cli.execution.cluster.DaskCluster`.

    Returns
    -------
    pandas.DataFrame
        One row a point, in grid order, the columns of docs/output.md.

    Raises
    ------
    BackendUnavailable
        The backend cannot start.
    ChunksLost
        It stopped part-way (:mod:`spinup_cli.execution.chunks`).
    """
    import pandas as pd

    config = as_config(config)
    progress = progress or Silent()
    grid = design_of(config)
    plan = ChunkPlan.for_grid(grid)
    problem = Problem.from_config(config)
    backend = backend or LocalProcesses(workers)
    results = {}
    backend.open()
    try:
        backend.prepare(problem, grid)
        progress.start(0)
        for chunk, columns in backend.solve(problem, grid, plan, PendingChunks(plan)):
            results[chunk] = columns
            progress.update(len(columns["status"]))
    finally:
        progress.close()
        backend.close()
    names = output_columns(config)
    frames = [pd.DataFrame({n: results[c][n] for n in names}) for c in range(plan.count)]
    return pd.concat(frames, ignore_index=True)


def _manifest(config, plan):
    manifest = {
        "config_hash": config.digest(),
        "points": plan.points,
        "chunk_points": plan.chunk_points,
        "version": __version__,
    }
    used = config.presets_used()
    if used:
        manifest["presets"] = used
    return manifest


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


def _held_manifest(checkpoints):
    """The manifest of the checkpoints there, or {} where it cannot be read."""
    try:
        return checkpoints.read_manifest()
    except (OSError, ValueError):
        return {}


def _prepare(config, output, plan, resume, force):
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
        replacing = checkpoints.exists() and _held_manifest(checkpoints) == _manifest(config, plan)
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
        manifest = _held_manifest(checkpoints)
        if manifest != _manifest(config, plan):
            changed = _changed_presets(manifest.get("presets"), config)
            if changed:
                raise SweepError(
                    f"{checkpoints.folder} holds an unfinished sweep, but {changed}; "
                    "pass --force to start over with the preset as it is now"
                )
            if manifest.get("config_hash") == digest:
                raise SweepError(
                    f"{checkpoints.folder} holds an unfinished sweep of this config, cut "
                    f"into chunks of {manifest.get('chunk_points', '?')} points by spinup "
                    f"{manifest.get('version', '?')} (spinup {__version__} cuts "
                    f"{plan.chunk_points}); pass --force to start over"
                )
            raise SweepError(
                f"{checkpoints.folder} holds an unfinished sweep of a different config "
                f"(hash {str(manifest.get('config_hash', '?'))[:12]}, this config "
                f"{digest[:12]}); resume with the config it was started with, "
                "or pass --force to start over"
            )
    if not os.access(output.parent, os.W_OK | os.X_OK):
        raise SweepError(
            f"the output folder {output.parent} is not writable; choose another --output"
        )
    return checkpoints, False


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
    progress: object | None = None,
    backend: object | None = None,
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
        extra = annotate(output) if annotate is not None else None
        if extra:
            try:
                add_metadata(output, extra)
            except OSError as exc:
                raise SweepIncomplete(
                    f"{write_error(exc)}: {output} holds every row, without what is added "
                    "to its metadata; rerun with --resume once that is fixed"
                ) from None
        return report
    except SweepError:
        refused = True
        raise
    finally:
        lock.release()
        if refused:  # nothing written: the folders made for it go too
            remove_folders(made)


def _sweep_locked(config, output, resume, force, progress, backend, log, started, quiet=False):
    grid = design_of(config)
    plan = ChunkPlan.for_grid(grid)
    checkpoints, complete = _prepare(config, output, plan, resume, force)
    if complete:
        if checkpoints.exists():
            _settle_checkpoints(checkpoints, config, output, log, quiet)
        table = pq.read_table(output, columns=["status", "tire_bottomed"])
        return SweepReport(
            grid.size,
            count_failures(table),
            time.monotonic() - started,
            0,
            output,
            bottomed=count_bottomed(table),
            already_complete=True,
        )
    backend = backend or LocalProcesses()
    try:
        backend.open()
    except BackendUnavailable as exc:
        raise SweepError(str(exc)) from None
    table_schema = schema(output_columns(config))
    digest = config.digest()
    final_schema = table_schema.with_metadata(file_metadata(config))
    resumed = checkpoints.exists() and not force
    try:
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
        checkpoints.start(_manifest(config, plan))
        problem = Problem.from_config(config)
        compiling = backend.needs_compile(problem)
        if compiling:
            log(
                "compiling the kernels for this machine, once (about a minute each); "
                "later sweeps load them in a fraction of a second, and `spinup compile` "
                "builds every kernel ahead"
            )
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
            check_complete(tmp, grid.size, plan.count, digest)
            os.replace(tmp, output)
        finally:
            tmp.unlink(missing_ok=True)
        where = str(backend)  # where the chunks ran, known now (and before a Dask close)
    except KeyboardInterrupt:
        raise SweepInterrupted(_kept(checkpoints, plan, resumed, RESUME)) from None
    except OSError as exc:
        what = write_error(exc)
        if is_disk_full(exc):
            then = "free some space, then rerun with --resume"
        else:
            then = "rerun with --resume once that is fixed"
        raise SweepIncomplete(f"{what}; {_kept(checkpoints, plan, True, then)}") from None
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


def _settle_checkpoints(checkpoints, config, output, log, quiet):
    """Checkpoints beside a complete output of the same config: an interrupted
    rerun of it, whose every row the file holds, goes; another config's is
    left for its own --resume. Either is said, unless ``quiet``."""
    held = _held_manifest(checkpoints).get("config_hash")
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


RESUME = "rerun with --resume"


def _kept(checkpoints, plan, keep_empty, then=RESUME):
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
        raise SweepIncomplete(f"{exc}; {_kept(in_order.checkpoints, plan, True)}") from None
    return computed


def file_metadata(config, config_text=None):
    """Key-value metadata of a sweep file: config, its --set overrides, resolved
    parameters, hash, version.

    config_text: the TOML it came from (default ``config.text``; empty if it
    was built in code, the resolved parameters say all).
    """
    from .solve.model import DERIVED_UNITS, derived_values

    values = {
        "config": (config.text if config_text is None else config_text) or "",
        "overrides": json.dumps(list(config.overrides)),
        "resolved": json.dumps(config.resolved(), sort_keys=True),
        "derived": json.dumps(derived_values(config), sort_keys=True),
        "derived_units": json.dumps(DERIVED_UNITS),
        "config_hash": config.digest(),
        "version": __version__,
        **({"presets": json.dumps(used)} if (used := config.presets_used()) else {}),
        # The parameter axes' units first: a sweep without any keeps its bytes.
        "units": json.dumps(
            {
                **{n: column_unit(n) for n in output_columns(config) if n not in COLUMN_UNITS},
                **COLUMN_UNITS,
            }
        ),
    }
    return {META_PREFIX + k: v for k, v in values.items()}
