"""Parameter axes of [sweep]: any parameter by its dotted name, and the switches."""

import itertools
import json

import numpy as np
import pandas as pd
import pyarrow.parquet as pq
import pytest

from spinup_cli.config.load import parse_config
from spinup_cli.design.grid import Grid
from spinup_cli.execution.local import LocalProcesses
from spinup_cli.orchestration import sweep, sweep_to_file
from spinup_cli.solve.landing import run_landing
from spinup_cli.solve.points import Problem, solve_points

from processes import invoke

SOLVER = "[solver]\nmax_step = 2e-3\n"
MASSES = (200000.0, 295743.0)
MU_STATIC = (0.9, 0.6)
LOADS = ("gear", "static")
SLIPS = (1.0, 0.5)
PARAMETERS = f"""{SOLVER}
[sweep]
slip_ratio = [1.0, 0.5]
"aircraft.mass" = [200000.0, 295743.0]
"friction.mu_static" = [0.9, 0.6]
"model.vertical_load" = ["gear", "static"]
"""
RESULTS = ["initial_wheel_speed", "wear", "spinup_time", "peak_load", "peak_friction", "steps"]


def equal(a, b):
    a, b = np.asarray(a), np.asarray(b)
    if a.dtype.kind == "f":
        return np.array_equal(a.view(np.int64), b.view(np.int64))  # to the bit, NaN too
    return np.array_equal(a, b)


def test_a_parameter_sweep_equals_the_sweeps_of_one_value_each():
    frame = sweep(parse_config(PARAMETERS), workers=1)
    assert len(frame) == 16
    for mass, mu, load in itertools.product(MASSES, MU_STATIC, LOADS):
        alone = sweep(
            parse_config(
                f"{SOLVER}[aircraft]\nmass = {mass}\n[friction]\nmu_static = {mu}\n"
                f'[model]\nvertical_load = "{load}"\n[sweep]\nslip_ratio = [1.0, 0.5]\n'
            ),
            workers=1,
        )
        rows = frame[
            (frame["aircraft.mass"] == mass)
            & (frame["friction.mu_static"] == mu)
            & (frame["model.vertical_load"] == load)
        ]
        assert len(rows) == len(alone) == 2
        for name in [*RESULTS, "status", "tire_bottomed"]:
            assert equal(rows[name], alone[name]), (mass, mu, load, name)
    # The switch and the parameters do change the results: the test can fail.
    assert frame["wear"].nunique() > 8


def test_every_lane_of_a_batch_different_gives_each_point_its_own_landing():
    config = parse_config(
        f'{SOLVER}[sweep]\n"friction.mu_static" = [0.9, 0.6]\n'
        '"aircraft.mass" = { start = 150000.0, stop = 300000.0, num = 40 }\n'
    )
    problem, grid = Problem.from_config(config), Grid.from_config(config)
    by_width = [solve_points(problem, grid.points(), width=w) for w in (1, 7, 64)]
    for other in by_width[1:]:
        for name in RESULTS:
            assert equal(by_width[0][name], other[name]), name
    first = by_width[0]
    for i in (0, 1, 39, 40, 79):
        mu, mass = float(first["friction.mu_static"][i]), float(first["aircraft.mass"][i])
        one = parse_config(f"{SOLVER}[aircraft]\nmass = {mass!r}\n[friction]\nmu_static = {mu}\n")
        summary = run_landing(one).summary
        for name in RESULTS:
            assert equal(first[name][i], summary[name]), (i, name)
    assert len(np.unique(first["wear"])) == 80


def test_grid_order_columns_and_units(write_config, tmp_path):
    out = tmp_path / "p.parquet"
    text = PARAMETERS + '"aircraft.main_gear_wheels" = [16, 18]\n'
    result = invoke("sweep", write_config(text), "--output", out, "--workers", 1, "--quiet")
    assert result.exit_code == 0, result.output
    table = pq.read_table(out)
    names = ["aircraft.mass", "friction.mu_static", "model.vertical_load"]
    names += ["aircraft.main_gear_wheels", "slip_ratio", "touchdown_speed", "sink_rate"]
    assert table.column_names[: len(names)] == names
    frame = table.to_pandas()
    expected = list(itertools.product(MASSES, MU_STATIC, LOADS, (16, 18), SLIPS))
    assert list(frame[names[:5]].itertuples(index=False, name=None)) == expected
    assert str(table.schema.field("model.vertical_load").type) == "string"
    assert str(table.schema.field("aircraft.main_gear_wheels").type) == "int64"
    units = {f.name: f.metadata[b"unit"].decode() for f in table.schema}
    assert units["aircraft.mass"] == "kg" and units["friction.mu_static"] == "-"
    metadata = table.schema.metadata
    assert json.loads(metadata[b"spinup.units"])["aircraft.mass"] == "kg"
    resolved = json.loads(metadata[b"spinup.resolved"])
    assert resolved["grid_order"] == names
    # The wheels axis reaches the kernel: the same slip, another load per tire.
    heavy = frame[(frame["aircraft.main_gear_wheels"] == 16) & (frame["slip_ratio"] == 1.0)]
    light = frame[(frame["aircraft.main_gear_wheels"] == 18) & (frame["slip_ratio"] == 1.0)]
    assert (heavy["peak_load"].to_numpy() > light["peak_load"].to_numpy()).all()


@pytest.mark.parametrize(
    ("axis", "message"),
    [
        ('"aircraft.mas" = [1.0]', "did you mean 'aircraft.mass'?"),
        ('"aircraft.mass" = [-1.0]', "Input should be greater than 0"),
        ('"aircraft.mass" = ["heavy"]', "Input should be a valid number"),
        ('"aircraft.mass" = { start = 1.0, stop = 2.0 }', "a range needs exactly"),
        (
            '"model.vertical_load" = ["gear", "tyre"]',
            "Input should be 'gear', 'static', 'tire' or 'ramp'",
        ),
        ('"model.vertical_load" = ["gear", "gear"]', "given more than once"),
        ('"aircraft.main_gear_wheels" = { start = 2, stop = 4, num = 3 }', "not a range"),
        ('"aircraft.main_gear_wheels" = [16.5]', "Input should be a valid integer"),
        ('"solver.rtol" = [1e-3]', "solver settings are not parameter axes"),
        ('"landing.sink_rate" = [1.0]', "written without a table: sink_rate"),
        ('"model.wear_coefficient" = [1e-4]', "wear_coefficient and hardness go together"),
    ],
)
def test_a_bad_parameter_axis_exits_2_naming_it_and_writes_nothing(
    write_config, refused, axis, message
):
    config = write_config(f"{SOLVER}[sweep]\nslip_ratio = 1.0\n{axis}\n")
    output = refused("sweep", config)
    name = axis.split("=")[0].strip().strip('"')
    assert f'{config}:5: sweep."{name}": ' in output
    assert message in output


def test_an_impossible_corner_of_the_grid_is_exit_2(write_config, tmp_path):
    config = write_config('[sweep]\n"tire.vertical_stiffness" = [1.7e6, 1.0e3]\n')
    result = invoke("check", config)
    assert result.exit_code == 2, result.output
    assert "at tire.vertical_stiffness = 1000: the static load" in result.output


def test_set_gives_a_parameter_axis_on_check_and_sweep(tmp_path):
    axis = 'sweep."aircraft.mass"=[200000.0, 250000.0]'
    checked = invoke("check", "configs/baseline.toml", "--set", axis)
    assert checked.exit_code == 0, checked.output
    assert "aircraft.mass [kg]: 2 values, 200000 to 250000" in checked.output
    assert "[grid] 2 points (2 aircraft.mass x 1 slip_ratio" in checked.output
    out = tmp_path / "set.parquet"
    swept = invoke("sweep", "configs/baseline.toml", "--set", axis, "--output", out, "--quiet")
    assert swept.exit_code == 0, swept.output
    assert pd.read_parquet(out)["aircraft.mass"].tolist() == [200000.0, 250000.0]
    bad = invoke("check", "configs/baseline.toml", "--set", 'sweep."aircraft.mass"=[0.0]')
    assert bad.exit_code == 2
    assert 'sweep."aircraft.mass"=[0.0]: Input should be greater than 0' in bad.output


def test_workers_and_resume_give_the_same_parameter_sweep(write_config, tmp_path):
    config = parse_config(
        f'{SOLVER}[sweep]\n"aircraft.mass" = {{ start = 2.0e5, stop = 3.0e5, num = 150 }}\n'
        '"model.friction_limit" = [1.0, "none"]\n'
    )
    one = tmp_path / "one.parquet"
    sweep_to_file(config, one, backend=LocalProcesses(1))
    two = tmp_path / "two.parquet"
    backend = LocalProcesses(2, in_process_points=0, start_method="spawn")
    sweep_to_file(config, two, backend=backend)
    assert one.read_bytes() == two.read_bytes()
    frame = pd.read_parquet(one)
    assert np.isinf(frame["model.friction_limit"][1::2]).all()


def test_show_and_plot_take_parameter_axes(write_config, tmp_path):
    out = tmp_path / "p.parquet"
    assert invoke("sweep", write_config(PARAMETERS), "--output", out, "--quiet").exit_code == 0
    shown = invoke(
        "show", out, "--rows", "aircraft.mass", "--columns", "model.vertical_load",
        "--where", "slip_ratio=1", "--where", "friction.mu_static=0.9",
    )  # fmt: skip
    assert shown.exit_code == 0, shown.output
    assert "by aircraft.mass (rows) and model.vertical_load (columns), at " in shown.output
    assert "friction.mu_static = 0.9, slip_ratio = 1" in shown.output
    assert "gear  static" in shown.output
    bad = invoke("show", out, "--where", "model.vertical_load=tyre")
    assert bad.exit_code == 2 and "it has gear, static" in bad.output
    figure = tmp_path / "p.png"
    plotted = invoke("plot", out, "--output", figure, "--where", "slip_ratio=1")
    assert plotted.exit_code == 0, plotted.output
    assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    too_many = invoke("plot", out, "--output", figure)
    assert too_many.exit_code == 2 and "4 axes vary" in too_many.output
