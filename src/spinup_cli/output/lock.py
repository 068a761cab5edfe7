"""The lock that keeps an output one sweep's: ``<name>.lock``, a kernel record lock.

Held for the whole sweep: a second sweep on the same output is refused, and
a killed one leaves no stale lock (the kernel drops it).
"""

import errno
import fcntl
import json
import os
import sys
import threading
import time
from pathlib import Path

from .files import OutputInUse

_HELD: set[str] = set()  # the lock files this process holds


_HELD_GUARD = threading.Lock()


class SweepLock:
    """``<output>.lock``, held with a POSIX record lock by one sweep at a time.

    A record lock (``lockf``), not ``flock``: it belongs to this process
    alone, so a forked worker does not inherit it and hold it past a kill -9
    of this process, and the kernel drops it when this process dies.

    The file holds who holds it (process id, command, start), for the
    message another sweep gets. It is removed on release; a sweep that
    opened the old file meanwhile finds it is no longer the one at that
    name, and opens it again.
    """

    def __init__(self, output):
        self.path = Path(output).with_name(Path(output).name + ".lock")
        self.fd = None

    def acquire(self):
        """Take the lock or raise :class:`OutputInUse`; OSError where it cannot be made."""
        key = os.path.realpath(self.path)
        with _HELD_GUARD:
            # A record lock does not exclude its own process, and closing any
            # descriptor of the file would drop it: sweeps of this process are
            # kept apart here, and never open a held lock's file again.
            if key in _HELD:
                raise OutputInUse("another sweep of this process")
            self._lock_file()
            _HELD.add(key)
            self.key = key
        return self

    def _lock_file(self):
        while True:
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
            try:
                fcntl.lockf(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError as exc:
                if exc.errno not in (errno.EACCES, errno.EAGAIN):
                    os.close(fd)
                    raise
                holder = self._holder(fd)
                os.close(fd)
                raise OutputInUse(holder) from None
            try:
                same = os.stat(self.path).st_ino == os.fstat(fd).st_ino
            except FileNotFoundError:
                same = False
            if same:
                break
            os.close(fd)  # released and removed while this waited: open the new one
        os.ftruncate(fd, 0)
        command = " ".join(Path(sys.argv[0]).name if i == 0 else a for i, a in enumerate(sys.argv))
        started = time.strftime("%Y-%m-%d %H:%M:%S")
        holder = {"pid": os.getpid(), "command": command, "started": started}
        os.write(fd, json.dumps(holder).encode())
        self.fd = fd

    @staticmethod
    def _holder(fd):
        try:
            held = json.loads(os.pread(fd, 4096, 0) or b"{}")
        except (OSError, ValueError):
            held = {}
        if not held:
            return "another sweep"
        return (
            f"the sweep of process {held.get('pid', '?')} ({held.get('command') or 'spinup'}), "
            f"started {held.get('started', '?')}"
        )

    def release(self):
        if self.fd is None:
            return
        with _HELD_GUARD:
            self.path.unlink(missing_ok=True)
            os.close(self.fd)
            self.fd = None
            _HELD.discard(self.key)

    def __enter__(self):
        return self.acquire()

    def __exit__(self, *exc):
        self.release()
