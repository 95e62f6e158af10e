"""Plot a plan file of `cargo xtask optimize`: angle, excitations and tendon forces over time.

Usage: plot_plan.py PLAN.csv  (writes PLAN.png beside it)
"""

import csv
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(path: Path) -> None:
    with path.open() as f:
        rows = list(csv.DictReader(f))
    columns = {k: [float(r[k]) for r in rows] for k in rows[0]}
    t = columns["time"]
    excitations = [k for k in columns if k in ("u1", "u2") or k.endswith(".excitation")]
    forces = [k for k in columns if k.endswith(".tendon_force")]
    fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    axes[0].plot(t, [math.degrees(a) for a in columns["elbow.angle"]])
    axes[0].set_ylabel("elbow angle θ (°)")
    for k in excitations:
        axes[1].plot(t, columns[k], label=k)
    axes[1].set_ylabel("excitation")
    axes[1].legend(fontsize="small")
    for k in forces:
        axes[2].plot(t, columns[k], label=k)
    axes[2].set_ylabel("tendon force (N)")
    axes[2].set_xlabel("time (s)")
    axes[2].legend(fontsize="small")
    fig.suptitle(f"planned movement: {path.name}")
    fig.tight_layout()
    fig.savefig(path.with_suffix(".png"), dpi=110)


if __name__ == "__main__":
    main(Path(sys.argv[1]))
