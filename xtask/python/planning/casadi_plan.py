"""The independent reference of the movement planner: CasADi + IPOPT on reference_model's equations.

Usage: casadi_plan.py --from 0 --to -0.7854 --duration 0.5 --intervals 50 --tol 1e-8
--out FILE.csv [--set MUSCLES.toml] [--rho R]. Writes FILE.csv and FILE.json in the plan format
of /work/plan/issue17_contract.md; a problem IPOPT does not solve exits with status 1 and its
reason on stderr, and writes nothing.

The problem (the contract's): x(0) is the rest state that holds θ0 with the least Σ a_i²
(muscle_set_reference.operating_point, the rule of forearm::operating_point: the helping
muscles share the moment, the others stay relaxed), θ(T) = θ1 with f(x(T), u(T)) = 0, the
cost J = ∫ Σ u_i² dt, u, a ∈ [0, 1], Ft ≥ 0, the slack rate σ ≥ 0 in
dFt/dt = Kt·(dltm/dθ·θ̇ − l̇m) + σ with Ft ⊥ σ. Hermite–Simpson, separated: the midpoint
states are variables, the midpoint excitations the mean of the ends (u piecewise linear), and
the slack rates have their own midpoint values (σ is an algebraic variable, not an input).

Complementarity: a penalty ρ ∫ Σ (Ft_i/Fo_i)(σ_i/σn_i) dt in the objective (Simpson's rule on
the same points), σn_i = Kt_i(0)·vmax_i (σ/σn is the tendon shortening the guard cancels, in
units of vmax). A penalty keeps IPOPT's constraints regular (a relaxed Ft·σ ≤ ε constraint
makes the constraint Jacobian degenerate as ε → 0) and is exact once ρ exceeds the
complementarity's multipliers: then one of Ft, σ sits on its bound and the product is only
IPOPT's barrier residue. With the objective unscaled, ρ = 1 let σ hold tendons up on the reach
(max Ft·σ 3e4 N²/s, J 2.7 % low). With the objective scaled (OBJECTIVE_SCALE) the default
ρ = 1e2 leaves Ft·σ ≤ 11 N²/s (scaled 4e-8; ≤ 0.05 N²/s from 100 intervals) and J moves by
1e-5 relative (reverse, 100 and 200 intervals) from ρ = 1e2 to 1e3 and by 1.6e-4 (reach, 50
intervals) to 1e4, while ρ = 1e4 made IPOPT run out of iterations on the reverse at 200
intervals (a sharper complementarity, the MPCC's lack of an interior). A larger --rho is
reached by continuation from 1e2 (``penalty_stages``). A tendon carrying force at the fixed
start has σ = 0 there by a bound. IPOPT's bound relaxation is off: relaxed bounds let Ft < 0
make the penalty negative. The JSON reports the penalty and the largest Ft·σ of every plan,
and a solution whose complementarity fails (COMPLEMENTARITY_TOLERANCE) is an error.

Scaling: the variables are x / [1 rad, 1 rad/s, Fo, vmax, 1], σ / σn; the defects are divided by
the same state scales, so every constraint is O(1).
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import casadi as ca
import numpy as np

import casadi_model as cm
import muscle_set_reference as msr
import reference_model as rm

#: Default weight of the complementarity penalty (see the module's doc).
RHO = 1e2
#: IPOPT's objective scaling. The cost's gradient in one excitation is ~h·u, 1e-7 at 400
#: intervals: unscaled, IPOPT's barrier (μ down to ~tol) held an excitation that belongs on its
#: bound u = 0 at μ/(∂J/∂u) ∝ K, so the triceps co-contracted more on every finer mesh and J
#: rose by 0.7 % (200 → 400) and 1.7 % (400 → 800) intervals instead of converging. ×1e3 puts
#: that residue below 2e-7 at 400 intervals; ×1e5 changes J by 4e-6 relative only.
OBJECTIVE_SCALE = 1e3
#: Weight of the first stage of the penalty continuation.
RHO_START = 1e2
#: Largest (Ft/Fo)(σ/σn) accepted at a solution of the penalised problem: e.g. 1 % of Fo with a
#: slack rate of 1e-3 σn (~150 N/s). Solved plans leave at most ~5e-7 (IPOPT's barrier residue at
#: ρ = 1e2: elbow6's reach to −0.5 rad at 25 intervals; the forearm's ≤ 1e-8); one that cannot be
#: made without a slack rate on a taut tendon (the reach in 0.05 s) keeps ~1e2 whatever ρ
#: (1e4 … 1e8 measured): the penalised NLP is solved, the movement is not.
COMPLEMENTARITY_TOLERANCE = 1e-5
#: θ is kept within the joint range widened by this much (rad): far beyond where any plan goes,
#: it only keeps the ligament exponentials (4.15) finite in IPOPT's trial steps.
THETA_MARGIN = 0.3
#: IPOPT's iteration limit: the reach solves in well under 100; an unsolvable problem is
#: reported (as Maximum_Iterations_Exceeded if nothing earlier) instead of running on.
MAX_ITERATIONS = 1000


@dataclass
class Problem:
    theta_from: float
    theta_to: float
    duration: float
    intervals: int
    tol: float = 1e-8
    rho: float = RHO
    #: False: σ = 0, every tendon taut throughout (a check for movements that never go slack).
    slack: bool = True


class PlanningError(RuntimeError):
    """IPOPT did not solve the problem; the message holds its return status."""


def start_state(model: rm.Model, theta: float) -> tuple[np.ndarray, np.ndarray]:
    """(x, u) at rest at θ with the least Σ a² (muscle_set_reference's independent solve)."""
    return msr.operating_point(model, theta)


def slack_rate_scale(model: rm.Model) -> np.ndarray:
    """σn_i = Kt_i(0)·vmax_i: the force rate of a tendon at its slack length shortening at vmax."""
    return np.array([m.tendon_stiffness(0.0) * m.max_velocity for m in model.muscles])


def ipopt_version() -> str:
    """IPOPT's version from the library CasADi ships (libipopt.so.X.Y.Z)."""
    folder = Path(ca.__file__).parent
    names = sorted(p.name for p in folder.glob("libipopt.so.*.*.*"))
    return names[-1].removeprefix("libipopt.so.") if names else "unknown"


def penalty_stages(rho: float) -> list[float]:
    """The penalty weights solved in turn: ×100 from RHO_START up to ρ (the first stage finds the
    movement while the penalty is weak, so that a strong one does not trap IPOPT in a worse
    local optimum, as a cold start at ρ = 1e4 did on the reach at 25 intervals before the
    objective was scaled: J 40× higher)."""
    stages = [rho]
    while stages[0] / 100.0 >= RHO_START:
        stages.insert(0, stages[0] / 100.0)
    return stages


def solve(model: rm.Model, problem: Problem, initial: dict | None = None) -> dict:
    """Solve the planning NLP; returns the collocation points (time, u, x, σ) and the statistics,
    or raises PlanningError with IPOPT's reason. ``initial``, a plan of the same movement on
    another mesh (what this returns), is interpolated for the initial guess."""
    started = time.perf_counter()
    n, m, k_count = model.state_count, model.size, problem.intervals
    h = problem.duration / k_count
    f = cm.rhs_function(model)
    sx = model.state_scale()
    ss = slack_rate_scale(model)
    fo = np.array([mu.max_force for mu in model.muscles])
    force = slice(2, 2 + m)

    # Scaled variables at the nodes (k = 0..K) and the midpoints (k = 0..K-1).
    xn = ca.SX.sym("x", n, k_count + 1)
    un = ca.SX.sym("u", m, k_count + 1)
    sn = ca.SX.sym("s", m, k_count + 1)
    xm = ca.SX.sym("xm", n, k_count)
    sm = ca.SX.sym("sm", m, k_count)

    def rate(xs, u, s):
        """dx/dt in scaled units at scaled state xs, slack rates s."""
        return f(xs * sx, u, s * ss) / sx

    def integrand(u, xs, s):
        """Σu² and the complementarity integrand Σ (Ft/Fo)(σ/σn) at one point."""
        return ca.sumsqr(u), ca.dot(xs[force], s)

    defects, cost, penalty = [], 0, 0
    rates = [rate(xn[:, k], un[:, k], sn[:, k]) for k in range(k_count + 1)]
    for k in range(k_count):
        um = 0.5 * (un[:, k] + un[:, k + 1])
        fm = rate(xm[:, k], um, sm[:, k])
        defects.append(xm[:, k] - 0.5 * (xn[:, k] + xn[:, k + 1]) - h / 8.0 * (rates[k] - rates[k + 1]))
        defects.append(xn[:, k + 1] - xn[:, k] - h / 6.0 * (rates[k] + 4.0 * fm + rates[k + 1]))
        ends = [integrand(un[:, j], xn[:, j], sn[:, j]) for j in (k, k + 1)]
        mid = integrand(um, xm[:, k], sm[:, k])
        cost += h / 6.0 * (ends[0][0] + 4.0 * mid[0] + ends[1][0])
        penalty += h / 6.0 * (ends[0][1] + 4.0 * mid[1] + ends[1][1])
    # Held at rest at the end: θ(T) = θ1 by the bounds, f(x(T), u(T)) = 0 with σ(T) = 0.
    defects.append(rate(xn[:, k_count], un[:, k_count], ca.DM.zeros(m)))
    g = ca.vertcat(*defects)

    w = ca.vertcat(ca.vec(xn), ca.vec(un), ca.vec(sn), ca.vec(xm), ca.vec(sm))
    x0, u0 = start_state(model, problem.theta_from)
    x0s = x0 / sx

    # Bounds, in the layout of w.
    low_x = np.full(n, -np.inf)
    high_x = np.full(n, np.inf)
    low_x[0], high_x[0] = rm.THETA_MIN - THETA_MARGIN, rm.THETA_MAX + THETA_MARGIN
    low_x[force] = 0.0
    low_x[2 + 2 * m :], high_x[2 + 2 * m :] = 0.0, 1.0
    lx = np.tile(low_x[:, None], (1, k_count + 1))
    hx = np.tile(high_x[:, None], (1, k_count + 1))
    lx[:, 0] = hx[:, 0] = x0s
    lx[0, -1] = hx[0, -1] = problem.theta_to
    ls = np.zeros((m, k_count + 1))
    slack_limit = np.inf if problem.slack else 0.0
    hs = np.full((m, k_count + 1), slack_limit)
    hs[:, -1] = 0.0
    # Complementarity at the fixed start, exactly: a tendon that carries force there is taut.
    # (The penalty cannot see it: the relaxed triceps carries 0.006 N, 3e-6 Fo, and took a
    # slack rate ∝ 1/h there, a force impulse at t = 0.)
    hs[x0[force] > 0.0, 0] = 0.0
    lbw = np.concatenate([
        lx.ravel(order="F"), np.zeros(m * (k_count + 1)), ls.ravel(order="F"),
        np.tile(low_x, k_count), np.zeros(m * k_count),
    ])
    ubw = np.concatenate([
        hx.ravel(order="F"), np.ones(m * (k_count + 1)), hs.ravel(order="F"),
        np.tile(high_x, k_count), np.full(m * k_count, slack_limit),
    ])

    # Initial guess: θ linear between the postures (θ̇ its slope), the rest the start equilibrium.
    tn = np.linspace(0.0, problem.duration, k_count + 1)
    tm = tn[:-1] + 0.5 * h
    slope = (problem.theta_to - problem.theta_from) / problem.duration

    def guess(times):
        x = np.tile(x0s[:, None], (1, times.size))
        x[0] = problem.theta_from + slope * times
        x[1] = slope
        return x

    w0 = np.concatenate([
        guess(tn).ravel(order="F"), np.tile(u0, k_count + 1), np.zeros(m * (k_count + 1)),
        guess(tm).ravel(order="F"), np.zeros(m * k_count),
    ])
    if initial is not None:
        def interpolate(key, times, scale):
            values = initial[key]
            return np.column_stack(
                [np.interp(times, initial["time"], values[:, j]) / scale[j] for j in range(values.shape[1])]
            )

        w0 = np.concatenate([
            interpolate("state", tn, sx).ravel(), interpolate("excitation", tn, np.ones(m)).ravel(),
            interpolate("slack_rate", tn, ss).ravel(), interpolate("state", tm, sx).ravel(),
            interpolate("slack_rate", tm, ss).ravel(),
        ])
        w0 = np.clip(w0, lbw, ubw)

    rho = ca.SX.sym("rho")
    nlp = {"x": w, "p": rho, "f": cost + rho * penalty, "g": g}
    options = {
        "ipopt.tol": problem.tol,
        "ipopt.obj_scaling_factor": OBJECTIVE_SCALE,
        "ipopt.linear_solver": "mumps",
        "ipopt.max_iter": MAX_ITERATIONS,
        "ipopt.print_level": 0,
        # The bounds exactly: relaxed ones (1e-8 by default) let Ft < 0 make the penalty
        # negative, which at ρ = 1e6 paid more than the whole cost.
        "ipopt.bound_relax_factor": 0.0,
        "print_time": False,
    }
    cold = ca.nlpsol("plan", "ipopt", nlp, options)
    # Later stages start from the previous solution and its multipliers, the barrier small.
    warm = ca.nlpsol("plan_warm", "ipopt", nlp, {
        **options,
        "ipopt.warm_start_init_point": "yes",
        "ipopt.mu_init": 1e-6,
        "ipopt.warm_start_bound_push": 1e-9,
        "ipopt.warm_start_mult_bound_push": 1e-9,
    })
    objective_parts = ca.Function("parts", [w], [cost, penalty])
    solve_seconds, iterations, result = 0.0, 0, None
    for weight in penalty_stages(problem.rho):
        solver = cold if result is None else warm
        start = {"x0": w0} if result is None else {
            "x0": result["x"], "lam_x0": result["lam_x"], "lam_g0": result["lam_g"]}
        solve_started = time.perf_counter()
        result = solver(**start, p=weight, lbx=lbw, ubx=ubw, lbg=0.0, ubg=0.0)
        solve_seconds += time.perf_counter() - solve_started
        stats = solver.stats()
        iterations += int(stats["iter_count"])
        if not stats["success"]:
            raise PlanningError(
                f"IPOPT: {stats['return_status']} after {stats['iter_count']} iterations at "
                f"ρ = {weight:g} (θ {problem.theta_from} → {problem.theta_to} rad in "
                f"{problem.duration} s, {k_count} intervals): no trajectory"
            )

    wopt = np.array(result["x"]).ravel()
    sizes = [n * (k_count + 1), m * (k_count + 1), m * (k_count + 1), n * k_count, m * k_count]
    parts = np.split(wopt, np.cumsum(sizes)[:-1])
    xn_v = parts[0].reshape(k_count + 1, n) * sx
    un_v = parts[1].reshape(k_count + 1, m)
    sn_v = parts[2].reshape(k_count + 1, m) * ss
    xm_v = parts[3].reshape(k_count, n) * sx
    sm_v = parts[4].reshape(k_count, m) * ss
    um_v = 0.5 * (un_v[:-1] + un_v[1:])

    # Interleave nodes and midpoints in time order.
    times = np.empty(2 * k_count + 1)
    times[0::2], times[1::2] = tn, tm
    states = np.empty((2 * k_count + 1, n))
    states[0::2], states[1::2] = xn_v, xm_v
    controls = np.empty((2 * k_count + 1, m))
    controls[0::2], controls[1::2] = un_v, um_v
    slack = np.empty((2 * k_count + 1, m))
    slack[0::2], slack[1::2] = sn_v, sm_v
    cost_value, penalty_value = (float(v) for v in objective_parts(wopt))
    product = states[:, force] / fo * slack / ss
    row, muscle = np.unravel_index(np.argmax(product), product.shape)
    if product[row, muscle] > COMPLEMENTARITY_TOLERANCE:
        raise PlanningError(
            f"IPOPT: {stats['return_status']} on the penalised problem, but the complementarity "
            f"fails: (Ft/Fo)(σ/σn) = {product[row, muscle]:.3g} for muscle {muscle + 1} at "
            f"t = {times[row]:.4g} s (Ft = {states[row, 2 + muscle]:.4g} N, σ = {slack[row, muscle]:.4g} N/s): "
            f"the movement needs a taut tendon pulled by a slack rate, so the model cannot make it "
            f"(θ {problem.theta_from} → {problem.theta_to} rad in {problem.duration} s): no trajectory"
        )
    return {
        "time": times,
        "excitation": controls,
        "state": states,
        "slack_rate": slack,
        "objective": cost_value,
        "penalty": penalty_value,
        "max_force_slack_product": float(np.max(states[:, force] * slack)),
        "iterations": iterations,
        "return_status": stats["return_status"],
        "solve_seconds": solve_seconds,
        "total_seconds": time.perf_counter() - started,
    }


def column_names(names: list[str], forearm: bool) -> list[str]:
    """The plan's CSV header: time, excitations, angle, velocity, then per quantity per muscle."""
    excitations = ["u1", "u2"] if forearm else [f"{name}.excitation" for name in names]
    columns = ["time", *excitations, "elbow.angle", "elbow.velocity"]
    for quantity in ("activation", "tendon_force", "fiber_length", "fiber_velocity"):
        columns += [f"{name}.{quantity}" for name in names]
    return columns


def write_plan(path: Path, model: rm.Model, names: list[str], forearm: bool, problem: Problem, plan: dict) -> None:
    """FILE.csv (one row per collocation point, repr precision) and FILE.json beside it."""
    m = model.size
    lengths = cm.fibre_lengths_function(model)
    with open(path, "w", newline="") as out:
        writer = csv.writer(out)
        writer.writerow(column_names(names, forearm))
        for t, u, x in zip(plan["time"], plan["excitation"], plan["state"]):
            lm = np.array(lengths(x)).ravel()
            row = [t, *u, x[0], x[1], *x[2 + 2 * m :], *x[2 : 2 + m], *lm, *x[2 + m : 2 + 2 * m]]
            writer.writerow([repr(float(v)) for v in row])
    summary = {
        "problem": {
            "from": problem.theta_from,
            "to": problem.theta_to,
            "duration": problem.duration,
            "intervals": problem.intervals,
            "scheme": "hermite-simpson",
            "cost_weights": {"excitation": 1.0},
            "tolerance": problem.tol,
            "complementarity": {"method": "penalty", "rho": problem.rho},
        },
        "status": "solved",
        "solver": f"casadi {ca.__version__} ipopt {ipopt_version()}",
        "objective": plan["objective"],
        "iterations": plan["iterations"],
        "solve_seconds": plan["solve_seconds"],
        "total_seconds": plan["total_seconds"],
        "complementarity_penalty": plan["penalty"],
        "max_force_slack_product": plan["max_force_slack_product"],
    }
    path.with_suffix(".json").write_text(json.dumps(summary, indent=2) + "\n")


def load_model(set_path: str | None) -> tuple[rm.Model, list[str], bool]:
    """The forearm (reference_model.Model()) or a muscle set's model, its muscle names, and
    whether it is the forearm (u1, u2 columns)."""
    if set_path is None:
        return rm.Model(), ["biceps", "triceps"], True
    muscle_set = msr.load(set_path)
    return msr.model(muscle_set), muscle_set.names, False


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--from", dest="theta_from", type=float, required=True, help="start angle θ0, rad")
    parser.add_argument("--to", dest="theta_to", type=float, required=True, help="end angle θ1, rad")
    parser.add_argument("--duration", type=float, required=True, help="T, s")
    parser.add_argument("--intervals", type=int, default=50, help="mesh intervals K")
    parser.add_argument("--tol", type=float, default=1e-8, help="IPOPT tol")
    parser.add_argument("--rho", type=float, default=RHO, help="complementarity penalty weight")
    parser.add_argument("--set", dest="set_path", help="muscle set TOML (default: the forearm)")
    parser.add_argument("--out", type=Path, required=True, help="FILE.csv (FILE.json beside it)")
    args = parser.parse_args(argv)
    for name in ("theta_from", "theta_to", "duration", "tol"):
        if not math.isfinite(getattr(args, name)):
            parser.error(f"{name} = {getattr(args, name)}: must be finite")
    if args.duration <= 0.0 or args.intervals < 1 or args.tol <= 0.0 or args.rho < 0.0:
        parser.error(
            f"duration = {args.duration}, intervals = {args.intervals}, tol = {args.tol}, rho = {args.rho}: "
            "need duration > 0, intervals ≥ 1, tol > 0, rho ≥ 0"
        )
    model, names, forearm = load_model(args.set_path)
    problem = Problem(args.theta_from, args.theta_to, args.duration, args.intervals, args.tol, args.rho)
    try:
        plan = solve(model, problem)
    except (PlanningError, ValueError, RuntimeError) as error:
        print(f"casadi_plan: {error}", file=sys.stderr)
        return 1
    write_plan(args.out, model, names, forearm, problem, plan)
    print(
        f"{args.out}: J = {plan['objective']:.8g}, {plan['iterations']} iterations, "
        f"{plan['solve_seconds']:.2f} s solve, {plan['total_seconds']:.2f} s total, "
        f"max Ft·σ = {plan['max_force_slack_product']:.3g} N²/s"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
