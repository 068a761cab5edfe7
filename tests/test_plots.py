"""`spinup plot`: a figure of each file kind, and its bad inputs (issue 18)."""

import subprocess
import sys

import pytest

from processes import invoke

SIGNATURES = {".png": b"\x89PNG", ".svg": b"<?xml", ".pdf": b"%PDF"}


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("plots")
    config = folder / "three.toml"
    config.write_text(
        "[solver]\nmax_step = 2e-3\n[sweep]\nslip_ratio = [0.0, 0.5, 1.0]\n"
        "touchdown_speed = [70.0, 90.0]\nsink_rate = [1.5, 2.5]\n"
    )
    sweep = folder / "three.parquet"
    assert invoke("sweep", config, "--output", sweep, "--quiet").exit_code == 0
    history = folder / "history.csv"
    assert invoke("run", "configs/baseline.toml", "--output", history).exit_code == 0
    return {"sweep": sweep, "history": history}


@pytest.mark.parametrize(
    ("kind", "args", "suffix", "labels"),
    [
        (
            "sweep",
            ["--where", "sink_rate=1.5", "--where", "touchdown_speed=70"],
            ".svg",
            ["slip_ratio", "wear [N s]"],
        ),
        ("sweep", ["--where", "sink_rate=2.5"], ".svg", ["touchdown_speed [m/s]", "slip_ratio"]),
        (
            "sweep",
            ["--value", "spinup_time"],
            ".svg",
            ["sink_rate [m/s]", "spinup_time [s]", "slip_ratio = 0.5"],
        ),
        ("sweep", [], ".png", []),
        ("history", [], ".svg", ["time [s]", "wheel speed [rad/s]", "vertical_load [N]"]),
        ("history", [], ".pdf", []),
    ],
)
def test_a_figure_of_each_kind(files, tmp_path, kind, args, suffix, labels):
    out = tmp_path / f"figure{suffix}"
    result = invoke("plot", files[kind], "--output", out, *args)
    assert result.exit_code == 0, result.output
    data = out.read_bytes()
    assert data.startswith(SIGNATURES[suffix]) and len(data) > 5000
    if suffix == ".svg":
        text = data.decode()
        for label in labels:  # matplotlib writes text into SVG as <!-- label --> comments
            assert f"<!-- {label} -->" in text, label


@pytest.mark.parametrize(
    ("kind", "args", "message"),
    [
        ("sweep", ["--value", "nope"], "--value nope: not a result column"),
        ("sweep", ["--value", "status"], "not a number column"),
        ("sweep", ["--value", "sink_rate"], "not a result column"),
        ("sweep", ["--where", "sink_rate=9"], "no such value"),
        (
            "sweep",
            [
                "--where",
                "slip_ratio=0",
                "--where",
                "touchdown_speed=70",
                "--where",
                "sink_rate=1.5",
            ],
            "no axis varies",
        ),
        ("history", ["--value", "wear"], "for sweep files"),
    ],
)
def test_bad_plots_exit_2(files, tmp_path, kind, args, message):
    out = tmp_path / "figure.png"
    result = invoke("plot", files[kind], "--output", out, *args)
    assert result.exit_code == 2, result.output
    assert message in result.output and not out.exists()


def test_plot_refuses_what_it_cannot_draw(files, tmp_path):
    assert (
        "give a file ending in"
        in invoke("plot", files["sweep"], "--output", tmp_path / "f.jpg").output
    )
    foreign = tmp_path / "foreign.csv"
    foreign.write_text("a,b\n1,2\n")
    result = invoke("plot", foreign, "--output", tmp_path / "f.png")
    assert result.exit_code == 2 and "not a readable Parquet file" in result.output


def test_plot_without_matplotlib_says_how_to_install(files, tmp_path):
    code = (
        "import sys\nsys.modules['matplotlib'] = None  # import matplotlib raises ImportError\n"
        "from spinup_cli.cli import main\n"
        f"main(['plot', {str(files['sweep'])!r}, '--output', {str(tmp_path / 'f.png')!r}])\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 2, done.stderr
    assert "pip install 'spinup-cli[figures]'" in done.stderr
    assert not (tmp_path / "f.png").exists()
