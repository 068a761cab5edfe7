"""Ctrl-C and SIGTERM before a command's work begins: one line, exit 130, also
for a background job of a non-interactive shell, which starts with SIGINT ignored."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest


def as_a_background_job():
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # what sh does for `spinup sweep ... &`


def wait_until_blocked_on(proc, timeout=20.0):
    """Return once ``proc`` waits for a writer of a FIFO (Linux's wchan), or after ``timeout``."""
    wchan = Path(f"/proc/{proc.pid}/wchan")
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        assert proc.poll() is None, proc.communicate()
        try:
            if "partner" in wchan.read_text() or "fifo" in wchan.read_text():
                return
        except OSError:
            pass
        time.sleep(0.05)


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_a_sweep_stopped_while_it_reads_its_config_exits_130(tmp_path, signum):
    # The config is a FIFO nobody writes: the sweep waits in its first read,
    # before any handler of its own, until the signal ends it.
    config = tmp_path / "config.toml"
    os.mkfifo(config)
    proc = subprocess.Popen(
        [sys.executable, "-m", "spinup_cli", "sweep", config, "--output", tmp_path / "x.parquet"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=as_a_background_job,
    )
    try:
        wait_until_blocked_on(proc)
        proc.send_signal(signum)
        out, err = proc.communicate(timeout=10)
    finally:
        proc.kill()
    assert (proc.returncode, out, err) == (130, "", "spinup: interrupted\n")
    assert list(tmp_path.iterdir()) == [config]
