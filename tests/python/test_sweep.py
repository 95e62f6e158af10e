"""Parameter studies of the packaged FMUs on Dask (xtask/python/forearm_sweep).

1. a small closed-loop study on a two-worker LocalCluster (separate processes) equals the
   serial run in this process bit for bit, both workers took runs, and each unpacked and
   instantiated each FMU once for all its runs (fmi3Reset between them); two studies at once
   on one cluster keep their own FMU plugins; a random study whose draws repeat is refused
   for that reason; a loop's metrics are what numpy gives here from the columns of
   ``demo.closed_loop`` (the same loop, run on its own);
2. a run the FMU refuses is recorded with the FMU's message, and the other runs are kept;
   wrong FMUs (FMI 2, swapped, no zip) are refused before anything runs, and a study whose
   every run failed exits with status 1;
3. a re-run skips the runs done, also after the study was killed (SIGKILL) in the middle:
   the rows written as they came back are kept; ^C writes the rows waiting; failed runs are
   retried only when asked; a results folder of another study is refused;
4. the r sweep's gains are the LQR gains of an independent design: scipy's CARE solution
   for the A, B of ``cargo xtask linearization`` and each strategy's Q, R = r·diag(R1, R2);
   a sweep of the plant alone over the hand mass gives the Chapter V passive drops of
   ``reference_model.py`` (final angle, peak tendon strain);
5. ``--scheduler`` sends a study to a separately started ``dask scheduler`` and ``dask
   worker`` on 127.0.0.1, whose processes cannot import the package from this checkout: the
   runner ships its code and the FMUs' bytes, and the results equal the serial run. (The
   plots are drawn there and in 4; that they draw, and the Monte Carlo plot's settling band
   and title, are all these tests check of them.)
6. xtask/studies/monte_carlo_integral.toml, cut to 8 subjects and 1 s: integral action lowers
   the final error of the nominal controller for every subject with an operating point,
   unloaded and with 5 kg in the hand, and ``forearm_sweep.summary`` gives the figures of
   the same rows.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest
from distributed import Client, LocalCluster
from fmpy import read_model_description
from scipy.linalg import solve_continuous_are

import reference_model as rm
from conftest import REPO_ROOT

sys.path.insert(0, str(REPO_ROOT / "xtask" / "python"))
import demo  # noqa: E402
from forearm_sweep import __main__ as command_line  # noqa: E402
from forearm_sweep import plots, results, runner, sampling, study, summary, worker  # noqa: E402

pytestmark = pytest.mark.rust

#: Columns that say where and how fast a run went, not what it gave.
CIRCUMSTANCES = ("seconds", "worker")

LOOP = """
name = "small_loop"
[run]
kind = "loop"
duration = {duration}
[sampling]
method = "random"
samples = {samples}
seed = 5
[parameters]
strategy = {{ values = ["joint_position", "full_state"] }}
"forearm.mass" = {{ relative = 0.2 }}
"biceps.max_isometric_force" = {{ relative = 0.2 }}
"triceps.tendon_slack_length" = {{ relative = 0.05 }}
[results]
metrics = ["settling_time", "peak_tendon_strain", "peak_excitation", "final_error"]
outputs = ["elbow.angle", "K"]
"""

FAILING = """
name = "failing"
[run]
kind = "loop"
duration = 0.5
[parameters]
r = { values = [0.01, 0.0, 0.1] }
[results]
metrics = ["final_error"]
outputs = ["K"]
"""

GRID = """
name = "gains"
[run]
kind = "fmu"
fmu = "lqr"
duration = 0.0
[sampling]
method = "grid"
[parameters]
strategy = {{ values = {strategies} }}
r = {{ values = {r} }}
[results]
outputs = ["K"]
"""


@pytest.fixture(scope="module")
def fmus(plant_fmu, lqr_fmu) -> dict[str, Path]:
    return {"plant": plant_fmu, "lqr": lqr_fmu}


@pytest.fixture(scope="module")
def descriptions(fmus) -> dict:
    return {role: read_model_description(str(path)) for role, path in fmus.items()}


@pytest.fixture(scope="module")
def client():
    """Two worker processes of one thread each on this machine."""
    with LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address="127.0.0.1:0", silence_logs=40
    ) as cluster, Client(cluster) as c:
        yield c


def write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "study.toml"
    path.write_text(text)
    return path


def load(tmp_path: Path, descriptions, text: str) -> study.Study:
    return study.load(write(tmp_path, text), descriptions)


def table(summary: runner.Summary) -> dict[str, list]:
    return pq.read_table(summary.results).to_pydict()


def outcome(rows: dict[str, list]) -> dict[str, list]:
    """The results as exact values: floats by their bits (NaN included)."""
    columns = {}
    for name, values in rows.items():
        if name not in CIRCUMSTANCES:
            floats = all(isinstance(v, float) or v is None for v in values)
            columns[name] = [None if v is None else np.float64(v).view(np.int64).item() for v in values] if floats else values
    return columns


# --- 1. two workers equal the serial run ---------------------------------------------------------


def test_two_workers_equal_the_serial_run_bit_for_bit(tmp_path, fmus, descriptions, client):
    s = load(tmp_path, descriptions, LOOP.format(duration=1.0, samples=8))
    serial = runner.run_study(s, fmus, tmp_path / "serial")
    parallel = runner.run_study(s, fmus, tmp_path / "parallel", client=client, chunk_size=1)
    assert (serial.ran, serial.failed, parallel.ran, parallel.failed) == (8, 0, 8, 0)
    assert outcome(table(parallel)) == outcome(table(serial))
    assert len(set(table(parallel)["worker"])) == 2, "both workers must take runs"
    # Reuse: each worker unpacked and instantiated each FMU once, whatever its number of runs.
    assert len(parallel.pools) == 2
    assert sum(p["runs"] for p in parallel.pools.values()) == 8
    for pool in parallel.pools.values():
        assert pool["instantiations"] == {"plant": 1, "lqr": 1}
    assert serial.pools["serial"] == {"runs": 8, "instantiations": {"plant": 1, "lqr": 1}}
    # The runs differ from each other (the parameters reach the FMUs) and all settle.
    rows = table(serial)
    assert len(set(rows["final_error"])) == 8 and all(0 < t < 1.0 for t in rows["settling_time"])
    assert rows["strategy"] != [rows["strategy"][0]] * 8


def test_a_reset_instance_runs_as_a_new_one(tmp_path, fmus, descriptions):
    """The pool's fmi3Reset leaves nothing of the run before: a run after seven others on one
    instance gives what it gives on a new pool."""
    s = load(tmp_path, descriptions, LOOP.format(duration=1.0, samples=8))
    serial = runner.run_study(s, fmus, tmp_path / "all")
    pool = worker.FmuPool(runner.read_fmus(fmus))
    last = sampling.runs(s)[-1]
    try:
        fresh = pool.run(s.plan(), {"index": last.index, "id": last.id, "values": last.values}, "fresh")
    finally:
        pool.close()
    row = {name: values[-1] for name, values in table(serial).items()}
    for name in ("settling_time", "final_error", "peak(u1)", "elbow.angle", "K[1,1]"):
        assert np.float64(fresh[name]).tobytes() == np.float64(row[name]).tobytes(), name


def test_studies_at_once_on_one_cluster_keep_their_own_plugins(fmus, client):
    data = runner.read_fmus(fmus)
    with runner._installed(client, data) as first:
        with runner._installed(client, data) as second:
            assert first != second
        # The second study's end unregisters its plugin only.
        assert all(client.run(lambda dask_worker: first in dask_worker.plugins).values())


def test_a_random_study_of_discrete_values_is_refused_with_the_reason(tmp_path, fmus, descriptions):
    text = GRID.format(strategies='["joint_position", "full_state"]', r="[0.01]")
    s = load(tmp_path, descriptions, text.replace('method = "grid"', 'method = "random"\nsamples = 10\nseed = 5'))
    with pytest.raises(study.StudyError, match='8 of the 10 samples repeat .*discrete values.*method = "grid"'):
        runner.run_study(s, fmus, tmp_path / "out")


NOMINAL_LOOP = """
name = "nominal_loop"
[run]
kind = "loop"
duration = 3.0
step = 0.001
[parameters]
strategy = { value = "full_state" }
[results]
metrics = ["settling_time", "peak_tendon_strain", "peak_excitation", "final_error"]
outputs = ["x_op"]
"""


def test_the_loop_metrics_are_those_of_the_closed_loop_of_demo(tmp_path, fmus, descriptions):
    """A loop row's metrics from demo.closed_loop's columns (the same loop on new instances)
    by numpy here, θ_op the controller's x_op[1]. (demo records no triceps strain.)"""
    summary = runner.run_study(load(tmp_path, descriptions, NOMINAL_LOOP), fmus, tmp_path / "out")
    row = {name: values[0] for name, values in table(summary).items()}
    columns = {name: np.array(values) for name, values in demo.closed_loop(str(fmus["plant"]), str(fmus["lqr"])).items()}
    error = columns["elbow.angle"] - row["x_op[1]"]
    inside = np.abs(error) <= 0.02 * abs(error[0])
    settled = np.logical_and.accumulate(inside[::-1])[::-1]  # inside from there to the end
    assert settled[-1] and not settled[0]
    print(f"settles at {row['settling_time']} s, final error {row['final_error']:.3e} rad")
    assert row["settling_time"] == columns["time"][np.argmax(settled)]
    assert row["final_error"] == error[-1]
    assert row["peak(biceps.tendon_strain)"] == columns["biceps.tendon_strain"].max()
    # The u of every step: the last, computed at T, is never sent.
    assert (row["peak(u1)"], row["peak(u2)"]) == (columns["u1"][:-1].max(), columns["u2"][:-1].max())


# --- 2. failures ---------------------------------------------------------------------------------


def test_a_refused_run_is_recorded_and_the_others_kept(tmp_path, fmus, descriptions, client):
    """r = 0 is inside the range r declares, but no LQR design exists for it: the controller
    fails fmi3ExitInitializationMode with a message naming the weights."""
    s = load(tmp_path, descriptions, FAILING)
    summary = runner.run_study(s, fmus, tmp_path / "out", client=client, chunk_size=1)
    rows = table(summary)
    assert (summary.ran, summary.failed) == (3, 1)
    assert rows["r"] == [0.01, 0.0, 0.1]
    assert rows["status"] == ["ok", "failed", "ok"]
    assert "fmi3ExitInitializationMode" in rows["message"][1] and "r = 0" in rows["message"][1]
    assert rows["message"][0] == rows["message"][2] == ""
    assert rows["final_error"][1] is None and rows["K[1,1]"][1] is None
    assert all(np.isfinite([rows["final_error"][k], rows["K[1,1]"][k]]).all() for k in (0, 2))


#: Case -> the --plant and --lqr given (fixtures, or a file of this name that is no zip) and
#: the error expected.
WRONG_FMUS = {
    "FMI 2": (("plant_fmu2", "lqr_fmu2"), "--plant .*: an FMI 2.0 package of forearm_plant, not the FMI 3 forearm_plant.fmu"),
    "swapped": (("lqr_fmu", "plant_fmu"), "--lqr .*: an FMI 3.0 package of forearm_plant, not the FMI 3 forearm_lqr.fmu"),
    "not a zip": (("plant_fmu", "text.fmu"), "--lqr .*text.fmu: not an FMU"),
}


@pytest.mark.parametrize("case", WRONG_FMUS)
def test_wrong_fmus_are_refused_before_anything_runs(tmp_path, capsys, request, case):
    names, message = WRONG_FMUS[case]
    (tmp_path / "text.fmu").write_text("not a zip")
    plant, lqr = (tmp_path / n if n.endswith(".fmu") else request.getfixturevalue(n) for n in names)
    argv = [str(write(tmp_path, FAILING)), "--plant", str(plant), "--lqr", str(lqr), "--serial", "--out", str(tmp_path / "out")]
    assert command_line.main(argv) == 2
    assert re.search(message, capsys.readouterr().err)
    assert not (tmp_path / "out").exists()


def test_a_study_whose_every_run_failed_exits_with_an_error(tmp_path, capsys, fmus):
    path = write(tmp_path, FAILING.replace("[0.01, 0.0, 0.1]", "[0.0]"))
    argv = [str(path), "--plant", str(fmus["plant"]), "--lqr", str(fmus["lqr"]), "--serial", "--out", str(tmp_path / "out"),
            "--no-progress"]
    assert command_line.main(argv) == 1
    assert "every run of failing failed" in capsys.readouterr().err


# --- 3. resume -----------------------------------------------------------------------------------


def test_a_rerun_skips_what_is_done_and_a_grown_study_runs_only_the_new_runs(tmp_path, fmus, descriptions):
    first = load(tmp_path, descriptions, GRID.format(strategies='["full_state"]', r="[0.01, 0.0, 0.1]"))
    out = tmp_path / "out"
    done = runner.run_study(first, fmus, out)
    assert (done.ran, done.skipped, done.failed) == (3, 0, 1)
    again = runner.run_study(first, fmus, out)
    assert (again.ran, again.skipped) == (0, 3)
    retried = runner.run_study(first, fmus, out, retry_failed=True)
    assert (retried.ran, retried.skipped, retried.failed) == (1, 2, 1)
    grown = load(tmp_path, descriptions, GRID.format(strategies='["full_state", "joint_position"]', r="[0.01, 0.0, 0.1]"))
    summary = runner.run_study(grown, fmus, out)
    assert (summary.ran, summary.skipped) == (3, 3)
    rows = table(summary)
    assert rows["index"] == list(range(6))
    assert rows["strategy"] == ["full_state"] * 3 + ["joint_position"] * 3
    assert len(list((out / "parts").glob("part-*.parquet"))) == 1, "the parts are compacted"


#: The command line with rows written as each comes back (not at most every 5 s).
EVERY_ROW = "import sys; from forearm_sweep import __main__, results; results.FLUSH_SECONDS = 0; sys.exit(__main__.main(sys.argv[1:]))"


def test_a_killed_study_keeps_the_rows_written_and_resumes(tmp_path, fmus, descriptions):
    """SIGKILL (no handler, no finally) as soon as a part file is written: the resumed study
    skips exactly the rows the parts hold, runs the others and equals a run without a kill."""
    path = write(tmp_path, LOOP.format(duration=1.0, samples=30))
    out = tmp_path / "out"
    command = [sys.executable, "-c", EVERY_ROW, str(path), "--plant", str(fmus["plant"]), "--lqr", str(fmus["lqr"]),
               "--serial", "--out", str(out), "--no-progress"]
    process = subprocess.Popen(command, cwd=REPO_ROOT / "xtask" / "python", stdout=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 60
        while not list(out.glob("parts/part-*.parquet")) and process.poll() is None and time.monotonic() < deadline:
            time.sleep(0.01)
        process.kill()
    finally:
        process.wait(timeout=30)
    assert process.returncode == -9, "killed in the middle of the study"
    assert not (out / results.RESULTS).exists()
    written = sum(pq.read_metadata(part).num_rows for part in out.glob("parts/part-*.parquet"))
    s = study.load(path, descriptions)
    resumed = runner.run_study(s, fmus, out)
    print(f"killed after {written} of 30 rows were written")
    assert 0 < written < 30 and (resumed.skipped, resumed.ran) == (written, 30 - written)
    assert outcome(table(resumed)) == outcome(table(runner.run_study(s, fmus, tmp_path / "fresh")))


def test_an_interrupt_writes_the_rows_waiting(tmp_path, fmus, descriptions, monkeypatch):
    """^C (KeyboardInterrupt) in the middle of a study writes the rows done, none of which
    was written yet (the first write is due 5 s after the start)."""
    s = load(tmp_path, descriptions, GRID.format(strategies='["full_state"]', r="[0.01, 0.02, 0.05, 0.1, 0.2]"))
    original = worker.FmuPool.run
    calls = []

    def interrupted(self, plan, run, name):
        calls.append(run["id"])
        if len(calls) == 4:
            raise KeyboardInterrupt
        return original(self, plan, run, name)

    monkeypatch.setattr(worker.FmuPool, "run", interrupted)
    with pytest.raises(KeyboardInterrupt):
        runner.run_study(s, fmus, tmp_path / "out")
    monkeypatch.setattr(worker.FmuPool, "run", original)
    resumed = runner.run_study(s, fmus, tmp_path / "out")
    assert (resumed.skipped, resumed.ran) == (3, 2)
    complete = runner.run_study(s, fmus, tmp_path / "fresh")
    assert outcome(table(resumed)) == outcome(table(complete))


def test_results_of_another_study_are_refused(tmp_path, fmus, descriptions):
    out = tmp_path / "out"
    runner.run_study(load(tmp_path, descriptions, LOOP.format(duration=0.5, samples=2)), fmus, out)
    with pytest.raises(study.StudyError, match="another study or FMU build.*duration"):
        runner.run_study(load(tmp_path, descriptions, LOOP.format(duration=1.0, samples=2)), fmus, out)


# --- 4. the r sweep against an independent design ------------------------------------------------


def test_the_r_sweep_gains_are_scipys_lqr_design(tmp_path, fmus, descriptions, client, rust_linearization):
    r_values = [1e-3, 0.01, 0.3, 1.0]
    s = load(tmp_path, descriptions, GRID.format(strategies='["joint_position", "muscle_length", "full_state"]', r=r_values) + 'plot = "gains"\n')
    summary = runner.run_study(s, fmus, tmp_path / "out", client=client)
    rows = table(summary)
    plots.draw(s, summary.results, tmp_path / "gains.png")
    assert (tmp_path / "gains.png").stat().st_size > 10_000
    a, b = np.array(rust_linearization["A"]), np.array(rust_linearization["B"])
    starts = {v.name: float(v.start) for v in descriptions["lqr"].modelVariables if v.name in ("R1", "R2")}
    # States of size one (the Ft and fibre-velocity entries are 1e-4 of the θ entries).
    d = np.diag([1.0, 1.0, rm.BICEPS.max_force, rm.TRICEPS.max_force, rm.BICEPS.max_velocity, rm.TRICEPS.max_velocity, 1.0, 1.0])
    worst = 0.0
    for k, (strategy, r) in enumerate(zip(rows["strategy"], rows["r"])):
        q = np.array(rust_linearization["strategies"][strategy]["Q"])
        weights = r * np.diag([starts["R1"], starts["R2"]])
        a_s, b_s = np.linalg.solve(d, a @ d), np.linalg.solve(d, b)
        p = solve_continuous_are(a_s, b_s, d @ q @ d, weights)
        expected = np.linalg.solve(weights, b_s.T @ p)  # the gain on the scaled states
        gain = np.array([[rows[f"K[{i},{j}]"][k] for j in range(1, 9)] for i in (1, 2)]) @ d
        error = np.abs(gain - expected) / np.linalg.norm(expected, axis=1, keepdims=True)
        worst = max(worst, error.max())
    print(f"r sweep vs scipy CARE: max |ΔK|/|row| = {worst:.2e}")
    assert len(rows["r"]) == 12 and worst < 1e-7


PASSIVE = """
name = "passive"
[run]
kind = "fmu"
fmu = "plant"
duration = 3.0
[parameters]
initialization = { value = "rest_slack" }
hand_mass = { values = [0.0, 5.0] }
rtol = { value = 1e-10 }
atol = { value = 1e-12 }
[results]
outputs = ["elbow.angle"]
metrics = ["peak_tendon_strain"]
"""


def test_a_plant_sweep_over_the_hand_mass_gives_the_passive_drops(tmp_path, fmus, descriptions, client, reference):
    rows = table(runner.run_study(load(tmp_path, descriptions, PASSIVE), fmus, tmp_path / "out", client=client))
    t = np.arange(3001) * 1e-3
    for k, scenario in enumerate(("passive", "passive_5kg")):
        assert rm.SCENARIOS[scenario][:2] == (rows["hand_mass"][k], 0.0)  # θ0 = 0, the default
        expected = reference(scenario)
        angle = expected.states(t[-1:])[0, 0]
        strains = expected.tendon_strains(t).max(axis=0)
        print(f"{scenario}: θ(3 s) {rows['elbow.angle'][k]:.9f} vs {angle:.9f} rad; peak strains "
              f"{rows['peak(biceps.tendon_strain)'][k]:.6e}, {rows['peak(triceps.tendon_strain)'][k]:.6e} vs {strains}")
        assert abs(rows["elbow.angle"][k] - angle) < 1e-8
        assert abs(rows["peak(biceps.tendon_strain)"][k] - strains[0]) < 1e-8
        assert abs(rows["peak(triceps.tendon_strain)"][k] - strains[1]) < 1e-8
    assert rows["peak(biceps.tendon_strain)"][1] > rows["peak(biceps.tendon_strain)"][0] > 0


def test_the_monte_carlo_plot_names_the_studys_band_and_not_dask(tmp_path, fmus, descriptions, monkeypatch):
    s = load(tmp_path, descriptions, LOOP.format(duration=0.5, samples=4) + 'settling_band = 0.05\nplot = "monte_carlo"\n')
    summary = runner.run_study(s, fmus, tmp_path / "serial")
    figures = []
    monkeypatch.setattr(plots.plt, "close", figures.append)
    plots.draw(s, summary.results, tmp_path / "mc.png")
    (figure,) = figures
    assert "Dask" not in figure.get_suptitle()
    assert figure.axes[0].get_title().startswith("settling time (s), 5 % band\n")


# --- 5. an existing cluster ----------------------------------------------------------------------


def test_a_cluster_without_workers_is_an_error_not_a_hang(tmp_path, fmus, descriptions, monkeypatch):
    monkeypatch.setattr(runner, "WORKER_TIMEOUT", 0.5)
    with LocalCluster(n_workers=0, processes=False, dashboard_address="127.0.0.1:0") as cluster, Client(cluster) as empty:
        with pytest.raises(study.StudyError, match="no worker joined the Dask cluster at .* in 0.5 s"):
            runner.run_study(load(tmp_path, descriptions, LOOP.format(duration=0.5, samples=2)), fmus, tmp_path / "out", client=empty)


def test_the_scheduler_option_runs_on_a_separate_cluster(tmp_path, fmus, descriptions):
    dask = Path(sys.executable).parent / "dask"
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    scheduler_file = tmp_path / "scheduler.json"
    common = dict(cwd=tmp_path, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    processes = [subprocess.Popen(
        [str(dask), "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
         "--scheduler-file", str(scheduler_file)], **common)]
    try:
        deadline = time.monotonic() + 30
        while not scheduler_file.exists() and time.monotonic() < deadline:
            time.sleep(0.1)
        address = json.loads(scheduler_file.read_text())["address"]
        assert address.startswith("tcp://127.0.0.1:")
        processes.append(subprocess.Popen(
            [str(dask), "worker", address, "--nthreads", "2", "--no-dashboard",
             "--local-directory", str(tmp_path / "worker")], **common))
        path = write(tmp_path, LOOP.format(duration=0.5, samples=4) + 'plot = "monte_carlo"\n')
        command = [sys.executable, "-m", "forearm_sweep", str(path), "--plant", str(fmus["plant"]),
                   "--lqr", str(fmus["lqr"]), "--scheduler", address, "--out", str(tmp_path / "remote"),
                   "--no-progress"]
        done = subprocess.run(command, cwd=REPO_ROOT / "xtask" / "python", capture_output=True, text=True, timeout=120)
        assert done.returncode == 0, done.stderr
        assert "4 run now (0 failed)" in done.stdout
        assert (tmp_path / "remote" / "small_loop.png").stat().st_size > 10_000
    finally:
        for process in reversed(processes):
            process.terminate()
            process.wait(timeout=30)
    remote = pq.read_table(tmp_path / "remote" / results.RESULTS).to_pydict()
    assert len(set(remote["worker"])) == 1 and remote["worker"][0].startswith("tcp://127.0.0.1:")
    serial = runner.run_study(study.load(path, descriptions), fmus, tmp_path / "serial")
    assert outcome(remote) == outcome(table(serial))


# --- 6. integral action over the Monte Carlo subjects ---------------------------------------------


def test_integral_action_lowers_the_final_error_of_the_nominal_controller(tmp_path, fmus, descriptions):
    """xtask/studies/monte_carlo_integral.toml cut to its first 8 subjects and 1 s: with one
    controller designed on the nominal arm, every subject that has an operating point at θ = 0
    (the plant's equilibrium initialization, monte_carlo_operating_points.toml) ends nearer θ_op
    with integral action than without, unloaded and with the 5 kg hand mass the controller does
    not know of; a subject whose biceps fibre leaves its force–length range under the load
    (the plant warns: no active force, the forearm falls whatever the law) is left out, and
    there are few of them."""
    shipped = (REPO_ROOT / "xtask" / "studies" / "monte_carlo_integral.toml").read_text()
    cut = shipped.replace("samples = 400", "samples = 8").replace("duration = 3.0", "duration = 1.0")
    assert cut.count("samples = 8") == cut.count("duration = 1.0") == 1
    rows = table(runner.run_study(load(tmp_path, descriptions, cut), fmus, tmp_path / "loop"))
    points = (REPO_ROOT / "xtask" / "studies" / "monte_carlo_operating_points.toml").read_text()
    held = table(runner.run_study(load(tmp_path, descriptions, points.replace("samples = 400", "samples = 8")), fmus,
                                  tmp_path / "points"))
    has_point = {(k // 2, held["hand_mass"][k]) for k in range(16) if held["status"][k] == "ok"}
    assert rows["status"] == ["ok"] * 32
    final, falls = {}, set()
    for k in range(32):
        key = (k // 4, rows["hand_mass"][k])
        final[key, rows["integral_action"][k]] = abs(rows["final_error"][k])
        if rows["integral_action"][k] and "left the force–length range" in rows["warnings"][k]:
            falls.add(key)
    compared = sorted(has_point - falls)
    for subject, hand_mass in compared:
        without, with_ = final[(subject, hand_mass), False], final[(subject, hand_mass), True]
        print(f"subject {subject}, hand mass {hand_mass} kg: |θ(T) − θ_op| {without:.3e} rad without, {with_:.3e} with")
        assert with_ < without, (subject, hand_mass)
    print(f"left out: {sorted(falls)} (the biceps fibre left its force–length range)")
    assert len(falls) <= 2 and len(compared) >= 12
    # forearm_sweep.summary pairs the same runs: its figures are those of the rows here.
    records = summary.compare(tmp_path / "loop", "integral_action", tmp_path / "points")
    for record in records:
        hand_mass, law = record["group"]["hand_mass"], record["integral_action"]
        subjects = sorted(s for s, m in has_point if m == hand_mass)
        assert (record["subjects"], record["no_operating_point"]) == (len(subjects), 8 - len(subjects))
        error = np.degrees([final[(s, hand_mass), law] for s in subjects])
        assert record["final_error_deg"]["median"] == pytest.approx(np.median(error), rel=1e-12)
        if law:
            overshoot = {(k // 4, rows["integral_action"][k]): rows["overshoot"][k] for k in range(32)
                         if rows["hand_mass"][k] == hand_mass}
            worse = sum(overshoot[s, True] > overshoot[s, False] + summary.OVERSHOOT_TOLERANCE for s in subjects)
            assert (record["compared"], record["worse_overshoot"]) == (len(subjects), worse)
