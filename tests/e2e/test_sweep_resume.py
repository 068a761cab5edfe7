"""Interrupted, killed and failing sweeps: checkpoints kept, --resume equal to a clean run."""

import errno
import os
import signal
import subprocess
import time

import pandas as pd
import pytest

from spinup_cli.config.load import load_config
from spinup_cli.design.grid import Grid
from spinup_cli.execution.chunks import ChunkPlan
from spinup_cli.orchestration.resume import manifest as _manifest
from spinup_cli.output.checkpoints import Checkpoints
from spinup_cli.output.reader import read_metadata
from sweep_configs import (
    LONG_LANDING,
    LONGER,
    RESUMABLE,
    SMALL,
    THREE_CHUNKS,
    RenameRefused,
    clean_bytes,
    damage,
    limit_file_size,
    stopped_within,
)

from processes import alive, children, cmdline, invoke, kill_after_chunks, spinup, wait_for_chunks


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


def test_a_second_sweep_on_a_running_output_is_refused(write_config, tmp_path):
    config = write_config(LONGER)
    out = tmp_path / "busy.parquet"
    proc = spinup("sweep", config, "--output", out, "--workers", 2, "--quiet")
    wait_for_chunks(tmp_path / "busy.parquet.partial", 1, proc)
    other = write_config(RESUMABLE, "other.toml")
    for args in ((config, "--resume"), (config, "--force"), (other, "--force")):
        second = invoke("sweep", args[0], "--output", out, args[1], "--quiet")
        assert second.exit_code == 2, second.output
        assert f"being written by the sweep of process {proc.pid}" in second.output
    assert proc.wait(timeout=300) == 0
    assert out.read_bytes() == clean_bytes(config, tmp_path)
    assert not (tmp_path / "busy.parquet.lock").exists()
    assert not (tmp_path / "busy.parquet.partial").exists()


@pytest.mark.parametrize("how", ["overwritten", "truncated", "empty"])
def test_a_damaged_checkpoint_is_recomputed_not_used(write_config, tmp_path, how):
    config = write_config(RESUMABLE)
    out = tmp_path / "d.parquet"
    partial = tmp_path / "d.parquet.partial"
    kill_after_chunks(partial, 10, "sweep", config, "--output", out, "--workers", 2, "--quiet")
    victim = sorted(partial.glob("chunk-*.parquet"))[3]
    damage(victim, how)
    resumed = spinup(
        "sweep", config, "--output", out, "--resume", "--quiet", stderr=subprocess.PIPE, text=True
    )
    _, err = resumed.communicate(timeout=300)
    assert resumed.returncode == 0, err
    said = [line for line in err.splitlines() if "damaged" in line]
    assert len(said) == 1 and victim.name in said[0] and "recomputed" in said[0], err
    assert "Traceback" not in err
    assert out.read_bytes() == clean_bytes(config, tmp_path)


def test_a_full_disk_is_one_line_exit_3_and_resumes(write_config, tmp_path, monkeypatch):
    config = write_config(RESUMABLE)
    out = tmp_path / "full.parquet"
    written = []
    real = Checkpoints.write_chunk

    def fills_up(self, chunk, table):
        if len(written) == 5:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(self.folder))
        written.append(chunk)
        real(self, chunk, table)

    monkeypatch.setattr(Checkpoints, "write_chunk", fills_up)
    result = invoke("sweep", config, "--output", out, "--workers", 1, "--quiet")
    assert result.exit_code == 3
    assert result.output.count("\n") == 1, result.output
    assert "the disk is full" in result.output and "--resume" in result.output
    assert "5 of 81 chunks" in result.output
    assert not out.exists()
    monkeypatch.setattr(Checkpoints, "write_chunk", real)
    assert invoke("sweep", config, "--output", out, "--resume", "--quiet").exit_code == 0
    assert out.read_bytes() == clean_bytes(config, tmp_path)


def test_a_write_the_system_refuses_is_one_line_exit_3(write_config, tmp_path):
    """A real OS error: a file size limit (ulimit -f) stops the growing output."""
    config = write_config(RESUMABLE)
    out = tmp_path / "limited.parquet"
    proc = spinup(
        "sweep",
        config,
        "--output",
        out,
        "--workers",
        1,
        "--quiet",
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=limit_file_size,
    )
    _, err = proc.communicate(timeout=300)
    assert proc.returncode == 3, err
    assert len(err.splitlines()) == 1 and "File too large" in err, err
    assert not out.exists()
    assert invoke("sweep", config, "--output", out, "--resume", "--quiet").exit_code == 0
    assert out.read_bytes() == clean_bytes(config, tmp_path)


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM])
def test_one_long_landing_in_one_process_stops_at_once(write_config, tmp_path, signum):
    config = write_config(LONG_LANDING + "[sweep]\nslip_ratio = 1.0\n")
    out = tmp_path / "long.parquet"
    proc = spinup(
        "sweep", config, "--output", out, "--workers", 1, stderr=subprocess.PIPE, text=True
    )
    took, err = stopped_within(proc, signum)
    assert proc.returncode == 130, err
    assert took < 1.5, took
    assert "no chunk was complete, so nothing is kept" in err and "--resume" not in err
    assert list(tmp_path.iterdir()) == [config]  # no checkpoints, lock or output left


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM])
def test_run_of_a_long_landing_stops_at_once(write_config, signum):
    config = write_config(LONG_LANDING)
    proc = spinup("run", config, stderr=subprocess.PIPE, text=True)
    took, err = stopped_within(proc, signum)
    assert proc.returncode == 130, err
    assert took < 1.5, took


def test_an_interrupt_stops_every_worker_within_a_second(write_config, tmp_path):
    config = write_config("[solver]\nduration = 100.0\n" + RESUMABLE)  # long landings
    proc = spinup("sweep", config, "--output", tmp_path / "w.parquet", "--workers", 2)
    time.sleep(4)
    workers = children(proc.pid)
    assert workers and proc.poll() is None
    took, _ = stopped_within(proc, signal.SIGTERM, settle=0)
    assert proc.returncode == 130 and took < 1.5, took
    deadline = time.monotonic() + 1.5
    while any(alive(w) for w in workers) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not any(alive(w) for w in workers)


def test_resume_of_a_complete_output_says_so(write_config, tmp_path):
    config = write_config(SMALL)
    out = tmp_path / "done.parquet"
    assert invoke("sweep", config, "--output", out, "--quiet").exit_code == 0
    before = out.read_bytes()
    result = invoke("sweep", config, "--output", out, "--resume")
    assert result.exit_code == 0
    assert "already complete: 45 points, 0 failed" in result.output
    assert "landings/s" not in result.output and out.read_bytes() == before


def test_a_failed_rename_keeps_every_chunk_and_resumes_from_them(
    write_config, tmp_path, monkeypatch
):
    from spinup_cli.orchestration import to_file

    config = write_config(SMALL)
    out = tmp_path / "r.parquet"

    monkeypatch.setattr(to_file, "os", RenameRefused())
    result = invoke("sweep", config, "--output", out, "--quiet")
    assert result.exit_code == 3 and result.output.count("\n") == 1, result.output
    assert "writing failed" in result.output and "1 of 1 chunk (45 of 45 points)" in result.output
    monkeypatch.undo()
    resumed = invoke("sweep", config, "--output", out, "--resume")
    assert resumed.exit_code == 0
    assert "every chunk from its checkpoint" in resumed.output
    assert out.read_bytes() == clean_bytes(config, tmp_path)


@pytest.mark.parametrize("kind", THREE_CHUNKS)
def test_resume_says_how_many_chunks_it_reuses(write_config, tmp_path, monkeypatch, kind):
    from spinup_cli.orchestration import to_file

    config = write_config(THREE_CHUNKS[kind])
    command = "sensitivity" if kind == "sensitivity" else "sweep"
    out = tmp_path / "r.parquet"
    partial = tmp_path / "r.parquet.partial"

    monkeypatch.setattr(to_file, "os", RenameRefused())
    stopped = invoke(command, config, "--output", out, "--quiet")
    assert stopped.exit_code == 3 and "3 of 3 chunks" in stopped.output, stopped.output
    (middle,) = partial.glob("chunk-00000001-*.parquet")
    middle.unlink()
    quiet = invoke(command, config, "--output", out, "--resume", "--quiet")
    assert quiet.exit_code == 3 and "resuming" not in quiet.output, quiet.output
    monkeypatch.undo()
    (middle,) = partial.glob("chunk-00000001-*.parquet")
    middle.unlink()
    resumed = invoke(command, config, "--output", out, "--resume")
    assert resumed.exit_code == 0, resumed.output
    assert "spinup: resuming: 2 of 3 chunks already done (128 of 192 points)" in resumed.stderr
    clean = tmp_path / "clean.parquet"
    assert invoke(command, config, "--output", clean, "--quiet").exit_code == 0
    assert out.read_bytes() == clean.read_bytes()


def test_resume_finishes_an_interrupted_force_and_clears_a_finished_ones_checkpoints(
    write_config, tmp_path
):
    """--force killed part-way leaves the old file and the new run's checkpoints;
    its --resume (as its interrupt says) finishes it, whichever config the old
    file holds, and a --resume with the old file's config leaves them alone."""
    old, new = write_config(SMALL, "old.toml"), write_config(LONGER, "new.toml")
    out, partial = tmp_path / "o.parquet", tmp_path / "o.parquet.partial"
    assert invoke("sweep", old, "--output", out, "--quiet").exit_code == 0
    kill_after_chunks(partial, 3, "sweep", new, "--output", out, "--force", "--quiet")
    kept = invoke("sweep", old, "--output", out, "--resume")
    assert kept.exit_code == 0 and "is already complete" in kept.output
    digest = load_config(new).digest()
    assert f"{partial} holds an unfinished sweep of another config (hash {digest[:12]}), " in (
        kept.output
    )
    assert partial.is_dir()
    finished = invoke("sweep", new, "--output", out, "--resume")
    assert finished.exit_code == 0, finished.output
    assert "resuming: " in finished.output and "5184 points, 0 failed" in finished.output
    assert read_metadata(out)["config_hash"] == digest and not partial.exists()
    # Interrupted again, on a file of its own config: the file holds every row.
    kill_after_chunks(partial, 3, "sweep", new, "--output", out, "--force", "--quiet")
    cleared = invoke("sweep", new, "--output", out, "--resume")
    assert cleared.exit_code == 0, cleared.output
    assert f"removed {partial}, an interrupted rerun of the sweep {out} holds" in cleared.output
    assert "is already complete" in cleared.output
    assert sorted(p.name for p in tmp_path.iterdir()) == ["new.toml", "o.parquet", "old.toml"]
