"""A planned movement played through the two FMUs (issue 17, item 4; xtask/python/movement.py).

The plan is the test plan of ``movement.py make-plan``: the plant FMU in closed loop with the
scheduled controller of issue 16 along the minimum-jerk reach θ = 0 → −0.7854 rad in 0.5 s,
held 0.5 s, recorded every 1 ms. It is the plant's own trajectory under its own excitations,
so the feedforward alone replays it exactly on the nominal arm, and the tracking controller,
whose estimate x̂ = C⁻¹y is then the plan's state, adds no feedback: the nominal errors are
rounding. The bounds of the loaded and perturbed arms are the measurements of
``movement.py run`` (docs/control.md, "Planned movements") with a margin of 1.5, tight enough
that a controller that dropped its feedback (the feedforward alone, several degrees off) or
its plan fails them.
"""

from __future__ import annotations

import sys

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.fmi1 import FMICallException

from conftest import REPO_ROOT

sys.path.insert(0, str(REPO_ROOT / "xtask" / "python"))
import movement  # noqa: E402  (the movement master)
import reaching  # noqa: E402

pytestmark = pytest.mark.rust


@pytest.fixture(scope="session")
def plan(plant_fmu, lqr_fmu, tmp_path_factory):
    path = tmp_path_factory.mktemp("plan") / "reach.csv"
    movement.make_plan(str(plant_fmu), str(lqr_fmu), path)
    return path


def errors(plant_fmu, lqr_fmu, plan, gains, controller=None, **kwargs):
    columns = movement.play(str(plant_fmu), str(lqr_fmu), str(plan), gains, controller, **kwargs)
    return movement.metrics(columns)


def test_the_test_plan_has_the_contracts_columns_and_reaches_the_target(plan):
    with open(plan) as f:
        header = f.readline().strip().split(",")
    assert header[:5] == ["time", "u1", "u2", "elbow.angle", "elbow.velocity"]
    assert header[-1] == "triceps.fiber_velocity" and len(header) == 13
    columns = movement.read_plan(str(plan))
    assert columns["time"][0] == 0.0 and columns["time"][-1] == pytest.approx(1.0)
    assert np.all(np.diff(columns["time"]) > 0)
    # The scheduled controller ends within 0.01° of the target (0.0000° in docs/control.md).
    assert abs(np.degrees(columns["elbow.angle"][-1] + 0.7854)) < 0.01


def test_on_the_nominal_arm_feedforward_and_tracking_replay_the_plan(plant_fmu, lqr_fmu, plan):
    # The same excitations on the same plant: the same trajectory, bit for bit.
    assert errors(plant_fmu, lqr_fmu, plan, None)["max"] == 0.0
    for gains in ("time_varying", "scheduled"):
        m = errors(plant_fmu, lqr_fmu, plan, gains, {"integral_action": True})
        # x̂ − x_d is rounding of C⁻¹y (1e-16 relative): the feedback is of that order.
        assert m["max"] < 1e-6, (gains, m)


#: The 2 kg runs' RMS angle error over the plan and the error 1 s after it (°), time-varying
#: gains, as movement.py run measures them (docs/control.md, "Planned movements"). Without
#: integral action the load's offset stays (the full-state design gives way by 38°).
MEASURED_LOAD = {
    "full_state, r = 0.01": (22.50, 37.68),
    "full_state, r = 0.01, integral": (1.899, 0.0000),
    "joint_position, r = 1e-5": (0.610, 0.569),
    "joint_position, r = 1e-5, integral": (0.269, 0.0004),
}
#: The final-error target of issue 16's reaches (°), for the runs that measure far below it.
FINAL_TARGET = 0.05


@pytest.mark.parametrize("design, controller", movement.DESIGNS)
def test_with_an_unknown_hand_load_the_feedback_holds_the_plan(
    plant_fmu, lqr_fmu, plan, design, controller
):
    load = {"hand_mass": movement.HAND_LOAD}
    alone = errors(plant_fmu, lqr_fmu, plan, None, plant=load)
    tracked = errors(plant_fmu, lqr_fmu, plan, "time_varying", controller, plant=load)
    rms, final = MEASURED_LOAD[design]
    assert tracked["rms"] < 1.5 * rms, tracked
    assert abs(tracked["final"]) < max(1.5 * final, FINAL_TARGET), tracked
    # The feedforward alone falls away under the load the plan did not know of.
    assert alone["rms"] > 4 * tracked["rms"], (alone, tracked)


def test_a_start_off_the_plan_is_brought_back_onto_it(plant_fmu, lqr_fmu, plan):
    columns = movement.read_plan(str(plan))
    start = {"initial.elbow.angle": float(columns["elbow.angle"][0]) + movement.OFFSET}
    m = errors(plant_fmu, lqr_fmu, plan, "time_varying", movement.DESIGNS[2][1], plant=start)
    assert m["settling"] is not None and m["settling"] < 1.0, m
    assert abs(m["final"]) < movement.SETTLED, m


def initialization_error(lqr_path, values: dict) -> str:
    lqr = reaching.Slave(str(lqr_path), "lqr")
    lqr.set(values)
    with pytest.raises(FMICallException):
        lqr.initialize(1.0)
    lqr.fmu.freeInstance()
    return " ".join(lqr.errors)


@pytest.mark.parametrize("version", ["3", "2"])
def test_a_bad_plan_is_an_error_naming_the_file_line_column_and_value(
    lqr_fmu, lqr_fmu2, plan, tmp_path, version
):
    lqr = lqr_fmu if version == "3" else lqr_fmu2
    lines = plan.read_text().splitlines()
    fields = lines[2].split(",")
    fields[1] = "nan"
    lines[2] = ",".join(fields)
    bad = tmp_path / "bad.csv"
    bad.write_text("\n".join(lines) + "\n")
    message = initialization_error(lqr, {"movement.file": str(bad)})
    assert str(bad) in message and "plan line 3, column `u1`: `nan`" in message, message
    missing = tmp_path / "missing.csv"
    message = initialization_error(lqr, {"movement.file": str(missing)})
    assert str(missing) in message, message
    # A plan made for another arm: the controller's tendon 1 mm longer puts every row's
    # biceps fibre 1 mm off its geometry, a hundred times the 10 µm allowed.
    slack = next(v for v in read_model_description(str(lqr)).modelVariables if v.name == "biceps.tendon_slack_length")
    lqr_values = {"movement.file": str(plan), "biceps.tendon_slack_length": float(slack.start) + 1e-3}
    message = initialization_error(lqr, lqr_values)
    assert "plan line 2: biceps.fiber_length" in message and "another arm" in message, message
    # Combinations the playback does not support are refused, not ignored.
    message = initialization_error(lqr, {"movement.file": str(plan), "predictor": True})
    assert "not supported with predictor" in message, message


@pytest.mark.parametrize("version", ["3", "2"])
def test_a_state_saved_mid_movement_restores_the_trajectory_bit_for_bit(
    plant_fmu, lqr_fmu, plant_fmu2, lqr_fmu2, plan, version
):
    plant_path, lqr_path = (plant_fmu, lqr_fmu) if version == "3" else (plant_fmu2, lqr_fmu2)
    steps, middle = 700, 300
    lqr = reaching.Slave(str(lqr_path), "lqr")
    lqr.set({"movement.file": str(plan), "integral_action": True})
    lqr.initialize(steps * movement.STEP)
    body = reaching.Slave(str(plant_path), "plant")
    body.set({"initialization": "equilibrium", "hand_mass": movement.HAND_LOAD})
    body.initialize(steps * movement.STEP)
    y_out, u_in = body.variables.vrs(reaching.SIGNALS), body.variables.vrs(reaching.EXCITATIONS)
    y_in, u_out = lqr.variables.vrs(reaching.SIGNALS), lqr.variables.vrs(reaching.EXCITATIONS)

    def run(first: int, last: int) -> bytes:
        out = []
        for k in range(first, last):
            t = k * movement.STEP
            lqr.set_floats(y_in, body.get_floats(y_out))
            u = lqr.get_floats(u_out)
            out.append(np.array(u).tobytes())
            body.set_floats(u_in, u)
            body.fmu.doStep(t, movement.STEP)
            lqr.fmu.doStep(t, movement.STEP)
        return b"".join(out)

    # fmpy names the FMI 2 functions as the standard does (FMUstate).
    if body.fmi2:
        get, put = "getFMUstate", "setFMUstate"
        serialize, deserialize = lqr.fmu.serializeFMUstate, lqr.fmu.deSerializeFMUstate
    else:
        get, put = "getFMUState", "setFMUState"
        serialize, deserialize = lqr.fmu.serializeFMUState, lqr.fmu.deserializeFMUState
    run(0, middle)
    saved_body = getattr(body.fmu, get)()
    blob = serialize(getattr(lqr.fmu, get)())
    first = run(middle, steps)
    getattr(body.fmu, put)(saved_body)
    getattr(lqr.fmu, put)(deserialize(blob))
    second = run(middle, steps)
    lqr.free()
    body.free()
    assert len(first) == (steps - middle) * 16
    assert first == second


def test_fmi2_plays_the_plan_as_fmi3_does(plant_fmu, lqr_fmu, plant_fmu2, lqr_fmu2, plan):
    load = {"hand_mass": movement.HAND_LOAD}
    play = {"gains": "time_varying", "controller": {"integral_action": True}, "plant": load, "hold": 0.1}
    three = movement.play(str(plant_fmu), str(lqr_fmu), str(plan), **play)
    two = movement.play(str(plant_fmu2), str(lqr_fmu2), str(plan), **play)
    assert three["u1"].tobytes() == two["u1"].tobytes()
    assert three["elbow.angle"].tobytes() == two["elbow.angle"].tobytes()


ELBOW6 = ("BIClong", "BICshort", "BRA", "TRIlong", "TRIlat", "TRImed")


def test_another_sets_controller_plays_its_own_plan_and_refuses_the_forearms(plant_fmu, plan, tmp_path):
    """The playback is generic over the muscle set: elbow6_lqr reads a plan in the general
    layout's names, and the forearm's plan is refused for its header."""
    plant6, lqr6 = (str(plant_fmu.parent / f"elbow6_{kind}.fmu") for kind in ("plant", "lqr"))
    excitations = tuple(f"{m}.excitation" for m in ELBOW6)
    own = tmp_path / "elbow6_plan.csv"
    reach = reaching.Movement("flex", 0.0, -0.5)
    movement.make_plan(plant6, lqr6, own, reach, muscles=ELBOW6, excitations=excitations)
    six = {"muscles": ELBOW6, "excitations": excitations, "hold": 0.2}
    m = movement.metrics(movement.play(plant6, lqr6, str(own), "time_varying", **six))
    assert m["max"] < 1e-6, m
    # Under a load the plan does not know of, the joint-position design with integral action
    # holds it where the feedforward alone falls away.
    design = movement.DESIGNS[3][1]
    load = {"hand_mass": movement.HAND_LOAD}
    loaded = movement.metrics(movement.play(plant6, lqr6, str(own), "time_varying", design, plant=load, **six))
    alone = movement.metrics(movement.play(plant6, lqr6, str(own), None, plant=load, **six))
    # Measured: 0.61° RMS against 72° (the feedforward alone ends 108° off).
    assert loaded["rms"] < 1.0 and loaded["rms"] < alone["rms"] / 4, (loaded, alone)
    message = initialization_error(lqr6, {"movement.file": str(plan)})
    assert "plan header: column 2 must be `BIClong.excitation`, found `u1`" in message, message
