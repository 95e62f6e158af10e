"""The main job's simulation: the thesis's active scenario through fmpy.

Usage: demo.py PLANT_FMU OUT_DIR. Writes OUT_DIR/active.csv (time and every output, named as
in the FMU) and OUT_DIR/active.png.
"""

import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import simulate_fmu  # noqa: E402
from fmpy.util import write_csv  # noqa: E402

#: The biceps pulse of Chapter V: u1 = 1 for 0 ≤ t < 0.1 s, then 0 (a repeated time is a step).
PULSE = np.array(
    [(0.0, 1.0, 0.0, 0.0), (0.1, 1.0, 0.0, 0.0), (0.1, 0.0, 0.0, 0.0), (3.0, 0.0, 0.0, 0.0)],
    dtype=[(name, np.float64) for name in ("time", "u1", "u2", "external_moment")],
)


def main(fmu: str, out_dir: str) -> None:
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    result = simulate_fmu(
        fmu,
        start_values={"initialization": 2, "initial.elbow.angle": math.pi / 2},
        input=PULSE,
        output_interval=1e-3,
        stop_time=3.0,
    )
    write_csv(str(out / "active.csv"), result)
    figure, (angle, force) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
    angle.plot(result["time"], result["elbow.angle"], label="θ")
    angle.axhline(-3 * math.pi / 10, color="grey", linestyle=":", label="θmin = −54°")
    angle.set_ylabel("elbow angle θ (rad)")
    angle.legend()
    force.plot(result["time"], result["biceps.tendon_force"], label="biceps")
    force.plot(result["time"], result["triceps.tendon_force"], label="triceps")
    force.set_ylabel("tendon force Ft (N)")
    force.set_xlabel("time (s)")
    force.legend()
    figure.suptitle("forearm_plant.fmu in fmpy: a 0.1 s biceps pulse lifts the hanging forearm")
    figure.tight_layout()
    figure.savefig(out / "active.png", dpi=120)
    print(f"wrote {out / 'active.csv'} and {out / 'active.png'}")


if __name__ == "__main__":
    main(*sys.argv[1:])
