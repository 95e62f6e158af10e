"""Why the full-state design lags a reach: its target x* holds the muscle states at the static
operating point x_op(θr). A master-side check (docs/control.md, "Reaching").

Usage: reaching_target.py PLANT_FMU LQR_FMU. The controller computes u = un(θr) − K (x̂ − x*)
with x̂ = C⁻¹ y and x* = x_op(θr) but for θ, θ̇. Handing it the signals y − C (x_d − x*) and
adding u_d − un(θr) to its output gives the law u_d − K (x̂ − x_d) of a target (x_d, u_d) that
the movement can follow: x_d, u_d are the states and excitations of a run that tracks (the
joint-position design of ``reaching.DESIGNS``), with θ, θ̇ the reference's. C comes from the
plant by differences (the signals are linear in the state), x_op(θr) and un(θr) from the
plant's equilibria on a grid of angles (``initialization = equilibrium``; the controller's
operating point at an angle is that equilibrium to the last bit). Prints the full-state
design's RMS error over the movement and final error with neither shift, each alone and both.
"""

from __future__ import annotations

import sys

import numpy as np

import reaching

#: The plant's initial.* parameters and outputs of the controller's state, in its order.
INITIAL = [
    "initial.elbow.angle", "initial.elbow.velocity",
    "initial.biceps.tendon_force", "initial.triceps.tendon_force",
    "initial.biceps.fiber_velocity", "initial.triceps.fiber_velocity",
    "initial.biceps.activation", "initial.triceps.activation",
]
STATE = [
    "elbow.angle", "elbow.velocity", "biceps.tendon_force", "triceps.tendon_force",
    "biceps.fiber_velocity", "triceps.fiber_velocity", "biceps.activation", "triceps.activation",
]
#: Increments of the differences, per state: small against each state's scale, and exact
#: anyway for linear signals (up to rounding).
INCREMENTS = [1e-4, 1e-3, 1.0, 1.0, 1e-4, 1e-4, 1e-3, 1e-3]
GEOMETRY = "consistent"
GRID_POINTS = 121


def plant_at(plant_path: str, values: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The plant's signals y, state and holding excitations after initialization with
    ``values``."""
    plant = reaching.Slave(plant_path, "plant")
    plant.set({"geometry": GEOMETRY, **values})
    plant.initialize(reaching.MOVE + reaching.HOLD)
    y, x, holding = (
        np.array(plant.get_floats(plant.variables.vrs(names)))
        for names in (reaching.SIGNALS, STATE, ["holding.u1", "holding.u2"])
    )
    plant.free()
    return y, x, holding


def sensor_matrix(plant_path: str) -> np.ndarray:
    """C of y = C x, by differences about the equilibrium at θ = 0."""
    y0, x0, _ = plant_at(plant_path, {"initialization": "equilibrium", "initial.elbow.angle": 0.0})
    c = np.zeros((len(reaching.SIGNALS), len(STATE)))
    for k, step in enumerate(INCREMENTS):
        x = x0.copy()
        x[k] += step
        y, _, _ = plant_at(plant_path, {"initialization": "explicit", **dict(zip(INITIAL, x))})
        c[:, k] = (y - y0) / step
    return c


def shifted_reach(plant_path, lqr_path, movement, tracked, c, shift_y: bool, shift_u: bool):
    """The full-state design (the controller's defaults), scheduled with feedforward, on
    ``movement``, its signals and excitations shifted towards the target of ``tracked``."""
    low, high = sorted((movement.start, movement.end))
    grid = np.linspace(low - 0.01, high + 0.01, GRID_POINTS)
    equilibria = [
        plant_at(plant_path, {"initialization": "equilibrium", "initial.elbow.angle": float(a)})
        for a in grid
    ]
    static_y = np.array([y for y, _, _ in equilibria])
    static_u = np.array([u for _, _, u in equilibria])
    x_d = np.column_stack([tracked[name] for name in STATE])
    u_d = np.column_stack([tracked[name] for name in reaching.EXCITATIONS])

    def at(angle, table):
        return np.array([np.interp(angle, grid, column) for column in table.T])

    duration = reaching.MOVE + reaching.HOLD
    lqr = reaching.Slave(lqr_path, "lqr")
    lqr.set({"geometry": GEOMETRY, **reaching.FEEDFORWARD.controller})
    lqr.initialize(duration)
    plant = reaching.Slave(plant_path, "plant")
    plant.set(
        {"geometry": GEOMETRY, "initialization": "equilibrium", "initial.elbow.angle": movement.start}
    )
    plant.initialize(duration)
    y_out, u_in = plant.variables.vrs(reaching.SIGNALS), plant.variables.vrs(reaching.EXCITATIONS)
    angle_out = plant.variables.vrs(["elbow.angle"])
    y_in, u_out = lqr.variables.vrs(reaching.SIGNALS), lqr.variables.vrs(reaching.EXCITATIONS)
    reference_in = lqr.variables.vrs(["reference.angle", "reference.velocity"])
    steps = round(duration / reaching.STEP)
    error = []
    for k in range(steps + 1):
        t = k * reaching.STEP
        angle, velocity = movement.reference(t)
        target = x_d[k].copy()
        target[:2] = angle, velocity
        static = at(angle, static_y) + c[:, 1] * velocity
        y = np.array(plant.get_floats(y_out))
        lqr.set_floats(y_in, y - (c @ target - static) if shift_y else y)
        lqr.set_floats(reference_in, [angle, velocity])
        u = np.array(lqr.get_floats(u_out))
        if shift_u:
            u = np.clip(u + u_d[k] - at(angle, static_u), 0.0, 1.0)
        error.append(plant.get_floats(angle_out)[0] - angle)
        if k == steps:
            break
        plant.set_floats(u_in, u)
        plant.fmu.doStep(t, reaching.STEP)
        lqr.fmu.doStep(t, reaching.STEP)
    plant.free()
    lqr.free()
    error = np.degrees(error)
    moving = np.arange(steps + 1) * reaching.STEP <= reaching.MOVE + 1e-12
    return float(np.sqrt(np.mean(error[moving] ** 2))), float(error[-1])


def main(plant_path: str, lqr_path: str) -> None:
    movement, design = reaching.MOVEMENTS[0], reaching.DESIGNS[-1]
    tracked = reaching.reach(
        plant_path, lqr_path, movement, reaching.FEEDFORWARD, GEOMETRY, design.strategy,
        {"r": design.r},
    )
    c = sensor_matrix(plant_path)
    print(f"reach {reaching.movement_label(movement)}, full_state r = 0.01, scheduled + feedforward;")
    print(f"target (x_d, u_d) from the {design.name} run")
    print("| target of the muscle states | excitation | RMS 0–0.5 s (°) | final (°) |")
    print("|---|---|---|---|")
    for shift_y, shift_u in ((False, False), (True, False), (False, True), (True, True)):
        rms, final = shifted_reach(plant_path, lqr_path, movement, tracked, c, shift_y, shift_u)
        print(
            f"| {'x_d(t)' if shift_y else 'x_op(θr)'} | {'u_d(t)' if shift_u else 'un(θr)'} "
            f"| {rms:.3f} | {final:+.4f} |"
        )


if __name__ == "__main__":
    main(*sys.argv[1:])
