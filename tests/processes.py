"""Helpers for tests that run `spinup`'s commands: in this process (click's
CliRunner), or as processes they start, watch and kill."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from click.testing import CliRunner

from spinup_cli.cli import main


def invoke(*args, env=None):
    """``spinup ARGS`` in this process; exceptions other than click's propagate."""
    return CliRunner().invoke(main, [str(a) for a in args], env=env, catch_exceptions=False)


def spinup(*args, **kwargs):
    # Python's fault handler in the child: SIGABRT then prints every thread's
    # stack before the process dies (stacks_of), for a test that finds it hung.
    env = {**(kwargs.pop("env", None) or os.environ), "PYTHONFAULTHANDLER": "1"}
    return subprocess.Popen(
        [sys.executable, "-m", "spinup_cli", *map(str, args)], env=env, **kwargs
    )


def stacks_of(proc):
    """Abort ``proc`` (started by :func:`spinup`) and its child processes, and
    return what they printed: each thread's stack, where its stderr is a pipe."""
    for pid in [*children(proc.pid), proc.pid]:
        try:
            os.kill(pid, signal.SIGABRT)
        except ProcessLookupError:
            pass
    _, err = proc.communicate(timeout=30)
    return err.decode(errors="replace") if isinstance(err, bytes) else (err or "")


def wait_for_chunks(folder, count, proc, timeout=120):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if folder.exists() and len(list(folder.glob("chunk-*.parquet"))) >= count:
            return
        assert proc.poll() is None, "the sweep ended before it could be interrupted"
        time.sleep(0.05)
    raise AssertionError("no checkpoints appeared")


def kill_after_chunks(partial, count, *args):
    """Start ``spinup ARGS`` and kill it (SIGKILL: no clean-up of its own) once
    ``count`` checkpoints are in its ``partial`` folder."""
    proc = spinup(*args)
    wait_for_chunks(partial, count, proc)
    proc.send_signal(signal.SIGKILL)
    proc.wait()


def children(pid):
    """Process ids whose parent is ``pid`` (Linux /proc)."""
    found = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            found.append(int(stat.parent.name))
    return found


def alive(pid):
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def cmdline(pid):
    """A process's command line as one string ("" once it is gone)."""
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode()
    except OSError:
        return ""
