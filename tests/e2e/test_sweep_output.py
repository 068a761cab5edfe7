"""`spinup sweep` end to end: what it writes, what it refuses, what it says."""

import errno
import json
import os
import re
import subprocess
import time
from pathlib import Path

import pandas as pd
import pyarrow.parquet as pq
import pytest

from spinup_cli.config.load import load_config, parse_config
from spinup_cli.execution.local import LocalProcesses
from spinup_cli.output import lock
from spinup_cli.output.reader import read_metadata
from spinup_cli.solve.landing import run_landing
from sweep_configs import RESUMABLE, SMALL

from processes import invoke, kill_after_chunks, spinup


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


def test_quiet_still_says_that_points_failed(write_config, tmp_path):
    config = write_config(
        '[solver]\nmethod = "fixed"\nstep = 0.05\n[sweep]\nslip_ratio = [0.0, 1.0]\n'
    )
    result = invoke("sweep", config, "--output", tmp_path / "q.parquet", "--quiet")
    assert result.exit_code == 1
    assert result.output.count("\n") == 1 and "2 of 2 points failed" in result.output


@pytest.mark.parametrize("force", [[], ["--force"]])
def test_a_file_named_like_the_checkpoint_folder_is_left_alone(write_config, tmp_path, force):
    config = write_config(SMALL)
    (tmp_path / "x.parquet.partial").write_text("mine")
    result = invoke("sweep", config, "--output", tmp_path / "x.parquet", *force)
    assert result.exit_code == 2 and "is a file, not a sweep's checkpoint folder" in result.output
    assert (tmp_path / "x.parquet.partial").read_text() == "mine"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["config.toml", "x.parquet.partial"]


@pytest.mark.parametrize("name", ["out.csv", "out.txt", "out", "o" * 300 + ".parquet"])
def test_outputs_that_are_not_parquet_files_are_refused(write_config, tmp_path, name):
    config = write_config(SMALL)
    result = invoke("sweep", config, "--output", tmp_path / name)
    assert result.exit_code == 2, result.output
    assert ".parquet" in result.output or "bytes long" in result.output
    assert list(tmp_path.iterdir()) == [config]
    via_config = write_config(SMALL + f'[output]\npath = "{tmp_path / name}"\n', "c2.toml")
    assert invoke("sweep", via_config).exit_code == 2


def test_an_output_whose_lock_cannot_be_made_is_refused(write_config, tmp_path, monkeypatch):
    config = write_config(SMALL)
    if Path("/proc/self").is_dir():  # Linux: /proc takes no new files
        result = invoke("sweep", config, "--output", "/proc/spinup-test.parquet")
        assert result.exit_code == 2, result.output
        assert "cannot write beside /proc/spinup-test.parquet" in result.output
        assert "choose another --output" in result.output

    # A read-only file system under folders the sweep made: they go again.
    def read_only(self):
        raise OSError(errno.EROFS, os.strerror(errno.EROFS), str(self.path))

    monkeypatch.setattr(lock.SweepLock, "_lock_file", read_only)
    result = invoke("sweep", config, "--output", tmp_path / "new" / "deeper" / "x.parquet")
    assert result.exit_code == 2, result.output
    assert "x.parquet.lock cannot be made (Read-only file system)" in result.output
    assert list(tmp_path.iterdir()) == [config]


def test_tire_bottomed_marks_deflection_past_the_rim(write_config, tmp_path):
    config = write_config("[sweep]\nsink_rate = [0.3, 2.0]\nslip_ratio = [1.0, 0.0]\n")
    out = tmp_path / "b.parquet"
    result = invoke("sweep", config, "--output", out)
    assert result.exit_code == 0
    frame = pd.read_parquet(out)
    section = 0.622 - 0.255  # tire radius less rim radius [m]
    for row in frame.itertuples():
        history = run_landing(load_config(config), row.slip_ratio, None, row.sink_rate, True)
        deepest = history.history["vertical_load"].max() / 1.7e6  # F_R / k_t [m]
        assert row.tire_bottomed == (deepest > section), row
    assert frame.tire_bottomed.tolist() == [False, True, False, True]
    assert "2 with the tire bottomed on its rim" in result.output
    field = pq.read_schema(out).field("spinup_time")
    assert b"NaN with status ok" in field.metadata[b"description"]


def test_a_compile_is_said_and_kept_out_of_the_rate(write_config, tmp_path, monkeypatch):
    """Kernels that are not built: the sweep says it compiles them before it
    starts, and the time it takes is in the wall time, not in the rate. The
    compile is stood in for by a wait, so that the test uses the built kernels
    (test_kernels.py shows which runs would compile)."""
    prepare = LocalProcesses.prepare

    def slow_prepare(self, problem, grid):
        time.sleep(3.0)
        prepare(self, problem, grid)

    monkeypatch.setattr(LocalProcesses, "needs_compile", lambda self, problem: True)
    monkeypatch.setattr(LocalProcesses, "prepare", slow_prepare)
    result = invoke("sweep", write_config(SMALL), "--output", tmp_path / "c.parquet")
    assert result.exit_code == 0, result.output
    said = result.output.index("compiling the kernels for this machine, once")
    summary = re.search(
        r"45 points.*?([\d.]+) s \((\d+) s of it compiling.*?(\d+) landings/s", result.output
    )
    assert said < summary.start()
    wall, compiling, rate = float(summary[1]), float(summary[2]), float(summary[3])
    assert compiling >= 3 and compiling > 0.5 * wall  # the compile is most of this run...
    assert rate > 5 * 45 / wall  # ...and not in its rate


def test_set_is_part_of_the_sweep_and_its_resume(write_config, tmp_path):
    config = write_config(RESUMABLE)
    out = tmp_path / "s.parquet"
    partial = tmp_path / "s.parquet.partial"
    heavier = ["--set", "aircraft.mass=300000.0"]
    kill_after_chunks(partial, 5, "sweep", config, "--output", out, "--quiet", *heavier)
    # The same file without the --set, or with another value, is another config.
    for other in ([], ["--set", "aircraft.mass=290000.0"]):
        refused = invoke("sweep", config, "--output", out, "--resume", *other)
        assert refused.exit_code == 2 and "different config" in refused.output
    resumed = invoke("sweep", config, "--output", out, "--resume", "--quiet", *heavier)
    assert resumed.exit_code == 0, resumed.output
    meta = read_metadata(out)
    assert json.loads(meta["overrides"]) == ["aircraft.mass=300000.0"]
    assert json.loads(meta["resolved"])["aircraft"]["mass"] == 300000.0
    by_file = write_config(RESUMABLE + "[aircraft]\nmass = 300000.0\n", "heavy.toml")
    direct = tmp_path / "direct.parquet"
    assert invoke("sweep", by_file, "--output", direct, "--quiet").exit_code == 0
    pd.testing.assert_frame_equal(pd.read_parquet(out), pd.read_parquet(direct))
    assert meta["config_hash"] == read_metadata(direct)["config_hash"]
