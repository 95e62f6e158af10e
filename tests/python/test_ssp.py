"""The closed loop as SSP (`cargo xtask ssp`): the FMI 2.0 package in fmpy's SSP simulator,
the FMI 3 package turned into one closed-loop FMU by fmu-manipulation-toolbox's container;
both for the perturbed start (forearm_loop) and for the reach driven by the reference FMU
(forearm_reach).

Masters schedule a loop differently, so the perturbed loop is compared twice: bit for bit with a Python
master that schedules as it does, and within a bound with the main job's loop
(xtask/python/demo.py), which reads the plant at t, feeds the controller, and steps the plant
with the u of that same t.
"""

from __future__ import annotations

import math
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi3 import FMU3Slave
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import read_ssd

import model_variables
from conftest import REPO_ROOT, _run_cargo

sys.path.insert(0, str(REPO_ROOT / "xtask" / "python"))
import demo  # noqa: E402  (the main job's fmpy master)

pytestmark = pytest.mark.rust

STEP = 1e-3
STOP = 3.0
RECORDED = [
    "elbow.angle",
    "biceps.tendon_force",
    "triceps.tendon_force",
    "biceps.activation",
    "triceps.activation",
]
SIGNALS = [f"y{k}" for k in range(1, 9)]


@pytest.fixture(scope="module")
def ssp_dir(plant_fmu, lqr_fmu) -> Path:
    """target/fmu after `cargo xtask ssp` (once per module)."""
    _run_cargo(["cargo", "xtask", "ssp"])
    return REPO_ROOT / "target" / "fmu"


def read_system(ssp_dir: Path, system: str):
    """(FMI 2 SSP, FMI 3 SSP, the SSP's parameter set as fmpy reads it, and as
    {component.variable: (type, value)}) of `system`."""
    ssp2, ssp3 = ssp_dir / f"{system}.ssp", ssp_dir / f"{system}_fmi3.ssp"
    ssd = read_ssd(str(ssp2))  # validates SystemStructure.ssd against the SSP 1.0 schema
    (binding,) = ssd.system.parameterBindings
    (parameter_set,) = binding.parameterValues
    parameters = {p.name: (p.type, p.value) for p in parameter_set.parameters}
    return ssp2, ssp3, parameter_set, parameters


@pytest.fixture(scope="module")
def packages(ssp_dir):
    """The closed loop from the perturbed start: read_system of forearm_loop."""
    return read_system(ssp_dir, "forearm_loop")


@pytest.fixture(scope="module")
def main_job_loop(plant_fmu, lqr_fmu):
    return demo.closed_loop(str(plant_fmu), str(lqr_fmu))


def instantiate(path: Path, name: str, parameters: dict) -> tuple[FMU3Slave, dict]:
    """An FMI 3 instance with the SSP's parameters of component `name` set, initialised."""
    description = read_model_description(str(path))
    variables = {v.name: v for v in description.modelVariables}
    fmu = FMU3Slave(
        guid=description.guid,
        unzipDirectory=extract(str(path)),
        modelIdentifier=description.coSimulation.modelIdentifier,
        instanceName=name,
    )
    fmu.instantiate()
    for key, (kind, value) in parameters.items():
        component, variable = key.split(".", 1)
        if component == name:
            vr = [variables[variable].valueReference]
            if kind == "Real":
                fmu.setFloat64(vr, [float(value)])
            else:
                fmu.setInt64(vr, [int(value)])
    fmu.enterInitializationMode(startTime=0.0)
    fmu.exitInitializationMode()
    return fmu, variables


def jacobi_loop(plant_fmu, lqr_fmu, parameters) -> np.ndarray:
    """fmpy's SSP schedule, written out: every connector starts at 0; each step, the plant
    and then the controller step with the inputs of the last exchange, and the outputs after
    the step are exchanged. Rows: the time at the step's start, then RECORDED after it."""
    plant, pv = instantiate(plant_fmu, "plant", parameters)
    lqr, lv = instantiate(lqr_fmu, "lqr", parameters)
    vrs = lambda variables, names: [variables[n].valueReference for n in names]  # noqa: E731
    y, u = [0.0] * 8, [0.0, 0.0]
    rows, t = [], 0.0
    while t < STOP:
        plant.setFloat64(vrs(pv, ["u1", "u2"]), u)
        plant.doStep(t, STEP)
        new_y = plant.getFloat64(vrs(pv, SIGNALS))
        recorded = plant.getFloat64(vrs(pv, RECORDED))
        lqr.setFloat64(vrs(lv, SIGNALS), y)
        lqr.doStep(t, STEP)
        u = lqr.getFloat64(vrs(lv, ["u1", "u2"]))
        y = new_y
        rows.append([t, *recorded])
        t += STEP
    for fmu in (plant, lqr):
        fmu.terminate()
        fmu.freeInstance()
    return np.array(rows)


def test_the_parameter_set_starts_the_plant_at_the_perturbed_point(packages, main_job_loop, plant_fmu, lqr_fmu):
    """The SSP's initial state is the main job's: xn (as the controller computes it) + z0."""
    _, _, _, parameters = packages
    explicit = model_variables.item_of(read_model_description(str(plant_fmu)), "initialization", "explicit")
    full_state = model_variables.item_of(read_model_description(str(lqr_fmu)), "strategy", "full_state")
    assert parameters["plant.initialization"] == ("Integer", str(explicit))
    assert parameters["lqr.strategy"] == ("Integer", str(full_state))
    assert float(parameters["plant.initial.elbow.angle"][1]) == main_job_loop["elbow.angle"][0]
    assert float(parameters["plant.initial.biceps.tendon_force"][1]) == (
        main_job_loop["biceps.tendon_force"][0]
    )


def test_the_fmi2_package_runs_in_fmpys_ssp_simulator(packages, plant_fmu, lqr_fmu, main_job_loop):
    """simulate_ssp on the FMI 2.0 FMUs equals the same schedule run on the FMI 3 FMUs bit for
    bit (one core behind both interfaces). Against the main job's loop its schedule lags the
    feedback by one step and starts from zero connectors: the angle differs by at most 3.7e-3
    rad (measured, in the first 0.1 s), bound 5e-3; by 3 s both rest at the operating point
    (measured difference 5e-7 rad, bound 1e-5)."""
    ssp2, _, parameter_set, parameters = packages
    ssp = simulate_ssp(str(ssp2), stop_time=STOP, step_size=STEP, parameter_set=parameter_set)
    jacobi = jacobi_loop(plant_fmu, lqr_fmu, parameters)
    assert len(ssp) == len(jacobi)
    np.testing.assert_array_equal(ssp["time"], jacobi[:, 0])
    for k, name in enumerate(RECORDED):
        np.testing.assert_array_equal(ssp[name], jacobi[:, 1 + k], err_msg=name)
    # Row k holds the values after the step from t_k, the main job's row k + 1. (Its clock
    # sums the steps, so it takes one step past 3 s; that row is left out.)
    angle = np.asarray(main_job_loop["elbow.angle"])[1:]
    difference = np.abs(ssp["elbow.angle"][: len(angle)] - angle)
    assert difference.max() < 5e-3, f"max |Δθ| = {difference.max():.2e} rad"
    assert difference[-1] < 1e-5, f"|Δθ(3 s)| = {difference[-1]:.2e} rad"


def container_fmu(ssp3: Path, parameters: dict, tmp_path: Path) -> Path:
    """The FMI 3 container FMU fmu-manipulation-toolbox builds from `ssp3` (its connections),
    with the SSP's parameter set as the container's start values (its SSP reader does not
    apply ParameterBindings)."""
    from fmu_manipulation_toolbox.assembly import Assembly

    shutil.copy(ssp3, tmp_path / ssp3.name)
    assembly = Assembly(ssp3.name, default_step_size=STEP, fmu_directory=tmp_path)
    for key, (_, value) in parameters.items():
        component, port = key.split(".", 1)
        assembly.root.add_start_value(f"forearm_{component}.fmu", port, value)
    assembly.make_fmu(fmi_version=3)
    container = tmp_path / ssp3.with_suffix(".fmu").name
    assert read_model_description(str(container)).fmiVersion == "3.0"
    return container


def test_the_fmi3_package_becomes_one_closed_loop_fmu(packages, tmp_path, main_job_loop):
    """fmu-manipulation-toolbox builds an FMI 3 container FMU from forearm_loop_fmi3.ssp (its
    connections). Its SSP reader does not apply ParameterBindings, so the SSP's parameter set
    goes in as the container's start values. fmpy simulates the container: it starts at the
    perturbed state and returns to the operating point; its internal schedule differs from
    the main job's by at most 4.1e-4 rad in the angle (measured), bound 1e-3."""
    _, ssp3, _, parameters = packages
    container = container_fmu(ssp3, parameters, tmp_path)
    result = simulate_fmu(str(container), stop_time=STOP, output_interval=STEP)
    angle = np.asarray(main_job_loop["elbow.angle"])
    assert len(result) == len(angle)
    assert result["elbow.angle"][0] == angle[0]
    difference = np.abs(result["elbow.angle"] - angle)
    assert difference.max() < 1e-3, f"max |Δθ| = {difference.max():.2e} rad"
    assert abs(result["elbow.angle"][-1]) < 1e-5


REACH_STOP = 2.0
REACH_TARGET = -math.pi / 4
#: The reach must end within 1° of the target at 2 s.
REACH_TOLERANCE = math.radians(1.0)
#: Issue 16's targets for the scheduled design: RMS error over the movement, error at 2 s.
RMS_TARGET, FINAL_TARGET = math.radians(1.0), math.radians(0.05)


@pytest.fixture(scope="module")
def reach(ssp_dir):
    """The reaching movement: read_system of forearm_reach."""
    return read_system(ssp_dir, "forearm_reach")


def minimum_jerk_angle(t: np.ndarray, start: float, target: float, duration: float) -> np.ndarray:
    """Flash & Hogan's minimum-jerk angle from rest at `start` at t = 0 to `target`."""
    s = np.clip(t / duration, 0.0, 1.0)
    return start + (target - start) * s**3 * (10 - 15 * s + 6 * s**2)


def test_the_reach_parameter_set_schedules_the_controller_on_the_consistent_geometry(
    reach, plant_fmu, lqr_fmu
):
    """The reach's parameters by the FMUs' own item names: the controller (joint-position
    weight, r = 1e-5) schedules its gains and feeds forward the holding excitations (SSV
    Booleans), plant and controller use the consistent geometry, the plant starts at rest at
    its operating point θ = 0, the reference reaches −π/4 in 0.5 s."""
    _, _, _, parameters = reach
    plant, lqr = (read_model_description(str(p)) for p in (plant_fmu, lqr_fmu))
    consistent = str(model_variables.item_of(plant, "geometry", "consistent"))
    assert parameters["plant.geometry"] == parameters["lqr.geometry"] == ("Integer", consistent)
    assert parameters["lqr.scheduling"] == parameters["lqr.feedforward"] == ("Boolean", "true")
    joint_position = model_variables.item_of(lqr, "strategy", "joint_position")
    assert parameters["lqr.strategy"] == ("Integer", str(joint_position))
    assert float(parameters["lqr.r"][1]) == 1e-5
    assert parameters["plant.initialization"] == (
        "Integer", str(model_variables.item_of(plant, "initialization", "equilibrium"))
    )
    assert float(parameters["plant.initial.elbow.angle"][1]) == 0.0
    assert float(parameters["reference.target_angle"][1]) == REACH_TARGET
    assert float(parameters["reference.duration"][1]) == 0.5


@pytest.fixture(scope="module")
def reach_fmi2(reach):
    """simulate_ssp of the FMI 2.0 reach, 1 ms steps to 2 s."""
    ssp2, _, parameter_set, _ = reach
    return simulate_ssp(str(ssp2), stop_time=REACH_STOP, step_size=STEP, parameter_set=parameter_set)


def test_the_fmi2_reach_runs_in_fmpys_ssp_simulator(reach_fmi2):
    """The reference FMU's angle reaches the controller (the exposed reference.angle is the
    minimum-jerk formula one step on: row k holds the outputs after the step from t_k), and
    the arm follows it within issue 16's targets: θ − θr 0.34° RMS over the movement
    (measured; target 1°), 0.0033° off −π/4 at 2 s (target 0.05°)."""
    t = reach_fmi2["time"]
    np.testing.assert_allclose(
        reach_fmi2["reference.angle"], minimum_jerk_angle(t + STEP, 0.0, REACH_TARGET, 0.5), rtol=0, atol=1e-12
    )
    error = reach_fmi2["elbow.angle"] - reach_fmi2["reference.angle"]
    rms = np.sqrt(np.mean(error[t + STEP <= 0.5] ** 2))
    assert rms < RMS_TARGET, f"RMS(θ − θr) = {math.degrees(rms):.3f}° over the movement"
    final = reach_fmi2["elbow.angle"][-1]
    assert abs(final - REACH_TARGET) < FINAL_TARGET, f"θ(2 s) = {final} rad"


def test_the_fmi3_reach_becomes_one_closed_loop_fmu(reach, reach_fmi2, tmp_path):
    """The FMI 3 reach as fmu-manipulation-toolbox's container (its Boolean start value
    included), simulated by fmpy: within 1° of −π/4 at 2 s. Its schedule differs from
    simulate_ssp's (which starts from zero connectors): the angles differ by at most 1.8e-4
    rad (measured), bound 1e-3."""
    _, ssp3, _, parameters = reach
    container = container_fmu(ssp3, parameters, tmp_path)
    result = simulate_fmu(str(container), stop_time=REACH_STOP, output_interval=STEP)
    final = result["elbow.angle"][-1]
    assert abs(final - REACH_TARGET) < REACH_TOLERANCE, f"θ(2 s) = {final} rad"
    # Row k of the SSP run is the container's row k + 1 (as for the loop above).
    angle = result["elbow.angle"][1:]
    difference = np.abs(reach_fmi2["elbow.angle"][: len(angle)] - angle)
    assert difference.max() < 1e-3, f"max |Δθ| = {difference.max():.2e} rad"
