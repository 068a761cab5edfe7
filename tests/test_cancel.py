"""The abort flag and the kernel thread (cancel.py)."""

import os
import signal
import threading

import pytest

from spinup_cli.cancel import (
    AbortFlag,
    Interrupted,
    call_interruptibly,
    deferred_signals,
    iterate_interruptibly,
)


def test_items_come_in_order_and_errors_reach_the_consumer():
    flag = AbortFlag()
    assert list(iterate_interruptibly((i * i for i in range(10)), flag)) == [
        i * i for i in range(10)
    ]
    assert not flag.is_set()  # a finished loop leaves the flag alone

    def failing():
        yield 1
        raise ValueError("from the thread")

    with pytest.raises(ValueError, match="from the thread"):
        list(iterate_interruptibly(failing(), AbortFlag()))


def test_a_flag_set_elsewhere_ends_the_loop_instead_of_hanging():
    flag = AbortFlag()

    def stopped_by_someone_else():
        yield 1
        flag.set()  # a timer, another thread: the producer can hand nothing more
        yield 2

    got = []
    done = threading.Event()

    def consume():
        try:
            for item in iterate_interruptibly(stopped_by_someone_else(), flag, ahead=1):
                got.append(item)
        except Interrupted:
            got.append("interrupted")
        done.set()

    threading.Thread(target=consume, daemon=True).start()  # not the main thread: a plain loop
    assert done.wait(5)
    got.clear()
    done.clear()
    # From the main thread, where the kernel thread is used:
    try:
        for item in iterate_interruptibly(stopped_by_someone_else(), flag, ahead=1):
            got.append(item)
    except Interrupted:
        got.append("interrupted")
    assert got[-1] == "interrupted"


def test_a_call_returns_its_value_and_raises_its_error():
    assert call_interruptibly(divmod, AbortFlag(), 7, 2) == (3, 1)
    with pytest.raises(ZeroDivisionError):
        call_interruptibly(divmod, AbortFlag(), 7, 0)


def test_deferred_signals_reach_their_handler_only_where_delivered():
    def interrupt(signum, frame):
        raise KeyboardInterrupt(signum)

    previous = signal.signal(signal.SIGTERM, interrupt)
    try:
        with deferred_signals() as deliver:
            deliver()  # nothing came: nothing happens
            os.kill(os.getpid(), signal.SIGTERM)  # unheld, its handler runs in here
            with pytest.raises(KeyboardInterrupt):
                deliver()
            deliver()  # delivered once
        assert signal.getsignal(signal.SIGTERM) is interrupt
        # Caught and not delivered inside: delivered on leaving.
        with pytest.raises(KeyboardInterrupt):
            with deferred_signals():
                os.kill(os.getpid(), signal.SIGTERM)
        assert signal.getsignal(signal.SIGTERM) is interrupt
        # Leaving on an exception of its own: that one, not the signal's.
        with pytest.raises(ValueError):
            with deferred_signals():
                os.kill(os.getpid(), signal.SIGTERM)
                raise ValueError
    finally:
        signal.signal(signal.SIGTERM, previous)
