"""Mesh study of the CasADi reference plans (issue 17, item 2): the reach and its reverse.

Usage: casadi_mesh_study.py [--intervals 25 50 100 200] [--out-dir DIR] [--rho R]. For each
movement and mesh: solves (casadi_plan), writes the plan into DIR, replays it
(replay.replay) and prints a markdown table: objective, IPOPT iterations, solve time, the
replay's final angle error and RMS difference, and the relative change of the objective from
the next coarser mesh (the issue's target: below 0.1 % on doubling), and how far from rest the
replay ends (the largest |dx/dt| over its state's scale, 1/s: the plan's end condition holds
the stiff fibre modes at rest only as well as the mesh resolves them).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import casadi_plan as cp
import reference_model as rm
import replay

#: (name, from, to, duration): the contract's reach and its reverse.
MOVEMENTS = [("reach", 0.0, -0.7854, 0.5), ("reverse", -0.7854, 0.0, 0.5)]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--intervals", type=int, nargs="+", default=[25, 50, 100, 200])
    parser.add_argument("--out-dir", type=Path, default=Path("target/plans/casadi"))
    parser.add_argument("--rho", type=float, default=cp.RHO)
    parser.add_argument("--tol", type=float, default=1e-8)
    args = parser.parse_args(argv)
    args.out_dir.mkdir(parents=True, exist_ok=True)
    model = rm.Model()
    print("| movement | K | J | change on doubling | iterations | solve s | total s | max Ft·σ N²/s "
          "| replay final error ° | replay RMS ° | replay final θ̇ rad/s | replay end rest 1/s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for name, start, end, duration in MOVEMENTS:
        previous = None
        for k in args.intervals:
            problem = cp.Problem(start, end, duration, k, args.tol, args.rho)
            try:
                plan = cp.solve(model, problem)
            except cp.PlanningError as error:
                print(f"| {name} | {k} | failed: {error} |||||||||")
                previous = None
                continue
            path = args.out_dir / f"{name}_{k}.csv"
            cp.write_plan(path, model, ["biceps", "triceps"], True, problem, plan)
            check = replay.replay(path, model)
            j = plan["objective"]
            # How far the replay's end is from rest: the largest |dx/dt| over the state's scale.
            rest = max(abs(r) / s for r, s in zip(check["final_rates"], model.state_scale()))
            change = "" if previous is None else f"{100.0 * (j - previous) / previous:+.3f} %"
            previous = j
            print(
                f"| {name} | {k} | {j:.6e} | {change} | {plan['iterations']} | {plan['solve_seconds']:.2f} "
                f"| {plan['total_seconds']:.2f} | {plan['max_force_slack_product']:.2g} "
                f"| {check['final_angle_error_deg']:+.2e} | {check['rms_angle_deg']:.2e} "
                f"| {check['final_velocity']:+.2e} | {rest:.1e} |",
                flush=True,
            )
    return 0


if __name__ == "__main__":
    sys.exit(main())
