"""`spinup sweep`: fan-out, checkpoints, resume, failures, metadata (issue 3)."""

import json
import os
import signal
import subprocess
import sys
import time

import pandas as pd
import pyarrow.parquet as pq
import pytest
from click.testing import CliRunner

from spinup_cli import chunks
from spinup_cli.chunks import ChunkPlan, LocalProcesses
from spinup_cli.cli import main
from spinup_cli.config import load_config, parse_config
from spinup_cli.grid import Grid
from spinup_cli.landing import run_landing
from spinup_cli.orchestration import _manifest, sweep, sweep_to_file
from spinup_cli.storage import Checkpoints, read_metadata

from processes import alive, children, cmdline, spinup, wait_for_chunks

SMALL = """
[solver]
max_step = 2e-3
[sweep]
slip_ratio = { start = 0.0, stop = 1.0, num = 5 }
touchdown_speed = [70.0, 80.0, 90.0]
sink_rate = [1.5, 2.5, 3.0]
"""


def invoke(*args):
    return CliRunner().invoke(main, [str(a) for a in args], catch_exceptions=False)


def test_grid_order_and_values(write_config, tmp_path):
    out = tmp_path / "small.parquet"
    result = invoke("sweep", write_config(SMALL), "--output", out, "--workers", 1)
    assert result.exit_code == 0, result.output
    frame = pd.read_parquet(out)
    assert len(frame) == 45
    # slip_ratio slowest, sink_rate fastest.
    expected = [
        (s, v, z) for s in (0, 0.25, 0.5, 0.75, 1.0) for v in (70, 80, 90) for z in (1.5, 2.5, 3.0)
    ]
    assert (
        list(zip(frame.slip_ratio, frame.touchdown_speed, frame.sink_rate, strict=True)) == expected
    )
    # Each row is the landing `spinup run` gives for that point.
    config = parse_config(SMALL)
    for i in (0, 22, 44):
        row = frame.iloc[i]
        one = run_landing(config, row.slip_ratio, row.touchdown_speed, row.sink_rate).summary
        assert row.wear == one["wear"] and row.steps == one["steps"]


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
        "import threading\nfrom spinup_cli.chunks import start_method\n"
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

    monkeypatch.setattr(chunks, "ProcessPoolExecutor", no_pool)
    out = tmp_path / "s.parquet"
    result = invoke("sweep", write_config(SMALL), "--output", out, "--workers", 2)
    assert result.exit_code == 0, result.output
    assert "on 1 local worker process" in result.output  # says where it ran
    assert len(pd.read_parquet(out)) == 45


def test_metadata_round_trip(write_config, tmp_path):
    text = SMALL + "[model]\nwear_coefficient = 1e-4\nhardness = 3e6\n"
    config = write_config(text)
    out = tmp_path / "meta.parquet"
    assert invoke("sweep", config, "--output", out, "--quiet").exit_code == 0
    meta = read_metadata(out)
    assert meta["config"] == text
    parsed = parse_config(meta["config"])
    assert meta["config_hash"] == parsed.digest()
    assert json.loads(meta["resolved"]) == parsed.resolved()
    assert json.loads(meta["units"])["wear"] == "N s"
    assert meta["version"]
    schema = pq.read_schema(out)
    assert schema.field("wear_volume").metadata[b"unit"] == b"m^3"
    assert schema.field("peak_load").metadata[b"unit"] == b"N"


def test_existing_output_is_refused_then_forced(write_config, tmp_path):
    config = write_config(SMALL)
    out = tmp_path / "o.parquet"
    out.write_text("precious")
    result = invoke("sweep", config, "--output", out)
    assert result.exit_code == 2 and "--force" in result.output
    assert out.read_text() == "precious"
    assert invoke("sweep", config, "--output", out, "--force", "--quiet").exit_code == 0
    assert len(pd.read_parquet(out)) == 45


def test_failed_points_keep_their_rows(write_config, tmp_path):
    config = write_config(
        '[model]\nvertical_load = "static"\nrolling_radius = "static"\nfriction_limit = "none"\n'
        '[solver]\nmethod = "fixed"\nstep = 0.05\n[sweep]\nslip_ratio = [0.0, 1.0]\n'
    )
    out = tmp_path / "f.parquet"
    result = invoke("sweep", config, "--output", out)
    assert result.exit_code == 1
    assert "1 failed" in result.output
    frame = pd.read_parquet(out)
    assert frame.status[0] == "ok"
    assert frame.status[1].startswith("a fixed step's error estimate exceeded the tolerances")
    assert frame.wear.isna().tolist() == [False, True]


@pytest.mark.parametrize(
    ("setup", "args", "message"),
    [
        (None, ["--workers", "0"], "--workers"),
        ("file", ["--output", "{tmp}/blocker/out.parquet"], "cannot create the output folder"),
        (None, ["--output", "{tmp}"], "is a folder"),
        ("nosweep", [], "[sweep] is missing"),
        ("nottoml", [], "not valid TOML"),
        (None, ["--resume", "--force"], "exclude each other"),
    ],
)
def test_bad_arguments_exit_2(write_config, tmp_path, setup, args, message):
    text = {"nosweep": "[landing]\nslip_ratio = 0.5\n", "nottoml": "slip_ratio = = 1\n"}
    config = write_config(text.get(setup, SMALL))
    if setup == "file":
        (tmp_path / "blocker").write_text("a file where a folder should be")
    before = sorted(tmp_path.rglob("*"))
    args = [a.replace("{tmp}", str(tmp_path)) for a in args]
    if "--output" not in args:
        args += ["--output", str(tmp_path / "x.parquet")]
    result = invoke("sweep", config, *args)
    assert result.exit_code == 2, result.output
    assert message in result.output
    assert sorted(tmp_path.rglob("*")) == before


RESUMABLE = """
[sweep]
slip_ratio = { start = 0.0, stop = 1.0, num = 72 }
touchdown_speed = { start = 70.0, stop = 90.0, num = 72 }
"""  # 5184 points in 81 chunks of 64: enough that worker processes start


def test_kill_9_then_resume_equals_a_clean_run(write_config, tmp_path):
    config = write_config(RESUMABLE)
    out = tmp_path / "r.parquet"
    partial = tmp_path / "r.parquet.partial"
    proc = spinup("sweep", config, "--output", out, "--workers", 2, "--quiet")
    wait_for_chunks(partial, 10, proc)
    workers = children(proc.pid)
    assert workers  # the worker process (and, when spawned, multiprocessing's tracker)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    # Orphaned workers notice their parent is gone and exit on their own.
    deadline = time.monotonic() + 20
    while any(alive(w) for w in workers) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not any(alive(w) for w in workers)
    assert not out.exists()
    kept = len(list(partial.glob("chunk-*.parquet")))
    assert 10 <= kept < 81
    refused = invoke("sweep", config, "--output", out)
    assert refused.exit_code == 2 and "--resume" in refused.output
    other = write_config(RESUMABLE + "sink_rate = 2.5\n", "other.toml")
    wrong = invoke("sweep", other, "--output", out, "--resume")
    assert wrong.exit_code == 2 and "different config" in wrong.output
    resumed = invoke("sweep", config, "--output", out, "--resume", "--quiet")
    assert resumed.exit_code == 0, resumed.output
    assert not partial.exists()
    clean = tmp_path / "clean.parquet"
    assert invoke("sweep", config, "--output", clean, "--quiet").exit_code == 0
    pd.testing.assert_frame_equal(pd.read_parquet(out), pd.read_parquet(clean))
    assert read_metadata(out) == read_metadata(clean)
    assert out.read_bytes() == clean.read_bytes()


def test_resume_refuses_checkpoints_cut_into_other_chunks(write_config, tmp_path):
    """Checkpoints of the same config from a version that cut other chunks."""
    config = write_config(RESUMABLE)
    out = tmp_path / "old.parquet"
    parsed = load_config(config)
    manifest = _manifest(parsed, ChunkPlan.for_grid(Grid.from_config(parsed)))
    Checkpoints(out).start({**manifest, "chunk_points": 21, "version": "0.0.9"})
    before = sorted(tmp_path.rglob("*"))
    refused = invoke("sweep", config, "--output", out, "--resume")
    assert refused.exit_code == 2
    assert "chunks of 21 points by spinup 0.0.9" in refused.output
    assert "--force" in refused.output
    assert sorted(tmp_path.rglob("*")) == before  # nothing touched
    assert invoke("sweep", config, "--output", out, "--force", "--quiet").exit_code == 0


def test_a_worker_process_killed_exits_3_and_resumes(write_config, tmp_path):
    # Steps ten times finer than RESUMABLE's, so that the sweep is still
    # running (a few seconds) when its worker process has started.
    config = write_config("[solver]\nmax_step = 1e-4\n" + RESUMABLE)
    out = tmp_path / "k.parquet"
    partial = tmp_path / "k.parquet.partial"
    proc = spinup(
        "sweep", config, "--output", out, "--workers", 2, stderr=subprocess.PIPE, text=True
    )
    wait_for_chunks(partial, 1, proc)
    deadline = time.monotonic() + 60
    while not (workers := [p for p in children(proc.pid) if "tracker" not in cmdline(p)]):
        assert time.monotonic() < deadline and proc.poll() is None
        time.sleep(0.02)
    os.kill(workers[0], signal.SIGKILL)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 3, err
    assert "a worker process died" in err and "--resume" in err
    assert not out.exists()
    assert not list(tmp_path.rglob("*.tmp"))
    assert list(partial.glob("chunk-*.parquet"))
    resumed = invoke("sweep", config, "--output", out, "--resume", "--quiet")
    assert resumed.exit_code == 0, resumed.output
    clean = tmp_path / "clean.parquet"
    assert invoke("sweep", config, "--output", clean, "--workers", 1, "--quiet").exit_code == 0
    assert out.read_bytes() == clean.read_bytes()


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM])
def test_interrupt_keeps_checkpoints_and_writes_no_output(write_config, tmp_path, signum):
    config = write_config(RESUMABLE)
    out = tmp_path / "i.parquet"
    partial = tmp_path / "i.parquet.partial"
    proc = spinup(
        "sweep", config, "--output", out, "--workers", 2, stderr=subprocess.PIPE, text=True
    )
    wait_for_chunks(partial, 5, proc)
    os.kill(proc.pid, signum)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert "--resume" in err
    assert not out.exists()
    assert list(partial.glob("chunk-*.parquet"))
    assert not list(tmp_path.rglob("*.tmp"))


def test_progress_lines_off_a_terminal(write_config, tmp_path):
    proc = spinup(
        "sweep",
        write_config(SMALL),
        "--output",
        tmp_path / "p.parquet",
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 0, err
    assert out == ""  # stdout stays for results
    assert "45 points, 0 failed" in err and "landings/s" in err
