"""A config's points solved in memory, into one DataFrame in grid order."""

from __future__ import annotations

import os
from typing import TYPE_CHECKING

from ..columns import output_columns
from ..config.load import as_config
from ..design import design_of
from ..execution.chunks import ChunkPlan, PendingChunks
from ..execution.interface import Backend, ProgressMeter
from ..execution.local import LocalProcesses
from ..execution.progress import Silent
from ..solve.points import Problem

if TYPE_CHECKING:
    import pandas as pd

    from ..config.tables import Config


def sweep(
    config: Config | str | os.PathLike,
    workers: int = 2,
    progress: ProgressMeter | None = None,
    backend: Backend | None = None,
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
