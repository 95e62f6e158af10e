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
   raises FMICallException worded as fmpy's, the FMU's reason in ``messages``; a freed
   instance, a file that is no FMU and one instance passed as both FMUs raise Python errors;
   the GIL is released while a loop runs (another thread runs meanwhile).
"""

from __future__ import annotations

import sys
import threading
import time

import numpy as np
import pyarrow.parquet as pq
import pytest
from fmpy import read_model_description

from conftest import REPO_ROOT

sys.path.insert(0, str(REPO_ROOT / "xtask" / "python"))
import demo  # noqa: E402
from forearm_sweep import runner, sampling, study, worker  # noqa: E402
from fmu_variables import Variables  # noqa: E402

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
    assert str(error.value) == "fmi3ExitInitializationMode failed with status 3 (error)."
    statuses = [status for status, _ in instance.messages]
    assert statuses == [3] and "r = 0" in instance.messages[0][1], instance.messages
    instance.clear_messages()
    assert instance.messages == []
    instance.reset()  # back to Instantiated: the instance serves again
    instance.enterInitializationMode()
    instance.exitInitializationMode()
    instance.freeInstance()
    with pytest.raises(ValueError, match="freed"):
        instance.getFloat64(variables.vrs(["r"]))


def test_wrong_arguments_raise_python_errors(fmus, tmp_path):
    not_an_fmu = tmp_path / "plain.fmu"
    not_an_fmu.write_text("no zip")
    with pytest.raises(OSError, match="plain.fmu"):
        forearm_master.Fmu(not_an_fmu)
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
