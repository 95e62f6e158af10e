"""The project's movement planner (`cargo xtask optimize`, src/planning) checked three ways
(issue 17, item 2):

- the optimum satisfies the dynamics: its excitations, replayed open loop through the
  independent reference_model (exact slack events, rtol 1e-10), end within the issue's 0.5° of
  the planned end angle (measured: 1e-3° at 50 intervals, 1e-5° at 200);
- an independent solve, CasADi's IPOPT on reference_model's equations (casadi_plan.py, exact
  AD Hessian, its own penalty and start), reaches the same cost within the issue's 1 % and the
  same trajectory within 1° RMS (measured at 100 intervals: 1e-5 relative for the reach, 1.4e-3
  for the reverse, whose slack phase the neighbour-coupled complementarity starts one point
  later);
- mesh refinement converges: the reach's cost changes by less than the issue's 0.1 % on
  doubling 400 intervals (measured 0.063 %; the convergence is about first order in h, set by
  the burst that brings the biceps back to its holding force at the end).

The reverse (−π/4 → 0), where the biceps goes slack and taut again, converges slower (0.81 %
on doubling 200 intervals, docs/planning.md); it is checked here for the first two.
"""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from conftest import REPO_ROOT, _run_cargo

sys.path.insert(0, str(REPO_ROOT / "xtask" / "python" / "planning"))
import casadi_plan as cp  # noqa: E402
import replay  # noqa: E402

import reference_model as rm  # noqa: E402

pytestmark = pytest.mark.rust

REACH = (0.0, -0.7854)
REVERSE = (-0.7854, 0.0)


def rust_plan(tmp_path, theta_from, theta_to, intervals, *extra):
    out = tmp_path / f"rust_{theta_from}_{theta_to}_{intervals}.csv"
    _run_cargo([
        "cargo", "xtask", "optimize",
        "--from", repr(theta_from), "--to", repr(theta_to), "--duration", "0.5",
        "--intervals", str(intervals), "--out", str(out), *extra,
    ])
    return out, json.loads(out.with_suffix(".json").read_text())


def casadi(theta_from, theta_to, intervals):
    problem = cp.Problem(theta_from=theta_from, theta_to=theta_to, duration=0.5, intervals=intervals)
    return cp.solve(rm.Model(), problem)


@pytest.mark.parametrize("movement", [REACH, REVERSE], ids=["reach", "reverse"])
def test_the_plan_matches_casadi_and_replays_through_the_reference(tmp_path, movement):
    path, summary = rust_plan(tmp_path, *movement, 100)
    assert summary["status"] == "solved" and summary["hessian"] == "exact"
    reference = casadi(*movement, 100)
    assert summary["objective"] == pytest.approx(reference["objective"], rel=0.01)
    header, data = replay.read_plan(path)
    angle = data[:, header.index("elbow.angle")]
    time = data[:, header.index("time")]
    np.testing.assert_allclose(time, reference["time"], rtol=0, atol=1e-12)
    rms = np.degrees(np.sqrt(np.mean((angle - reference["state"][:, 0]) ** 2)))
    assert rms < 1.0, rms
    result = replay.replay(path)
    assert abs(result["final_angle_error_deg"]) < 0.5, result
    # The project's own integrator agrees (the summary's replay).
    assert abs(summary["replay"]["final_angle_error_deg"]) < 0.5, summary["replay"]


def test_the_reach_cost_converges_on_doubling_the_mesh(tmp_path):
    _, summary = rust_plan(tmp_path, *REACH, 400, "--refine")
    assert abs(summary["refined"]["relative_change"]) < 1e-3, summary["refined"]


@pytest.mark.parametrize(
    "to, duration, reason",
    [
        # Past the flexion stop the ligaments' 137 N·m exceed what the biceps can pull.
        ("-1.0472", "0.5", "the end posture cannot be held"),
        ("-0.7854", "0.05", "IPOPT ended with"),
    ],
)
def test_a_problem_without_solution_writes_no_plan(tmp_path, to, duration, reason):
    out = tmp_path / "none.csv"
    done = subprocess.run(
        ["cargo", "xtask", "optimize", "--from", "0", "--to", to, "--duration", duration,
         "--intervals", "50", "--out", str(out)],
        cwd=REPO_ROOT, capture_output=True, text=True,
    )
    assert done.returncode != 0
    assert "no movement found" in done.stderr and reason in done.stderr, done.stderr
    assert not out.exists() and not out.with_suffix(".json").exists()


def test_the_planned_reach_plays_through_the_fmus(tmp_path, plant_fmu, lqr_fmu):
    """Issue 17, item 4: the plan as the controller FMU's movement (feedforward and
    time-varying LQR) in fmpy. Bounds from docs/control.md's measured table, ×1.5: nominal
    0.0017° RMS (full state); 2 kg hand load 0.378° RMS, joint position with integral action;
    the plan's excitations alone under the load 55.6° RMS."""
    sys.path.insert(0, str(REPO_ROOT / "xtask" / "python"))
    import movement

    path, _ = rust_plan(tmp_path, *REACH, 100)

    def rms(gains, controller=None, **kwargs):
        columns = movement.play(str(plant_fmu), str(lqr_fmu), str(path), gains, controller, **kwargs)
        return movement.metrics(columns)["rms"]

    assert rms("time_varying") < 1.5 * 0.0017
    joint_integral = dict(movement.DESIGNS)["joint_position, r = 1e-5, integral"]
    load = {"hand_mass": 2.0}
    tracked = rms("time_varying", joint_integral, plant=load)
    assert tracked < 1.5 * 0.378, tracked
    assert rms(None, plant=load) > 50 * tracked
