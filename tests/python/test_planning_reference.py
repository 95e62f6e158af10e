"""The CasADi reference of the movement planner (issue 17, item 2; xtask/python/planning).

- The port of reference_model's equations to CasADi symbols (casadi_model) equals
  reference_model.Model.rhs at random states and inputs, and its branch functions equal
  reference_model's across every branch. The port performs the same floating-point
  operations in the same order (Horner in φ, log1p and expm1 in the tendon and passive laws),
  so only rounding separates them; each rate is compared against the size of its largest
  term (it is a difference of forces of order Fo, so its own magnitude can be far smaller),
  at 1e-12 of that: a thousand ulps, and a wrong constant or sign anywhere shows as O(1).
- The start state (muscle_set_reference.operating_point, the least Σ a²) is an equilibrium
  and, at θ = 0, the thesis's operating point (model.md: Ft1, a1, u1 to 2e-7; Ft2 0.3 % above
  the printed value, the thesis's loose solver).
- The planned reach replays open loop through reference_model.simulate (exact slack events)
  within the issue's 0.5° at its end; the measured error at 50 intervals is ~1e-4 °.
- Problems without a solution exit with status 1, IPOPT's reason and no files: an end past the
  flexion stop (θ = −π/3, where the ligaments push 137 N·m) and the reach in 0.05 s.
"""

from __future__ import annotations

import json
import math
import sys

import numpy as np
import pytest

from conftest import REPO_ROOT

sys.path.insert(0, str(REPO_ROOT / "xtask" / "python" / "planning"))
import casadi_model as cm  # noqa: E402
import casadi_plan as cp  # noqa: E402
import replay  # noqa: E402

import muscle_set_reference as msr  # noqa: E402
import reference_model as rm  # noqa: E402

RELATIVE = 1e-12
REACH = ("0", "-0.7854", "0.5")
#: The thesis's operating point (6.29)–(6.31) at full precision (simulation.m, Appendix B; the
#: values test_core_reference checks reference_model against).
PRINTED_FT1, PRINTED_FT2 = 48.81338308368773, 0.00579507754982
PRINTED_A1, PRINTED_U1 = 0.0282777126953, 0.0057864447052


def random_state(model: rm.Model, rng) -> tuple[np.ndarray, np.ndarray]:
    """θ over the joint range, θ̇ within ±10 rad/s, Ft from −0.3 Fo (below slack, where the
    law still has an inverse) to 1.2 Fo (both tendon branches), l̇m within ±vmax, a, u in [0, 1]."""
    fo = np.array([m.max_force for m in model.muscles])
    vmax = np.array([m.max_velocity for m in model.muscles])
    m = model.size
    x = np.concatenate([
        [rng.uniform(rm.THETA_MIN, rm.THETA_MAX), rng.uniform(-10.0, 10.0)],
        rng.uniform(-0.3, 1.2, m) * fo,
        rng.uniform(-1.0, 1.0, m) * vmax,
        rng.uniform(0.0, 1.0, m),
    ])
    return x, rng.uniform(0.0, 1.0, m)


def term_sizes(model: rm.Model, x, u) -> np.ndarray:
    """Per rate, the sum of the magnitudes of its terms (what its rounding is relative to)."""
    m, theta, theta_dot = model.size, x[0], x[1]
    limb = model.limb
    sizes = np.empty(model.state_count)
    sizes[0] = abs(theta_dot)
    torque = abs(limb.gravity_moment(theta)) + abs(rm.passive_moment(theta, 0.0)) + rm.JOINT_DAMPING * abs(theta_dot)
    for i, muscle in enumerate(model.muscles):
        ft, lm_dot, a = x[2 + i], x[2 + m + i], x[2 + 2 * m + i]
        torque += abs(model.moment_arm(i, theta) * ft)
        stiffness = muscle.tendon_stiffness(ft)
        sizes[2 + i] = abs(stiffness) * (abs(model.paths[i].d_theta(theta) * theta_dot) + abs(lm_dot))
        l_norm = model.fibre_length(i, theta, ft) / muscle.optimal_length
        fibre = (
            rm.passive_force(l_norm) + abs(muscle.viscosity * lm_dot)
            + abs(muscle.active_force(model.fibre_length(i, theta, ft), lm_dot, a))
        )
        sizes[2 + m + i] = (abs(ft) + fibre) / muscle.mass
        sizes[2 + 2 * m + i] = ((muscle.beta + (1.0 - muscle.beta) * u[i]) * a + u[i]) / muscle.tau
    sizes[1] = torque / limb.joint_inertia
    return sizes


def test_the_port_equals_the_reference_rhs():
    model = rm.Model()
    f = cm.rhs_function(model)
    rng = np.random.default_rng(17)
    branches = set()
    for _ in range(50):
        x, u = random_state(model, rng)
        expected = model.rhs(x, u)
        got = np.array(f(x, u, np.zeros(model.size))).ravel()
        scale = term_sizes(model, x, u)
        assert np.all(np.abs(got - expected) <= RELATIVE * scale), (x, u, got - expected)
        branches |= {x[2 + i] < m.critical_force for i, m in enumerate(model.muscles)}
    assert branches == {True, False}, "both tendon branches sampled"


def test_the_port_equals_the_reference_rhs_for_elbow6():
    # Any M: the six muscles of src/muscle_sets/elbow6.toml through muscle_set_reference.
    model = msr.model(msr.load(REPO_ROOT / "src" / "muscle_sets" / "elbow6.toml"))
    f = cm.rhs_function(model)
    rng = np.random.default_rng(6)
    for _ in range(20):
        x, u = random_state(model, rng)
        expected = model.rhs(x, u)
        got = np.array(f(x, u, np.zeros(model.size))).ravel()
        assert np.all(np.abs(got - expected) <= RELATIVE * term_sizes(model, x, u)), got - expected


def test_the_slack_rate_adds_to_the_force_rate_and_gives_the_slack_mode():
    # σ enters dFt/dt alone; σ = −Kt·(dltm/dθ θ̇ − l̇m) is reference_model's slack mode.
    model = rm.Model()
    f = cm.rhs_function(model)
    rng = np.random.default_rng(18)
    for _ in range(10):
        x, u = random_state(model, rng)
        rates = [model.muscles[i].tendon_stiffness(x[2 + i]) * model.tendon_length_rate(i, x) for i in range(2)]
        sigma = np.array([-rates[0], 0.0])
        got = np.array(f(x, u, sigma)).ravel()
        expected = model.rhs(x, u, slack=(True, False))
        assert np.all(np.abs(got - expected) <= RELATIVE * term_sizes(model, x, u)), got - expected


@pytest.mark.parametrize("l_norm", np.linspace(0.3, 1.8, 31))
def test_the_branch_functions_equal_the_reference(l_norm):
    # The fibres of the forearm stay within 0.72–1.2 lo: the outer branches of fl and Fpe
    # are checked here directly.
    assert float(cm.force_length(l_norm)) == pytest.approx(rm.force_length(l_norm), rel=RELATIVE, abs=1e-15)
    assert float(cm.passive_force(l_norm)) == pytest.approx(rm.passive_force(l_norm), rel=RELATIVE, abs=1e-15)


@pytest.mark.parametrize("theta", [0.0, -0.7854])
def test_the_start_state_is_an_equilibrium(theta):
    model = rm.Model()
    x, u = cp.start_state(model, theta)
    rates = model.rhs(x, u)
    # Round-off of forces of ~Fo over the masses and inertia: 1e-12 of each rate's terms.
    assert np.all(np.abs(rates) <= RELATIVE * term_sizes(model, x, u)), rates
    # The thesis's rule: the biceps holds, the triceps is relaxed (carrying its passive force).
    assert x[6] > 0.0 and x[7] == 0.0 and u[1] == 0.0
    assert x[3] == pytest.approx(model.held_force(1, theta, 0.0), rel=1e-12)


def test_the_start_state_at_zero_is_the_thesis_operating_point():
    model = rm.Model()
    x, u = cp.start_state(model, 0.0)
    xn, un = model.operating_point()
    np.testing.assert_allclose(x, xn, rtol=1e-10, atol=1e-15)
    np.testing.assert_allclose(u, un, rtol=1e-10, atol=1e-15)
    # Ft2 is 0.3 % above the printed one (the thesis's loose solver), which moves Ft1 through
    # the torque balance by −r2 ΔFt2 / r1 (1.35e-7 relative) and a1, u1 in proportion.
    assert x[2] == pytest.approx(PRINTED_FT1, rel=2e-7)
    assert x[6] == pytest.approx(PRINTED_A1, rel=2e-7)
    assert u[0] == pytest.approx(PRINTED_U1, rel=2e-7)
    assert x[3] == pytest.approx(PRINTED_FT2, rel=4e-3)


def plan_files(tmp_path, *args):
    out = tmp_path / "plan.csv"
    status = cp.main(["--from", args[0], "--to", args[1], "--duration", args[2], *args[3:], "--out", str(out)])
    return status, out


def test_the_reach_replays_within_half_a_degree(tmp_path):
    status, out = plan_files(tmp_path, *REACH, "--intervals", "50")
    assert status == 0
    summary = json.loads(out.with_suffix(".json").read_text())
    assert summary["status"] == "solved"
    assert summary["problem"]["intervals"] == 50 and summary["problem"]["scheme"] == "hermite-simpson"
    header, data = replay.read_plan(out)
    assert header == [
        "time", "u1", "u2", "elbow.angle", "elbow.velocity",
        "biceps.activation", "triceps.activation", "biceps.tendon_force", "triceps.tendon_force",
        "biceps.fiber_length", "triceps.fiber_length", "biceps.fiber_velocity", "triceps.fiber_velocity",
    ]
    assert data.shape[0] == 101
    # Midpoint excitations are the means of their ends; the ends are the postures at rest.
    np.testing.assert_allclose(data[1::2, 1:3], 0.5 * (data[0:-1:2, 1:3] + data[2::2, 1:3]), rtol=0, atol=1e-15)
    assert data[-1, 3] == pytest.approx(-0.7854, abs=1e-12) and data[0, 3] == 0.0
    result = replay.replay(out)
    assert abs(result["final_angle_error_deg"]) < 0.5, result
    assert math.isfinite(result["rms_angle_deg"]) and abs(result["final_velocity"]) < 1e-2, result


@pytest.mark.parametrize(
    "args, reason",
    [
        # Past the flexion stop the ligaments' 137 N·m exceed what the biceps can pull.
        (("0", "-1.0472", "0.5"), "Infeasible_Problem_Detected"),
        # 0.05 s: only a slack rate on a taut tendon (a force from nowhere) would brake it.
        (("0", "-0.7854", "0.05"), "complementarity fails"),
    ],
)
def test_a_problem_without_solution_is_a_failure(tmp_path, capsys, args, reason):
    status, out = plan_files(tmp_path, *args, "--intervals", "25")
    assert status == 1
    error = capsys.readouterr().err
    assert "IPOPT" in error and reason in error and "no trajectory" in error, error
    assert not out.exists() and not out.with_suffix(".json").exists()
