"""The compiled master (``forearm_master``, xtask/pymaster) against fmpy, the reference.

1. The closed loop of ``forearm_master.closed_loop`` is ``demo.couple``'s bit for bit: every
   recorded column at every communication point, for the nominal subject and for Monte Carlo
   subjects with their parameters set.
2. Result rows: all 400 subjects of xtask/studies/monte_carlo.toml run through the compiled
   pool; the fmpy pool runs again a selection of them, taken from what the compiled master
   gave: subjects that failed (no operating point: the controller refuses the design), subjects
   whose run warned, and plain ones. Every column but the run's seconds and worker is equal
   bit for bit, the failure messages and warnings included. A study of the plant alone (the
   hand-mass drops) and one of the controller alone (the gains over r, r = 0 refused) give the
   same rows under both masters.
3. The module's own behaviour: an FMU from its .fmu or its unpacked folder; a refused call
   raises FMICallException, fmpy's sentence followed by the instance and the FMU's reason,
   with fmpy's attributes; a freed instance, a file that is no FMU, an FMI 2 FMU, lengths that
   do not match, durations and steps a run cannot take, rows beyond memory and one instance
   passed as both FMUs raise Python errors that say which; the GIL is released while a loop
   runs (another thread runs meanwhile), and a signal handler's exception stops a run (the
   instance is the run's alone meanwhile).

The suite (``cargo xtask test``) sets FOREARM_MASTER_REQUIRED, as CI sets CI: then a missing
module fails the file instead of skipping it.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
import time
import zipfile

import numpy as np
import pyarrow.parquet as pq
import pytest
from fmpy import read_model_description

from conftest import REPO_ROOT

sys.path.insert(0, str(REPO_ROOT / "xtask" / "python"))
import demo  # noqa: E402
from forearm_sweep import runner, sampling, study, worker  # noqa: E402
from fmu_variables import Variables  # noqa: E402

if os.environ.get("FOREARM_MASTER_REQUIRED") or os.environ.get("CI"):
    import forearm_master  # noqa: E402  (built by the suite: missing is a failure)
else:
    forearm_master = pytest.importorskip(
        "forearm_master", reason="the compiled master is built into .venv by cargo xtask test (maturin develop)"
    )

pytestmark = pytest.mark.rust

MONTE_CARLO = REPO_ROOT / "xtask" / "studies" / "monte_carlo.toml"
#: Columns that say where and how fast a run went, not what it gave.
CIRCUMSTANCES = ("seconds", "worker")

DROPS = """
name = "drops"
[run]
kind = "fmu"
fmu = "plant"
duration = 0.5
[sampling]
method = "grid"
[parameters]
hand_mass = { values = [0.0, 2.0, 5.0] }
[results]
outputs = ["elbow.angle", "biceps.tendon_force"]
metrics = ["peak_tendon_strain"]
"""

GAINS = """
name = "gains"
[run]
kind = "fmu"
fmu = "lqr"
duration = 0.0
[sampling]
method = "grid"
[parameters]
strategy = { values = ["joint_position", "full_state"] }
r = { values = [0.0, 0.01, 0.3] }
[results]
outputs = ["K"]
"""


@pytest.fixture(scope="module")
def fmus(plant_fmu, lqr_fmu) -> dict:
    return {"plant": plant_fmu, "lqr": lqr_fmu}


@pytest.fixture(scope="module")
def descriptions(fmus) -> dict:
    return {role: read_model_description(str(path)) for role, path in fmus.items()}


@pytest.fixture(scope="module")
def monte_carlo(descriptions) -> study.Study:
    return study.load(MONTE_CARLO, descriptions)


def bits(value):
    """A value as exact data: a float (numpy's too) by its bits, NaN included."""
    if isinstance(value, (float, np.floating)):
        return np.float64(value).view(np.int64).item()
    return value


def exact(row: dict) -> dict:
    return {name: bits(v) for name, v in row.items() if name not in CIRCUMSTANCES}


def spec(run: sampling.Run) -> dict:
    return {"index": run.index, "id": run.id, "values": run.values}


def pools(fmus):
    data = runner.read_fmus(fmus)
    return worker.FmuPool(data, "compiled"), worker.FmuPool(data, "fmpy")


# --- 1. trajectories ----------------------------------------------------------------------------


def test_the_closed_loop_is_demo_couple_bit_for_bit(fmus, monte_carlo):
    compiled, fmpy = pools(fmus)
    plan = monte_carlo.plan()
    subjects = [{}, *(r.values for r in sampling.runs(monte_carlo)[:3])]
    final_angles = set()
    try:
        for values in subjects:
            columns = []
            for pool, couple in ((compiled, _compiled_couple), (fmpy, _fmpy_couple)):
                slaves = {role: pool.acquire(role) for role in ("plant", "lqr")}
                for name, value in values.items():
                    parameter = plan["parameters"][name]
                    for role, vr in parameter["targets"].items():
                        slaves[role].set(vr, value, parameter)
                columns.append(couple(slaves["plant"], slaves["lqr"]))
                for slave in slaves.values():
                    pool.release(slave)
            mine, reference = columns
            assert list(mine) == list(reference) == ["time", *demo.RECORDED, *demo.EXCITATIONS]
            for name in reference:
                expected = np.asarray(reference[name], dtype=np.float64)
                assert mine[name].shape == expected.shape == (3001,), name
                assert np.array_equal(mine[name].view(np.int64), expected.view(np.int64)), (values, name)
            final_angles.add(mine["elbow.angle"][-1])
        assert len(final_angles) == len(subjects), "the parameters reach the FMUs"
    finally:
        compiled.close()
        fmpy.close()


def _compiled_couple(plant, lqr) -> dict:
    return worker.compiled_couple(forearm_master, plant, lqr, demo.DURATION, demo.STEP, demo.PERTURBATION, demo.RECORDED)


def _fmpy_couple(plant, lqr) -> dict:
    return demo.couple(plant.fmu, lqr.fmu, plant.variables, lqr.variables, recorded=demo.RECORDED)


# --- 2. result rows -----------------------------------------------------------------------------


def test_monte_carlo_rows_equal_fmpy_bit_for_bit(fmus, monte_carlo):
    plan = monte_carlo.plan()
    runs = sampling.runs(monte_carlo)
    compiled, fmpy = pools(fmus)
    try:
        rows = [compiled.run(plan, spec(r), "compiled") for r in runs]
        failed = [k for k, row in enumerate(rows) if row["status"] != "ok"]
        warned = [k for k, row in enumerate(rows) if row["status"] == "ok" and row["warnings"]]
        # The study's known failures and warnings (docs/sweeps.md: 3 subjects without an
        # operating point, about 20 runs that warn) must be among the rows compared.
        assert failed and warned, (failed, warned)
        chosen = sorted({*failed, *warned[:3], 0, 1, 2, len(runs) - 1})
        for k in chosen:
            reference = fmpy.run(plan, spec(runs[k]), "fmpy")
            assert exact(rows[k]) == exact(reference), k
        for k in failed:
            assert rows[k]["message"].startswith("lqr: fmi3ExitInitializationMode: "), rows[k]["message"]
        assert compiled.stats() == {"runs": len(runs), "instantiations": {"plant": 1, "lqr": 1}}
    finally:
        compiled.close()
        fmpy.close()


@pytest.mark.parametrize("text", [DROPS, GAINS], ids=["plant alone", "controller alone"])
def test_single_fmu_studies_equal_fmpy_bit_for_bit(tmp_path, fmus, descriptions, text):
    path = tmp_path / "study.toml"
    path.write_text(text)
    s = study.load(path, descriptions)
    results = {}
    for master in worker.MASTERS:
        summary = runner.run_study(s, fmus, tmp_path / master, master=master)
        results[master] = summary
    tables = {m: pq.read_table(r.results).to_pylist() for m, r in results.items()}
    assert [exact(row) for row in tables["compiled"]] == [exact(row) for row in tables["fmpy"]]
    statuses = [row["status"] for row in tables["compiled"]]
    if text is GAINS:
        assert statuses == ["failed", "ok", "ok"] * 2
        assert all("r = 0" in row["message"] for row in tables["compiled"] if row["status"] == "failed")
    else:
        assert statuses == ["ok"] * 3
        assert len({row["elbow.angle"] for row in tables["compiled"]}) == 3, "the hand mass reaches the plant"


# --- 3. the module ------------------------------------------------------------------------------


def test_an_fmu_loads_from_its_archive_or_its_folder(fmus):
    archive = forearm_master.Fmu(fmus["lqr"])
    folder = forearm_master.Fmu(archive.directory)
    assert archive.model_identifier == folder.model_identifier == "forearm_lqr"
    variables = Variables(read_model_description(str(fmus["lqr"])))
    gains = []
    for fmu in (archive, folder):
        instance = fmu.instantiate("lqr")
        instance.enterInitializationMode()
        instance.exitInitializationMode()
        gains.append(instance.getFloat64(variables.vrs(["K[1,1]", "K[2,8]"])))
        instance.freeInstance()
    assert gains[0] == gains[1] and all(np.isfinite(gains[0]))


def test_a_refused_call_raises_with_fmpys_wording_and_keeps_the_fmus_reason(fmus):
    variables = Variables(read_model_description(str(fmus["lqr"])))
    instance = forearm_master.Fmu(fmus["lqr"]).instantiate("lqr")
    instance.setFloat64(variables.vrs(["r"]), [0.0])
    instance.enterInitializationMode()
    with pytest.raises(forearm_master.FMICallException) as error:
        instance.exitInitializationMode()
    statuses = [status for status, _ in instance.messages]
    assert statuses == [3] and "r = 0" in instance.messages[0][1], instance.messages
    (reason,) = instance.messages
    assert str(error.value) == f'fmi3ExitInitializationMode failed with status 3 (error). Instance "lqr" logged: {reason[1]}'
    assert (error.value.function, error.value.status, error.value.instance) == ("fmi3ExitInitializationMode", 3, "lqr")
    assert error.value.messages == [reason]
    instance.clear_messages()
    assert instance.messages == []
    instance.reset()  # back to Instantiated: the instance serves again
    instance.enterInitializationMode()
    instance.exitInitializationMode()
    instance.freeInstance()
    with pytest.raises(ValueError, match="freed"):
        instance.getFloat64(variables.vrs(["r"]))


def test_wrong_arguments_raise_python_errors(fmus, plant_fmu2, tmp_path):
    not_an_fmu = tmp_path / "plain.fmu"
    not_an_fmu.write_text("no zip")
    with pytest.raises(OSError, match="plain.fmu"):
        forearm_master.Fmu(not_an_fmu)
    no_description = tmp_path / "empty.fmu"
    with zipfile.ZipFile(no_description, "w") as archive:
        archive.writestr("readme.txt", "no model description")
    with pytest.raises(OSError, match="empty.fmu: not an FMU: no modelDescription.xml$"):
        forearm_master.Fmu(no_description)
    with pytest.raises(OSError, match=r"forearm_plant_fmi2.fmu: an FMI 2\.0 FMU; forearm_master loads FMI 3\.0 only$"):
        forearm_master.Fmu(plant_fmu2)
    with pytest.raises(OSError):
        forearm_master.Fmu(tmp_path / "missing.fmu")
    lqr = forearm_master.Fmu(fmus["lqr"]).instantiate("lqr")
    with pytest.raises(RuntimeError):  # one instance cannot be both FMUs of a loop
        forearm_master.closed_loop(
            lqr, lqr, duration=1.0, step=1e-3, perturbation=[], operating_point=[], initialization=(0, 0),
            initial=[], plant_outputs=[], controller_inputs=[], controller_outputs=[], plant_inputs=[], recorded=[],
        )
    with pytest.raises(ValueError, match="step"):
        forearm_master.run(lqr, recorded=[], duration=1.0, step=0.0)


def test_the_gil_is_released_while_a_loop_runs(fmus):
    compiled = worker.FmuPool(runner.read_fmus(fmus), "compiled")
    plant, lqr = compiled.acquire("plant"), compiled.acquire("lqr")
    ticks, stop = [], threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.perf_counter())

    other = threading.Thread(target=tick)
    other.start()
    try:
        start = time.perf_counter()
        worker.compiled_couple(forearm_master, plant, lqr, 60.0, demo.STEP, demo.PERTURBATION, demo.RECORDED)
        end = time.perf_counter()
    finally:
        stop.set()
        other.join()
        compiled.close()
    # The call's Python (reading the value references, the columns) is at its ends; with the
    # GIL held through the loop the other thread could not have run in the middle half of it.
    quarter = (end - start) / 4
    assert any(start + quarter < t < end - quarter for t in ticks)


def test_a_refusal_in_a_closed_loop_names_the_instance(fmus):
    compiled = worker.FmuPool(runner.read_fmus(fmus), "compiled")
    try:
        for refuser in ("plant", "lqr"):
            plant, lqr = compiled.acquire("plant"), compiled.acquire("lqr")
            perturbation = demo.PERTURBATION
            if refuser == "lqr":
                lqr.fmu.setFloat64(lqr.variables.vrs(["r"]), [0.0])
            else:
                perturbation = [float("nan")] * len(demo.PERTURBATION)
            with pytest.raises(forearm_master.FMICallException) as error:
                worker.compiled_couple(forearm_master, plant, lqr, demo.DURATION, demo.STEP, perturbation, demo.RECORDED)
            function = {"plant": "fmi3SetFloat64", "lqr": "fmi3ExitInitializationMode"}[refuser]
            assert (error.value.instance, error.value.function) == (refuser, function)
            assert str(error.value).startswith(f'{function} failed with status 3 (error). Instance "{refuser}" logged: ')
            assert error.value.messages and all(status == 3 for status, _ in error.value.messages)
            assert ("NaN" if refuser == "plant" else "r = 0") in str(error.value)
            compiled.release(plant)
            compiled.release(lqr)
    finally:
        compiled.close()


def test_a_failed_rows_message_is_fmpys_under_either_master_when_the_fmus_log_nothing():
    compiled = forearm_master.FMICallException('fmi3DoStep failed with status 3 (error). Instance "plant" logged no reason.')
    compiled.function, compiled.status = "fmi3DoStep", 3
    expected = "FMICallException: fmi3DoStep failed with status 3 (error)."
    assert worker.failure_message(compiled, [], forearm_master) == expected
    assert worker.failure_message(worker.FMICallException("fmi3DoStep", 3), [], None) == expected


def test_lengths_that_do_not_match_raise_value_errors_naming_the_argument(fmus):
    compiled = worker.FmuPool(runner.read_fmus(fmus), "compiled")
    plant, lqr = compiled.acquire("plant"), compiled.acquire("lqr")
    try:
        two = plant.variables.vrs(["hand_mass", "gravity"])
        for setter, value in (("setFloat64", 1.0), ("setInt64", 1), ("setBoolean", True)):
            with pytest.raises(ValueError, match=f"fmi3S{setter[1:]}: vr has 2 value references, values has 1"):
                getattr(plant.fmu, setter)(two, [value])
        with pytest.raises(ValueError, match="^perturbation: 7 entries for the 8 of operating_point; one each$"):
            worker.compiled_couple(forearm_master, plant, lqr, demo.DURATION, demo.STEP, demo.PERTURBATION[:-1], demo.RECORDED)
        pv, lv = plant.variables, lqr.variables
        arguments = dict(
            duration=demo.DURATION, step=demo.STEP, perturbation=demo.PERTURBATION,
            operating_point=lv.vrs(demo.OPERATING_POINT),
            initialization=(pv.vrs(["initialization"])[0], pv.item("initialization", "explicit")),
            initial=pv.vrs(demo.INITIAL), plant_outputs=pv.vrs(demo.SIGNALS),
            controller_inputs=lv.vrs(demo.SIGNALS), controller_outputs=lv.vrs(demo.EXCITATIONS),
            plant_inputs=pv.vrs(demo.EXCITATIONS), recorded=pv.vrs(demo.RECORDED),
        )
        for name, partner in (("initial", "operating_point"), ("controller_inputs", "plant_outputs"),
                              ("plant_inputs", "controller_outputs")):
            wrong = {**arguments, name: arguments[name][:-1]}
            n = len(arguments[name])
            with pytest.raises(ValueError, match=f"^{name}: {n - 1} entries for the {n} of {partner}; one each$"):
                forearm_master.closed_loop(plant.fmu, lqr.fmu, **wrong)
        # Refused before any FMI call: both instances are still in Instantiated.
        rows = forearm_master.closed_loop(plant.fmu, lqr.fmu, **arguments)
        assert rows.shape == (3001, 1 + len(demo.RECORDED) + len(demo.EXCITATIONS))
    finally:
        compiled.close()


@pytest.mark.parametrize(
    "duration, step, why",
    [
        (1.0, 0.0, r"duration = 1\.0 s, step = 0\.0 s: the step must be finite and > 0"),
        (1.0, -1e-3, "the step must be finite and > 0"),
        (1.0, float("inf"), r"step = inf s: the step must be finite and > 0"),
        (1.0, float("nan"), "step = NaN s: the step must be finite and > 0"),
        (float("inf"), 1e-3, "duration = inf s, .*the duration must be finite and >= 0"),
        (-1.0, 1e-3, "the duration must be finite and >= 0"),
        (1.0005, 1e-3, "the duration is not a whole number of steps"),
        (1e300, 1.0, r"^duration = 1e300 s, step = 1\.0 s: more than 1e9 steps$"),
    ],
)
def test_durations_and_steps_a_run_cannot_take_raise_value_errors(fmus, duration, step, why):
    instance = forearm_master.Fmu(fmus["lqr"]).instantiate("lqr")
    with pytest.raises(ValueError, match=why):
        forearm_master.run(instance, recorded=[], duration=duration, step=step)
    # Within the study loader's tolerance (1e-9 relative), as 3.0 s at 1e-3 s is.
    assert forearm_master.run(instance, recorded=[0], duration=1.0 + 1e-12, step=1e-3).shape == (1001, 1)


def test_rows_beyond_memory_raise_memory_error_before_any_call(fmus):
    variables = Variables(read_model_description(str(fmus["plant"])))
    instance = forearm_master.Fmu(fmus["plant"]).instantiate("plant")
    # 1e9 steps of 20 000 values: 1.6e14 bytes, more than a 47-bit address space holds.
    recorded = variables.vrs(["elbow.angle"]) * 20_000
    with pytest.raises(MemoryError, match="^1000000001 rows of 20000 values"):
        forearm_master.run(instance, recorded=recorded, duration=1e6, step=1e-3)
    assert forearm_master.run(instance, recorded=recorded[:1], duration=0.01, step=1e-3).shape == (11, 1)


class Stop(Exception):
    """What the test's signal handler raises."""


def test_a_signal_handlers_exception_stops_a_run(fmus):
    variables = Variables(read_model_description(str(fmus["plant"])))
    instance = forearm_master.Fmu(fmus["plant"]).instantiate("plant")
    time_vr = variables.vrs(["time"])
    refused = []

    def handler(signum, frame):
        # Python code that runs during the run: the instance is the run's alone meanwhile.
        try:
            instance.getFloat64(time_vr)
        except RuntimeError as error:
            refused.append(str(error))
        raise Stop

    duration = 2e4  # 2e7 steps, many seconds: the signal comes 0.1 s after the start
    previous = signal.signal(signal.SIGUSR1, handler)
    timer = threading.Timer(0.1, os.kill, (os.getpid(), signal.SIGUSR1))
    try:
        timer.start()
        with pytest.raises(Stop):
            forearm_master.run(instance, recorded=[], duration=duration, step=1e-3)
    finally:
        timer.cancel()
        timer.join()
        signal.signal(signal.SIGUSR1, previous)
    assert refused == ["Already borrowed"]
    # Stopped within the run, in Step Mode: the time is where it stopped; a reset serves again.
    (t,) = instance.getFloat64(variables.vrs(["time"]))
    assert 0.0 < t < duration
    instance.reset()
    assert forearm_master.run(instance, recorded=[0], duration=0.01, step=1e-3).shape == (11, 1)


def test_the_module_loads_numpy_at_import_and_names_its_classes():
    # numpy's API at import, not at the first array (where rust-numpy would panic on a failure).
    code = "import sys, forearm_master; print('numpy' in sys.modules)"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "True"
    assert forearm_master.Fmu.__module__ == forearm_master.Instance.__module__ == "forearm_master"
    assert "FMI 3" in forearm_master.__doc__
