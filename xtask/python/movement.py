"""A planned movement played through the forearm's two FMUs (issue 17, item 4).

Usage:

    movement.py make-plan PLANT_FMU LQR_FMU PLAN.csv
    movement.py run PLANT_FMU LQR_FMU PLAN.csv OUT_DIR

``make-plan`` writes a dynamically consistent test plan in the plan format of
docs/planning.md (src/movement.rs) before the planner exists: the plant FMU in closed loop
with the controller FMU of issue 16 (``joint_position``, r = 1e-5, scheduled gains with the
holding excitations fed forward) following the minimum-jerk reach θ = 0 → −0.7854 rad in
0.5 s of reaching.py, then holding 0.5 s; every 1 ms row holds the excitations the plant got
over the next step and the plant's states (both FMUs at their default thesis geometry, as the
planning problem's). The real plans come from ``cargo xtask optimize``.

``run`` plays PLAN.csv: the controller FMU gets ``movement.file`` and tracks it, u =
u_d(t) − K(t) (x̂ − x_d(t)), with the time-varying LQR along it (``movement.gains =
time_varying``) or the schedule's gains at the plan's angle (``scheduled``), for the thesis's
full-state design (r = 0.01) and the joint-position one (r = 1e-5), each also with integral
action of θ − θ_plan; the feedforward alone
(the plant driven by the plan's excitations, no feedback) for contrast. Each on the nominal
arm, with a 2 kg hand load the plan and the controller do not know of (plant ``hand_mass =
2``), and starting 5° off the plan. The plan's end is held for ``HOLD`` s after it. Writes
OUT_DIR/movement.csv (every run's angle and excitations), OUT_DIR/movement_metrics.csv and
OUT_DIR/movement.png, and prints the table.
"""

from __future__ import annotations

import argparse
import csv
import math
from pathlib import Path

import numpy as np

import reaching

STEP = reaching.STEP
#: The reach of the test plan and its hold.
REACH = reaching.Movement("flex", 0.0, -0.7854)
PLAN_HOLD = 0.5
#: How long the plan's end is held after it in a run, in s.
HOLD = 1.0
#: The settling band around the plan's angle, in degrees.
SETTLED = 0.1
#: The hand load neither the plan nor the controller knows of, kg.
HAND_LOAD = 2.0
#: The start offset of the perturbed runs, rad (5°).
OFFSET = math.radians(5.0)
#: The controller designs played: the thesis's (full state, r = 0.01) and the one of issue 16
#: that follows reaches (joint position, r = 1e-5), each without and with integral action
#: (the full state's default weight 1000; 10 for joint position, whose stiff loop rings at
#: 1000 with a 2 kg load, docs/control.md "Reaching").
DESIGNS = (
    ("full_state, r = 0.01", {"strategy": "full_state", "r": 0.01}),
    ("full_state, r = 0.01, integral", {"strategy": "full_state", "r": 0.01, "integral_action": True}),
    ("joint_position, r = 1e-5", {"strategy": "joint_position", "r": 1e-5}),
    (
        "joint_position, r = 1e-5, integral",
        {"strategy": "joint_position", "r": 1e-5, "integral_action": True, "integral_weight": 10.0},
    ),
)


def columns(muscles, excitations) -> tuple[list[str], list[str]]:
    """The plan's state columns and the signals y1 … yN of a set of ``muscles`` (docs/planning.md)."""
    states = ["elbow.angle", "elbow.velocity"]
    for quantity in ("activation", "tendon_force", "fiber_length", "fiber_velocity"):
        states += [f"{m}.{quantity}" for m in muscles]
    return states, [f"y{k}" for k in range(1, 3 + 3 * len(muscles))]


def make_plan(
    plant_path: str,
    lqr_path: str,
    out: Path,
    reach: reaching.Movement = REACH,
    muscles=reaching.MUSCLES,
    excitations=reaching.EXCITATIONS,
) -> None:
    """Writes the test plan (see the module docs) to ``out``: by default the forearm's, for
    another set its ``muscles`` and their ``excitations`` (``<muscle>.excitation``)."""
    duration = reaching.MOVE + PLAN_HOLD
    lqr = reaching.Slave(lqr_path, "lqr")
    lqr.set({"strategy": "joint_position", "r": 1e-5, "scheduling": True, "feedforward": True})
    lqr.initialize(duration)
    plant = reaching.Slave(plant_path, "plant")
    plant.set({"initialization": "equilibrium", "initial.elbow.angle": reach.start})
    plant.initialize(duration)
    state_names, signals = columns(muscles, excitations)
    y_out, u_in, states = (plant.variables.vrs(n) for n in (signals, list(excitations), state_names))
    y_in, u_out = lqr.variables.vrs(signals), lqr.variables.vrs(list(excitations))
    reference_in = lqr.variables.vrs(["reference.angle", "reference.velocity"])
    steps = round(duration / STEP)
    rows = []
    for k in range(steps + 1):
        t = k * STEP
        lqr.set_floats(y_in, plant.get_floats(y_out))
        lqr.set_floats(reference_in, reach.reference(t))
        u = lqr.get_floats(u_out)
        rows.append([t, *u, *plant.get_floats(states)])
        if k == steps:
            break
        plant.set_floats(u_in, u)
        plant.fmu.doStep(t, STEP)
        lqr.fmu.doStep(t, STEP)
    plant.free()
    lqr.free()
    write_rows(out, ("time", *excitations, *state_names), rows)


def write_rows(path: Path, header, rows) -> None:
    """CSV with floats in Python's shortest round-trip form (the plan reads back exactly)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        w.writerows([[repr(float(v)) for v in row] for row in rows])


def read_plan(path: str) -> dict:
    """The plan's columns as arrays."""
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, k] for k, name in enumerate(header)}


def play(
    plant_path: str,
    lqr_path: str,
    plan_path: str,
    gains: str | None,
    controller: dict | None = None,
    plant: dict | None = None,
    hold: float = HOLD,
    muscles=reaching.MUSCLES,
    excitations=reaching.EXCITATIONS,
) -> dict:
    """One run of the plan: the controller with ``movement.gains = gains`` and the parameters
    ``controller`` in closed loop, or with ``gains = None`` the plant driven by the plan's
    excitations at each communication point. ``plant`` adds plant parameters; ``muscles`` and
    ``excitations`` name another set's. Returns the columns time, the excitations, elbow.angle
    and the plan's angle there (``plan.angle``), and ``warnings``."""
    plan = read_plan(plan_path)
    start, end = plan["time"][0], plan["time"][-1]
    duration = end - start + hold
    initial = {"initialization": "equilibrium", "initial.elbow.angle": float(plan["elbow.angle"][0])}
    body = reaching.Slave(plant_path, "plant")
    body.set({**initial, **(plant or {})})
    body.initialize(duration)
    lqr = None
    if gains is not None:
        lqr = reaching.Slave(lqr_path, "lqr")
        lqr.set({**(controller or {}), "movement.file": str(plan_path), "movement.gains": gains})
        lqr.initialize(duration)
    _, signals = columns(muscles, excitations)
    if lqr is not None:
        y_in, u_out = lqr.variables.vrs(signals), lqr.variables.vrs(list(excitations))
    y_out, u_in = body.variables.vrs(signals), body.variables.vrs(list(excitations))
    angle = body.variables.vrs(["elbow.angle"])
    steps = round(duration / STEP)
    rows = []
    for k in range(steps + 1):
        t = k * STEP
        if lqr is None:
            u = [float(np.interp(start + t, plan["time"], plan[name])) for name in excitations]
        else:
            lqr.set_floats(y_in, body.get_floats(y_out))
            u = lqr.get_floats(u_out)
        planned = float(np.interp(start + t, plan["time"], plan["elbow.angle"]))
        rows.append([t, *u, *body.get_floats(angle), planned])
        if k == steps:
            break
        body.set_floats(u_in, u)
        body.fmu.doStep(t, STEP)
        if lqr is not None:
            lqr.fmu.doStep(t, STEP)
    data = np.array(rows)
    names = ("time", *excitations, "elbow.angle", "plan.angle")
    result = {n: data[:, k] for k, n in enumerate(names)}
    result["warnings"] = body.warnings + (lqr.warnings if lqr else [])
    result["plan_duration"] = end - start
    body.free()
    if lqr is not None:
        lqr.free()
    return result


def metrics(columns: dict) -> dict:
    """RMS and largest |θ − θ_plan| over the plan (degrees), the error at the run's end, and
    the settling time: from the start, the time after which the error stays within
    ``SETTLED``° (None if it never does)."""
    t = columns["time"]
    error = np.degrees(columns["elbow.angle"] - columns["plan.angle"])
    during = t <= columns["plan_duration"] + 1e-12
    outside = np.nonzero(np.abs(error) > SETTLED)[0]
    if outside.size == 0:
        settling = 0.0
    elif outside[-1] == len(t) - 1:
        settling = None
    else:
        settling = float(t[outside[-1] + 1])
    return {
        "rms": float(np.sqrt(np.mean(error[during] ** 2))),
        "max": float(np.abs(error[during]).max()),
        "final": float(error[-1]),
        "settling": settling,
    }


#: The arms a plan is played on: label and plant parameters.
CASES = (
    ("nominal", {}),
    (f"{HAND_LOAD:g} kg hand load", {"hand_mass": HAND_LOAD}),
    ("start 5° off", None),
)


def cases(plan: dict) -> list[tuple[str, dict]]:
    """The CASES with the perturbed start's angle filled in from ``plan``."""
    offset = {"initial.elbow.angle": float(plan["elbow.angle"][0]) + OFFSET}
    return [(name, offset if extra is None else extra) for name, extra in CASES]


def run_all(plant_path: str, lqr_path: str, plan_path: str) -> list[dict]:
    """Every controller variant on every arm: records with design, gains, case, columns and
    metrics."""
    plan = read_plan(plan_path)
    runs = []
    for case, extra in cases(plan):
        variants = [("feedforward only", None, None)]
        for design, controller in DESIGNS:
            for gains in ("time_varying", "scheduled"):
                variants.append((design, gains, controller))
        for design, gains, controller in variants:
            columns = play(plant_path, lqr_path, plan_path, gains, controller, plant=extra)
            runs.append(
                {
                    "design": design,
                    "gains": gains or "none (open loop)",
                    "case": case,
                    "columns": columns,
                    "metrics": metrics(columns),
                }
            )
    return runs


def table(runs: list[dict]) -> str:
    lines = [
        "| arm | design | gains | RMS (°) | max (°) | final (°) | settled within 0.1° at (s) |",
        "|---|---|---|---|---|---|---|",
    ]
    for run in runs:
        m = run["metrics"]
        settling = "never" if m["settling"] is None else f"{m['settling']:.3f}"
        lines.append(
            f"| {run['case']} | {run['design']} | {run['gains']} | {m['rms']:.4f} | "
            f"{m['max']:.4f} | {m['final']:+.4f} | {settling} |"
        )
    return "\n".join(lines)


def plot(runs: list[dict], out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    arms = list(dict.fromkeys(run["case"] for run in runs))
    fig, axes = plt.subplots(2, len(arms), figsize=(5 * len(arms), 7), sharex=True, squeeze=False)
    for j, arm in enumerate(arms):
        chosen = [run for run in runs if run["case"] == arm]
        top, bottom = axes[0][j], axes[1][j]
        c = chosen[0]["columns"]
        top.plot(c["time"], np.degrees(c["plan.angle"]), "k--", label="plan", linewidth=1)
        for run in chosen:
            c = run["columns"]
            label = f"{run['design']}, {run['gains']}" if run["gains"][0] != "n" else run["design"]
            top.plot(c["time"], np.degrees(c["elbow.angle"]), label=label, linewidth=1)
            bottom.plot(c["time"], np.degrees(c["elbow.angle"] - c["plan.angle"]), linewidth=1)
        top.set_title(arm)
        top.set_ylabel("θ (°)")
        bottom.set_ylabel("θ − θ_plan (°)")
        bottom.set_xlabel("t (s)")
        for ax in (top, bottom):
            ax.grid(True, alpha=0.3)
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def write_runs(runs: list[dict], out_dir: Path) -> None:
    """movement.csv: time and, per run, its angle and excitations; movement_metrics.csv."""
    time = runs[0]["columns"]["time"]
    header, columns = ["time", "plan.angle"], [time, runs[0]["columns"]["plan.angle"]]
    for run in runs:
        tag = f"{run['case']} | {run['design']} | {run['gains']}"
        for name in ("elbow.angle", "u1", "u2"):
            header.append(f"{tag} | {name}")
            columns.append(run["columns"][name])
    write_rows(out_dir / "movement.csv", header, np.array(columns).T)
    with (out_dir / "movement_metrics.csv").open("w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["arm", "design", "gains", "rms_deg", "max_deg", "final_deg", "settling_s"])
        for run in runs:
            m = run["metrics"]
            w.writerow([run["case"], run["design"], run["gains"], m["rms"], m["max"], m["final"], m["settling"]])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    made = sub.add_parser("make-plan")
    ran = sub.add_parser("run")
    for p in (made, ran):
        p.add_argument("plant_fmu")
        p.add_argument("lqr_fmu")
        p.add_argument("plan")
    ran.add_argument("out_dir")
    args = parser.parse_args()
    if args.command == "make-plan":
        make_plan(args.plant_fmu, args.lqr_fmu, Path(args.plan))
        return
    out = Path(args.out_dir)
    out.mkdir(parents=True, exist_ok=True)
    runs = run_all(args.plant_fmu, args.lqr_fmu, args.plan)
    write_runs(runs, out)
    plot(runs, out / "movement.png")
    print(table(runs))


if __name__ == "__main__":
    main()
