"""The feedback delay in the FMU closed loop against the linear prediction, and the predictor
(issue 16, item 4; xtask/python/delay_study.py, docs/control.md ("Reflex delay")).

The prediction is the sampled linear loop lifted over the delay (``delay_study.LinearLoop``,
this repository's Python lift, itself checked against the Rust one in test_delay_model.py)
for the A, B of ``cargo xtask linearization`` and the gain the controller FMU reports; the
loop is the two FMUs through fmpy from x_op + 0.1·z0. The margins of the bounds: the study
measures the FMU loop returning up to 9 ms for full_state r = 0.01 against the predicted
8.65 ms (the triceps' excitation clamped at 0 lowers the loop gain), and not at 10 ms; so
predicted − 2 ms must return and predicted + 3 ms must not, a step of slack on each side.
"""

from __future__ import annotations

import sys

import pytest

from conftest import REPO_ROOT

sys.path.insert(0, str(REPO_ROOT / "xtask" / "python"))
import delay_study  # noqa: E402  (the delay study's master and linear model)

pytestmark = pytest.mark.rust

STRATEGY, R = "full_state", 0.01
SMALL = 0.1


@pytest.fixture(scope="module")
def predicted(rust_linearization, lqr_fmu) -> float:
    study = delay_study.Study(None, str(lqr_fmu), rust_linearization)
    return study.linear(STRATEGY, R).predicted_margin()


def returns(plant_fmu, lqr_fmu, delay: float, **controller) -> bool:
    parameters = {"strategy": STRATEGY, "r": R, "feedback_delay": delay, **controller}
    run = delay_study.closed_loop(str(plant_fmu), str(lqr_fmu), parameters, SMALL)
    return delay_study.returns(run, SMALL)


def test_the_loop_returns_inside_the_predicted_margin_and_not_past_it(plant_fmu, lqr_fmu, predicted):
    print(f"predicted margin {predicted * 1e3:.2f} ms")
    assert 0.005 < predicted < 0.015, predicted
    assert returns(plant_fmu, lqr_fmu, predicted - 0.002)
    assert not returns(plant_fmu, lqr_fmu, predicted + 0.003)


def test_the_predictor_holds_the_posture_with_50_ms_that_the_plain_law_does_not(plant_fmu, lqr_fmu):
    """50 ms is almost six times full_state's margin: without the predictor the loop rings in a
    limit cycle of ±64° (measured); with it it settles from the full perturbation into the 2 %
    band in 0.63 s (measured; 0.13 s without delay), the bound leaving room for a change of
    the plant's solver, not for a loop that rings."""
    parameters = {"strategy": STRATEGY, "r": R, "feedback_delay": delay_study.DESIGN_DELAY}
    with_predictor = delay_study.closed_loop(str(plant_fmu), str(lqr_fmu), {**parameters, "predictor": True})
    result = delay_study.metrics(with_predictor)
    assert result["returns"] and result["settling"] < 2.0, result
    assert 0.0 <= with_predictor.excitations.min() and with_predictor.excitations.max() <= 1.0
    without = delay_study.closed_loop(str(plant_fmu), str(lqr_fmu), parameters)
    assert not delay_study.returns(without), delay_study.metrics(without)
