"""Worker processes: the same file for any number of them, forked safely, memory bounded."""

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd

from spinup_cli.config.load import load_config
from spinup_cli.execution import local
from spinup_cli.execution.local import LocalProcesses
from spinup_cli.orchestration import sweep, sweep_to_file
from sweep_configs import RESUMABLE, SMALL, stopped_within

from processes import children, cmdline, invoke, spinup, wait_for_chunks


def test_workers_give_identical_files(write_config, tmp_path):
    config = write_config(SMALL)
    cli = tmp_path / "cli.parquet"
    assert invoke("sweep", config, "--output", cli, "--quiet").exit_code == 0
    loaded = load_config(config)
    for workers in (1, 2, 3):
        # in_process_points=0: worker processes even for this small grid;
        # spawned (the test process runs threads; the CLI's forks are below).
        out = tmp_path / f"w{workers}.parquet"
        backend = LocalProcesses(workers, in_process_points=0, start_method="spawn")
        sweep_to_file(loaded, out, backend=backend)
        assert out.read_bytes() == cli.read_bytes()
    pd.testing.assert_frame_equal(
        pd.read_parquet(cli),
        sweep(loaded, backend=LocalProcesses(2, in_process_points=0)),
    )


def test_the_command_forks_its_workers_and_writes_the_same_file(write_config, tmp_path):
    config = write_config("[solver]\nmax_step = 2e-4\n" + RESUMABLE)
    forked = tmp_path / "forked.parquet"
    proc = spinup("sweep", config, "--output", forked, "--workers", 3, "--quiet")
    wait_for_chunks(tmp_path / "forked.parquet.partial", 1, proc)
    # A forked worker runs the parent's command line; a spawned one, spawn_main.
    parent = cmdline(proc.pid)
    lines = [cmdline(p) for p in children(proc.pid)]
    assert proc.wait(timeout=300) == 0
    assert parent and lines.count(parent) == 2, (parent, lines)
    alone = tmp_path / "alone.parquet"
    assert invoke("sweep", config, "--output", alone, "--workers", 1, "--quiet").exit_code == 0
    assert forked.read_bytes() == alone.read_bytes()


def test_workers_are_forked_only_from_a_single_thread():
    code = (
        "import threading\nfrom spinup_cli.execution.local import start_method\n"
        "print(start_method())\nthreading.Thread(target=threading.Event().wait).start()\n"
        "print(start_method())\nimport os\nos._exit(0)\n"
    )
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    result = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True
    )
    assert result.stdout.split() == ["fork", "spawn"], result.stderr


def test_small_grids_start_no_worker_processes(write_config, tmp_path, monkeypatch):
    def no_pool(*args, **kwargs):
        raise AssertionError("a worker pool was started for a small grid")

    monkeypatch.setattr(local, "ProcessPoolExecutor", no_pool)
    out = tmp_path / "s.parquet"
    result = invoke("sweep", write_config(SMALL), "--output", out, "--workers", 2)
    assert result.exit_code == 0, result.output
    assert "on 1 local worker process" in result.output  # says where it ran
    assert len(pd.read_parquet(out)) == 45


def test_memory_does_not_grow_with_the_grid(write_config, tmp_path):
    """10^18 points: the parent's memory before and while chunks run is that of a small grid."""
    config = write_config(
        "[sweep]\nslip_ratio = { start = 0.0, stop = 1.0, num = 1000000 }\n"
        "touchdown_speed = { start = 50.0, stop = 100.0, num = 1000000 }\n"
        "sink_rate = { start = 0.0, stop = 3.0, num = 1000000 }\n"
    )
    proc = spinup("sweep", config, "--output", tmp_path / "huge.parquet", stderr=subprocess.PIPE)

    def peak():
        status = Path(f"/proc/{proc.pid}/status").read_text()
        return int(re.search(r"VmHWM:\s+(\d+) kB", status)[1])  # kB

    time.sleep(3)
    early = peak()
    time.sleep(3)
    late = peak()
    took, _ = stopped_within(proc, signal.SIGINT, settle=0)
    assert proc.returncode == 130 and took < 1.5, took
    assert late < 600_000 and late - early < 50_000, (early, late)  # it grew by 250 MB/s
