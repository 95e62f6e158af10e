"""The PNG counterparts of the thesis's figures, from the data `cargo xtask figures` writes.

Usage: figures.py OUT_DIR. Reads OUT_DIR/figures.json (the index written by
xtask/src/figures.rs) and the files under OUT_DIR/data, and writes one PNG per thesis figure
into OUT_DIR, named after it (fig5_3.png, ...).
"""

import csv
import json
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

#: Line style and legend label of each formulation, in the order of FormulationKind::ALL.
FORMULATIONS = {
    "full": ("-", "Full (10 states)"),
    "length_velocity": ("--", "muscle length-velocity (8)"),
    "force_velocity": (":", "tendon force-muscle velocity (8)"),
}
#: Thesis figure numbers of the scenario trajectories and of their tendon strains.
SCENARIOS = {
    "passive": ("5.3", "5.7", "Passive Simulation with no Weight"),
    "passive_5kg": ("5.4", "5.8", "Passive Simulation with Weight (5 kg)"),
    "active": ("5.5", "5.9", "Active Simulation with no Weight"),
    "active_5kg": ("5.6", "5.10", "Active Simulation with Weight (5 kg)"),
}
#: The four panels of a trajectory figure: column, title, unit, scale from SI.
PANELS = [
    ("elbow.angle", "Angle", "deg", 180 / math.pi),
    ("elbow.velocity", "Angle Velocity", "deg/s", 180 / math.pi),
    ("biceps.tendon_force", "Bicep Tendon Force", "N", 1.0),
    ("triceps.tendon_force", "Tricep Tendon Force", "N", 1.0),
]
#: Receptor groups as the thesis plots them: (name, [(signal index, legend label)]).
#: y = C x (model.md): y1 joint angle, y2 joint velocity, y3-y4 Golgi tendon organs,
#: y5-y6 spindles, y7-y8 Renshaw cells (activations); biceps first in each pair.
JOINT = ("joint receptors", [(0, "y1 joint angle"), (1, "y2 joint velocity")])
SPINDLES = ("muscle spindles", [(4, "y5 bicep spindle"), (5, "y6 tricep spindle")])
TENDON_ORGANS = ("Golgi tendon organs", [(2, "y3 bicep GTO"), (3, "y4 tricep GTO")])
RENSHAW = ("Renshaw cells", [(6, "y7 bicep Renshaw"), (7, "y8 tricep Renshaw")])
#: Figures 8.1-8.10: (number, strategy, strategy's name in the thesis, receptor group).
#: The thesis draws joint receptors, spindles and tendon organs for the joint and length
#: strategies (8.1-8.6) and adds the Renshaw cells for the full-state strategy (8.7-8.10).
GAIN_FIGURES = [
    ("8.1", "joint_position", "joint", JOINT),
    ("8.2", "joint_position", "joint", SPINDLES),
    ("8.3", "joint_position", "joint", TENDON_ORGANS),
    ("8.4", "muscle_length", "length", JOINT),
    ("8.5", "muscle_length", "length", SPINDLES),
    ("8.6", "muscle_length", "length", TENDON_ORGANS),
    ("8.7", "full_state", "full state", JOINT),
    ("8.8", "full_state", "full state", SPINDLES),
    ("8.9", "full_state", "full state", TENDON_ORGANS),
    ("8.10", "full_state", "full state", RENSHAW),
]


#: Panels of the loop figures 7.1, 7.2, 8.11 and 8.13: column, title, unit, scale from SI.
LOOP_PANELS = [
    ("elbow.angle", "Angle", "deg", 180 / math.pi),
    ("biceps.tendon_force", "Bicep Tendon Force", "N", 1.0),
    ("triceps.tendon_force", "Tricep Tendon Force", "N", 1.0),
    ("biceps.activation", "Bicep Activation", "-", 1.0),
]
#: Panels of Figures 8.12 and 8.14.
LENGTH_PANELS = [
    ("biceps.fiber_length", "Bicep Muscle Length", "mm", 1e3),
    ("biceps.tendon_strain", "Bicep Tendon Strain", "%", 100.0),
]
#: Line style and legend label of each strategy.
STRATEGIES = {
    "joint_position": ("-", "joint position"),
    "muscle_length": ("--", "muscle length"),
    "full_state": (":", "full state"),
}


def read_csv(path: Path) -> dict[str, list[float]]:
    """The columns of a trajectory CSV, by name."""
    with path.open(newline="") as f:
        rows = csv.reader(f)
        names = next(rows)
        columns: dict[str, list[float]] = {name: [] for name in names}
        for row in rows:
            for name, value in zip(names, row):
                columns[name].append(float(value))
    return columns


def save(fig: plt.Figure, out: Path, number: str) -> None:
    path = out / f"fig{number.replace('.', '_')}.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    print(f"wrote {path}")


def trajectory_figure(runs, title: str, panels=PANELS) -> plt.Figure:
    """A panel per entry of `panels` (2 or 4) against time; `runs`: [(columns, style, label)]."""
    rows = len(panels) // 2
    fig, axes = plt.subplots(rows, 2, figsize=(11, 3.75 * rows + 0.75), sharex=True)
    axes = axes.reshape(rows, 2)
    for ax, (column, name, unit, scale) in zip(axes.flat, panels):
        for columns, style, label in runs:
            ax.plot(
                columns["time"],
                [v * scale for v in columns[column]],
                style,
                label=label,
            )
        ax.set_title(name)
        ax.set_ylabel(f"{name} ({unit})")
        ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("time (s)")
    axes[0, 0].legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    return fig


def scenario_runs(data: Path, files: dict[str, str]):
    return [
        (read_csv(data / files[kind]), style, label)
        for kind, (style, label) in FORMULATIONS.items()
    ]


def scenario_figures(index, data: Path, out: Path) -> None:
    """Figures 5.3-5.6 (trajectories) and 5.7-5.10 (tendon strains)."""
    rupture = 100 * index["rupture_strain"]
    for name, (trajectories, strains, caption) in SCENARIOS.items():
        runs = scenario_runs(data, index["scenarios"][name])
        title = f"Thesis Figure {trajectories}: Trajectories for {caption}"
        save(trajectory_figure(runs, title), out, trajectories)

        fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
        for ax, muscle in zip(axes, ["biceps", "triceps"]):
            for columns, style, label in runs:
                strain = [100 * v for v in columns[f"{muscle}.tendon_strain"]]
                ax.plot(columns["time"], strain, style, label=label)
            ax.axhline(rupture, color="red", lw=1, label=f"rupture ({rupture:g} %)")
            ax.set_title(f"{muscle.capitalize()} tendon strain")
            ax.set_xlabel("time (s)")
            ax.set_ylabel("tendon strain (%)")
            ax.grid(alpha=0.3)
        axes[0].legend(fontsize=8)
        fig.suptitle(f"Thesis Figure {strains}: Tendon Strains for {caption}")
        fig.tight_layout()
        save(fig, out, strains)


def initial_value_figures(index, data: Path, out: Path) -> None:
    """Figures 5.1 (accurate initial values) and 5.2 (the inaccurate ones of (5.8))."""
    runs = scenario_runs(data, index["scenarios"]["passive"])
    title = "Thesis Figure 5.1: Simulation with Accurate IC's (passive, lm = ltm(0) - lts)"
    save(trajectory_figure(runs, title), out, "5.1")

    inaccurate = index["inaccurate"]
    lm = ", ".join(f"{v:g}" for v in inaccurate["fiber_length"])
    strain = ", ".join(f"{100 * v:.2f} %" for v in inaccurate["initial_tendon_strain"])
    if "skipped" in inaccurate:
        print(f"Figure 5.2 skipped (lm = ({lm}), strain {strain}): {inaccurate['skipped']}")
        return
    accurate = runs[0][0]
    title = (
        f"Thesis Figure 5.2: Simulation with Inaccurate IC's "
        f"(Full model, lm = ({lm}) m, Ft = 0; initial tendon strain {strain})"
    )
    fig = trajectory_figure(
        [
            (read_csv(data / inaccurate["file"]), "-", "Full, inaccurate IC's (5.8)"),
            (accurate, "--", "Full, accurate IC's"),
        ],
        title,
    )
    save(fig, out, "5.2")


def gain_figures(index, data: Path, out: Path) -> None:
    """Figures 8.1-8.10: the gains K_y = K C^-1 on the receptor signals against r."""
    gains = json.loads((data / index["gains"]).read_text())
    r = gains["r"]
    for number, strategy, thesis_name, (group, signals) in GAIN_FIGURES:
        per_r = gains[strategy]
        fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
        for pool, (ax, target) in enumerate(zip(axes, ["Bicep", "Tricep"])):
            for k, label in signals:
                ax.plot(r, [g[pool][k] for g in per_r], label=label)
            ax.axhline(0.0, color="grey", lw=0.5)
            ax.set_xscale("log")
            ax.set_title(f"Feedback to {target} motoneurons (u{pool + 1})")
            ax.set_xlabel("input weight r (-)")
            ax.set_ylabel("gain K_y (u = un − K_y (y − yn))")
            ax.grid(alpha=0.3, which="both")
            ax.legend(fontsize=8)
        fig.suptitle(
            f"Thesis Figure {number}: Feedback from {group} to motoneurons "
            f"for {thesis_name} strategy"
        )
        fig.tight_layout()
        save(fig, out, number)


def loop_figures(index, data: Path, out: Path) -> None:
    """Figures 7.1, 7.2 (open loop) and 8.11-8.14 (closed loops) from xn + z0."""
    loops = index["loops"]
    z0 = ", ".join(f"{v:g}" for v in loops["perturbation"])
    start = f"from xn + z0, z0 = [{z0}], u = un"
    for model, number, caption in [
        ("linear", "7.1", "Trajectory of the linear system"),
        ("nonlinear", "7.2", "Trajectory of the nonlinear system"),
    ]:
        runs = [(read_csv(data / loops["open_loop"][model]), "-", f"{model}, open loop")]
        title = f"Thesis Figure {number}: {caption} ({start})"
        save(trajectory_figure(runs, title, LOOP_PANELS), out, number)
    for model, numbers, caption in [
        ("linear", ("8.11", "8.12"), "linear system"),
        ("nonlinear", ("8.13", "8.14"), "nonlinear system"),
    ]:
        files = loops["closed_loop"][model]
        runs = [
            (read_csv(data / files[name]), style, label)
            for name, (style, label) in STRATEGIES.items()
        ]
        title = f"Thesis Figure {numbers[0]}: Trajectories of the strategies, {caption} (LQR, r = 0.01)"
        save(trajectory_figure(runs, title, LOOP_PANELS), out, numbers[0])
        title = f"Thesis Figure {numbers[1]}: Bicep length and tendon strain, {caption}"
        save(trajectory_figure(runs, title, LENGTH_PANELS), out, numbers[1])


def main(out_dir: str) -> None:
    out = Path(out_dir)
    data = out / "data"
    index = json.loads((out / "figures.json").read_text())
    initial_value_figures(index, data, out)
    scenario_figures(index, data, out)
    gain_figures(index, data, out)
    loop_figures(index, data, out)


if __name__ == "__main__":
    main(*sys.argv[1:])
