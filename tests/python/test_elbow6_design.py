"""elbow6_lqr.fmu's design against scipy (issue 18): 20 states, 6 inputs.

The controller FMU of the six-muscle set designs its full-state LQR at θ = 0 with the
library's Riccati solver (sign function, Newton refinement with Bartels–Stewart Lyapunov
solves). The reference here shares no code with it: the independent model of
``muscle_set_reference.py`` gives the operating point (least Σ a²) and A, B by central
differences; ``scipy.linalg.solve_continuous_are`` solves the Riccati equation in the
coordinates of states of unit size, as test_closed_loop's reference does for the forearm.
"""

from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from scipy.linalg import solve_continuous_are

import fmu_instance
import muscle_set_reference as msr

ELBOW6 = Path(__file__).resolve().parents[2] / "src" / "muscle_sets" / "elbow6.toml"
#: Relative step of the central differences, per state's nominal size (test_closed_loop).
FD_STEP = 1e-5
#: The FMU's defaults: R = r·diag(R1 … R6) with r = 0.01 and every Ri = 100.
R_SCALE, INPUT_WEIGHT = 0.01, 100.0
#: Central differences leave errors of about 1e-10 of each row of A and B (truncation
#: FD_STEP², rounding ε/FD_STEP), which the Riccati solution amplifies by its condition;
#: measured 4.9e-12 of K's rows; a K off by more than 1e-9 of its rows fails.
GAIN_TOL = 1e-9


def nominal(model) -> np.ndarray:
    """The states' sizes: 1 rad, 1 rad/s, Fo, vmax, 1 (test_closed_loop.NOMINAL per muscle)."""
    m = model.size
    sizes = np.ones(model.state_count)
    for i, muscle in enumerate(model.muscles):
        sizes[2 + i] = muscle.max_force
        sizes[2 + m + i] = muscle.max_velocity
    return sizes


def reference_gain(model) -> np.ndarray:
    x, u = msr.operating_point(model, 0.0)
    n, m = model.state_count, model.size
    scale = nominal(model)
    a, b = np.empty((n, n)), np.empty((n, m))
    for j in range(n):
        e = np.zeros(n)
        e[j] = FD_STEP * scale[j]
        a[:, j] = (model.rhs(x + e, u) - model.rhs(x - e, u)) / (2 * e[j])
    for j in range(m):
        e = np.zeros(m)
        e[j] = FD_STEP
        b[:, j] = (model.rhs(x, u + e) - model.rhs(x, u - e)) / (2 * FD_STEP)
    c = model.sensor_matrix()
    r = R_SCALE * INPUT_WEIGHT * np.eye(m)
    d = np.diag(scale)
    a_s, b_s, q_s = np.linalg.solve(d, a @ d), np.linalg.solve(d, b), d @ c.T @ c @ d
    p = solve_continuous_are(a_s, b_s, q_s, r)
    gain = np.linalg.solve(r, b_s.T @ p) @ np.linalg.inv(d)
    assert np.max(np.linalg.eigvals(a - b @ gain).real) < 0
    return gain


@pytest.mark.rust
def test_the_six_muscle_gain_is_scipys(plant_fmu, tmp_path):
    fmu = plant_fmu.parent / "elbow6_lqr.fmu"
    assert fmu.is_file(), "`cargo xtask fmu` packages elbow6_lqr.fmu"
    description = read_model_description(str(fmu))
    controller = fmu_instance.Instance(description, extract(str(fmu), unzipdir=str(tmp_path)), "elbow6")
    try:
        controller.initialize()
        model = msr.model(msr.load(ELBOW6))
        n, m = model.state_count, model.size
        names = [f"K[{i},{j}]" for i in range(1, m + 1) for j in range(1, n + 1)]
        gain = controller.get(names).reshape(m, n)
    finally:
        controller.free()
    expected = reference_gain(model)
    # Row-relative in states of unit size, as test_closed_loop.row_relative.
    scale = nominal(model)
    actual, wanted = gain * scale, expected * scale
    error = np.abs(actual - wanted) / np.linalg.norm(wanted, axis=1, keepdims=True)
    row, col = np.unravel_index(np.argmax(error), error.shape)
    print(f"elbow6: K of the FMU vs FD + scipy CARE: max |ΔK|/|row| = {error.max():.2e} at K[{row + 1},{col + 1}]")
    assert error.max() < GAIN_TOL
