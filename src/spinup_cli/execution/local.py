"""The local backend: chunks solved over worker processes on this machine
(this process among them, in a thread).

:class:`LocalProcesses` and :class:`~spinup_cli.execution.cluster.DaskCluster`
share one interface (:class:`~spinup_cli.execution.interface.Backend`) and the
same chunks (:mod:`.chunks`).
"""

import functools
import gc
import multiprocessing
import os
import signal
import sys
import threading
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, ThreadPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool

from ..cancel import POLL, AbortFlag, deferred_signals, iterate_interruptibly
from ..solve.kernels import missing, needed
from .chunks import ChunksLost, load_kernels, solve_chunk

PARENT_POLL = 0.5  # s between a worker's checks that its parent is alive
# Fewer points than this are solved in this process whatever --workers says:
# starting worker processes (a spawned one imports the package and loads the
# kernels first) would cost more than sharing a fraction of a second of work
# saves.
IN_PROCESS_POINTS = 5000


# Worker side: the problem is sent once per process, then only chunk indices.
_WORKER: dict[str, object] = {}


def _exit_with_parent(parent):
    # A parent killed with SIGKILL cannot tell its workers; they would block
    # on their task queue forever, holding memory and the parent's stdout.
    while os.getppid() == parent:
        threading.Event().wait(PARENT_POLL)
    os._exit(1)


def start_method():
    """How worker processes start here: "fork" if this process runs one thread.

    A forked worker has this process's kernels loaded and shares their memory:
    no imports, nothing to load, where a spawned worker imports the package
    and loads its kernels first.
    Forking is safe only without other threads, which would leave any lock
    they hold locked in the child forever, so it is chosen only on Linux and
    only while this process runs no other thread, of Python or of a library
    (``/proc/self/task``). Otherwise "spawn": fresh interpreters.
    """
    try:
        alone = sys.platform.startswith("linux") and len(os.listdir("/proc/self/task")) == 1
    except OSError:
        alone = False
    return "fork" if alone else "spawn"


def _init_worker(problem, grid, plan, parent):
    # The parent decides when to stop (a forked worker would otherwise have
    # its handlers, which turn SIGTERM into KeyboardInterrupt).
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    threading.Thread(target=_exit_with_parent, args=(parent,), daemon=True).start()
    _WORKER.update(problem=problem, grid=grid, plan=plan)
    load_kernels(problem)
    # What loading made lives as long as the process: keep the garbage
    # collector off it, here and in the interpreter's last collection at exit,
    # which would otherwise walk all of it while the parent waits.
    gc.freeze()


def _solve_chunk_in_worker(chunk):
    return _solve_indexed(chunk, **_WORKER)


def _solve_indexed(chunk, problem, grid, plan, abort=None):
    return chunk, solve_chunk(problem, grid, plan, chunk, abort)


class LocalProcesses:
    """Chunks solved on this machine: in this process, or in a thread of it
    beside ``workers - 1`` worker processes.

    A :class:`~.interface.Backend`, as :class:`~.cluster.DaskCluster` is;
    ``prepare`` loads the kernels here.
    """

    def __init__(self, workers=2, in_process_points=IN_PROCESS_POINTS, start_method=None):
        self.workers = workers
        self.in_process_points = in_process_points
        self.start_method = start_method  # "fork" or "spawn"; None: :func:`start_method`
        self.in_process = workers == 1  # after solve(): whether it started no workers

    def __str__(self):
        if self.in_process:
            return "1 local worker process"
        return f"{self.workers} local worker processes"

    def open(self):
        return self

    def close(self):
        pass

    def needs_compile(self, problem):
        """Whether :meth:`prepare` will compile the kernels (a cold cache)."""
        return bool(missing(needed(problem), problem.model))

    def prepare(self, problem, grid):
        load_kernels(problem)

    def solve(self, problem, grid, plan, chunks):
        if not len(chunks):
            return
        self.in_process = (
            self.workers == 1 or len(chunks) == 1 or chunks.points < self.in_process_points
        )
        abort = AbortFlag()
        if self.in_process:
            # In a thread, so that Ctrl-C is handled while a chunk computes.
            solved = (_solve_indexed(chunk, problem, grid, plan, abort) for chunk in chunks)
            yield from iterate_interruptibly(solved, abort)
            return
        try:
            yield from self._fan_out(problem, grid, plan, chunks, abort)
        except BrokenProcessPool:
            raise ChunksLost("a worker process died") from None

    def _fan_out(self, problem, grid, plan, chunks, abort):
        # This process is one of the workers: a thread of its own solves chunks
        # (the kernels release the GIL) beside workers - 1 processes.
        method = self.start_method or start_method()
        context = multiprocessing.get_context(method)
        # Loaded before the fork, so that forked workers have them too (the
        # processes are forked before this process starts its thread), and so
        # that spawned ones find them cached.
        load_kernels(problem)
        here = ThreadPoolExecutor(max_workers=1)
        there = ProcessPoolExecutor(
            max_workers=self.workers - 1,
            mp_context=context,
            initializer=_init_worker,
            initargs=(problem, grid, plan, os.getpid()),
        )
        # Two chunks in hand per worker, so that none waits for this process
        # between chunks. Executors start at their first submit: forks first.
        solve_here = functools.partial(
            _solve_indexed, problem=problem, grid=grid, plan=plan, abort=abort
        )
        lanes = {here: (solve_here, 2), there: (_solve_chunk_in_worker, 2 * (self.workers - 1))}
        starts = [there, here] if method == "fork" else [here, there]
        queue = iter(chunks)
        pending: dict = {}  # future -> its executor

        def refill(executor):
            solve, depth = lanes[executor]
            held = sum(1 for owner in pending.values() if owner is executor)
            for _ in range(depth - held):
                chunk = next(queue, None)
                if chunk is None:
                    return
                pending[executor.submit(solve, chunk)] = executor

        finished = False
        # Ctrl-C and SIGTERM take effect only where deliver() is called: raised
        # inside the executors' code they could leave one of its locks taken
        # and the shutdown below waiting forever (cancel.deferred_signals).
        with deferred_signals() as deliver:
            try:
                for executor in starts:
                    refill(executor)
                while pending:
                    done, _ = wait(pending, timeout=POLL, return_when=FIRST_COMPLETED)
                    deliver()
                    for future in done:
                        refill(pending.pop(future))
                        yield future.result()
                finished = True
            finally:
                # After the last chunk the processes exit in their own time while
                # the caller finishes its file. Otherwise (an interrupt, a lost
                # worker, the caller gone) nothing they compute is wanted: this
                # process's thread stops at its next step, the processes are killed.
                if not finished:
                    abort.set()
                    _kill_workers(there)
                for executor in lanes:
                    executor.shutdown(wait=not finished, cancel_futures=True)


def _kill_workers(executor):
    # ProcessPoolExecutor waits for running tasks however long they take;
    # its processes are reachable only through this attribute.
    for process in list((getattr(executor, "_processes", None) or {}).values()):
        try:
            process.kill()
        except (OSError, ValueError, AttributeError):
            pass
