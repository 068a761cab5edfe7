"""Each command's ways to fail, and each exit status held against the README's
table ("Exit status"); every exception class of the package is a SpinupError."""

import ast
import builtins
import errno
import functools
import importlib
import re
from pathlib import Path

import pytest

from spinup_cli import errors
from spinup_cli.solve import build, kernels
from sweep_configs import SMALL

from processes import invoke

ROOT = Path(__file__).resolve().parents[2]
SOURCES = ROOT / "src" / "spinup_cli"

#: Each kind of ending and the words of its row in the README's table.
KINDS = {
    "done": "done",
    "failed points": "some points failed",
    "bad usage": "bad usage or a bad config",
    "incomplete": "a worker process died",
    "build failed": "could not build a kernel",
    "interrupted": "interrupted (Ctrl-C or SIGTERM)",
}

FAILING = (
    '[model]\nvertical_load = "static"\nrolling_radius = "static"\nfriction_limit = "none"\n'
    '[solver]\nmethod = "fixed"\nstep = 0.05\n[sweep]\nslip_ratio = [0.0, 1.0]\n'
)  # one of its two landings fails: a fixed step past its tolerances


@functools.cache
def readme_table():
    """The README's "Exit status" table: status -> its meaning."""
    text = (ROOT / "README.md").read_text()
    table = text.split("Exit status:", 1)[1].split("\n\n")[1]
    rows = re.findall(r"^\| (\d+) \| (.+) \|$", table, re.MULTILINE)
    assert rows, "no rows under the README's 'Exit status:'"
    return {int(status): meaning for status, meaning in rows}


def readme_status(kind):
    """The README's status for ``kind`` (of :data:`KINDS`): its one row naming it."""
    found = [s for s, meaning in readme_table().items() if KINDS[kind] in meaning]
    assert len(found) == 1, f"{kind!r}: rows {found} of the README's table name it"
    return found[0]


def test_each_row_of_the_readme_is_a_kind_and_each_kind_carries_its_row():
    assert sorted(readme_table()) == sorted(readme_status(kind) for kind in KINDS)
    assert errors.EXIT_DONE == readme_status("done")
    assert errors.EXIT_FAILED_POINTS == readme_status("failed points")
    assert errors.BadUsage.exit_code == errors.EXIT_USAGE == readme_status("bad usage")
    assert errors.Incomplete.exit_code == errors.EXIT_INCOMPLETE == readme_status("incomplete")
    assert errors.BuildError.exit_code == errors.EXIT_BUILD_FAILED == readme_status("build failed")
    assert errors.EXIT_INTERRUPTED == readme_status("interrupted")


def ends(result, kind, line=None):
    """Assert that ``result`` left with the README's status for ``kind`` and,
    if given, that ``line`` is one whole line of what it printed."""
    assert result.exit_code == readme_status(kind), result.output
    if line is not None:
        assert line in result.output.splitlines(), result.output


@pytest.fixture(scope="module")
def sweep_file(tmp_path_factory):
    """A small grid's finished file."""
    folder = tmp_path_factory.mktemp("exit")
    config = folder / "small.toml"
    config.write_text(SMALL)
    out = folder / "small.parquet"
    ends(invoke("sweep", config, "--output", out, "--workers", 1, "--quiet"), "done")
    return config, out


def test_bad_config_keys_and_options_are_bad_usage(write_config, tmp_path):
    bad = write_config("[aircraft]\nmas = 70000.0\n")
    ends(invoke("check", bad), "bad usage")
    ends(invoke("run", bad), "bad usage")
    ends(invoke("sweep", bad, "--output", tmp_path / "o.parquet"), "bad usage")
    ends(invoke("run", "configs/baseline.toml", "--slip", "2"), "bad usage")
    ends(invoke("check", "configs/baseline.toml", "--set", "nokey=1"), "bad usage")


def test_an_unknown_preset_is_bad_usage():
    result = invoke("aircraft", "show", "A3200")
    ends(result, "bad usage")
    assert result.output.startswith("Error: unknown aircraft preset 'A3200'")
    ends(invoke("check", "configs/baseline.toml", "--set", "aircraft.preset='NOPE'"), "bad usage")


def test_a_missing_file_is_bad_usage(tmp_path):
    ends(invoke("check", tmp_path / "nope.toml"), "bad usage")
    ends(invoke("show", tmp_path / "nope.parquet"), "bad usage")
    ends(invoke("summarize", tmp_path / "nope.parquet"), "bad usage")
    ends(invoke("plot", tmp_path / "nope.parquet", "--output", tmp_path / "p.png"), "bad usage")


def test_a_where_that_selects_nothing_is_bad_usage(sweep_file):
    _, out = sweep_file
    result = invoke("show", out, "--where", "slip_ratio=0.3")
    ends(result, "bad usage")
    assert result.output.startswith("Error: --where slip_ratio=0.3")
    ends(invoke("show", out, "--where", "nothing=1"), "bad usage")


def test_an_existing_output_or_one_in_use_is_bad_usage(sweep_file):
    from spinup_cli.output.lock import SweepLock

    config, out = sweep_file
    ends(invoke("sweep", config, "--output", out, "--quiet"), "bad usage")
    lock = SweepLock(out).acquire()
    try:
        result = invoke("sweep", config, "--output", out, "--force", "--quiet")
    finally:
        lock.release()
    ends(result, "bad usage")
    assert f"Error: {out} is being written by another sweep of this process" in result.output


def test_a_refused_write_is_incomplete(tmp_path, monkeypatch):
    from spinup_cli.output import writer

    def full(history, path):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(writer, "write_history", full)
    out = tmp_path / "history.csv"
    result = invoke("run", "configs/baseline.toml", "--output", out)
    ends(result, "incomplete")
    assert result.output.splitlines()[-1].startswith(f"spinup: --output {out}: ")
    assert "nothing was written: free some space or choose another --output" in result.output
    ends(invoke("run", "configs/baseline.toml", "--output", tmp_path / "history.txt"), "bad usage")


def test_a_sweep_whose_workers_are_lost_is_incomplete(write_config, tmp_path, monkeypatch):
    from spinup_cli.execution.chunks import ChunksLost
    from spinup_cli.execution.local import LocalProcesses

    def lost(self, problem, grid, plan, chunks):
        raise ChunksLost("a worker process died")
        yield  # a generator, as the backend's solve is

    monkeypatch.setattr(LocalProcesses, "solve", lost)
    result = invoke("sweep", write_config(SMALL), "--output", tmp_path / "o.parquet", "--quiet")
    ends(result, "incomplete")
    assert result.output.startswith("spinup: a worker process died; ")


def test_a_failed_build_has_its_own_status(monkeypatch):
    def fails(todo, processes=None, on_built=None):
        raise build.BuildFailed(f"{todo[0]}: the compiler ran out of memory")

    monkeypatch.setattr(kernels, "missing", lambda wanted, model: kernels.ALL[:1])
    monkeypatch.setattr(build, "build", fails)
    result = invoke("compile")
    ends(
        result,
        "build failed",
        f"spinup: could not build a kernel: {kernels.ALL[0]}: the compiler ran out of memory",
    )


def test_failed_points_and_a_finished_run(write_config, tmp_path):
    result = invoke("sweep", write_config(FAILING), "--output", tmp_path / "f.parquet")
    ends(result, "failed points")
    assert "1 failed" in result.output
    ends(invoke("run", "configs/baseline.toml"), "done")
    ends(invoke("aircraft", "list"), "done")


def test_an_interrupted_run(monkeypatch):
    from spinup_cli.solve import landing

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(landing, "run_landing", interrupted)
    ends(
        invoke("run", "configs/baseline.toml"),
        "interrupted",
        "spinup: interrupted; nothing was written",
    )


def _classes():
    """Every class of src/: (module, class name, whether at the module's top level,
    the names its bases are written as)."""
    for path in sorted(SOURCES.rglob("*.py")):
        module = ".".join(path.relative_to(SOURCES.parent).with_suffix("").parts)
        module = module.removesuffix(".__init__")
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.ClassDef):
                bases = [ast.unparse(base) for base in node.bases]
                yield module, node.name, node in tree.body, bases


def test_every_exception_class_of_the_package_is_a_spinup_error():
    found = []
    for module, name, top_level, bases in _classes():
        if not top_level:
            # One made inside a function cannot be imported: its bases, as
            # written, are no builtin exception.
            builtin = [b for b in bases if isinstance(getattr(builtins, b, None), type)]
            assert not [b for b in builtin if issubclass(getattr(builtins, b), Exception)], (
                f"{module}: {name}({', '.join(bases)})"
            )
            continue
        cls = getattr(importlib.import_module(module), name)
        if issubclass(cls, Exception):
            found.append(name)
            assert issubclass(cls, errors.SpinupError), f"{module}.{name}"
    # The walk reaches them: each kind's classes, the builtin-based ones too.
    for name in ("ConfigError", "SweepIncomplete", "BuildFailed", "MissingFile", "ChunksLost"):
        assert name in found
