"""The main job: the closed loop of forearm_plant.fmu and forearm_lqr.fmu through fmpy.

Usage: demo.py PLANT_FMU LQR_FMU OUT_DIR. From the thesis's perturbation x0 = xn + z0
(Figures 8.13-8.14) the full-state LQR returns the forearm to the operating point. Writes
OUT_DIR/closed_loop.csv and OUT_DIR/closed_loop.png.

``couple`` is the master itself, on two instances whose parameters the caller has set; the
parameter studies (``forearm_sweep``) run it on their Dask workers, which therefore import
this module without matplotlib (imported by ``main`` only). Variables are named here; their
value references and the Enumeration items' values come from each FMU's model description
(``fmu_variables``).
"""

import csv
import sys
from pathlib import Path

from fmpy.fmi3 import FMU3Slave

from fmu_variables import Variables
from unpacked import unpack

#: The thesis's perturbation z0 on [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (linsimulation.m).
PERTURBATION = [0.2, 0.0, 30.0, 30.0, 0.0, 0.0, 0.2, 0.0]
STEP = 1e-3
DURATION = 3.0
#: The plant's initial.* parameters of the force-velocity states, in state order.
INITIAL = [
    "initial.elbow.angle", "initial.elbow.velocity",
    "initial.biceps.tendon_force", "initial.triceps.tendon_force",
    "initial.biceps.fiber_velocity", "initial.triceps.fiber_velocity",
    "initial.biceps.activation", "initial.triceps.activation",
]
#: The controller's operating point x_op[1..8] (same state order).
OPERATING_POINT = [f"x_op[{k}]" for k in range(1, 9)]
SIGNALS = [f"y{k}" for k in range(1, 9)]
EXCITATIONS = ["u1", "u2"]
#: The plant outputs the loop records, the columns after time.
RECORDED = (
    "elbow.angle",
    "biceps.tendon_force",
    "triceps.tendon_force",
    "biceps.activation",
    "triceps.activation",
    "biceps.fiber_length",
    "biceps.tendon_strain",
)


def instantiate(path: str, name: str) -> tuple[FMU3Slave, Variables]:
    """An instance of the FMU at ``path`` (unpacked once per process) and its variables."""
    description, directory = unpack(path)
    fmu = FMU3Slave(
        guid=description.guid,
        unzipDirectory=directory,
        modelIdentifier=description.coSimulation.modelIdentifier,
        instanceName=name,
    )
    fmu.instantiate()
    return fmu, Variables(description)


def closed_loop(
    plant_path: str, lqr_path: str, strategy: str = "full_state", duration: float = DURATION
) -> dict[str, list[float]]:
    """The two FMUs coupled every STEP s from xn + z0 for ``duration`` s: the columns time,
    RECORDED and u1, u2 (the controller's output, fed to the plant over the next step);
    ``strategy`` is an item of the controller's ``strategy``."""
    lqr, lqr_variables = instantiate(lqr_path, "lqr")
    lqr.setInt64(lqr_variables.vrs(["strategy"]), [lqr_variables.item("strategy", strategy)])
    plant, plant_variables = instantiate(plant_path, "plant")
    columns = couple(plant, lqr, plant_variables, lqr_variables, duration)
    for fmu in (plant, lqr):
        fmu.terminate()
        fmu.freeInstance()
    return columns


def couple(
    plant: FMU3Slave,
    lqr: FMU3Slave,
    plant_variables: Variables,
    lqr_variables: Variables,
    duration: float = DURATION,
    step: float = STEP,
    perturbation: list[float] = PERTURBATION,
    recorded: tuple[str, ...] = RECORDED,
) -> dict[str, list[float]]:
    """The closed loop of two instances in Instantiated, their parameters set: the controller
    designs its law in initialization, the plant starts at its x_op + ``perturbation``, and
    both are stepped every ``step`` s for ``duration`` s. Returns the columns time,
    ``recorded`` (plant outputs by name) and u1, u2; leaves both in Step Mode."""
    lqr.enterInitializationMode(startTime=0.0, stopTime=duration)
    lqr.exitInitializationMode()
    nominal = lqr.getFloat64(lqr_variables.vrs(OPERATING_POINT))
    explicit = plant_variables.item("initialization", "explicit")
    plant.setInt64(plant_variables.vrs(["initialization"]), [explicit])
    plant.setFloat64(plant_variables.vrs(INITIAL), [x + z for x, z in zip(nominal, perturbation)])
    plant.enterInitializationMode(startTime=0.0, stopTime=duration)
    plant.exitInitializationMode()
    y_out, u_in, outputs = (plant_variables.vrs(names) for names in (SIGNALS, EXCITATIONS, recorded))
    y_in, u_out = lqr_variables.vrs(SIGNALS), lqr_variables.vrs(EXCITATIONS)
    rows = []
    steps = round(duration / step)
    for k in range(steps + 1):
        t = k * step
        lqr.setFloat64(y_in, plant.getFloat64(y_out))
        u = lqr.getFloat64(u_out)
        rows.append([t, *plant.getFloat64(outputs), *u])
        if k == steps:
            break
        plant.setFloat64(u_in, u)
        plant.doStep(t, step)
        lqr.doStep(t, step)
    header = ["time", *recorded, "u1", "u2"]
    return {name: [row[k] for row in rows] for k, name in enumerate(header)}


def main(plant_path: str, lqr_path: str, out_dir: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    columns = closed_loop(plant_path, lqr_path)
    header = list(columns)
    rows = list(zip(*columns.values()))
    with open(out / "closed_loop.csv", "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(header)
        writer.writerows(rows)
    figure, axes = plt.subplots(4, 1, sharex=True, figsize=(8, 9))
    plots = [
        ("elbow angle θ (rad)", ["elbow.angle"]),
        ("tendon force Ft (N)", ["biceps.tendon_force", "triceps.tendon_force"]),
        ("activation a", ["biceps.activation", "triceps.activation"]),
        ("excitation u", ["u1", "u2"]),
    ]
    for axis, (label, names) in zip(axes, plots):
        for name in names:
            axis.plot(columns["time"], columns[name], label=name)
        axis.set_ylabel(label)
        axis.legend(loc="upper right")
    axes[-1].set_xlabel("time (s)")
    figure.suptitle("forearm_plant.fmu + forearm_lqr.fmu (full-state LQR, r = 0.01) from xn + z0")
    figure.tight_layout()
    figure.savefig(out / "closed_loop.png", dpi=120)
    print(f"wrote {out / 'closed_loop.csv'} and {out / 'closed_loop.png'}")


if __name__ == "__main__":
    main(*sys.argv[1:])
