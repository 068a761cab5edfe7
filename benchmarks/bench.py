"""`make bench`: per-landing cost of each way to run the model, in one run.

Measures, on this machine and in this one process (or its children):
(a) scipy solve_ivp RK45 on the same model (the test oracle's right-hand side),
(b) the one-landing kernel, (c) the batched kernel on one core, by width,
(c) also from numba's cache when the prebuilt module is in use (core.aot),
(d) `spinup sweep` end to end with 1 and 2 workers, (e) the same sweep on a
Dask LocalCluster of 2 worker processes (when Dask is installed), plus the
cold compile and CLI start-up. Writes results/BENCHMARKS.md. A benchmark, not a test: nothing
here asserts a time.
"""

import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numba
import numpy as np
import scipy
from scipy.integrate import solve_ivp

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))

import spinup_cli  # noqa: E402
from spinup_cli.config.load import parse_config  # noqa: E402
from spinup_cli.core import aot  # noqa: E402
from spinup_cli.core.dopri import integrate_landing  # noqa: E402
from spinup_cli.design import design_of  # noqa: E402
from spinup_cli.design.grid import Grid  # noqa: E402
from spinup_cli.solve.points import Problem, solve_points  # noqa: E402

import oracle  # noqa: E402

NO_ABORT = np.zeros(1, dtype=np.int64)  # the kernels' abort flag, never set here
SWEEP_POINTS = int(os.environ.get("SPINUP_BENCH_POINTS", "100000"))
SPINUP = [str(ROOT / ".venv/bin/spinup")]
# A git revision whose batched kernel is timed beside this tree's (e.g. the
# commit before a kernel change): `SPINUP_BENCH_AGAINST=HEAD~1 make bench`.
AGAINST = os.environ.get("SPINUP_BENCH_AGAINST")


def best_of(repeats, fn):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def scipy_rk45():
    rhs, _, y0 = oracle.model(1.0, 75.6, 2.0)
    return best_of(
        3,
        lambda: solve_ivp(rhs, (0, 2), y0, method="RK45", rtol=1e-3, atol=1e-3, max_step=1e-3),
    )


def one_landing(problem):
    omega0 = 0.0
    integrate_landing(problem.model, problem.solver, 75.6, 2.0, omega0, False, NO_ABORT)
    n = 200
    return (
        best_of(
            3,
            lambda: [
                integrate_landing(problem.model, problem.solver, 75.6, 2.0, omega0, False, NO_ABORT)
                for _ in range(n)
            ],
        )
        / n
    )


def batched(problem, grid, width):
    points = grid.points()
    solve_points(problem, {name: a[:8] for name, a in points.items()}, width=width)
    return best_of(3, lambda: solve_points(problem, points, width=width)) / grid.size


KERNEL_CHILD = """
import sys
sys.path.insert(0, {bench!r})
import bench
print(bench.kernel_in_process({text!r}))
"""


def kernel_in_child(text, **env_changes):
    """:func:`kernel_in_process` in a child process with these environment variables."""
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_CPU_FEATURES"}
    code = KERNEL_CHILD.format(bench=str(ROOT / "benchmarks"), text=text)
    done = subprocess.run(
        [sys.executable, "-c", code],
        env={**env, **env_changes},
        check=True,
        capture_output=True,
        text=True,
    )
    return float(done.stdout.split()[-1])


def against(revision, text, rounds=3):
    """Per-landing seconds of the batched kernel of this tree and of ``revision``'s
    (its src/ from git), in alternating child processes: ``(this, that)``."""
    with tempfile.TemporaryDirectory() as tmp:
        archive = subprocess.run(
            ["git", "archive", revision, "src"], cwd=ROOT, check=True, capture_output=True
        ).stdout
        subprocess.run(["tar", "-x", "-C", tmp], input=archive, check=True)
        theirs = {"PYTHONPATH": str(Path(tmp) / "src")}  # before the editable install
        kernel_in_child(text, **theirs)  # compiles and builds theirs, once
        ours_times, their_times = [], []
        for _ in range(rounds):
            ours_times.append(kernel_in_child(text))
            their_times.append(kernel_in_child(text, **theirs))
    return min(ours_times), min(their_times)


def kernel_in_process(text):
    """Per-landing seconds of the batched kernel, width 64, on a config's grid, here."""
    paper = parse_config(text)
    return batched(Problem.from_config(paper), Grid.from_config(paper), 64)


_BARRIER = {}


def _keep_barrier(barrier):
    _BARRIER["barrier"] = barrier


def _kernel_after_barrier(text, repeats):
    """Seconds for ``repeats`` passes of the batched kernel over a config's grid,
    timed from a barrier that every process of the pool reaches first."""
    paper = parse_config(text)
    problem, grid = Problem.from_config(paper), Grid.from_config(paper)
    points = grid.points()
    solve_points(problem, {name: a[:8] for name, a in points.items()})
    _BARRIER["barrier"].wait()
    start = time.perf_counter()
    for _ in range(repeats):
        solve_points(problem, points)
    return time.perf_counter() - start, repeats * grid.size


def kernel_in_processes(text, processes, repeats=5):
    """Aggregate per-landing seconds of the batched kernel in `processes` at once.

    No sweep around it: what the machine's cores give to several processes,
    which bounds what `spinup sweep` can reach with that many workers. The
    processes start together at a barrier, and the slowest one's time counts.
    """
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    context = multiprocessing.get_context("spawn")
    barrier = context.Barrier(processes)
    with ProcessPoolExecutor(
        processes, mp_context=context, initializer=_keep_barrier, initargs=(barrier,)
    ) as pool:
        runs = list(pool.map(_kernel_after_barrier, [text] * processes, [repeats] * processes))
    return max(seconds for seconds, _ in runs) / sum(landings for _, landings in runs)


def vector_width():
    features = numba.config.CPU_FEATURES or ""
    return "512-bit (AVX-512)" if features.endswith("-prefer-256-bit") else "LLVM's default"


def run(args, env=None):
    return run_output(args, env)[0]


def run_output(args, env=None):
    """Seconds `spinup ARGS` took, and what it printed on stdout."""
    start = time.perf_counter()
    done = subprocess.run(SPINUP + args, check=True, capture_output=True, env=env, text=True)
    return time.perf_counter() - start, done.stdout


SWEEP_REPEATS = 5
# What `spinup sweep` imports before its first landing, the prebuilt kernel's loader included.
SWEEP_IMPORTS = "import click, numpy, pydantic, pyarrow.parquet, tqdm, llvmlite.binding"


def timed_sweeps(config, folder, worker_counts):
    """Median seconds of `spinup sweep` per worker count: end to end, and inside.

    The counts alternate, run after run, so that a change in the machine's
    speed (these VMs' swing by up to 1.8x) reaches each of them alike. Inside:
    the sweep's own wall time from its summary line, which starts after the
    interpreter has started and imported the command's modules.
    """
    outside = {w: [] for w in worker_counts}
    inside = {w: [] for w in worker_counts}
    for _ in range(SWEEP_REPEATS):
        for workers in worker_counts:
            out = Path(folder) / f"w{workers}.parquet"
            args = ["sweep", str(config), "--output", str(out), "--workers", str(workers)]
            start = time.perf_counter()
            done = subprocess.run(
                SPINUP + args + ["--force"], check=True, capture_output=True, text=True
            )
            outside[workers].append(time.perf_counter() - start)
            summary = done.stderr.strip().splitlines()[-1]
            inside[workers].append(float(re.search(r", ([0-9.]+) s, ", summary).group(1)))
    return (
        {w: statistics.median(t) for w, t in outside.items()},
        {w: statistics.median(t) for w, t in inside.items()},
    )


def timed_pair(grid, campaign, folder, repeats=3):
    """Median seconds of `spinup sweep` (2 workers) of a grid and a campaign, in turns."""
    times = {grid: [], campaign: []}
    for _ in range(repeats):
        for config in times:
            out = Path(folder) / f"{config.stem}.parquet"
            args = ["sweep", str(config), "--output", str(out), "--force", "--quiet"]
            times[config].append(run(args))
    return statistics.median(times[grid]), statistics.median(times[campaign])


def tree_memory(pid):
    """Bytes of process ``pid`` and its descendants (Linux /proc): the tree's, and the largest.

    Proportional set sizes: a page that forked workers share with their parent
    counts once in all, not once per process as resident sizes would.
    """
    children = {}
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            ppid = int(stat.read_text().rsplit(")", 1)[1].split()[1])
        except (OSError, IndexError, ValueError):
            continue
        children.setdefault(ppid, []).append(int(stat.parent.name))
    sizes, todo = [], [pid]
    while todo:
        current = todo.pop()
        todo += children.get(current, [])
        try:
            rollup = Path(f"/proc/{current}/smaps_rollup").read_text()
        except OSError:
            continue
        for line in rollup.splitlines():
            if line.startswith("Pss:"):
                sizes.append(int(line.split()[1]) * 1024)
    return sum(sizes), max(sizes, default=0)


def large_sweep(folder):
    """`spinup sweep configs/large.toml` (10^6 points, 2 workers): seconds, peak bytes.

    The peaks (whole process tree, largest process; proportional set sizes)
    are sampled every 0.2 s.
    """
    out = Path(folder) / "large.parquet"
    args = ["sweep", str(ROOT / "configs/large.toml"), "--output", str(out), "--quiet"]
    start = time.perf_counter()
    proc = subprocess.Popen(SPINUP + args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    tree = largest = 0
    while proc.poll() is None:
        total, one = tree_memory(proc.pid)
        tree, largest = max(tree, total), max(largest, one)
        time.sleep(0.2)
    elapsed = time.perf_counter() - start
    if proc.returncode != 0:
        raise RuntimeError(f"large sweep failed: {proc.stderr.read().decode()}")
    return elapsed, tree, largest


def dask_sweep(config, out):
    """Seconds for `spinup sweep --scheduler` on a running 2-process LocalCluster."""
    try:
        from distributed import LocalCluster
    except ImportError:
        return None
    with LocalCluster(
        n_workers=2, threads_per_worker=1, host="127.0.0.1", dashboard_address=None
    ) as cluster:
        return run(
            ["sweep", str(config), "--output", str(out), "--scheduler", cluster.scheduler_address]
            + ["--quiet"]
        )


PARAMETER_POINTS = 4096
# The same landings (a static wheel at 75.6 m/s and 2 m/s; at these settings
# every one takes its 2000 steps of max_step), the mass given two ways: one
# value for the whole grid, or a parameter axis, fastest, so that every lane
# of every batch has a mass of its own (the per-lane kernel, solve/kernels.py). And
# a campaign of static wheels whose three parameter inputs differ in every lane.
FIXED_MASS = f"[sweep]\nslip_ratio = {{ start = 0.9, stop = 1.0, num = {PARAMETER_POINTS} }}\n"
MASS_AXIS = (
    "[sweep]\nslip_ratio = 1.0\n"
    f'"aircraft.mass" = {{ start = 2.0e5, stop = 2.95743e5, num = {PARAMETER_POINTS} }}\n'
)
THREE_INPUTS = (
    f"[campaign]\nlandings = {PARAMETER_POINTS}\nseed = 1\n[campaign.inputs]\n"
    '"aircraft.mass" = { distribution = "uniform", min = 2.0e5, max = 2.95743e5 }\n'
    '"friction.sigma0" = { distribution = "uniform", min = 0.5, max = 2.0 }\n'
    '"tire.vertical_stiffness" = { distribution = "uniform", min = 1.5e6, max = 1.9e6 }\n'
)

# FIXED_MASS's landings on an oleo-pneumatic strut: tests/solve/test_oleo.py's
# strut for the baseline's four main struts together (not a sourced one).
OLEO = FIXED_MASS + (
    '[strut]\nmodel = "oleo"\nstroke = 0.6\npneumatic_area = 0.28\n'
    "extended_pressure = 5.0e6\nair_volume = 0.21\npolytropic_exponent = 1.1\n"
    "oil_density = 850.0\nhydraulic_area = 0.25\norifice_area = 0.004\n"
    "discharge_coefficient = 0.7\n"
)


def parameter_costs(repeats=5):
    """Per-landing seconds of the batched kernel (width 64, one core), in turns:
    ``(without parameter axes, every lane a mass of its own, a campaign of
    three parameter inputs, their steps, the grid on the oleo strut, its steps)``."""
    timed = {}
    for text in (FIXED_MASS, MASS_AXIS, THREE_INPUTS, OLEO):
        config = parse_config(text)
        problem, grid = Problem.from_config(config), design_of(config)
        points = grid.points()
        steps = solve_points(problem, points)["steps"].mean()  # compiles, if need be
        timed[text] = (problem, points, steps, [])
    for _ in range(repeats):
        for problem, points, _, times in timed.values():
            start = time.perf_counter()
            solve_points(problem, points)
            times.append((time.perf_counter() - start) / PARAMETER_POINTS)
    texts = (FIXED_MASS, MASS_AXIS, THREE_INPUTS)
    fixed, axis, campaign = (min(timed[t][3]) for t in texts)
    return (
        fixed,
        axis,
        campaign,
        *(timed[t][2] for t in texts),
        min(timed[OLEO][3]),
        timed[OLEO][2],
    )


def campaign_config(folder, landings):
    """configs/campaign.toml's inputs, ``landings`` of them, no compare key."""
    text = (ROOT / "configs/campaign.toml").read_text()
    text = text.replace("landings = 20000", f"landings = {landings}")
    text = text[: text.index("[campaign.compare]")]
    path = Path(folder) / "campaign.toml"
    path.write_text(text)
    return path


def sweep_config(folder, points):
    side = round(points**0.5)
    path = Path(folder) / "bench.toml"
    path.write_text(
        f"[sweep]\nslip_ratio = {{ start = 0.0, stop = 1.0, num = {side} }}\n"
        f"touchdown_speed = {{ start = 60.0, stop = 100.0, num = {side} }}\n"
    )
    return path, side * side


def main():
    paper_text = (
        "[sweep]\nslip_ratio = { start = 0.0, stop = 1.0, num = 40 }\n"
        "touchdown_speed = { start = 70.0, stop = 90.0, num = 50 }\n"
    )
    paper = parse_config(paper_text)
    problem, grid = Problem.from_config(paper), Grid.from_config(paper)
    rows = []
    t_scipy = scipy_rk45()
    rows.append(("(a) scipy solve_ivp RK45, one landing", t_scipy))
    t_one = one_landing(problem)
    rows.append(("(b) one-landing kernel", t_one))
    widths = {w: batched(problem, grid, w) for w in (1, 4, 8, 16, 32, 64, 128)}
    for w, t in widths.items():
        rows.append((f"(c) batched kernel, one core, width {w}", t))
    # One process and two, timed alike (from a barrier, 5 passes each), in turns.
    alone, together = [], []
    for _ in range(2):
        alone.append(kernel_in_processes(paper_text, 1))
        together.append(kernel_in_processes(paper_text, 2))
    alone, together = min(alone), min(together)
    rows.append(("(c) batched kernel, width 64, 1 process timed like the next row", alone))
    rows.append(("(c) batched kernel, width 64, in 2 processes at once (aggregate)", together))
    if vector_width() != "LLVM's default":
        narrow = kernel_in_child(paper_text, SPINUP_PREFER_512_BIT="0")
        rows.append(("(c) batched kernel, width 64, 256-bit vectors (LLVM's default)", narrow))
    (
        fixed_mass,
        mass_axis,
        campaign_lanes,
        fixed_steps,
        axis_steps,
        campaign_steps,
        oleo,
        oleo_steps,
    ) = parameter_costs()
    rows.append(("(f) batched kernel, width 64, static wheels, one mass", fixed_mass))
    rows.append(("(f) the same, aircraft.mass a parameter axis, every lane its own", mass_axis))
    rows.append(("(f) a campaign of three parameter inputs, every lane its own", campaign_lanes))
    rows.append(("(f) the grid of one mass on the oleo-pneumatic strut", oleo))
    compared = against(AGAINST, paper_text) if AGAINST else None
    if compared:
        rows.append(
            ("(g) batched kernel, width 64, this tree (child processes, in turns)", compared[0])
        )
        rows.append((f"(g) the same, the tree of {AGAINST}", compared[1]))
    if aot.status() == "built":
        jitted = kernel_in_child(paper_text, SPINUP_AOT="0")
        rows.append(("(c) batched kernel, width 64, from numba's cache (SPINUP_AOT=0)", jitted))

    with tempfile.TemporaryDirectory() as tmp:
        config, points = sweep_config(tmp, SWEEP_POINTS)
        sweeps, inside = timed_sweeps(config, tmp, (1, 2))
        campaign = campaign_config(tmp, points)
        grid_vs_campaign = timed_pair(config, campaign, tmp)
        for workers, t in sweeps.items():
            rows.append((f"(d) spinup sweep, {points} points, {workers} worker(s)", t / points))
        on_dask = dask_sweep(config, Path(tmp) / "dask.parquet")
        if on_dask is not None:
            rows.append((f"(e) spinup sweep, {points} points, LocalCluster of 2", on_dask / points))
            same = (Path(tmp) / "dask.parquet").read_bytes() == (
                Path(tmp) / "w2.parquet"
            ).read_bytes()
        large, large_tree, large_one = large_sweep(tmp)
        cold_env = dict(os.environ, SPINUP_CACHE_DIR=str(Path(tmp) / "cold-cache"))
        table3 = ["sweep", str(ROOT / "configs/table3.toml"), "--force", "--quiet"]
        table3 += ["--output", str(Path(tmp) / "table3.parquet")]
        cold_compile, compile_output = run_output(["compile"], env=cold_env)
        peaks = [float(m) for m in re.findall(r"peak memory (\d+) MiB", compile_output)]
        after_sweep = run(table3, env=cold_env)
        after_run = run(["run", str(ROOT / "configs/baseline.toml")], env=cold_env)
        warm_sweep = best_of(3, lambda: run(table3))
        jit_sweep = best_of(3, lambda: run(table3, env=dict(os.environ, SPINUP_AOT="0")))
        imports = best_of(3, lambda: subprocess.run([sys.executable, "-c", SWEEP_IMPORTS]))
        helps = best_of(3, lambda: run(["--help"]))
        check = best_of(3, lambda: run(["check", str(ROOT / "configs/table3.toml")]))

    best_width = min(widths, key=widths.get)
    t_batch = widths[best_width]
    lines = [
        "# Benchmarks",
        "",
        "Made by `make bench` (benchmarks/bench.py) in one run on one machine; per-landing",
        "times at the paper's solver settings (adaptive Dormand-Prince, 2 s, max_step 1e-3,",
        "rtol = atol = 1e-3); kernels best of 3, sweeps the median of 5. Regenerate rather",
        "than edit.",
        "",
        f"- machine: {platform.processor() or platform.machine()}, {_cpu_model()}, "
        f"{os.cpu_count()} cores, {platform.system()} {platform.release()}",
        f"- versions: Python {platform.python_version()}, numpy {np.__version__}, "
        f"numba {numba.__version__}, scipy {scipy.__version__}, spinup {spinup_cli.__version__}",
        f"- vectors: {vector_width()} (spinup_cli.core._jit.prefer_512_bit_vectors)",
        f"- batched kernel: the prebuilt module (spinup_cli.core.aot, {aot.status()}) "
        "unless a row says numba's cache",
        "",
        "| what | per landing | vs scipy |",
        "|---|---|---|",
    ]
    for name, t in rows:
        lines.append(f"| {name} | {t * 1e3:.4f} ms | {t_scipy / t:.0f}x |")
    lines += [
        "",
        "Ratios:",
        f"- batched kernel (width {best_width}) over scipy RK45, one core: "
        f"{t_scipy / t_batch:.0f}x",
        f"- batched kernel over the one-landing kernel: {t_one / t_batch:.2f}x",
        f"- a parameter axis fastest (aircraft.mass, every lane of a batch its own, "
        f"{PARAMETER_POINTS} landings) over one mass for the grid: "
        f"{mass_axis / fixed_mass:.3f}x per landing ({axis_steps:.0f} and {fixed_steps:.0f} "
        "steps a landing; best of 5 alternating passes)",
        f"- a campaign of static wheels whose mass, sigma0 and tire stiffness differ in "
        f"every lane over one mass for the grid: {campaign_lanes / fixed_mass:.3f}x per "
        f"landing ({campaign_steps:.0f} steps a landing; the same passes)",
        f"- the grid of one mass on the oleo-pneumatic strut (its air spring's power "
        f"is a call to libm's pow for every lane and stage) over the linear strut: "
        f"{oleo / fixed_mass:.3f}x per landing ({oleo_steps:.0f} steps a landing; the "
        "same passes)",
        *(
            [
                f"- this tree's batched kernel over {AGAINST}'s: {compared[0] / compared[1]:.3f}x "
                "per landing (best of 3 alternating child processes each)"
            ]
            if compared
            else []
        ),
        f"- the bare kernel in 2 processes at once over 1 process: "
        f"{alone / together:.2f}x (what the 2 cores give the bare kernel)",
        f"- `spinup sweep`, 2 workers over 1 worker, end to end: {sweeps[1] / sweeps[2]:.2f}x "
        f"({points} points: {sweeps[1]:.2f} s and {sweeps[2]:.2f} s, medians of "
        f"{SWEEP_REPEATS} alternating runs)",
        f"- the same, by the rate the sweep reports (its own wall time, from after the "
        f"interpreter's start and imports): {inside[1] / inside[2]:.2f}x "
        f"({inside[1]:.1f} s and {inside[2]:.1f} s)",
        *(
            [
                f"- the same sweep on a Dask LocalCluster of 2 worker processes (1 thread "
                f"each, started beforehand): {on_dask:.1f} s end to end, "
                f"{sweeps[2] / on_dask:.2f}x the local 2-worker rate; file "
                f"{'identical' if same else 'DIFFERENT'} to the local one"
            ]
            if on_dask is not None
            else ["- Dask not installed: no LocalCluster row"]
        ),
        f"- a campaign of {points} sampled landings (configs/campaign.toml's inputs, no "
        f"compare key), 2 workers, over the grid sweep of as many points: "
        f"{grid_vs_campaign[1] / grid_vs_campaign[0]:.3f}x per landing "
        f"({grid_vs_campaign[1]:.2f} s and {grid_vs_campaign[0]:.2f} s, medians of 3 "
        "alternating runs)",
        f"- `spinup sweep configs/large.toml` (1 000 000 points, 2 workers): {large:.1f} s "
        f"end to end, {1e6 / large:.0f} landings/s; peak memory {large_tree / 2**20:.0f} MiB "
        f"for the whole process tree, {large_one / 2**20:.0f} MiB its largest process "
        "(proportional set sizes, sampled every 0.2 s)",
        "",
        "Start-up:",
        f"- `spinup compile` with an empty kernel cache (numba compiles the six kernels, "
        f"two at a time, and the prebuilt modules are built): {cold_compile:.1f} s; "
        f"peak memory of a build process {max(peaks, default=0):.0f} MiB",
        f"- after it, the first `spinup sweep configs/table3.toml`: {after_sweep:.2f} s, and "
        f"`spinup run configs/baseline.toml`: {after_run:.2f} s (nothing compiled)",
        f"- warm, the same sweep: {warm_sweep:.2f} s with the prebuilt module "
        f"({aot.status()}), {jit_sweep:.2f} s from numba's cache (SPINUP_AOT=0); "
        f"importing its dependencies (`{SWEEP_IMPORTS}`): {imports:.2f} s",
        f"- `spinup --help`: {helps:.2f} s; `spinup check configs/table3.toml`: {check:.2f} s "
        "(neither imports numba)",
        "",
    ]
    out = ROOT / "results/BENCHMARKS.md"
    out.write_text("\n".join(lines))
    print("\n".join(lines))


def _cpu_model():
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown CPU"


if __name__ == "__main__":
    main()
