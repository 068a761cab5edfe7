"""Configs and helpers the sweep tests share: a small grid, a resumable one, a refused rename."""

import errno
import os
import resource
import signal
import subprocess
import time

from processes import invoke, stacks_of

SMALL = """
[solver]
max_step = 2e-3
[sweep]
slip_ratio = { start = 0.0, stop = 1.0, num = 5 }
touchdown_speed = [70.0, 80.0, 90.0]
sink_rate = [1.5, 2.5, 3.0]
"""


RESUMABLE = """
[sweep]
slip_ratio = { start = 0.0, stop = 1.0, num = 72 }
touchdown_speed = { start = 70.0, stop = 90.0, num = 72 }
"""  # 5184 points in 81 chunks of 64: enough that worker processes start


LONGER = "[solver]\nmax_step = 2e-4\n" + RESUMABLE  # a few seconds on two workers


def clean_bytes(config, tmp_path):
    clean = tmp_path / "clean.parquet"
    result = invoke("sweep", config, "--output", clean, "--workers", 1, "--quiet", "--force")
    assert result.exit_code == 0, result.output
    return clean.read_bytes()


def damage(path, how):
    data = path.read_bytes()
    if how == "overwritten":  # in place, the length kept: a torn or corrupted write
        middle = len(data) // 2
        path.write_bytes(data[:middle] + bytes(64) + data[middle + 64 :])
    elif how == "truncated":
        path.write_bytes(data[: len(data) // 3])
    else:
        path.write_bytes(b"")


def limit_file_size():
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # a write past the limit fails with EFBIG
    resource.setrlimit(resource.RLIMIT_FSIZE, (300_000, 300_000))


LONG_LANDING = "[solver]\nduration = 50000.0\nmax_steps = 100000000\n"  # 5e7 steps: a minute


def stopped_within(proc, signum, settle=3.0):
    """Send ``signum`` once ``proc`` has run ``settle`` s; return (seconds to exit, stderr)."""
    time.sleep(settle)
    assert proc.poll() is None, "it ended before it could be interrupted"
    sent = time.monotonic()
    proc.send_signal(signum)
    try:
        _, err = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        stacks = stacks_of(proc)
        raise AssertionError(f"still running 60 s after signal {signum}:\n{stacks}") from None
    return time.monotonic() - sent, err


class RenameRefused:
    """os for the orchestration alone: its rename of the finished file is
    refused, the checkpoints are still written, and the sweep stops after its
    last one, every chunk kept."""

    def __getattr__(self, name):
        return getattr(os, name)

    @staticmethod
    def replace(source, target):
        raise OSError(errno.EACCES, os.strerror(errno.EACCES), str(target))


# 192 points: three chunks of 64 (the kernels' lanes), in one process.
THREE_CHUNKS = {
    "sweep": SMALL.replace("num = 5", "num = 4")
    .replace("touchdown_speed = [70.0, 80.0, 90.0]", "touchdown_speed = [70.0, 75.0, 80.0, 85.0]")
    .replace("sink_rate = [1.5, 2.5, 3.0]", "sink_rate = { start = 0.5, stop = 3.0, num = 12 }"),
    "campaign": (
        "[solver]\nmax_step = 2e-3\n[campaign]\nlandings = 64\n[campaign.inputs]\n"
        'touchdown_speed = { distribution = "uniform", min = 70.0, max = 90.0 }\n'
        "[campaign.compare]\nslip_ratio = [1.0, 0.5, 0.0]\n"
    ),
    "sensitivity": (
        "[solver]\nmax_step = 2e-3\n[sensitivity]\nsamples = 64\nseed = 1\n[sensitivity.inputs]\n"
        "touchdown_speed = { min = 70.0, max = 90.0 }\n"
    ),
}
