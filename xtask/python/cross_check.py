"""Input and reference CSVs of the FMI Cross-Check tree (`cargo xtask cross-check`).

Usage: cross_check.py OUT_DIR. Writes forearm_plant_in.csv, forearm_plant_ref.csv,
forearm_lqr_in.csv and forearm_lqr_ref.csv, in the CSV rules of the cross-check (quoted
names of the model description in the first line, time first, C float literals).

The references do not come from the FMUs: the plant's is the independent Python model
(tests/python/reference_model.py, written from the spec, at rtol 1e-10), the controller's
the independent design of tests/python/test_closed_loop.py (Jacobians of that model by central
differences, Riccati equation by scipy) applied to the plant reference's sensor signals.

The experiment is the FMUs' defaults (what an importer simulates): the plant starts held at
its operating point θ = 0 (initialization = equilibrium); the input is the Chapter V active
pulse, full biceps excitation for 0.1 s, then the excitation that holds the operating point,
so that the arm swings, the tendons turn slack or taut seven times, and it settles back. The
controller (full-state LQR, its default) sees that swing's sensor signals.
"""

import csv
import sys
from pathlib import Path

import numpy as np

TESTS = Path(__file__).resolve().parents[2] / "tests" / "python"
sys.path.insert(0, str(TESTS))
import reference_model as rm  # noqa: E402
import test_closed_loop as design  # noqa: E402  (the independent LQR design)

STOP_TIME = 3.0
OUTPUT_INTERVAL = 1e-3
PULSE_END = 0.1
#: The plant's recorded outputs, in the reference model's state order (≤ 10, as the rules ask).
PLANT_OUTPUTS = {
    "elbow.angle": 0,
    "elbow.velocity": 1,
    "biceps.tendon_force": 2,
    "triceps.tendon_force": 3,
    "biceps.activation": 6,
    "triceps.activation": 7,
}
SENSORS = [f"y{k}" for k in range(1, 9)]


def write_csv(path: Path, header: list[str], rows) -> None:
    with path.open("w", newline="") as f:
        writer = csv.writer(f, quoting=csv.QUOTE_NONE, lineterminator="\n")
        f.write(",".join(f'"{name}"' for name in header) + "\n")
        writer.writerows([[repr(float(v)) for v in row] for row in rows])


def main(out_dir: str) -> None:
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    model = rm.Model()
    xn, un = model.operating_point()
    # The plant's inputs: the pulse, then the holding excitation; no external moment.
    write_csv(
        out / "forearm_plant_in.csv",
        ["time", "u1", "u2", "external_moment"],
        [[0.0, 1.0, 0.0, 0.0], [PULSE_END, 1.0, 0.0, 0.0],
         [PULSE_END, un[0], 0.0, 0.0], [STOP_TIME, un[0], 0.0, 0.0]],
    )
    trajectory = rm.simulate(model, xn, [(0.0, (1.0, 0.0)), (PULSE_END, (un[0], 0.0))], STOP_TIME)
    t = np.linspace(0.0, STOP_TIME, round(STOP_TIME / OUTPUT_INTERVAL) + 1)
    x = trajectory.states(t)
    columns = list(PLANT_OUTPUTS.values())
    write_csv(out / "forearm_plant_ref.csv", ["time", *PLANT_OUTPUTS],
              np.column_stack([t, x[:, columns]]))
    # The controller's inputs: the swing's sensor signals y = C x (linear between samples,
    # as the rules interpolate them); its reference: the law at each sample.
    c = design.sensor_matrix()
    y = x @ c.T
    write_csv(out / "forearm_lqr_in.csv", ["time", *SENSORS], np.column_stack([t, y]))
    gain = design.reference_gain("full_state")
    u = np.clip(un - (np.linalg.solve(c, y.T).T - xn) @ gain.T, 0.0, 1.0)
    write_csv(out / "forearm_lqr_ref.csv", ["time", "u1", "u2"], np.column_stack([t, u]))
    print(f"wrote the cross-check inputs and references into {out}")


if __name__ == "__main__":
    main(*sys.argv[1:])
