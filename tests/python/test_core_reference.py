"""Checks of the Python reference model, and of the Rust simulator against it.

The reference (``reference_model.py``) is written from ``shared/spec/model.md``
alone. Its own checks reproduce the numbers the spec quotes from the thesis;
the ``rust`` tests compare ``cargo xtask simulate`` trajectories with it.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import reference_model as rm
from reference_model import BICEPS, MOMENT_ARM, PATH_LENGTH, TRICEPS, Model

SCENARIOS = tuple(rm.SCENARIOS)
FORMULATIONS = ("full", "length_velocity", "force_velocity")

#: Full-precision nominal values of simulation.m (Appendix B); model.md prints them to 8 digits.
PRINTED_FT1 = 48.81338308368773
PRINTED_FT2 = 0.00579507754982
PRINTED_A1 = 0.0282777126953
PRINTED_U1 = 0.0057864447052


# --- Printed checks of model.md -------------------------------------------------------------


def test_geometry_matches_printed_values():
    # Tolerances: half a unit of the last printed digit.
    assert MOMENT_ARM[0](0.0) == pytest.approx(0.048283, abs=5e-7)
    assert MOMENT_ARM[1](0.0) == pytest.approx(-0.019004, abs=5e-7)
    assert PATH_LENGTH[0](0.0) - BICEPS.tendon_slack_length == pytest.approx(0.1248828696, abs=5e-11)
    assert PATH_LENGTH[1](0.0) - TRICEPS.tendon_slack_length == pytest.approx(0.110528, abs=5e-7)
    assert PATH_LENGTH[0].d_theta(0.0) == pytest.approx(0.039760, abs=5e-7)
    # Slack-length rule of A.2: muscle at 1.2 lo at the extreme of the range.
    assert PATH_LENGTH[0](math.pi / 2) - 1.2 * BICEPS.optimal_length == pytest.approx(0.198, abs=5e-4)
    assert PATH_LENGTH[1](-3 * math.pi / 10) - 1.2 * TRICEPS.optimal_length == pytest.approx(0.17931, abs=5e-6)


def test_path_derivatives_match_finite_differences():
    h = 1e-5
    for path in (*MOMENT_ARM, *PATH_LENGTH):
        for theta in (-0.9, 0.0, 0.7, 1.5):
            first = (path(theta + h) - path(theta - h)) / (2 * h)
            second = (path(theta + h) - 2 * path(theta) + path(theta - h)) / h**2
            assert path.d_theta(theta) == pytest.approx(first, rel=1e-8, abs=1e-12)
            assert path.d2_theta(theta) == pytest.approx(second, rel=1e-4, abs=1e-6)


def test_joint_inertia_matches_printed_value():
    assert Model().limb.joint_inertia == pytest.approx(0.097860, abs=5e-7)
    # The hand mass adds gravity torque only, no inertia (as in asys.m).
    assert Model().with_hand_mass(5.0).limb.joint_inertia == Model().limb.joint_inertia


def test_tendon_stiffness_at_nominal_point():
    assert BICEPS.tendon_stiffness(48.81338308) == pytest.approx(173243, abs=0.5)


@pytest.mark.parametrize("muscle", [BICEPS, TRICEPS], ids=["biceps", "triceps"])
def test_tendon_length_inverts_tendon_law_on_each_branch(muscle):
    lts = muscle.tendon_slack_length
    for strain in (-0.01, 0.0, 0.005, 0.015, 0.025, 0.05, 0.1):
        ft = muscle.tendon_force(strain)
        assert muscle.tendon_length(ft) == pytest.approx(lts * (1 + strain), rel=1e-13)
        dl = 1e-7 * lts
        slope = (muscle.tendon_force(strain + dl / lts) - muscle.tendon_force(strain - dl / lts)) / (2 * dl)
        assert muscle.tendon_stiffness(ft) == pytest.approx(slope, rel=1e-6)


@pytest.mark.parametrize("muscle", [BICEPS, TRICEPS], ids=["biceps", "triceps"])
def test_tendon_law_branches_meet_exactly(muscle):
    """The joining offset replaces the printed 0.2375, which left a 7.7e-7 Fo step.

    With the step, lt(Ft) is no inverse of Ft(lt), and the full and length-velocity
    formulations differed from the force-velocity one by 7e-8 rad whenever a tendon
    crossed 0.5125 Fo.
    """
    fo, lts = muscle.max_force, muscle.tendon_slack_length
    below = fo * rm.TENDON_A * math.expm1(rm.TENDON_B * rm.TENDON_CRITICAL_STRAIN)
    assert muscle.tendon_force(rm.TENDON_CRITICAL_STRAIN) == pytest.approx(below, rel=1e-15)
    assert rm.TENDON_OFFSET == pytest.approx(0.2375, rel=3.3e-6)
    log_branch = lts * (1 + math.log1p(rm.TENDON_CRITICAL_FORCE_RATIO / rm.TENDON_A) / rm.TENDON_B)
    assert muscle.tendon_length(muscle.critical_force) == pytest.approx(log_branch, rel=1e-15)


def test_curves_at_landmarks():
    assert rm.force_length(1.0) == 1.0
    assert rm.force_length(0.5) == rm.force_length(1.5) == 0.0
    assert rm.force_velocity(0.0) == 1.0
    assert rm.force_velocity(-1.0) == pytest.approx(0.0, abs=1e-4)
    assert rm.passive_force(1.0) == 0.0
    # Continuous where the exponential turns linear.
    assert rm.passive_force(1.4 - 1e-12) == pytest.approx(rm.passive_force(1.4), abs=1e-3)


# --- Operating point (6.29)–(6.31) -----------------------------------------------------------


def test_operating_point_matches_printed_values():
    xn, un = Model().operating_point()
    assert xn[2] == pytest.approx(PRINTED_FT1, rel=2e-7)
    assert xn[6] == pytest.approx(PRINTED_A1, rel=2e-7)
    assert un[0] == pytest.approx(PRINTED_U1, rel=2e-7)
    # model.md: the equations give Ft2 ≈ 0.00581 N, 0.3 % above the printed value.
    assert xn[3] == pytest.approx(0.00581, abs=5e-6)
    assert 1.002 < xn[3] / PRINTED_FT2 < 1.004
    assert np.all(xn[[0, 1, 4, 5, 7]] == 0.0) and un[1] == 0.0


def test_operating_point_is_an_equilibrium():
    model = Model()
    xn, un = model.operating_point()
    assert np.max(np.abs(model.rhs(xn, un))) < 1e-9


def test_printed_biceps_force_follows_from_printed_triceps_force():
    """The 1.4e-7 offset of Ft1 from the printed value is the printed Ft2's error."""
    model = Model()
    moment = model.limb.gravity_moment(0.0) + rm.passive_moment(0.0, 0.0)
    ft1 = (moment - MOMENT_ARM[1](0.0) * PRINTED_FT2) / MOMENT_ARM[0](0.0)
    assert ft1 == pytest.approx(PRINTED_FT1, rel=1e-9)


def test_linearisation_matches_printed_entries():
    """Finite-difference ∂f/∂x at (xn, un) against the (7.1) entries that follow from the model."""
    model = Model()
    xn, un = model.operating_point()
    a = np.empty((8, 8))
    for j in range(8):
        dx = np.zeros(8)
        dx[j] = 1e-6 * max(1.0, abs(xn[j]))
        a[:, j] = (model.rhs(xn + dx, un) - model.rhs(xn - dx, un)) / (2 * dx[j])
    # (row, column) 1-based: printed value, tolerance of half its last digit.
    exact = {
        (1, 2): (1.0, 1e-9),
        (2, 2): (-7.153, 5e-4),
        (2, 3): (-0.4934, 5e-5),
        (2, 4): (0.1942, 5e-5),
        (3, 2): (6888.09, 5e-3),
        (3, 5): (-173243, 0.5),
        (5, 5): (-514.82, 5e-3),
        (5, 7): (-3995.87, 5e-3),
        (6, 6): (-420.17, 5e-3),
        (7, 7): (-20.463, 5e-4),
        (8, 8): (-20.0, 1e-9),
    }
    for (i, j), (value, tol) in exact.items():
        assert a[i - 1, j - 1] == pytest.approx(value, abs=tol), (i, j)
    # Entries model.md prints with "≈" (they involve the imprecise printed Ft2).
    for (i, j), value in {(4, 2): -2112.7, (4, 6): -203275, (6, 8): -5990.8}.items():
        assert a[i - 1, j - 1] == pytest.approx(value, rel=1e-3), (i, j)


# --- Hybrid (slack tendon) behaviour of the reference ----------------------------------------

FINE_GRID = np.linspace(0.0, rm.SCENARIO_DURATION, 30001)


def test_initial_tendon_modes():
    model = Model()
    rest = np.zeros(8)
    # Falling from horizontal: the triceps would shorten at once, so it starts slack.
    assert (model.initial_slack(0, rest, (0, 0)), model.initial_slack(1, rest, (0, 0))) == (False, True)
    hanging = rest.copy()
    hanging[0] = math.pi / 2
    assert not model.initial_slack(0, hanging, (1, 0)) and not model.initial_slack(1, hanging, (1, 0))


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_reference_tendons_never_push(reference, scenario):
    x = reference(scenario).states(FINE_GRID)
    assert np.min(x[:, 2:4]) > -1e-9


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_reference_slack_force_is_held(reference, scenario):
    trajectory = reference(scenario)
    for piece in trajectory.pieces:
        t = np.linspace(piece.t0, piece.t1, 20)
        forces = piece.solution(t)[2:4]
        for i in (0, 1):
            if piece.slack[i]:
                assert np.all(forces[i] == forces[i][0])


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_reference_is_converged(reference, scenario):
    """The reference's own error is far below the comparison tolerances.

    Measured: DOP853 at rtol 1e-10 against DOP853 at 1e-12 and against Radau at
    1e-10 differ by at most 1e-10 rad in θ and 1e-9 Fo in the tendon forces.
    """
    baseline = reference(scenario).states(FINE_GRID)
    for method, rtol in (("DOP853", 1e-12), ("Radau", 1e-10)):
        other = rm.simulate_scenario(scenario, rtol=rtol, method=method).states(FINE_GRID)
        assert np.max(np.abs(other[:, 0] - baseline[:, 0])) < 1e-9, method
        assert np.max(np.abs(other[:, 2] - baseline[:, 2])) < 1e-8 * BICEPS.max_force, method
        assert np.max(np.abs(other[:, 3] - baseline[:, 3])) < 1e-8 * TRICEPS.max_force, method


# --- Qualitative behaviour ----------------------------------------------------------------------


@pytest.mark.parametrize("scenario", ["passive", "passive_5kg"])
def test_passive_forearm_falls(reference, scenario):
    theta = reference(scenario).states(FINE_GRID)[:, 0]
    assert theta[-1] > 1.4
    if scenario == "passive":
        # Without a weight the ligaments stop it close to full extension. (With 5 kg it
        # overshoots to about 1.75 rad before settling.)
        assert np.max(theta) < math.pi / 2 + 0.05


@pytest.mark.parametrize("scenario", ["active", "active_5kg"])
def test_active_pulse_lifts_forearm(reference, scenario):
    theta = reference(scenario).states(FINE_GRID)[:, 0]
    assert theta[0] == math.pi / 2
    assert np.min(theta) < 1.0


# --- Rust against the reference ---------------------------------------------------------------

#: Maximum |Rust − reference| over the 1 ms grid, both at rtol 1e-10: θ in rad,
#: tendon force as a fraction of Fo, fibre length in m, tendon strain.
#:
#: The reference is good to 1e-10 rad and 1e-9 Fo (test_reference_is_converged).
#: - force_velocity is the reference's own formulation, so only integration error
#:   separates them; measured ≈1e-9 rad, ≈7e-9 Fo, 1e-10 m, 2e-10 strain
#:   (DP5(4) at rtol 1e-10). A 10× margin.
#: - full and length_velocity integrate other states of the same physics (the tendon
#:   law's branches join exactly, test_tendon_law_branches_meet_exactly), so the same
#:   bounds hold for them.
TOLERANCES = {
    formulation: {"angle": 1e-8, "force": 1e-7, "fibre_length": 1e-9, "strain": 2e-9}
    for formulation in ("force_velocity", "full", "length_velocity")
}
#: Activation obeys a linear ODE decoupled from the mechanics: only integration error.
ACTIVATION_TOLERANCE = 1e-9
#: Mode switches at grazing turning points are ill-conditioned in time (up to 3e-5 s
#: between reference tolerances); slack flags are compared away from them.
SWITCH_WINDOW = 1e-4

MUSCLE_COLUMNS = (("biceps", BICEPS), ("triceps", TRICEPS))


def _max_difference(rust_values, reference_values, times):
    difference = np.abs(rust_values - reference_values)
    k = int(np.argmax(difference))
    return difference[k], times[k]


@pytest.mark.rust
@pytest.mark.parametrize("formulation", FORMULATIONS)
@pytest.mark.parametrize("scenario", SCENARIOS)
def test_rust_matches_reference(reference, rust_run, scenario, formulation):
    run = rust_run(scenario, formulation)
    t = run["time"]
    assert t[0] == 0.0 and t[-1] == pytest.approx(rm.SCENARIO_DURATION)
    assert np.allclose(np.diff(t), 1e-3)
    trajectory = reference(scenario)
    x = trajectory.states(t)
    fibre_lengths = trajectory.fibre_lengths(t)
    strains = trajectory.tendon_strains(t)
    tol = TOLERANCES[formulation]

    error, when = _max_difference(run["elbow.angle"], x[:, 0], t)
    assert error < tol["angle"], f"max |Δθ| = {error:.3e} rad at t = {when:.3f} s"
    for i, (name, muscle) in enumerate(MUSCLE_COLUMNS):
        error, when = _max_difference(run[f"{name}.tendon_force"], x[:, 2 + i], t)
        assert error < tol["force"] * muscle.max_force, f"max |ΔFt| {name} = {error:.3e} N at t = {when:.3f} s"
        error, when = _max_difference(run[f"{name}.activation"], x[:, 6 + i], t)
        assert error < ACTIVATION_TOLERANCE, f"max |Δa| {name} = {error:.3e} at t = {when:.3f} s"
        error, when = _max_difference(run[f"{name}.fiber_length"], fibre_lengths[:, i], t)
        assert error < tol["fibre_length"], f"max |Δlm| {name} = {error:.3e} m at t = {when:.3f} s"
        error, when = _max_difference(run[f"{name}.tendon_strain"], strains[:, i], t)
        assert error < tol["strain"], f"max |Δε| {name} = {error:.3e} at t = {when:.3f} s"


@pytest.mark.rust
@pytest.mark.parametrize("formulation", FORMULATIONS)
@pytest.mark.parametrize("scenario", SCENARIOS)
def test_rust_slack_flags_match_reference(reference, rust_run, scenario, formulation):
    run = rust_run(scenario, formulation)
    t = run["time"]
    trajectory = reference(scenario)
    switches = np.array([start for start, _ in trajectory.switches])
    away = np.min(np.abs(t[:, None] - switches[None, :]), axis=1) > SWITCH_WINDOW
    expected = trajectory.slack(t)
    for i, (name, _) in enumerate(MUSCLE_COLUMNS):
        flags = run[f"{name}.slack"] != 0.0
        wrong = t[away & (flags != expected[:, i])]
        assert wrong.size == 0, f"{name} slack flag differs at t = {wrong[:10]}"
