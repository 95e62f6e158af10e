"""The controller FMU beyond the thesis's design (issue 16): integral action (LQI) against an
independent augmented Riccati design, the feedback delay's signal history, the reference and
schedule inputs and their bad values, and the controller's state in its FMU state.

The loop is the master of test_closed_loop.py (FMI 3: set y, read u, step; FMI 2: set y, step,
read u), and x(0) = x_op + z0 as there.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from scipy.linalg import solve_continuous_are

import reference_model as rm
from test_closed_loop import (  # noqa: F401  (fixtures)
    EXCITATIONS, INITIAL_STATE, NOMINAL, SENSORS, STRATEGIES, Z0, fmus, new_instance,
    read_design, reference_jacobians, row_relative, state_weight,
)

STEP = 1e-3
VERSIONS = ("3.0", "2.0")


def loop(new_instance, plant_values: dict, lqr_values: dict, duration: float, reference=None):
    """θ(t) and u(t) of the FMI 3 closed loop from x_op + z0; ``reference(t) -> (θr, θ̇r)``."""
    controller = new_instance("lqr")
    plant = new_instance("plant")
    controller.initialize(lqr_values)
    x0 = read_design(controller).x_op + Z0
    plant.initialize({"initialization": "explicit", **dict(zip(INITIAL_STATE, x0)), **plant_values})
    y_vrs, u_vrs = plant.vrs(SENSORS), plant.vrs(EXCITATIONS)
    in_vrs, out_vrs = controller.vrs(SENSORS), controller.vrs(EXCITATIONS)
    n = round(duration / STEP)
    angles, excitations = [], []
    for k in range(n + 1):
        t = k * STEP
        controller.set_floats(in_vrs, plant.get_floats(y_vrs))
        if reference is not None:
            angle, velocity = reference(t)
            controller.set({"reference.angle": angle, "reference.velocity": velocity})
        u = controller.get_floats(out_vrs)
        angles.append(plant.get(["elbow.angle"])[0])
        excitations.append(u)
        if k == n:
            break
        plant.set_floats(u_vrs, u)
        plant.fmu.doStep(t, STEP)
        controller.fmu.doStep(t, STEP)
    return np.array(angles), np.array(excitations)


def augmented_reference_gain(strategy: str, weight: float) -> tuple[np.ndarray, np.ndarray]:
    """[K, Kξ] of the LQI design from the reference model's finite-difference A, B and scipy's
    CARE on the model augmented by ξ̇ = θ, with Q_ξ = weight · Q(1,1)."""
    model = rm.Model()
    xn, un = model.operating_point()
    a, b = reference_jacobians(model, xn, un)
    q = state_weight(strategy)
    a_aug = np.zeros((9, 9))
    a_aug[:8, :8] = a
    a_aug[8, 0] = 1.0
    b_aug = np.vstack([b, np.zeros((1, 2))])
    q_aug = np.zeros((9, 9))
    q_aug[:8, :8] = q
    q_aug[8, 8] = weight * q[0, 0]
    r = 0.01 * np.diag([100.0, 150.0])
    # Scaled to states of unit size, as test_closed_loop's reference does.
    d = np.diag([*NOMINAL, 1.0])
    p = solve_continuous_are(np.linalg.solve(d, a_aug @ d), np.linalg.solve(d, b_aug), d @ q_aug @ d, r)
    gain = np.linalg.solve(r, np.linalg.solve(d, b_aug).T @ p) @ np.linalg.inv(d)
    assert np.max(np.linalg.eigvals(a_aug - b_aug @ gain).real) < 0
    return gain[:, :8], gain[:, 8]


@pytest.mark.parametrize("strategy", STRATEGIES)
def test_the_integral_gains_match_an_independent_augmented_riccati_design(new_instance, strategy):
    """The tolerance is test_closed_loop's GAIN_TOL: the reference's A, B are central
    differences (error ~1e-9 of each row)."""
    controller = new_instance("lqr")
    controller.initialize({"strategy": strategy, "integral_action": True, "integral_weight": 10.0})
    gain = read_design(controller).gain
    integral = controller.get(["K_integral[1]", "K_integral[2]"])
    expected_gain, expected_integral = augmented_reference_gain(strategy, 10.0)
    assert row_relative(gain, expected_gain).max() < 1e-7
    np.testing.assert_allclose(integral, expected_integral, rtol=1e-6)


def test_integral_action_removes_the_offset_of_a_load_the_controller_does_not_know(new_instance):
    """A 2 kg hand load on the plant only: without integral action the arm settles 23° low
    (measured), with it the error is gone by 3 s."""
    load = {"hand_mass": 2.0}
    plain, _ = loop(new_instance, load, {}, 3.0)
    integral, u = loop(new_instance, load, {"integral_action": True, "integral_weight": 100.0}, 3.0)
    print(f"θ(3 s): {math.degrees(plain[-1]):.3f}° without, {math.degrees(integral[-1]):.2e}° with")
    assert abs(math.degrees(plain[-1])) > 5.0
    assert abs(math.degrees(integral[-1])) < 0.01
    assert np.all((u >= 0.0) & (u <= 1.0))


def feed(controller, signals: np.ndarray) -> np.ndarray:
    """The excitations a controller gives for a sequence of signals, one per 1 ms step."""
    in_vrs, out_vrs = controller.vrs(SENSORS), controller.vrs(EXCITATIONS)
    out = []
    for k, y in enumerate(signals):
        controller.set_floats(in_vrs, y)
        out.append(controller.get_floats(out_vrs))
        controller.fmu.doStep(k * STEP, STEP)
    return np.array(out)


def wandering_signals(controller, n: int) -> np.ndarray:
    """Signals around the operating point's, each a different smooth wander."""
    y_op = controller.get(list(SENSORS))
    t = np.arange(n)[:, None] * STEP
    phases = np.arange(8)[None, :]
    return y_op + (0.02 + 0.1 * np.abs(y_op)) * np.sin(7.0 * t + phases)


def test_a_delay_of_whole_steps_gives_the_law_of_the_signals_that_long_ago(new_instance):
    plain, delayed = new_instance("lqr"), new_instance("lqr")
    plain.initialize()
    delayed.initialize({"feedback_delay": 0.005})
    signals = wandering_signals(plain, 60)
    now, late = feed(plain, signals), feed(delayed, signals)
    # Bit for bit: the same law of the same signals, 5 steps later; before, the first.
    assert np.array_equal(late[5:], now[:-5])
    assert np.array_equal(late[:5], np.repeat(now[:1], 5, axis=0))


def test_a_fractional_delay_interpolates_between_communication_points(new_instance):
    plain, delayed = new_instance("lqr"), new_instance("lqr")
    plain.initialize()
    delayed.initialize({"feedback_delay": 0.0025})
    signals = wandering_signals(plain, 40)
    late = feed(delayed, signals)
    midway = 0.5 * (signals[:-3] + signals[1:-2])
    expected = feed(plain, midway)
    # The law is affine in y: interpolated signals or interpolated excitations agree to
    # rounding.
    np.testing.assert_allclose(late[3:], expected, rtol=0, atol=1e-14)


@pytest.mark.parametrize("version", VERSIONS)
def test_the_integral_and_the_delay_are_part_of_the_fmu_state(fmus, version):
    controller = fmus.controller(version=version)
    try:
        controller.initialize({"integral_action": True, "feedback_delay": 0.01})
        signals = wandering_signals(controller, 120)
        in_vrs, out_vrs = controller.vrs(SENSORS), controller.vrs(EXCITATIONS)

        def run(rows) -> np.ndarray:
            out = []
            for k in rows:
                controller.set_floats(in_vrs, signals[k])
                if version == "2.0":
                    controller.fmu.doStep(k * STEP, STEP)
                out.append(controller.get_floats(out_vrs) + [controller.get(["angle_error_integral"])[0]])
                if version == "3.0":
                    controller.fmu.doStep(k * STEP, STEP)
            return np.array(out)

        run(range(60))
        saved = controller.fmu.serializeFMUState(controller.fmu.getFMUState())
        first = run(range(60, 120))
        controller.fmu.setFMUState(controller.fmu.deserializeFMUState(saved))
        again = run(range(60, 120))
        assert np.array_equal(first, again)
        assert np.all(first[:, 2] != 0.0)
    finally:
        controller.free()


def test_the_schedule_holds_the_designs_of_its_angles(new_instance):
    """Grid point j is the design of operating_angle = schedule[j].angle (made apart)."""
    scheduled = new_instance("lqr")
    scheduled.initialize({"scheduling": True, "schedule.points": 5,
                          "schedule.min_angle": -0.6, "schedule.max_angle": 1.0})
    angles = scheduled.get([f"schedule[{j}].angle" for j in range(1, 6)])
    np.testing.assert_allclose(angles, np.linspace(-0.6, 1.0, 5), rtol=0, atol=1e-15)
    for j in (1, 4):
        single = new_instance("lqr")
        single.initialize({"operating_angle": float(angles[j - 1])})
        design = read_design(single)
        gain = scheduled.get([f"schedule[{j}].K[{i},{k}]" for i in (1, 2) for k in range(1, 9)])
        assert np.array_equal(gain.reshape(2, 8), design.gain)
        assert np.array_equal(scheduled.get([f"schedule[{j}].x_op[{k}]" for k in range(1, 9)]), design.x_op)
    # Beyond schedule.points, the last point.
    assert scheduled.get(["schedule[48].angle"])[0] == angles[-1]


def test_a_reference_outside_the_schedule_is_clamped_with_a_warning(new_instance):
    controller = new_instance("lqr")
    controller.initialize({"scheduling": True})
    controller.set({"reference.angle": 1.5})
    controller.fmu.doStep(0.0, STEP)
    warnings = controller.logged("reference.angle = 1.5", "outside the schedule [-0.85, 1.25]")
    assert len(warnings) == 1, controller.messages
    outside = controller.get(list(EXCITATIONS))
    controller.set({"reference.angle": 1.25})
    assert np.array_equal(controller.get(list(EXCITATIONS)), outside)


def test_a_nan_reference_is_refused_by_name(new_instance):
    controller = new_instance("lqr")
    controller.initialize({"tracking": True})
    with pytest.raises(FMICallException, match="status 3"):
        controller.set({"reference.angle": float("nan")})
    assert controller.logged("fmi3SetFloat64: reference.angle = NaN is not finite"), controller.messages


@pytest.mark.parametrize("values, named", [
    ({"scheduling": True, "schedule.min_angle": -1.3}, "schedule.min_angle = -1.3"),
    ({"integral_action": True, "integral_weight": 0.0}, "integral_weight = 0"),
])
def test_a_design_that_cannot_be_made_names_its_parameters(new_instance, values, named):
    controller = new_instance("lqr")
    with pytest.raises(FMICallException):
        controller.initialize(values)
    assert controller.logged(named), controller.messages


def test_tracking_a_constant_reference_holds_another_posture(new_instance):
    """With the gains of θ = 0, tracking θr = 0.3 rad holds the arm near it, off by the
    holding excitations' difference; integral action removes the offset."""
    reference = lambda t: (0.3, 0.0)  # noqa: E731
    plain, _ = loop(new_instance, {}, {"tracking": True}, 3.0, reference=reference)
    integral, _ = loop(new_instance, {}, {"tracking": True, "integral_action": True, "integral_weight": 100.0},
                       3.0, reference=reference)
    print(f"θ(3 s) − θr: {plain[-1] - 0.3:.4f} rad without, {integral[-1] - 0.3:.2e} rad with integral action")
    assert abs(plain[-1] - 0.3) > 1e-3
    assert abs(integral[-1] - 0.3) < 1e-4


def test_model_following_integral_action_leaves_a_nominal_arm_as_it_was(new_instance):
    """On the nominal arm the internal model predicts the loop: ξ stays near 0 and θ(t) is
    the plain law's to 1e-6 rad (the model integrates at rtol 1e-8, the plant at 1e-6),
    where plain integral action overshoots by degrees; with an unknown 2 kg load the error
    is gone by 3 s."""
    lqi = {"integral_action": True, "integral_weight": 1000.0}
    plain, _ = loop(new_instance, {}, {}, 2.0)
    following, _ = loop(new_instance, {}, {**lqi, "model_following": True}, 2.0)
    integral, _ = loop(new_instance, {}, lqi, 2.0)
    print(f"max |θ − θ_plain|: model following {np.max(np.abs(following - plain)):.2e} rad, "
          f"plain integral {np.max(np.abs(integral - plain)):.2e} rad")
    assert np.max(np.abs(following - plain)) < 1e-6
    assert np.max(np.abs(integral - plain)) > 1e-2
    loaded, _ = loop(new_instance, {"hand_mass": 2.0}, {**lqi, "model_following": True}, 3.0)
    print(f"θ(3 s) with 2 kg: {math.degrees(loaded[-1]):.2e}°")
    assert abs(math.degrees(loaded[-1])) < 0.01


def test_the_predictor_holds_a_scheduled_posture_it_did_not_design_for(new_instance):
    """Scheduled at −π/4 with 50 ms of delay: the predictor predicts about the schedule's
    equilibrium there, not operating_angle's (it was 9.8° off before, the review found)."""
    angle = -math.pi / 4
    geometry = {"geometry": "consistent"}
    plant, controller = new_instance("plant"), new_instance("lqr")
    controller.initialize({**geometry, "scheduling": True, "feedback_delay": 0.05, "predictor": True})
    plant.initialize({**geometry, "initialization": "equilibrium", "initial.elbow.angle": angle})
    y_vrs, u_vrs = plant.vrs(SENSORS), plant.vrs(EXCITATIONS)
    in_vrs, out_vrs = controller.vrs(SENSORS), controller.vrs(EXCITATIONS)
    for k in range(2000):
        t = k * STEP
        controller.set_floats(in_vrs, plant.get_floats(y_vrs))
        controller.set({"reference.angle": angle})
        plant.set_floats(u_vrs, controller.get_floats(out_vrs))
        plant.fmu.doStep(t, STEP)
        controller.fmu.doStep(t, STEP)
    error = math.degrees(plant.get(["elbow.angle"])[0] - angle)
    print(f"θ − θr after 2 s: {error:.2e}°")
    assert abs(error) < 0.05
