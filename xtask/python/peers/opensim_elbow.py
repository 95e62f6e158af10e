"""OpenSim peer of the forearm model's "active" scenario.

Builds in code a one-degree-of-freedom elbow with two Millard2012AccelerationMuscle
actuators (muscle mass, compliant tendon, three states each) carrying the Table 5.1
parameters of src/params.rs, drives the biceps with the scenario's 0.1 s pulse and times
3 s of integration by the OpenSim Manager.

Coordinates: the pin's coordinate q is elbow flexion measured from horizontal, q = -theta
(theta of model.md: 0 horizontal, pi/2 hanging), so that flexion is positive as OpenSim's
moment arms are. Gravity is -y; the forearm lies along its body x axis, its body y axis on
the flexor side.

Run alone: python opensim_elbow.py [--repeats N]  (prints one JSON object).
"""

import argparse
import json
import math
import statistics
import time

import opensim as osim

# Table 5.1 / data.m (src/params.rs, Params::default()).
FOREARM_MASS = 1.43  # kg
FOREARM_LENGTH = 0.333  # m
COM_FROM_DISTAL = 0.165  # m
FOREARM_INERTIA = 0.0575  # kg m^2 about the centre of mass
GRAVITY = 9.81  # m/s^2

MUSCLES = {
    # name: Fo (N), lo (m), lts (m), muscle mass (kg), Bm (kg/s), path points
    "biceps": dict(
        max_isometric_force=1950.0,
        optimal_length=0.15,
        tendon_slack_length=0.198,
        mass=0.432,
        damping=150.0,
        # Origin on the ground (humerus) and insertion on the forearm, in m. Fitted (least
        # squares, once, offline) so that the straight-line path has length ltm1 = 0.378 m
        # of (A.3) at full extension and moment arms close to (4.2): 0.0144 m against
        # 0.0147 m at the start, within 0.0052 m up to 90 degrees of flexion (0.007 m short
        # at 120).
        origin=(0.1498, 0.2949),
        insertion=(0.0492, -0.0065),
    ),
    "triceps": dict(
        max_isometric_force=2200.0,
        optimal_length=0.102,
        tendon_slack_length=0.1793,
        mass=0.357,
        damping=150.0,
        # As above for ltm2 = 0.260 m of (A.4) and (4.3): -0.0231 m against -0.0233 m at
        # the start, within 0.006 m up to 90 degrees (a straight line without the olecranon
        # wrap loses the arm beyond).
        origin=(-0.0239, 0.2786),
        insertion=(-0.0186, -0.0232),
    ),
}
# Activation (3.3): tau = 0.01 s rising, tau/beta = 0.05 s decaying.
ACTIVATION_TIME_CONSTANT = 0.01
DEACTIVATION_TIME_CONSTANT = 0.05
MAX_VELOCITY = 7.0  # vmax = 7 lo/s (Table 5.1)

PULSE = 0.1  # s of full biceps excitation
DURATION = 3.0  # s
START_ANGLE = math.pi / 2  # theta: hanging (the active scenario)
ACCURACY = 1e-6

# Mp(theta, theta') of (4.1) as a generalised force on q = -theta.
PASSIVE_MOMENT = (
    "-10*exp(-25*(0.9424777960769379 - q)) + exp(-25*(1.5707963267948966 + q)) - 0.7*qdot"
)


def _muscle(name, spec, ground, forearm):
    """A Millard2012AccelerationMuscle with the thesis's curves matched where they can be."""
    fo, lo = spec["max_isometric_force"], spec["optimal_length"]
    muscle = osim.Millard2012AccelerationMuscle(name, fo, lo, spec["tendon_slack_length"], 0.0)
    muscle.addNewPathPoint(f"{name}_origin", ground, osim.Vec3(*spec["origin"], 0))
    muscle.addNewPathPoint(f"{name}_insertion", forearm, osim.Vec3(*spec["insertion"], 0))
    muscle.setMass(spec["mass"])
    muscle.set_max_contraction_velocity(MAX_VELOCITY)
    # Millard's damping force is fiber_damping * Fo * (dlm/dt)/lo; ours is Bm dlm/dt.
    muscle.set_fiber_damping(spec["damping"] * lo / fo)
    # Our model has no tendon or passive-fibre viscosity.
    muscle.set_tendon_force_length_damping(0.0)
    muscle.set_fiber_force_length_damping(0.0)
    activation = muscle.upd_MuscleFirstOrderActivationDynamicModel()
    activation.set_activation_time_constant(ACTIVATION_TIME_CONSTANT)
    activation.set_deactivation_time_constant(DEACTIVATION_TIME_CONSTANT)
    # Tendon (3.14): Ft = Fo at strain 0.033, stiffness 37.5 Fo, toe ends at 0.5125 Fo.
    muscle.setTendonForceLengthCurve(osim.TendonForceLengthCurve(0.033, 37.5, 0.5125, 0.5))
    # Active force-length (A.1) vanishes at 0.5 lo; Millard's smooth curve needs a longer
    # descending limb (max error 0.15 of Fo against the parabola).
    muscle.setActiveForceLengthCurve(osim.ActiveForceLengthCurve(0.5, 0.75, 1.6, 0.8616, 0.0))
    # Force-velocity (A.2): isometric slope 1.5574 = tan 1, zero at -vmax.
    muscle.setForceVelocityCurve(
        osim.ForceVelocityCurve(0.0, 0.45, 1.5574, 0.0, 0.2, 1.8, 0.6, 0.9)
    )
    # Fpe (3.25) in newtons is negligible below 1.4 lo: no passive fibre force there.
    passive = osim.FiberForceLengthCurve()
    passive.setCurveStrains(0.4, 1.0)
    muscle.setFiberForceLengthCurve(passive)
    return muscle


def limb(name, start_flexion=0.0):
    """A model of the forearm on its elbow pin under gravity, at rest at the flexion
    ``start_flexion`` (rad, −θ), without muscles: (model, ground, forearm)."""
    model = osim.Model()
    model.setName(name)
    model.setGravity(osim.Vec3(0, -GRAVITY, 0))
    ground = model.getGround()
    arm = FOREARM_LENGTH - COM_FROM_DISTAL  # centre of mass from the elbow
    # Only Izz acts on the pin; the others just make a valid inertia.
    forearm = osim.Body(
        "forearm",
        FOREARM_MASS,
        osim.Vec3(arm, 0, 0),
        osim.Inertia(1e-3, FOREARM_INERTIA, FOREARM_INERTIA),
    )
    model.addBody(forearm)
    elbow = osim.PinJoint(
        "elbow", ground, osim.Vec3(0), osim.Vec3(0), forearm, osim.Vec3(0), osim.Vec3(0)
    )
    flexion = elbow.updCoordinate()
    flexion.setName("flexion")
    flexion.setRangeMin(-math.pi)
    flexion.setRangeMax(math.pi)
    flexion.setDefaultValue(start_flexion)
    flexion.setDefaultSpeedValue(0.0)
    model.addJoint(elbow)
    return model, ground, forearm


def build():
    """The model and its initial state: at rest, hanging, tendons at their slack length."""
    model, ground, forearm = limb("forearm_elbow", -START_ANGLE)

    muscles = {}
    for name, spec in MUSCLES.items():
        muscles[name] = _muscle(name, spec, ground, forearm)
        model.addForce(muscles[name])

    passive = osim.ExpressionBasedCoordinateForce("flexion", PASSIVE_MOMENT)
    passive.setName("passive_moment")
    model.addForce(passive)

    controller = osim.PrescribedController()
    controller.setName("pulse")
    for muscle in muscles.values():
        controller.addActuator(muscle)
    pulse = osim.PiecewiseConstantFunction()  # 1 on [0, 0.1), 0 from 0.1 on
    pulse.addPoint(0.0, 1.0)
    pulse.addPoint(PULSE, 0.0)
    pulse.addPoint(DURATION, 0.0)
    controller.prescribeControlForActuator("biceps", pulse)
    controller.prescribeControlForActuator("triceps", osim.Constant(0.0))
    model.addController(controller)

    state = model.initSystem()
    # The scenario's start (PhysicalState::at_rest_slack): each fibre spans its path less
    # the slack tendon, at rest and without activation; no equilibrium solve.
    model.realizePosition(state)
    for name, muscle in muscles.items():
        slack = MUSCLES[name]["tendon_slack_length"]
        muscle.setFiberLength(state, muscle.getLength(state) - slack)
        muscle.setFiberVelocity(state, 0.0)
        muscle.setActivation(state, 0.0)
    return model, state, muscles


def moment_arms(model, state, muscles):
    """Moment arm (m) and path length (m) of each muscle at the state's posture."""
    flexion = model.getCoordinateSet().get("flexion")
    model.realizePosition(state)
    return {
        name: {
            "moment_arm": muscle.computeMomentArm(state, flexion),
            "path_length": muscle.getLength(state),
        }
        for name, muscle in muscles.items()
    }


def integrator_name(manager):
    """The name of the Manager's integrator method (its default unless one was set)."""
    method = manager.getIntegratorMethod()
    for attribute in dir(osim.Manager):
        prefix = "IntegratorMethod_"
        if attribute.startswith(prefix) and getattr(osim.Manager, attribute) == method:
            return attribute[len(prefix) :]
    return str(method)


def _run(model, initial, record):
    """Integrates 3 s from a copy of `initial`, split at the end of the pulse as our
    integrator restarts at each input breakpoint. Returns (manager, final state)."""
    manager = osim.Manager(model)
    manager.setIntegratorAccuracy(ACCURACY)
    manager.setWriteToStorage(False)
    manager.setRecordStatesTrajectory(record)
    manager.initialize(osim.State(initial))
    manager.integrate(PULSE)
    # integrate() returns the Manager's own state: copy it to outlive the Manager.
    return manager, osim.State(manager.integrate(DURATION))


def simulate(model, initial):
    """CPU seconds of one run: the Manager's construction, initialize and integration."""
    start = time.process_time()
    _run(model, initial, record=False)
    return time.process_time() - start


def count_steps(model, initial):
    """(integrator name, steps, final state) of an untimed run that records every step.

    The Python bindings do not expose SimTK::Integrator's step counter, so the steps are
    the states the Manager records, one per step, less the initial one of each of the two
    integrate calls.
    """
    manager, final = _run(model, initial, record=True)
    recorded = manager.getStatesTrajectory().getSize()
    return integrator_name(manager), recorded - 2, final


def trajectory(model, initial, times):
    """Elbow angle theta (rad, model.md's convention) at each of `times`."""
    manager = osim.Manager(model)
    manager.setIntegratorAccuracy(ACCURACY)
    manager.setWriteToStorage(False)
    manager.initialize(osim.State(initial))
    flexion = model.getCoordinateSet().get("flexion")
    angles = []
    for t in times:
        state = manager.integrate(t) if t > 0 else manager.getState()
        angles.append(-flexion.getValue(state))
    return angles


def measure(repeats=5):
    """The peer's figures as a dict (see bench_peers.py)."""
    osim.Logger.setLevelString("error")
    model, initial, muscles = build()
    cpu = [simulate(model, initial) for _ in range(repeats)]
    method, steps, final = count_steps(model, initial)
    flexion = model.getCoordinateSet().get("flexion")
    # Where the pulse's end falls in the trajectory: the check that the arm flexes under
    # the pulse and falls back under gravity.
    checkpoints = [0.0, PULSE, 0.2, 0.3, 0.5, 1.0, 2.0, DURATION]
    angles = trajectory(model, initial, checkpoints)
    return {
        "name": "opensim",
        "version": osim.__version__,
        "simulated": (
            "1-dof elbow, two Millard2012AccelerationMuscle (biceps, triceps; "
            "Table 5.1 Fo, lo, lts, muscle mass), biceps excitation 1 for t < 0.1 s, "
            "3 s from rest hanging (theta = pi/2)"
        ),
        "integrator": method,
        "accuracy": ACCURACY,
        "timestep": None,
        "states": model.getNumStateVariables(),
        "steps": steps,
        "cpu_seconds": {
            "median": statistics.median(cpu),
            "min": min(cpu),
            "max": max(cpu),
        },
        "repeats": repeats,
        "timed": "Manager construction, initialize and integrate (initSystem once, "
        "outside; no equilibrium solve: fibres start at path length less slack tendon)",
        "final_angle": -flexion.getValue(final),
        "angle_checkpoints": dict(zip((str(t) for t in checkpoints), angles, strict=True)),
        "start_geometry": moment_arms(model, initial, muscles),
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    print(json.dumps(measure(args.repeats), indent=2))


if __name__ == "__main__":
    main()
