"""Reaching movements through the two FMUs (issue 16, item 3; xtask/python/reaching.py).

The forearm reaches from θ = 0 to −π/4 along a minimum-jerk reference in 0.5 s and holds it
1.5 s, both FMUs with ``geometry = consistent``. The bounds are the issue's targets for the
scheduled design (RMS angle error below 1° over the movement, below 0.05° at 2 s, excitations
in [0, 1], tendon strain below rupture and fibres in their force–length range), not
tolerances on a reproduction: the runs measure 0.34° and 0.003° (docs/control.md,
"Reaching"), and the fixed gains of θ = 0 end 0.3° off, six times the final target. The
communication step does not decide them: halving it moves θ by less than 0.001°.
"""

from __future__ import annotations

import sys

import numpy as np
import pytest

from conftest import REPO_ROOT

sys.path.insert(0, str(REPO_ROOT / "xtask" / "python"))
import reaching  # noqa: E402  (the reaching master)

pytestmark = pytest.mark.rust

FLEX = reaching.MOVEMENTS[0]
#: The design found to meet the targets (joint-position weight, r = 1e-5) and the thesis's.
TUNED, THESIS = reaching.DESIGNS[-1], reaching.DESIGNS[0]


def run(plant_fmu, lqr_fmu, variant, design=TUNED) -> dict:
    columns = reaching.reach(
        str(plant_fmu), str(lqr_fmu), FLEX, variant,
        strategy=design.strategy, controller={"r": design.r},
    )
    return reaching.metrics(columns)


def test_the_reference_is_a_minimum_jerk_reach():
    t = np.linspace(0.0, reaching.MOVE + reaching.HOLD, 2001)
    angle, velocity = np.array([FLEX.reference(x) for x in t]).T
    assert angle[0] == FLEX.start and angle[-1] == FLEX.end
    assert velocity[0] == 0.0 and velocity[-1] == 0.0
    # θ̇r is the derivative of θr: central differences, second order in the 1 ms spacing.
    np.testing.assert_allclose(np.gradient(angle, t)[1:-1], velocity[1:-1], atol=1e-4)
    # The minimum-jerk path peaks at 15/8 of the mean velocity, half way.
    mean = (FLEX.end - FLEX.start) / reaching.MOVE
    assert FLEX.reference(reaching.MOVE / 2)[1] == pytest.approx(15 / 8 * mean, rel=1e-12)


def test_scheduled_gains_with_feedforward_meet_the_targets_and_fixed_gains_do_not(
    plant_fmu, lqr_fmu
):
    scheduled = run(plant_fmu, lqr_fmu, reaching.FEEDFORWARD)
    assert scheduled["rms_move"] < reaching.RMS_TARGET, scheduled
    assert abs(scheduled["final"]) < reaching.FINAL_TARGET, scheduled
    assert reaching.within_limits(scheduled), scheduled
    fixed = run(plant_fmu, lqr_fmu, reaching.FIXED)
    assert abs(fixed["final"]) > reaching.FINAL_TARGET, fixed
    assert fixed["rms_move"] > scheduled["rms_move"], (fixed, scheduled)


def test_integral_action_meets_the_targets_with_an_unknown_hand_load(plant_fmu, lqr_fmu):
    integral = run(plant_fmu, lqr_fmu, reaching.INTEGRAL.loaded(reaching.HAND_LOAD))
    assert reaching.meets_targets(integral), integral
    without = run(plant_fmu, lqr_fmu, reaching.FEEDFORWARD.loaded(reaching.HAND_LOAD))
    assert abs(without["final"]) > reaching.FINAL_TARGET, without


@pytest.mark.xfail(
    strict=True,
    reason="the thesis's full-state design (r = 0.01) lags the reach by 6.6° RMS: its weight on "
    "the Renshaw and spindle signals holds the muscle states at the static x_op(θr) "
    "(docs/control.md, Reaching)",
)
def test_the_thesis_design_meets_the_movement_target(plant_fmu, lqr_fmu):
    scheduled = run(plant_fmu, lqr_fmu, reaching.FEEDFORWARD, THESIS)
    assert scheduled["rms_move"] < reaching.RMS_TARGET, scheduled


def test_the_fmi2_packages_reach_as_the_fmi3_ones(plant_fmu, lqr_fmu, plant_fmu2, lqr_fmu2):
    runs = [
        reaching.reach(str(p), str(c), FLEX, reaching.INTEGRAL, strategy=TUNED.strategy,
                       controller={"r": TUNED.r})
        for p, c in ((plant_fmu, lqr_fmu), (plant_fmu2, lqr_fmu2))
    ]
    for name, column in runs[0].items():
        if isinstance(column, np.ndarray):
            np.testing.assert_array_equal(runs[1][name], column, err_msg=name)
