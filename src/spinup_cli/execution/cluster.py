"""A Dask distributed cluster as a sweep backend.

The same chunks as a local sweep (:class:`~spinup_cli.execution.chunks.ChunkPlan`), one
Dask task each, so a chunk costs seconds against Dask's millisecond per-task
overhead and the file is bit-identical to a local run: every point is solved
by the same compiled kernel, whichever machine runs it. Results stream back
in completion order and :mod:`.orchestration` checkpoints them as they arrive, so
``--resume``, progress and failures behave as locally.

Dask is optional (``pip install 'spinup-cli[dask]'``): this module imports
``distributed`` only when a cluster is opened, and its tasks import no more of
spinup_cli on a worker than a local worker process does.
"""

import itertools
import logging
import platform
import uuid
from concurrent.futures import CancelledError
from importlib.metadata import version
from typing import Any

from .. import __version__
from ..errors import Incomplete
from .chunks import BackendUnavailable, ChunksLost, solve_chunk

INSTALL_HINT = "pip install 'spinup-cli[dask]'"
WORKER_WAIT = 60.0  # s a sweep waits for a first worker to join the scheduler
IN_FLIGHT = 1024  # chunks submitted ahead: more than any cluster's workers take at once
# The client's parts log tracebacks of their own when the scheduler goes away;
# the sweep says what happened and what to do in one line instead (exit 3).
# distributed gives several of its loggers levels of their own, so each is set.
_QUIETED = "distributed"


class WorkerMismatch(Incomplete):
    """A worker whose installation differs from the client's."""


def build_identity():
    """What must match between the client and every worker for identical files."""
    from ..core.sources import kernel_sources_hash

    return {
        "spinup_cli": __version__,
        "kernel sources": kernel_sources_hash(),
        "numba": version("numba"),
        "numpy": version("numpy"),
        "python": platform.python_version(),
    }


def _solve_chunk_task(identity, payload, chunk):
    # A worker that joins after the up-front check is held to it here.
    mine = build_identity()
    if mine != identity:
        raise WorkerMismatch(f"a worker's installation differs: {_differences(identity, mine)}")
    problem, grid, plan = payload
    return chunk, solve_chunk(problem, grid, plan, chunk)


def _differences(expected, found):
    return ", ".join(
        f"{key} {found.get(key)} (client: {value})"
        for key, value in expected.items()
        if found.get(key) != value
    )


class DaskCluster:
    """Chunks solved as tasks on an existing Dask distributed scheduler.

    address: the scheduler, e.g. ``tcp://10.0.0.5:8786``; or scheduler_file:
    the JSON file ``dask scheduler --scheduler-file`` writes. One of the two.
    """

    def __init__(self, address=None, scheduler_file=None, worker_wait=WORKER_WAIT):
        if (address is None) == (scheduler_file is None):
            raise ValueError("give either a scheduler address or a scheduler file")
        self.address = address
        self.scheduler_file = scheduler_file
        self.worker_wait = worker_wait
        self.client: Any = None  # a distributed.Client while open
        self.identity = None

    def __str__(self):
        where = self.address or f"the scheduler in {self.scheduler_file}"
        if self.client is None:
            return f"Dask scheduler {where}"
        info = self.client.scheduler_info()
        workers = info.get("workers", {})
        threads = sum(w.get("nthreads", 1) for w in workers.values())
        address = info.get("address", where)
        return f"Dask scheduler {address}: {len(workers)} workers, {threads} threads"

    def open(self):
        """Connect, wait for a worker, check every worker's installation."""
        try:
            import distributed
        except ImportError:
            raise BackendUnavailable(
                f"--scheduler needs Dask's distributed package, which is not installed: "
                f"{INSTALL_HINT}"
            ) from None
        where = self.address or f"the scheduler named in {self.scheduler_file}"
        names = [_QUIETED] + [
            n for n in logging.root.manager.loggerDict if n.startswith(_QUIETED + ".")
        ]
        self._log_levels = {n: logging.getLogger(n).level for n in names}
        for name in names:
            logging.getLogger(name).setLevel(logging.CRITICAL)
        try:
            self.client = distributed.Client(
                address=self.address,
                scheduler_file=self.scheduler_file and str(self.scheduler_file),
                set_as_default=False,
            )
        except (OSError, TimeoutError, ValueError) as exc:
            self.close()
            raise BackendUnavailable(
                f"cannot reach the Dask scheduler at {where} ({exc}); check the address "
                "and that `dask scheduler` is running"
            ) from None
        try:
            self._check_workers(where)
        except BaseException:
            self.close()
            raise
        return self

    def _check_workers(self, where):
        try:
            self.client.wait_for_workers(1, timeout=self.worker_wait)
        except TimeoutError:
            raise BackendUnavailable(
                f"no Dask worker joined {where} within {self.worker_wait:.0f} s; "
                f"start one with `dask worker {self.address or '--scheduler-file ...'}`"
            ) from None
        self.identity = build_identity()
        try:
            found = self.client.run(build_identity)
        except Exception as exc:  # noqa: BLE001 - a worker that cannot even import us
            raise BackendUnavailable(
                f"the Dask workers cannot run spinup_cli ({type(exc).__name__}: {exc}); "
                "install the same spinup-cli on every worker"
            ) from None
        wrong = {
            addr: _differences(self.identity, theirs)
            for addr, theirs in found.items()
            if theirs != self.identity
        }
        if wrong:
            lines = "; ".join(f"{addr}: {diff}" for addr, diff in sorted(wrong.items()))
            raise BackendUnavailable(
                f"{len(wrong)} of {len(found)} Dask workers run a different installation "
                f"({lines}); install the client's versions on every worker"
            )

    def close(self):
        if self.client is not None:
            try:
                self.client.close(timeout=5)
            except Exception:  # noqa: BLE001, S110 - a scheduler already gone
                pass
            self.client = None
        for name, level in getattr(self, "_log_levels", {}).items():
            logging.getLogger(name).setLevel(level)
        self._log_levels = {}

    def needs_compile(self, problem):
        return False  # the workers compile, each into its own cache

    def prepare(self, problem, grid):
        pass

    def solve(self, problem, grid, plan, chunks):
        """Yield ``(chunk, columns)`` as the cluster finishes them."""
        from distributed import KilledWorker, as_completed
        from distributed.comm import CommClosedError

        if not len(chunks):
            return
        client = self.client
        tag = uuid.uuid4().hex[:8]
        futures = set()
        queue = iter(chunks)

        def submit(chunk):
            future = client.submit(
                _solve_chunk_task, self.identity, payload, chunk, key=f"spinup-chunk-{chunk}-{tag}"
            )
            futures.add(future)
            return future

        try:
            [payload] = client.scatter([(problem, grid, plan)], broadcast=True, hash=False)
            # A window of chunks in flight, refilled as they finish: the
            # scheduler balances them over however many workers there are and
            # reschedules those of a worker that is lost, and a grid of any
            # size costs the client the same memory.
            window = [submit(c) for c in itertools.islice(queue, IN_FLIGHT)]
            finished = as_completed(window, loop=client.loop)
            for future in finished:
                yield future.result()
                futures.discard(future)
                future.release()
                following = next(queue, None)
                if following is not None:
                    finished.add(submit(following))
        except (CancelledError, CommClosedError, OSError, TimeoutError) as exc:
            raise ChunksLost(f"the Dask scheduler went away ({type(exc).__name__})") from None
        except KilledWorker as exc:
            raise ChunksLost(f"Dask gave up on a chunk that killed its workers: {exc}") from None
        except WorkerMismatch as exc:
            raise ChunksLost(f"{exc}; install the client's versions on every worker") from None
        finally:
            if futures and self.client is not None:
                try:
                    client.cancel(list(futures))
                except Exception:  # noqa: BLE001, S110 - a scheduler already gone
                    pass
