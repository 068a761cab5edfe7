"""Stopping compiled work from Python: Ctrl-C and SIGTERM within a fraction of a second.

A signal handler runs only in the main thread, and only between bytecodes: a
landing integrated in compiled code on the main thread would hold it off for
as long as the landing takes (minutes, for a long one). So the kernels take
an abort flag, a one-element array they read at every step, and
:func:`call_interruptibly` runs them in a thread while the main thread waits
where signals reach it; on an interrupt it sets the flag, and the kernel
returns at its next step.
"""

import queue
import signal
import threading
from contextlib import contextmanager

import numpy as np

STOP_WAIT = 1.0  # s an interrupted call is given to return before it is left behind
POLL = 0.05  # s between the waiting main thread's looks


class Interrupted(KeyboardInterrupt):
    """A computation stopped by its abort flag: its results are incomplete."""


class AbortFlag:
    """The flag the kernels read: ``array`` is what they are passed."""

    def __init__(self):
        self.array = np.zeros(1, dtype=np.int64)

    def set(self):
        self.array[0] = 1

    def is_set(self):
        return bool(self.array[0])

    def raise_if_set(self):
        if self.is_set():
            raise Interrupted


def call_interruptibly(function, abort, *args):
    """``function(*args)``, with Ctrl-C and SIGTERM handled meanwhile.

    From the main thread, the call runs in a daemon thread; an exception in
    the main thread while it waits (KeyboardInterrupt) sets ``abort``, gives
    the call ``STOP_WAIT`` seconds to return, and is raised. From any other
    thread, where no signal is delivered, it is a plain call.
    """
    if threading.current_thread() is not threading.main_thread():
        return function(*args)
    outcome = {}

    def target():
        try:
            outcome["value"] = function(*args)
        except BaseException as exc:  # noqa: BLE001 - handed to the waiting thread
            outcome["error"] = exc

    # A daemon: a call that does not return in time must not hold the exit.
    thread = threading.Thread(target=target, name="spinup-kernel", daemon=True)
    thread.start()
    try:
        while thread.is_alive():
            thread.join(POLL)
    except BaseException:
        abort.set()
        thread.join(STOP_WAIT)
        raise
    if "error" in outcome:
        raise outcome["error"]
    return outcome["value"]


def iterate_interruptibly(items, abort, ahead=2):
    """Yield the items of iterable ``items``, computed in one daemon thread.

    The thread runs up to ``ahead`` items ahead of the consumer (which writes
    one while the next computes); Ctrl-C and SIGTERM reach the main thread
    meanwhile, as in :func:`call_interruptibly`. One thread for all the
    items: a thread started for each would land on an idle core each time
    and slow the kernel it drives.
    From a thread other than the main one, a plain loop.
    """
    if threading.current_thread() is not threading.main_thread():
        yield from items
        return
    handed: queue.Queue = queue.Queue(maxsize=ahead)

    def hand(kind, value):
        while not abort.is_set():
            try:
                handed.put((kind, value), timeout=POLL)
                return True
            except queue.Full:
                continue
        return False

    def produce():
        try:
            for item in items:
                if not hand("item", item):
                    return
            hand("done", None)
        except BaseException as exc:  # noqa: BLE001 - handed to the consumer
            hand("error", exc)

    thread = threading.Thread(target=produce, name="spinup-kernel", daemon=True)
    thread.start()
    finished = False
    try:
        while True:
            try:
                kind, value = handed.get(timeout=POLL)
            except queue.Empty:
                if not thread.is_alive() and handed.empty():
                    # It stopped without a word: the flag was set from elsewhere.
                    raise Interrupted from None
                continue
            if kind == "done":
                finished = True
                return
            if kind == "error":
                raise value
            yield value
    finally:
        if not finished:
            abort.set()  # an early exit (an interrupt, the consumer gone) stops the producer
        thread.join(STOP_WAIT)


@contextmanager
def deferred_signals(signums=(signal.SIGINT, signal.SIGTERM)):
    """Hold the Python handlers of these signals to the points the caller picks.

    Yields ``deliver``: a call that runs the held handler (which raises
    KeyboardInterrupt, typically) if one of the signals came meanwhile. A
    handler runs between any two bytecodes of the main thread, also inside
    ``concurrent.futures.wait`` while it takes its futures' locks one by one:
    raised there, it leaves a lock taken that the thread finishing that future
    then waits on forever, and the pool's shutdown on that thread (a sweep that
    hangs on Ctrl-C instead of stopping). Only signals with a Python handler
    are held; a signal caught and not yet delivered is delivered on leaving,
    unless an exception is leaving already. Outside the main thread, where no
    handler runs, nothing is held.
    """
    caught = []
    previous = {}
    if threading.current_thread() is threading.main_thread():
        for signum in signums:
            handler = signal.getsignal(signum)
            if callable(handler):
                previous[signum] = handler
                signal.signal(signum, lambda number, frame: caught.append(number))

    def deliver():
        if caught:
            number = caught[0]
            caught.clear()
            previous[number](number, None)

    try:
        yield deliver
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)
    deliver()
