"""Reaching movements of the forearm: forearm_plant.fmu and forearm_lqr.fmu in closed loop
through fmpy, the controller following a minimum-jerk reference (issue 16, item 3).

Usage: reaching.py PLANT_FMU LQR_FMU [--figure-dir DIR] prints the markdown tables of
docs/control.md's "Reaching" (every movement, design, variant and geometry) and, with
``--figure-dir``, writes its reach_*.png plots; ``cargo xtask demo --reach`` runs one reach
(demo_reach.py). Every communication point t_k (1 ms apart) the master reads the plant's
y1 … y8, sets them and the reference θr(t_k), θ̇r(t_k) on the controller, reads its u1, u2,
sets them on the plant and steps both. The plant starts at rest at the equilibrium of the
movement's start angle (``initialization = equilibrium``), the biceps holding it.

A movement goes from ``start`` to ``end`` along a minimum-jerk path in ``MOVE`` s, then holds
``end`` for ``HOLD`` s. A variant is a set of controller parameters (fixed gains of θ = 0,
scheduled gains with or without the feedforward of the holding excitations, integral action)
and plant parameters (a hand load the controller does not know of); both FMUs get the same
``geometry``. ``metrics`` gives the numbers of docs/control.md's reaching table, ``table`` the
table itself. Both FMI versions run (``Slave``); variables are addressed by name
(``fmu_variables``).
"""

from __future__ import annotations

import argparse
import csv
import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.fmi3 import FMU3Slave

from fmu_variables import Variables
from unpacked import unpack

STEP = 1e-3
#: Duration of the minimum-jerk movement and of the hold after it, in s.
MOVE = 0.5
HOLD = 1.5
SIGNALS = [f"y{k}" for k in range(1, 9)]
EXCITATIONS = ["u1", "u2"]
MUSCLES = ("biceps", "triceps")
#: The plant outputs recorded, the columns after time, reference and excitations.
RECORDED = (
    "elbow.angle",
    "elbow.velocity",
    "biceps.activation",
    "triceps.activation",
    "biceps.tendon_force",
    "triceps.tendon_force",
    "biceps.fiber_length",
    "triceps.fiber_length",
    "biceps.fiber_velocity",
    "triceps.fiber_velocity",
    "biceps.tendon_strain",
    "triceps.tendon_strain",
)
#: The physiological limits the plant watches (src/physiology.rs): tendon rupture strain and
#: the force–length range of lm/lo where a fibre produces active force.
RUPTURE_STRAIN = 0.10
FORCE_LENGTH_RANGE = (0.5, 1.5)
#: A number in a warning, elided to group the warnings by kind.
NUMBER = re.compile(r"-?\d+(\.\d+)?")
#: fmi3Status / fmi2Status of a warning and of an error.
WARNING = 1
ERROR = 3


@dataclass(frozen=True)
class Movement:
    name: str
    start: float
    end: float

    def reference(self, t: float) -> tuple[float, float]:
        """The minimum-jerk reference θr(t), θ̇r(t): a quintic from rest at ``start`` to rest at
        ``end`` over [0, MOVE], then ``end``."""
        s = min(max(t / MOVE, 0.0), 1.0)
        span = self.end - self.start
        angle = self.start + span * s**3 * (10 - 15 * s + 6 * s * s)
        velocity = span / MOVE * 30 * s * s * (1 - s) ** 2
        return angle, velocity


MOVEMENTS = (
    Movement("flex", 0.0, -math.pi / 4),
    Movement("return", -math.pi / 4, 0.0),
    Movement("extend", 0.0, math.pi / 3),
)


@dataclass(frozen=True)
class Variant:
    """A controller design (its parameters) and, optionally, a load on the plant."""

    name: str
    controller: dict
    plant: dict = field(default_factory=dict)

    def loaded(self, hand_mass: float) -> Variant:
        return Variant(
            f"{self.name} + {hand_mass:g} kg", self.controller, {**self.plant, "hand_mass": hand_mass}
        )


FIXED = Variant("fixed gains of θ = 0", {"tracking": True, "scheduling": False, "operating_angle": 0.0})
SCHEDULED = Variant("scheduled", {"scheduling": True, "feedforward": False})
FEEDFORWARD = Variant("scheduled + feedforward", {"scheduling": True, "feedforward": True})
INTEGRAL = Variant(
    "scheduled + feedforward + integral",
    {"scheduling": True, "feedforward": True, "integral_action": True},
)
VARIANTS = (FIXED, SCHEDULED, FEEDFORWARD, INTEGRAL)
#: The hand load the controller does not know of (issue 16: "also with a 2 kg hand load").
HAND_LOAD = 2.0


class Slave:
    """A co-simulation instance of an FMI 3 or FMI 2 FMU, its variables set and read by name;
    the messages it logs with status Warning are kept in ``warnings``, those with Error in
    ``errors``."""

    def __init__(self, path: str, name: str):
        description, directory = unpack(path)
        self.variables = Variables(description)
        self.fmi2 = description.fmiVersion == "2.0"
        kind = FMU2Slave if self.fmi2 else FMU3Slave
        self.fmu = kind(
            guid=description.guid,
            unzipDirectory=directory,
            modelIdentifier=description.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.warnings: list[str] = []
        self.errors: list[str] = []
        if self.fmi2:
            self._callbacks = fmi2CallbackFunctions()
            self._callbacks.logger = fmi2CallbackLoggerTYPE(
                lambda env, inst, status, category, message: self._log(status, message)
            )
            self.fmu.instantiate(callbacks=self._callbacks)
        else:
            self.fmu.instantiate(
                logMessage=lambda env, status, category, message: self._log(status, message)
            )

    def _log(self, status: int, message: bytes) -> None:
        if status == WARNING:
            self.warnings.append(message.decode())
        elif status == ERROR:
            self.errors.append(message.decode())

    def set(self, values: dict) -> None:
        """Sets ``values`` by name: floats, Booleans (bools), Enumerations (by item), Int64s,
        Strings."""
        for name, value in values.items():
            variable = self.variables.variable(name)
            value = self.variables.value(name, value)
            vr = [variable.valueReference]
            if variable.type == "Boolean":
                self.fmu.setBoolean(vr, [value])
            elif variable.type == "String":
                self.fmu.setString(vr, [value])
            elif variable.type in ("Enumeration", "Int64", "Integer"):
                (self.fmu.setInteger if self.fmi2 else self.fmu.setInt64)(vr, [value])
            else:
                self.set_floats(vr, [float(value)])

    def set_floats(self, vrs: list[int], values) -> None:
        (self.fmu.setReal if self.fmi2 else self.fmu.setFloat64)(vrs, list(values))

    def get_floats(self, vrs: list[int]) -> list[float]:
        return (self.fmu.getReal if self.fmi2 else self.fmu.getFloat64)(vrs)

    def initialize(self, stop_time: float) -> None:
        if self.fmi2:
            self.fmu.setupExperiment(startTime=0.0, stopTime=stop_time)
            self.fmu.enterInitializationMode()
        else:
            self.fmu.enterInitializationMode(startTime=0.0, stopTime=stop_time)
        self.fmu.exitInitializationMode()

    def free(self) -> None:
        self.fmu.terminate()
        self.fmu.freeInstance()


def reach(
    plant_path: str,
    lqr_path: str,
    movement: Movement,
    variant: Variant,
    geometry: str = "consistent",
    strategy: str = "full_state",
    controller: dict | None = None,
    step: float = STEP,
) -> dict:
    """The closed loop of ``movement`` under ``variant``: the columns time, reference.angle,
    reference.velocity, u1, u2, RECORDED and each muscle's lm/lo (``<muscle>.normalized_fiber_length``)
    as arrays, and ``warnings``, the warnings both FMUs logged. ``controller`` adds controller
    parameters (r, …) to the variant's."""
    duration = MOVE + HOLD
    lqr = Slave(lqr_path, "lqr")
    lqr.set({"geometry": geometry, "strategy": strategy, **variant.controller, **(controller or {})})
    lqr.initialize(duration)
    plant = Slave(plant_path, "plant")
    plant.set(
        {
            "geometry": geometry,
            "initialization": "equilibrium",
            "initial.elbow.angle": movement.start,
            **variant.plant,
        }
    )
    plant.initialize(duration)
    y_out, u_in, outputs = (plant.variables.vrs(n) for n in (SIGNALS, EXCITATIONS, RECORDED))
    y_in, u_out = lqr.variables.vrs(SIGNALS), lqr.variables.vrs(EXCITATIONS)
    reference_in = lqr.variables.vrs(["reference.angle", "reference.velocity"])
    steps = round(duration / step)
    rows = []
    for k in range(steps + 1):
        t = k * step
        reference = movement.reference(t)
        lqr.set_floats(y_in, plant.get_floats(y_out))
        lqr.set_floats(reference_in, reference)
        u = lqr.get_floats(u_out)
        rows.append([t, *reference, *u, *plant.get_floats(outputs)])
        if k == steps:
            break
        plant.set_floats(u_in, u)
        plant.fmu.doStep(t, step)
        lqr.fmu.doStep(t, step)
    header = ["time", "reference.angle", "reference.velocity", *EXCITATIONS, *RECORDED]
    data = np.array(rows)
    columns = {name: data[:, k] for k, name in enumerate(header)}
    columns["warnings"] = plant.warnings + lqr.warnings
    optimal = plant.get_floats(plant.variables.vrs([f"{m}.optimal_length" for m in MUSCLES]))
    for muscle, lo in zip(MUSCLES, optimal):
        columns[f"{muscle}.normalized_fiber_length"] = columns[f"{muscle}.fiber_length"] / lo
    plant.free()
    lqr.free()
    return columns


def metrics(columns: dict) -> dict:
    """The numbers of one run: RMS angle error θ − θr over the movement and over the run, the
    error at the end and its peak (all in degrees), each excitation's range and the fraction of
    communication steps it sits at 0 or 1 (where the controller clamps it), each muscle's
    peak tendon strain and range of lm/lo, and the number of warnings."""
    time = columns["time"]
    error = np.degrees(columns["elbow.angle"] - columns["reference.angle"])
    moving = time <= MOVE + 1e-12
    result = {
        "rms_move": float(np.sqrt(np.mean(error[moving] ** 2))),
        "rms_all": float(np.sqrt(np.mean(error**2))),
        "final": float(error[-1]),
        "peak": float(np.abs(error).max()),
        "warnings": len(columns["warnings"]),
    }
    for k, muscle in enumerate(MUSCLES, start=1):
        u = columns[f"u{k}"]
        result[f"u{k}_range"] = (float(u.min()), float(u.max()))
        result[f"u{k}_at_limit"] = float(np.mean((u <= 0.0) | (u >= 1.0)))
        result[f"{muscle}_strain"] = float(columns[f"{muscle}.tendon_strain"].max())
        lengths = columns[f"{muscle}.normalized_fiber_length"]
        result[f"{muscle}_lm"] = (float(lengths.min()), float(lengths.max()))
    return result


#: The targets of issue 16 for the scheduled designs, in degrees.
RMS_TARGET = 1.0
FINAL_TARGET = 0.05


def within_limits(m: dict) -> bool:
    """Excitations in [0, 1] and every muscle inside the limits the plant watches."""
    return all(
        0.0 <= m[f"u{k}_range"][0] and m[f"u{k}_range"][1] <= 1.0
        and m[f"{muscle}_strain"] < RUPTURE_STRAIN
        and FORCE_LENGTH_RANGE[0] < m[f"{muscle}_lm"][0]
        and m[f"{muscle}_lm"][1] < FORCE_LENGTH_RANGE[1]
        for k, muscle in enumerate(MUSCLES, start=1)
    )


def meets_targets(m: dict) -> bool:
    return m["rms_move"] < RMS_TARGET and abs(m["final"]) < FINAL_TARGET and within_limits(m)


@dataclass(frozen=True)
class Design:
    """A strategy and input-weight scale r of the controller, shared by a table's variants."""

    strategy: str
    r: float
    #: The LQI weight of the integral variants (None: the controller's default).
    integral_weight: float | None = None

    @property
    def name(self) -> str:
        return f"{self.strategy}, r = {self.r:g}"

    @property
    def weights(self) -> dict:
        """The controller parameters beside the strategy."""
        extra = {} if self.integral_weight is None else {"integral_weight": self.integral_weight}
        return {"r": self.r, **extra}

    @property
    def controller(self) -> dict:
        return {"strategy": self.strategy, **self.weights}


#: The thesis's design (the controller's defaults) and the one found to meet the targets:
#: joint-position weight, r a thousand times smaller, and an integral weight of 10: with the
#: default 1000 (chosen for the full-state Monte Carlo) its stiff loop with a 2 kg point mass
#: on the hand rings at the excitation limits (docs/control.md, "Reaching").
DESIGNS = (Design("full_state", 0.01), Design("joint_position", 1e-5, 10.0))
#: The variants of each table: the four designs, and loaded versions of the scheduled ones
#: (the 2 kg as the thesis's (4.15) takes a hand mass, gravity only, and as a point mass that
#: also adds its inertia).
TABLE_VARIANTS = (
    *VARIANTS,
    FEEDFORWARD.loaded(HAND_LOAD),
    INTEGRAL.loaded(HAND_LOAD),
    Variant(
        f"{INTEGRAL.name} + {HAND_LOAD:g} kg with inertia",
        INTEGRAL.controller,
        {"hand_mass": HAND_LOAD, "hand_inertia": "point_mass"},
    ),
)
GEOMETRIES = ("consistent", "thesis")


def run_all(plant_path: str, lqr_path: str, designs=DESIGNS, variants=TABLE_VARIANTS) -> list[dict]:
    """Every movement under every design, variant and geometry: one record per run with its
    keys design, movement, variant, geometry, columns and metrics."""
    runs = []
    for design in designs:
        for movement in MOVEMENTS:
            for variant in variants:
                for geometry in GEOMETRIES:
                    columns = reach(
                        plant_path, lqr_path, movement, variant, geometry,
                        design.strategy, design.weights,
                    )
                    runs.append({
                        "design": design, "movement": movement, "variant": variant,
                        "geometry": geometry, "columns": columns, "metrics": metrics(columns),
                    })
    return runs


def movement_label(movement: Movement) -> str:
    def angle(a: float) -> str:
        return "0" if a == 0 else f"{a / math.pi:+.3g}π"

    return f"{angle(movement.start)} → {angle(movement.end)}"


def table(runs: list[dict], design: Design) -> str:
    """The markdown table of ``design``'s runs: the consistent geometry's metrics, and the
    thesis geometry's RMS over the movement and final error beside them."""
    lines = [
        "| movement | variant | RMS 0–0.5 s (°) | RMS 0–2 s (°) | final (°) | peak (°) "
        "| u1 range | u2 range | at 0 or 1: u1, u2 | peak strain biceps, triceps "
        "| lm/lo biceps, triceps | meets | thesis geometry: RMS 0–0.5 s, final (°) |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    by_key = {(r["design"], r["movement"], r["variant"].name, r["geometry"]): r["metrics"] for r in runs}
    for run in runs:
        if run["design"] != design or run["geometry"] != "consistent":
            continue
        m = run["metrics"]
        t = by_key[(run["design"], run["movement"], run["variant"].name, "thesis")]
        lines.append(
            f"| {movement_label(run['movement'])} | {run['variant'].name} "
            f"| {m['rms_move']:.3f} | {m['rms_all']:.3f} | {m['final']:+.4f} | {m['peak']:.3f} "
            f"| {m['u1_range'][0]:.3f}–{m['u1_range'][1]:.3f} "
            f"| {m['u2_range'][0]:.3f}–{m['u2_range'][1]:.3f} "
            f"| {100 * m['u1_at_limit']:.0f} %, {100 * m['u2_at_limit']:.0f} % "
            f"| {100 * m['biceps_strain']:.2f} %, {100 * m['triceps_strain']:.2f} % "
            f"| {m['biceps_lm'][0]:.2f}–{m['biceps_lm'][1]:.2f}, "
            f"{m['triceps_lm'][0]:.2f}–{m['triceps_lm'][1]:.2f} "
            f"| {'yes' if meets_targets(m) else 'no'} "
            f"| {t['rms_move']:.3f}, {t['final']:+.4f} |"
        )
    return "\n".join(lines)


#: The strategies and input-weight scales of the design table (``strategy_table``).
STRATEGIES = ("joint_position", "muscle_length", "full_state")
SCALES = (1e-2, 1e-3, 1e-4, 1e-5)


def strategy_table(plant_path: str, lqr_path: str, movement: Movement = MOVEMENTS[0]) -> str:
    """How the design decides the reach: RMS error over the movement and final error of
    ``movement`` (consistent geometry) under scheduled gains with feedforward, without and
    with integral action, for every strategy and r of SCALES."""
    lines = [
        f"| strategy | r | RMS 0–{MOVE:g} s (°) | final (°) | with integral: RMS, final (°) |",
        "|---|---|---|---|---|",
    ]
    for strategy in STRATEGIES:
        for r in SCALES:
            m, i = (
                metrics(reach(plant_path, lqr_path, movement, v, strategy=strategy, controller={"r": r}))
                for v in (FEEDFORWARD, INTEGRAL)
            )
            lines.append(
                f"| {strategy} | {r:g} | {m['rms_move']:.3f} | {m['final']:+.4f} "
                f"| {i['rms_move']:.3f}, {i['final']:+.4f} |"
            )
    return "\n".join(lines)


def write_csv(columns: dict, path: Path) -> None:
    names = [n for n, c in columns.items() if isinstance(c, np.ndarray)]
    with open(path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(names)
        writer.writerows(zip(*(columns[n] for n in names)))


def plot(runs: list[dict], title: str, path: Path) -> None:
    """θ and θr, the error, the excitations and the tendon strains of ``runs`` (one movement),
    one line style per variant."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(5, 1, sharex=True, figsize=(9, 12))
    reference = runs[0]["columns"]
    axes[0].plot(reference["time"], np.degrees(reference["reference.angle"]), "k:", label="θr")
    for k, run in enumerate(runs):
        c, name = run["columns"], run["variant"].name
        color = f"C{k}"
        axes[0].plot(c["time"], np.degrees(c["elbow.angle"]), color=color, label=name)
        axes[1].plot(c["time"], np.degrees(c["elbow.angle"] - c["reference.angle"]), color=color)
        axes[2].plot(c["time"], c["u1"], color=color)
        axes[2].plot(c["time"], c["u2"], color=color, linestyle="--")
        axes[3].plot(c["time"], 100 * c["biceps.tendon_strain"], color=color)
        axes[3].plot(c["time"], 100 * c["triceps.tendon_strain"], color=color, linestyle="--")
        axes[4].plot(c["time"], c["biceps.normalized_fiber_length"], color=color)
        axes[4].plot(c["time"], c["triceps.normalized_fiber_length"], color=color, linestyle="--")
    labels = (
        "θ, θr (°)", "θ − θr (°)", "excitation (— u1, -- u2)",
        "tendon strain (%)\n(— biceps, -- triceps)", "lm/lo\n(— biceps, -- triceps)",
    )
    for axis, label in zip(axes, labels):
        axis.set_ylabel(label)
        axis.grid(alpha=0.3)
    axes[1].axhline(0.0, color="k", linewidth=0.5)
    axes[0].legend(fontsize=7, loc="best")
    axes[-1].set_xlabel("time (s)")
    figure.suptitle(title)
    figure.tight_layout()
    figure.savefig(path, dpi=90)
    plt.close(figure)


def figure_name(design: Design, movement: Movement, geometry: str) -> str:
    return f"reach_{design.strategy}_{movement.name}_{geometry}.png"


def warning_summary(runs: list[dict], geometry: str) -> str:
    """The kinds of warning the runs with ``geometry`` logged (numbers elided), each with the
    number of runs that logged it and its first instance."""
    selected = [r for r in runs if r["geometry"] == geometry]
    kinds: dict[str, list[str]] = {}
    for run in selected:
        first_of_kind: dict[str, str] = {}
        for warning in run["columns"]["warnings"]:
            first_of_kind.setdefault(NUMBER.sub("…", warning), warning)
        for kind, warning in first_of_kind.items():
            kinds.setdefault(kind, []).append(warning)
    if not kinds:
        return f"none in {len(selected)} runs"
    return "; ".join(f"{len(w)} of {len(selected)} runs: {w[0]}" for w in kinds.values())


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("plant_fmu")
    parser.add_argument("lqr_fmu")
    parser.add_argument("--figure-dir", type=Path, help="write the reach_*.png plots here")
    parser.add_argument("--geometry-figures", nargs="+", default=["consistent"], choices=GEOMETRIES)
    args = parser.parse_args(argv)
    print(f"### The design: {movement_label(MOVEMENTS[0])}, scheduled + feedforward\n")
    print(strategy_table(args.plant_fmu, args.lqr_fmu))
    runs = run_all(args.plant_fmu, args.lqr_fmu)
    for design in DESIGNS:
        print(f"\n### {design.name}\n")
        print(table(runs, design))
    for geometry in GEOMETRIES:
        print(f"\nwarnings with geometry = {geometry}: {warning_summary(runs, geometry)}")
    if args.figure_dir:
        args.figure_dir.mkdir(parents=True, exist_ok=True)
        for design in DESIGNS:
            for movement in MOVEMENTS:
                for geometry in args.geometry_figures:
                    selected = [
                        r for r in runs
                        if r["design"] == design and r["movement"] == movement
                        and r["geometry"] == geometry
                    ]
                    path = args.figure_dir / figure_name(design, movement, geometry)
                    plot(
                        selected,
                        f"reach {movement_label(movement)} in {MOVE:g} s, {design.name}, "
                        f"geometry = {geometry}",
                        path,
                    )
                    print(f"wrote {path}")


if __name__ == "__main__":
    main()
