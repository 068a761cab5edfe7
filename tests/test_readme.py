"""Every shell command of the README's code blocks, run as written, in order, in a
folder as `make run` leaves the repository: the configs, the committed results,
the .venv (its kernels built), nothing else."""

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

#: The commands this test does not run, each with why: any other command of a
#: block is run, and each of these must still be in the README as written.
NOT_RUN = {
    "make run": "the set-up the test's folder stands for",
    "make test": "runs this test",
    "pip install 'spinup-cli[dask]'": "installs into the environment",
    "machine-a$ dask scheduler --port 8786 --scheduler-file ~/scheduler.json": "another machine",
    "machine-b$ dask worker tcp://machine-a:8786 --nworkers 2 --nthreads 1": "another machine",
    "machine-c$ dask worker tcp://machine-a:8786 --nworkers 16 --nthreads 1": "another machine",
    "spinup sweep configs/large.toml --scheduler tcp://machine-a:8786": "machine-a's scheduler",
    "DASK_SCHEDULER_ADDRESS=tcp://machine-a:8786 spinup sweep configs/large.toml": (
        "machine-a's scheduler"
    ),
    "spinup sweep configs/large.toml --scheduler-file ~/scheduler.json": "machine-a's scheduler",
}

# Commands the README says exit 1 (their comment says so): a finished file
# with failed landings in it.
EXIT_ONE = ("spinup sensitivity configs/sensitivity.toml --force",)


def readme_commands():
    """The shell commands of the README's ```sh and ```console blocks, in order,
    each without its comment: a line of an sh block, a ``$ `` line of a console one."""
    text = (ROOT / "README.md").read_text()
    commands = []
    for kind, block in re.findall(r"```(sh|console)\n(.*?)```", text, re.DOTALL):
        for line in block.splitlines():
            if kind == "console":
                if not line.startswith("$ "):
                    continue  # what the command prints
                line = line[2:]
            command = re.sub(r"\s+#\s.*$", "", line).strip()
            if command:
                commands.append(command)
    return commands


def made_run_folder(folder):
    """``folder`` as `make run` leaves the repository: tracked configs and
    results, and the environment in .venv, which holds the kernels' cache or
    names it (SPINUP_CACHE_DIR)."""
    tracked = subprocess.run(
        ["git", "ls-files", "configs", "results"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    ).stdout.split()
    for name in tracked:
        (folder / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / name, folder / name)
    (folder / ".venv").symlink_to(Path(sys.prefix))
    return folder


def activated(folder):
    """The environment `source .venv/bin/activate` leaves in ``folder``."""
    shown = subprocess.run(
        ["bash", "-c", "source .venv/bin/activate && env -0"],
        cwd=folder,
        capture_output=True,
        check=True,
    ).stdout
    return dict(entry.split("=", 1) for entry in shown.decode().split("\0") if "=" in entry)


def test_the_readme_commands_run_as_written(tmp_path):
    commands = readme_commands()
    assert set(NOT_RUN) <= set(commands), set(NOT_RUN) - set(commands)
    assert set(EXIT_ONE) <= set(commands), set(EXIT_ONE) - set(commands)
    text = (ROOT / "README.md").read_text()
    for command in EXIT_ONE:  # the README says so where it gives the command
        assert "exit 1" in text.split(command, 1)[1].splitlines()[0], command
    activate = "source .venv/bin/activate"
    folder = made_run_folder(tmp_path)
    # A shell without spinup on its PATH, until the README puts it there.
    path = os.environ["PATH"].split(os.pathsep)
    env = {
        **os.environ,
        "PATH": os.pathsep.join(p for p in path if not shutil.which("spinup", path=p)),
    }
    ran = []
    for command in commands:
        if command in NOT_RUN:
            continue
        done = subprocess.run(
            ["bash", "-c", command],
            cwd=folder,
            env=env,
            capture_output=True,
            text=True,
            timeout=120,
        )
        expected = 1 if command in EXIT_ONE else 0
        assert done.returncode == expected, (command, done.stdout[-2000:], done.stderr[-2000:])
        assert "Traceback" not in done.stderr and "Warning:" not in done.stderr, command
        if command == activate:
            env = activated(folder)
            found = Path(shutil.which("spinup", path=env["PATH"])).resolve()
            assert found == (folder / ".venv/bin/spinup").resolve()
        ran.append(command)
    assert len(ran) == len(commands) - len(NOT_RUN)
