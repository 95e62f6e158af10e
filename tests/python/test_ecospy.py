"""The closed loop of both FMUs in ecospy, an importer the project does not write.

ecospy (Ecos, a C++ co-simulation engine on its own FMI loader, fmi4c) couples the plant's
y1 … y8 to the controller and the controller's u1, u2 back to the plant, with the plant
started where the issue's user started it: ``initial.elbow.angle`` = 0.2 rad, held there (the
default ``initialization = equilibrium``), the controller bringing it back to its operating
point. Ecos prints "Function "fmi3GetVersion" is not provided by this FMU" for the FMI 3
packages: that is fmi4c's placeholder for a function it has not bound; both libraries do
export fmi3GetVersion (nm -D).

Ecos's fixed-step algorithm (src/ecos/algorithm/fixed_step_algorithm.cpp and
src/ecos/simulation.cpp, v0.7) is a Jacobi scheme on buffered values: every instance applies
its pending sets, steps and reads all its outputs; then the connections copy the outputs read
into pending sets, and every instance applies them and reads again. The controller's u read
after its step is the law at the y it held *before* the transfer, so the plant steps over
[t_k+1, t_k+2] with u = law(y_k): u comes back one step late. ``ecos_master`` below makes
the same calls through fmpy, in the same order, from the model descriptions' value
references, and the two runs must agree.
"""

from __future__ import annotations

import ecospy  # its engine needs Debian's libtbb12 (.ci/run installs it)
import numpy as np
import pytest
from fmpy import extract, read_model_description

import fmu_instance

pytestmark = pytest.mark.rust

STEP = 1e-3
STEPS = 1000
START = {"initial.elbow.angle": 0.2}
SENSORS = tuple(f"y{k}" for k in range(1, 9))
EXCITATIONS = ("u1", "u2")
#: Plant variables compared at every step, with their units.
RECORDED = {
    "elbow.angle": "rad",
    "elbow.velocity": "rad/s",
    "biceps.tendon_force": "N",
    "triceps.tendon_force": "N",
    "u1": "",
    "u2": "",
}
#: Both runs make the same FMI calls with the same arguments, in the same order, on the same
#: library, so they must agree bit for bit (measured: they do, FMI 3 and FMI 2). A master that
#: feeds u back one step later than Ecos moves the angle by 6e-4 rad
#: (test_the_comparison_sees_a_one_step_shift), so the comparison pins down the coupling.
TOLERANCE = 0.0
#: The shift test's floor, far above rounding and far below the measured 6e-4 rad.
SHIFT_FLOOR = 1e-5


def ecospy_run(plant_path, lqr_path) -> dict[str, np.ndarray]:
    """The loop in ecospy: RECORDED on the plant at t = 0, h, …, STEPS·h."""
    with ecospy.EcosSimulationStructure() as structure:
        structure.add_model("plant", plant_path)
        structure.add_model("lqr", lqr_path)
        for y in SENSORS:
            structure.make_real_connection(f"plant::{y}", f"lqr::{y}")
        for u in EXCITATIONS:
            structure.make_real_connection(f"lqr::{u}", f"plant::{u}")
        structure.add_parameter_set("start", {f"plant::{n}": v for n, v in START.items()})
        with ecospy.EcosSimulation(structure=structure, step_size=STEP) as sim:
            sim.init(parameter_set="start")
            rows = [[sim.get_real(f"plant::{n}") for n in RECORDED]]
            for _ in range(STEPS):
                sim.step()
                rows.append([sim.get_real(f"plant::{n}") for n in RECORDED])
            sim.terminate()
    return dict(zip(RECORDED, np.array(rows).T))


def ecos_master(plant: fmu_instance.Instance, lqr: fmu_instance.Instance, shift: int = 0):
    """Ecos's calls through fmpy (module docstring). Values cross in ``transfer``: the plant's
    y to the controller, the controller's u (as last read) to the plant. ``shift`` = 1 feeds
    u one further step late, for the test that the bound can tell."""
    y_out, u_in, rec = plant.vrs(SENSORS), plant.vrs(EXCITATIONS), plant.vrs(RECORDED)
    y_in, u_out = lqr.vrs(SENSORS), lqr.vrs(EXCITATIONS)
    read = {}
    late = []

    def transfer():
        lqr.set_floats(y_in, read["y"])
        late.append(read["u"])
        plant.set_floats(u_in, late[-1 - shift] if len(late) > shift else late[0])

    def gets():
        read["y"], read["u"] = plant.get_floats(y_out), lqr.get_floats(u_out)

    for instance in (plant, lqr):
        instance.enter_initialization_mode()
    plant.set(START)
    for _ in range(2):  # one pass per instance, as Ecos does in Initialization Mode
        gets()
        transfer()
    for instance in (plant, lqr):
        instance.fmu.exitInitializationMode()
    gets()
    transfer()
    gets()
    rows = [plant.get_floats(rec)]
    t = 0.0
    for _ in range(STEPS):
        for instance in (plant, lqr):
            instance.fmu.doStep(t, STEP)
        gets()
        transfer()
        gets()
        t += STEP
        rows.append(plant.get_floats(rec))
    return dict(zip(RECORDED, np.array(rows).T))


@pytest.fixture(scope="module")
def packages(plant_fmu, lqr_fmu, plant_fmu2, lqr_fmu2):
    return {"3.0": (plant_fmu, lqr_fmu), "2.0": (plant_fmu2, lqr_fmu2)}


def master_run(paths, tmp_path, shift: int = 0) -> dict[str, np.ndarray]:
    instances = []
    for path, name in zip(paths, ("plant", "lqr")):
        description = read_model_description(str(path))
        unzip_dir = extract(str(path), unzipdir=str(tmp_path / name))
        instances.append(fmu_instance.Instance(description, unzip_dir, name))
    try:
        return ecos_master(*instances, shift=shift)
    finally:
        for instance in instances:
            instance.fmu.terminate()
            instance.free()


def largest_differences(a: dict, b: dict) -> dict[str, float]:
    return {n: float(np.max(np.abs(a[n] - b[n]))) for n in RECORDED}


@pytest.mark.parametrize("version", ["3.0", "2.0"])
def test_ecospy_loop_equals_the_same_coupling_through_fmpy(packages, tmp_path, version):
    paths = [str(p) for p in packages[version]]
    ecos = ecospy_run(*paths)
    ours = master_run(paths, tmp_path)
    differences = largest_differences(ecos, ours)
    t = np.arange(STEPS + 1) * STEP
    at = {s: float(np.interp(s, t, ecos["elbow.angle"])) for s in (0.1, 0.5, 1.0)}
    print(f"FMI {version}: ecospy elbow.angle {at}; max |ecospy − fmpy master|: {differences}")
    assert ecos["elbow.angle"][0] == pytest.approx(START["initial.elbow.angle"], abs=1e-12)
    for name, unit in RECORDED.items():
        assert differences[name] <= TOLERANCE, f"{name}: {differences[name]:.3e} {unit}"
    # The loop did work: the controller drove the arm most of the way back to θ = 0.
    assert abs(ecos["elbow.angle"][-1]) < 0.5 * START["initial.elbow.angle"]


def test_the_comparison_sees_a_one_step_shift(packages, tmp_path):
    """The same master with u fed back one step later than Ecos does is told apart."""
    paths = packages["3.0"]
    exact = master_run(paths, tmp_path / "exact")
    shifted = master_run(paths, tmp_path / "shifted", shift=1)
    differences = largest_differences(exact, shifted)
    print(f"one step later: {differences}")
    assert differences["elbow.angle"] > SHIFT_FLOOR
