"""OpenSim Moco's plan of the issue-17 reach on the project's OpenSim peer elbow.

The peer (xtask/python/peers/opensim_elbow.py: its geometry, limb and passive moment,
imported) is rebuilt with DeGrooteFregly2016Muscle actuators carrying Table 5.1's Fo, lo,
lts, vmax = 7 lo/s, tau = 0.01 s / tau/beta = 0.05 s and the damping Bm, and Moco's
MocoCasADiSolver poses the contract's problem (/work/plan/issue17_contract.md):

- start at rest in static equilibrium, state fixed: theta(0), velocity 0, the activations
  and (compliant) normalised tendon forces of the equilibrium computed here by
  `equilibrium` (least summed squared activation that holds the posture, the rule of
  src/operating_point.rs), the initial excitation free;
- end held at rest: theta(T), velocity 0, and endpoint constraints for the rest of
  f(x(T), u(T)) = 0: joint acceleration 0, excitation = activation (da/dt = 0) and, with
  compliant tendons, fibre velocity 0 (dFt/dt = 0); --end rest keeps only theta(T) and
  velocity 0 (the setup of the issue's first Moco figures);
- cost: MocoControlGoal, weight 1, the integral of the summed squared excitations, not
  divided by the duration;
- Hermite-Simpson on K uniform mesh intervals, IPOPT with a limited-memory Hessian,
  convergence and constraint tolerances both `--tol`, `parallel` = 0 (one thread).

Geometry: --geometry peer (default) keeps the peer's straight-line paths, whose moment arms
drift from (4.2)/(4.3) past 90 degrees of flexion (at theta = -pi/4 the biceps' is 0.025 m
against 0.035 m and the triceps' +0.0006 m against -0.016 m); --geometry thesis puts the
project's own polynomials in a FunctionBasedPath: length (A.3)/(A.4), moment arm (4.2)/(4.3)
(the torque) and lengthening speed d ltm/dq q' (the path velocity), as the thesis's default
geometry uses the two fits.

Angles: the peer's coordinate q is flexion, q = -theta (theta of model.md), so theta 0 ->
-pi/4 is q 0 -> +pi/4; the CSV is written back in theta.

The plan CSV and JSON follow the contract's format; the JSON's solve_seconds is the wall time
of MocoStudy.solve() alone, solve_cpu_seconds its CPU time. Moco leaves a file
delete_this_to_stop_optimization_*.txt in the working directory while it solves (it is
removed at the end; a killed solve leaves it). Run with the OpenSim venv:

  /work/opensim-venv/bin/python xtask/python/planning/moco_plan.py \
      --from 0 --to -0.7854 --duration 0.5 --intervals 50 --tol 1e-4 --out target/moco.csv
"""

import argparse
import csv
import json
import math
import os
import sys
import time
from pathlib import Path

import tomllib

import numpy as np
import opensim as osim
from numpy.polynomial import Polynomial
from scipy.optimize import brentq, minimize

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "peers"))
import opensim_elbow as peer  # noqa: E402  (the peer's constants and geometry)

COORDINATE = "/jointset/elbow/flexion"
FOREARM = Path(__file__).resolve().parents[3] / "src" / "muscle_sets" / "forearm.toml"
# theta's range of model.md, [-3 pi/10, pi/2], on q = -theta: the state's bounds.
Q_BOUNDS = (-math.pi / 2, 3 * math.pi / 10)
SPEED_BOUND = 50.0  # rad/s, Moco's usual default, stated so the guess (the midpoint) is 0


def polynomial_in_q(coefficients):
    """The polynomial in q (numpy, lowest order first) of one of src/muscle_sets/forearm.toml's
    polynomials in phi (degrees, lowest order first), phi = 90 + (180/pi) q on the peer's
    coordinate q = -theta (model.md: phi = 180 (pi/2 - theta)/pi)."""
    return Polynomial(coefficients)(Polynomial([90.0, 180.0 / math.pi]))


def thesis_path(name):
    """A FunctionBasedPath with the project's default ("thesis") geometry for `name`: length
    ltm (A.3)/(A.4), moment arm r (4.2)/(4.3) for the torque (OpenSim's moment arm on q is r:
    positive for the flexor) and lengthening speed dltm/dq q' from the length's own slope, as
    the thesis's model uses the two fits."""
    spec = next(m for m in tomllib.loads(FOREARM.read_text())["muscle"] if m["name"] == name)
    length = polynomial_in_q(spec["path"]["length"])
    arm = polynomial_in_q(spec["path"]["moment_arm"])
    slope = length.deriv()
    path = osim.FunctionBasedPath()
    path.setName(f"{name}_path")
    coordinates = osim.StdVectorString()
    coordinates.append(COORDINATE)
    path.setCoordinatePaths(coordinates)
    path.setLengthFunction(osim_polynomial(length))
    path.appendMomentArmFunction(osim_polynomial(arm))
    path.setLengtheningSpeedFunction(times_speed(slope))
    return path


def osim_polynomial(polynomial):
    """An osim.PolynomialFunction (highest order first) of a numpy Polynomial."""
    coefficients = polynomial.coef[::-1]
    vector = osim.Vector(len(coefficients), 0.0)
    for i, c in enumerate(coefficients):
        vector.set(i, float(c))
    return osim.PolynomialFunction(vector)


def times_speed(polynomial):
    """g(q) q' as an osim.MultivariatePolynomialFunction of (q, q'): its coefficients run
    over the powers (i of q, j of q') with i + j <= order, i outer, j inner."""
    order = len(polynomial.coef)  # deg g + 1
    terms = [(i, j) for i in range(order + 1) for j in range(order + 1 - i)]
    vector = osim.Vector(len(terms), 0.0)
    for index, (i, j) in enumerate(terms):
        if j == 1 and i < len(polynomial.coef):
            vector.set(index, float(polynomial.coef[i]))
    function = osim.MultivariatePolynomialFunction()
    function.setDimension(2)
    function.setOrder(order)
    function.setCoefficients(vector)
    return function


def project_muscle(name, spec, ground, forearm, tendon, geometry):
    """A DeGrooteFregly2016Muscle with the project's parameters for `name`, on the peer's
    straight line (`geometry` "peer") or the thesis's polynomials ("thesis")."""
    fo, lo = spec["max_isometric_force"], spec["optimal_length"]
    muscle = osim.DeGrooteFregly2016Muscle()
    muscle.setName(name)
    muscle.set_max_isometric_force(fo)
    muscle.set_optimal_fiber_length(lo)
    muscle.set_tendon_slack_length(spec["tendon_slack_length"])
    carry_project_muscle_constants(muscle, spec["damping"], tendon)
    if geometry == "thesis":
        muscle.set_path(thesis_path(name))
    else:
        muscle.addNewPathPoint(f"{name}_origin", ground, osim.Vec3(*spec["origin"], 0))
        muscle.addNewPathPoint(f"{name}_insertion", forearm, osim.Vec3(*spec["insertion"], 0))
    return muscle


def carry_project_muscle_constants(muscle, damping, tendon):
    """The thesis's rules on a DGF muscle (Fo, lo, lts already set).

    vmax = 7 lo/s; activation 0.01 s rising, 0.05 s decaying; no pennation; no passive fibre
    force (the project's Fpe is in newtons, negligible); tendon strain 0.033 at Fo, as the
    project's tendon (3.14) (37.5 eps - 0.2375 = 1); the fibre damping Bm (N s/m) as DGF's
    normalised damping, Fo * d * v/(vmax lo); tendon compliant (implicit) or rigid.
    """
    fo, lo = muscle.get_max_isometric_force(), muscle.get_optimal_fiber_length()
    muscle.set_max_contraction_velocity(peer.MAX_VELOCITY)
    muscle.set_activation_time_constant(peer.ACTIVATION_TIME_CONSTANT)
    muscle.set_deactivation_time_constant(peer.DEACTIVATION_TIME_CONSTANT)
    muscle.set_pennation_angle_at_optimal(0.0)
    muscle.set_ignore_passive_fiber_force(True)
    muscle.set_tendon_strain_at_one_norm_force(0.033)
    muscle.set_fiber_damping(damping * peer.MAX_VELOCITY * lo / fo)
    muscle.set_min_control(0.0)
    muscle.set_max_control(1.0)
    muscle.set_ignore_tendon_compliance(tendon == "rigid")
    muscle.set_tendon_compliance_dynamics_mode("implicit")


def build_elbow(tendon, geometry="peer"):
    """The peer elbow with DGF muscles, no controller (Moco supplies the excitations)."""
    model, ground, forearm = peer.limb("forearm_elbow_dgf")
    for name, spec in peer.MUSCLES.items():
        model.addForce(project_muscle(name, spec, ground, forearm, tendon, geometry))
    passive = osim.ExpressionBasedCoordinateForce("flexion", peer.PASSIVE_MOMENT)
    passive.setName("passive_moment")
    model.addForce(passive)
    model.finalizeConnections()
    return model


def dgf_muscles(model):
    """The model's DeGrooteFregly2016Muscle actuators, in force-set order."""
    muscles = []
    forces = model.getForceSet()
    for i in range(forces.getSize()):
        muscle = osim.DeGrooteFregly2016Muscle.safeDownCast(forces.get(i))
        if muscle is not None:
            muscles.append(muscle)
    return muscles


def equilibrium(model, coordinate, q0):
    """Activations (and normalised tendon forces) that hold `coordinate` at q0 at rest.

    Among the activations in [0, 1] that make the joint acceleration zero with every muscle in
    force equilibrium at zero fibre velocity, the one of least sum a_i^2 (SLSQP), as
    src/operating_point.rs resolves the redundancy. Returns (activations, tendon forces
    normalised by Fo), one per muscle in force-set order.
    """
    model = model.clone()
    # The equilibrium is the same physics in either mode; equilibrateMuscles wants explicit.
    for muscle in dgf_muscles(model):
        muscle.set_tendon_compliance_dynamics_mode("explicit")
    state = model.initSystem()
    muscles = dgf_muscles(model)
    coord = model.getCoordinateSet().get(coordinate)
    coord.setValue(state, q0)
    coord.setSpeedValue(state, 0.0)

    def settle(activations):
        for muscle, a in zip(muscles, activations, strict=True):
            muscle.setActivation(state, float(a))
            if a > 0 or muscle.get_ignore_tendon_compliance():
                muscle.computeInitialFiberEquilibrium(state)
            else:
                # Relaxed, no passive fibre force: the tendon carries nothing (DGF's
                # bisection on [0, 5] finds no sign change there).
                muscle.setStateVariableValue(state, "normalized_tendon_force", 0.0)
        model.realizeAcceleration(state)
        return coord.getAccelerationValue(state)

    n = len(muscles)
    result = minimize(
        lambda a: float(np.dot(a, a)),
        np.full(n, 0.05),
        jac=lambda a: 2 * a,
        method="SLSQP",
        bounds=[(0.0, 1.0)] * n,
        constraints=[{"type": "eq", "fun": lambda a: settle(a)}],
        options={"ftol": 1e-14, "maxiter": 200},
    )
    # SLSQP sees the equilibrium solver's bisection noise; polish along its direction.
    direction = np.clip(result.x, 0.0, 1.0)
    scale = brentq(lambda k: settle(k * direction), 0.0, 1.0 / max(direction.max(), 1e-9),
                   xtol=1e-14)
    activations = scale * direction
    residual = settle(activations)
    if abs(residual) > 1e-6 or abs(scale - 1.0) > 1e-3:  # rad/s^2: J 1e-6 ~ 1e-7 N m
        raise RuntimeError(
            f"no equilibrium at {coordinate} = {q0} rad: {result.message}, "
            f"acceleration {residual} rad/s^2, polish scale {scale}"
        )
    forces = [m.getTendonForce(state) / m.get_max_isometric_force() for m in muscles]
    return [float(a) for a in activations], forces


def pose(model, coordinate, q0, q1, duration, activations, tendon_forces, tendon, end):
    """The MocoStudy of the contract's problem on `model` (see the module's doc); `end`
    "equilibrium" (the contract's) or "rest" (angle and velocity 0 only)."""
    study = osim.MocoStudy()
    study.setName("reach")
    problem = study.updProblem()
    problem.setModel(model)
    problem.setTimeBounds(0.0, duration)
    path = model.getCoordinateSet().get(coordinate).getAbsolutePathString()
    low, high = sorted((q0, q1))
    bounds = state_bounds(model, coordinate, low, high)
    problem.setStateInfo(f"{path}/value", bounds, q0, q1)
    problem.setStateInfo(f"{path}/speed", [-SPEED_BOUND, SPEED_BOUND], 0.0, 0.0)
    for muscle, a, f in zip(dgf_muscles(model), activations, tendon_forces, strict=True):
        muscle_path = muscle.getAbsolutePathString()
        problem.setStateInfo(f"{muscle_path}/activation", [0.0, 1.0], a)
        if tendon == "compliant":
            problem.setStateInfo(f"{muscle_path}/normalized_tendon_force", [0.0, 5.0], f)
        problem.setControlInfo(muscle_path, [0.0, 1.0])
        if end == "rest":
            continue
        add_final_zero(problem, f"{muscle.getName()}_activation_rate",
                       f"{muscle_path}|excitation", f"{muscle_path}|activation")
        if tendon == "compliant":
            add_final_zero(problem, f"{muscle.getName()}_fiber_rest",
                           f"{muscle_path}|fiber_velocity")
    if end == "equilibrium":
        add_final_zero(problem, "joint_acceleration", f"{path}|acceleration")
    effort = osim.MocoControlGoal("effort", 1.0)
    effort.setExponent(2)
    effort.setDivideByDuration(False)
    problem.addGoal(effort)
    return study


def state_bounds(model, coordinate, low, high):
    """The coordinate's bounds: the elbow's range (theta in [-3 pi/10, pi/2]) widened to
    contain both end postures."""
    if coordinate == "flexion":
        return [min(Q_BOUNDS[0], low), max(Q_BOUNDS[1], high)]
    coord = model.getCoordinateSet().get(coordinate)
    return [min(coord.getRangeMin(), low), max(coord.getRangeMax(), high)]


def add_final_zero(problem, name, output, minus=None):
    """An endpoint constraint output(T) (- minus(T)) = 0."""
    goal = osim.MocoFinalOutputGoal(name)
    goal.setOutputPath(output)
    if minus is not None:
        goal.setSecondOutputPath(minus)
        goal.setOperation("subtraction")
    goal.setMode("endpoint_constraint")
    problem.addGoal(goal)


def configure(study, intervals, tol):
    """MocoCasADiSolver with the pinned settings."""
    solver = study.initCasADiSolver()
    solver.set_num_mesh_intervals(intervals)
    solver.set_transcription_scheme("hermite-simpson")
    solver.set_interpolate_control_mesh_interior_points(True)
    solver.set_optim_solver("ipopt")
    solver.set_optim_convergence_tolerance(tol)
    solver.set_optim_constraint_tolerance(tol)
    solver.set_optim_hessian_approximation("limited-memory")
    solver.set_parallel(0)
    solver.set_verbosity(0)
    return solver


def solve(study):
    """(solution, wall seconds, CPU seconds of this process, both of solve() alone); a
    failed solution is unsealed. The CPU time is the figure less disturbed when other work
    shares the cores (solve() is single-threaded with parallel = 0)."""
    start, cpu = time.perf_counter(), time.process_time()
    solution = study.solve()
    seconds, cpu = time.perf_counter() - start, time.process_time() - cpu
    if solution.isSealed():
        solution.unseal()
    return solution, seconds, cpu


def muscle_outputs(study, solution, muscles):
    """Fibre length, fibre velocity and tendon force (N) of each muscle at the solution's
    times, from MocoStudy.analyze."""
    names = osim.StdVectorString()
    for muscle in muscles:
        for output in ("fiber_length", "fiber_velocity", "tendon_force"):
            names.append(f"{muscle.getAbsolutePathString()}\\|{output}")
    table = study.analyze(solution, names)
    return {
        label: np.array(table.getDependentColumn(label).to_numpy())
        for label in table.getColumnLabels()
    }


def plan_rows(study, solution, model, coordinate, to_theta, order, excitation_names):
    """(header, rows) of the plan CSV: the contract's columns in theta's convention, the
    muscles in `order` (names)."""
    path = model.getCoordinateSet().get(coordinate).getAbsolutePathString()
    times = np.array(solution.getTimeMat())
    angle, velocity = to_theta(
        np.array(solution.getStateMat(f"{path}/value")),
        np.array(solution.getStateMat(f"{path}/speed")),
    )
    by_name = {m.getName(): m for m in dgf_muscles(model)}
    muscles = [by_name[name] for name in order]
    outputs = muscle_outputs(study, solution, muscles)
    paths = [m.getAbsolutePathString() for m in muscles]
    columns = [times]
    columns += [np.array(solution.getControlMat(p)) for p in paths]
    columns += [angle, velocity]
    columns += [np.array(solution.getStateMat(f"{p}/activation")) for p in paths]
    for output in ("tendon_force", "fiber_length", "fiber_velocity"):
        columns += [outputs[f"{p}|{output}"] for p in paths]
    header = ["time", *excitation_names, "elbow.angle", "elbow.velocity"]
    for quantity in ("activation", "tendon_force", "fiber_length", "fiber_velocity"):
        header += [f"{n}.{quantity}" for n in order]
    return header, np.column_stack(columns)


def write_plan(out, header, rows, summary):
    """PLAN.csv and PLAN.json beside it."""
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with out.open("w", newline="") as file:
        writer = csv.writer(file)
        writer.writerow(header)
        writer.writerows([[repr(float(v) + 0.0) for v in row] for row in rows])  # no -0.0
    out.with_suffix(".json").write_text(json.dumps(summary, indent=2) + "\n")


def summarise(problem, solution, solve_seconds, total_seconds, start_state):
    """The plan JSON's fields."""
    return {
        "problem": problem,
        "status": "solved" if solution.success() else "failed",
        "solver_status": solution.getStatus(),
        "solver": f"opensim {osim.__version__} moco casadi ipopt",
        "objective": solution.getObjective(),
        "iterations": solution.getNumIterations(),
        "solve_seconds": solve_seconds,
        "moco_solver_duration": solution.getSolverDuration(),
        "total_seconds": total_seconds,
        "start": start_state,
        "opensim": osim.__version__,
    }


def settings(intervals, tol):
    """The solver settings pinned, for the JSON."""
    return {
        "solver": "MocoCasADiSolver",
        "transcription": "hermite-simpson",
        "num_mesh_intervals": intervals,
        "optim_convergence_tolerance": tol,
        "optim_constraint_tolerance": tol,
        "hessian": "limited-memory",
        "parallel": 0,
        "guess": "Moco default (bounds midpoints)",
    }


def plan(model, coordinate, theta_to_q, q_to_theta, spec):
    """Solves the contract's problem on `model` (DGF muscles, built). `spec` holds from, to
    (theta, rad), duration, intervals, tol, tendon, order (muscle names in the CSV's order),
    excitations (their column names), problem (extra JSON fields), started (perf_counter at
    the start of the set-up). Returns (header, rows, summary)."""
    q0, q1 = theta_to_q(spec["from"]), theta_to_q(spec["to"])
    activations, forces = equilibrium(model, coordinate, q0)
    study = pose(model, coordinate, q0, q1, spec["duration"], activations, forces,
                 spec["tendon"], spec["end"])
    configure(study, spec["intervals"], spec["tol"])
    solution, solve_seconds, solve_cpu = solve(study)
    total = time.perf_counter() - spec["started"]
    header, rows = plan_rows(study, solution, model, coordinate,
                             lambda q, qd: (q_to_theta(q), -qd), spec["order"],
                             spec["excitations"])
    problem = {
        **spec["problem"],
        "tendon": spec["tendon"],
        "end": spec["end"],
        "from": spec["from"],
        "to": spec["to"],
        "duration": spec["duration"],
        "intervals": spec["intervals"],
        "scheme": "hermite-simpson",
        "tol": spec["tol"],
        "cost": {"excitation_squared": 1.0},
        "settings": settings(spec["intervals"], spec["tol"]),
    }
    names = [m.getName() for m in dgf_muscles(model)]
    start_state = {
        "muscles": names,
        "activation": activations,
        "normalized_tendon_force": forces,
    }
    summary = summarise(problem, solution, solve_seconds, total, start_state)
    summary["solve_cpu_seconds"] = solve_cpu
    summary["loadavg"] = list(os.getloadavg())
    return header, rows, summary


def plan_elbow(theta0, theta1, duration, intervals, tol, tendon, end, geometry):
    """Solves the reach on the peer elbow. Returns (header, rows, summary)."""
    started = time.perf_counter()
    osim.Logger.setLevelString("error")
    model = build_elbow(tendon, geometry)
    model.initSystem()
    spec = {
        "from": theta0, "to": theta1, "duration": duration, "intervals": intervals,
        "tol": tol, "tendon": tendon, "end": end, "order": list(peer.MUSCLES),
        "excitations": ["u1", "u2"], "started": started,
        "problem": {
            "model": "OpenSim peer elbow (opensim_elbow.py) with DeGrooteFregly2016Muscle",
            "geometry": geometry,
            "angle_mapping": "theta = -q (q = /jointset/elbow/flexion)",
        },
    }
    return plan(model, "flexion", lambda theta: -theta, lambda q: -q, spec)


def cli(description):
    """The command line shared with moco_arm26.py."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--from", dest="theta0", type=float, default=0.0, help="rad")
    parser.add_argument("--to", dest="theta1", type=float, default=-math.pi / 4, help="rad")
    parser.add_argument("--duration", type=float, default=0.5, help="s")
    parser.add_argument("--intervals", type=int, default=50)
    parser.add_argument("--tol", type=float, default=1e-4)
    parser.add_argument("--tendon", choices=("compliant", "rigid"), default="compliant")
    parser.add_argument(
        "--end", choices=("equilibrium", "rest"), default="equilibrium",
        help="equilibrium: f(x(T), u(T)) = 0 (the contract); rest: angle and velocity only",
    )
    parser.add_argument("--out", required=True, help="PLAN.csv (PLAN.json is written beside)")
    return parser


def finish(out, header, rows, summary):
    """Writes the plan, prints its summary line; the exit status says whether it solved."""
    write_plan(out, header, rows, summary)
    keys = ("status", "objective", "iterations", "solve_seconds")
    print(json.dumps({k: summary[k] for k in keys}))
    return 0 if summary["status"] == "solved" else 1


def main():
    parser = cli(__doc__.splitlines()[0])
    parser.add_argument(
        "--geometry", choices=("peer", "thesis"), default="peer",
        help="peer: opensim_elbow.py's straight lines; thesis: the project's default "
        "geometry as a FunctionBasedPath (length (A.3)/(A.4), moment arm (4.2)/(4.3))",
    )
    args = parser.parse_args()
    header, rows, summary = plan_elbow(
        args.theta0, args.theta1, args.duration, args.intervals, args.tol, args.tendon,
        args.end, args.geometry,
    )
    return finish(args.out, header, rows, summary)


if __name__ == "__main__":
    sys.exit(main())
