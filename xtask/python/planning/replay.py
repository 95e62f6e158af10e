"""Replay a planned movement open loop through the independent reference model (issue 17, item 2).

Usage: replay.py PLAN.csv [--set MUSCLES.toml]. Reads a plan (the contract's CSV: time, the
excitations, then the states by the plant's output names), integrates its piecewise-linear
excitations from its first state with reference_model.simulate (DOP853 at rtol 1e-10, the
tendons' slack modes switched by exact events, not by the plan's complementarity), and prints
the final angle error against the plan's end angle, the RMS angle difference at the plan's
points and the final velocity. ``replay(path)`` returns them as a dict.

The excitations are linear between consecutive rows (for Hermite–Simpson the midpoint rows
are the means of their ends, so this is the plan's own u(t)); each row interval is one
segment of the simulation, so the integrator restarts at every kink of u(t).
"""

from __future__ import annotations

import argparse
import csv
import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[3] / "tests" / "python"))
import muscle_set_reference as msr  # noqa: E402
import reference_model as rm  # noqa: E402

RTOL = 1e-10


def read_plan(path: str | Path) -> tuple[list[str], np.ndarray]:
    """The header and the rows of a plan CSV; a non-finite or missing value is an error naming
    its column and row."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    data = np.empty((len(body), len(header)))
    for r, row in enumerate(body, start=2):
        if len(row) != len(header):
            raise ValueError(f"{path}: row {r} has {len(row)} values, the header {len(header)}")
        for c, text in enumerate(row):
            value = float(text)
            if not math.isfinite(value):
                raise ValueError(f"{path}: {header[c]} = {text} in row {r}: not finite")
            data[r - 2, c] = value
    return header, data


def muscle_names(header: list[str]) -> list[str]:
    return [name.removesuffix(".activation") for name in header if name.endswith(".activation")]


def excitation_columns(header: list[str], names: list[str]) -> list[int]:
    """The forearm's u1, u2 or a set's <muscle>.excitation columns."""
    if "u1" in header:
        return [header.index(f"u{i + 1}") for i in range(len(names))]
    return [header.index(f"{name}.excitation") for name in names]


def states(header: list[str], data: np.ndarray, names: list[str]) -> np.ndarray:
    """reference_model's states [θ, θ̇, Ft.., l̇m.., a..] at the rows."""
    columns = ["elbow.angle", "elbow.velocity"]
    for quantity in ("tendon_force", "fiber_velocity", "activation"):
        columns += [f"{name}.{quantity}" for name in names]
    return data[:, [header.index(c) for c in columns]]


def linear(t0: float, t1: float, u0: np.ndarray, u1: np.ndarray):
    """u(t) on [t0, t1], linear between u0 and u1."""

    def u(t: float) -> tuple[float, ...]:
        s = (t - t0) / (t1 - t0)
        return tuple((1.0 - s) * u0 + s * u1)

    return u


def replay(plan_csv_path: str | Path, model: rm.Model | None = None) -> dict:
    """Integrate the plan's excitations open loop from its first state with reference_model.

    Returns final_angle_error_deg (replayed − planned at the end), rms_angle_deg (over the
    plan's rows), final_velocity (rad/s, replayed), max_angle_error_deg, the plan's and the
    replay's end angles, the number of tendon mode switches of the replay, and the largest
    differences of tendon force (N) and fibre velocity (m/s) at the plan's rows (where a plan
    that rings in the stiff tendon mode would show it); final_rates is dx/dt at the replay's end
    (zero for a posture held at rest).
    """
    header, data = read_plan(plan_csv_path)
    names = muscle_names(header)
    if model is None:
        model = rm.Model()
    if model.size != len(names):
        raise ValueError(f"{plan_csv_path}: {len(names)} muscles in the plan, {model.size} in the model")
    time = data[:, header.index("time")]
    u = data[:, excitation_columns(header, names)]
    x = states(header, data, names)
    segments = [(time[k], linear(time[k], time[k + 1], u[k], u[k + 1])) for k in range(time.size - 1)]
    trajectory = rm.simulate(model, x[0], segments, time[-1], rtol=RTOL)
    replayed = trajectory.states(time)
    m = model.size
    force, velocity = slice(2, 2 + m), slice(2 + m, 2 + 2 * m)
    difference = np.degrees(replayed[:, 0] - x[:, 0])
    return {
        "final_angle_error_deg": float(difference[-1]),
        "rms_angle_deg": float(np.sqrt(np.mean(difference**2))),
        "max_angle_error_deg": float(np.max(np.abs(difference))),
        "final_velocity": float(replayed[-1, 1]),
        "planned_final_angle": float(x[-1, 0]),
        "replayed_final_angle": float(replayed[-1, 0]),
        "mode_switches": len(trajectory.pieces) - len(segments),
        "max_tendon_force_difference": float(np.max(np.abs(replayed[:, force] - x[:, force]))),
        "max_fiber_velocity_difference": float(np.max(np.abs(replayed[:, velocity] - x[:, velocity]))),
        "final_rates": model.rhs(replayed[-1], u[-1], trajectory.pieces[-1].slack).tolist(),
    }


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("plan", type=Path)
    parser.add_argument("--set", dest="set_path", help="muscle set TOML (default: the forearm)")
    args = parser.parse_args(argv)
    model = msr.model(msr.load(args.set_path)) if args.set_path else None
    result = replay(args.plan, model)
    for key, value in result.items():
        if isinstance(value, list):
            value = "[" + ", ".join(f"{v:.3g}" for v in value) + "]"
        print(f"{key}: {value:.6g}" if isinstance(value, float) else f"{key}: {value}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
