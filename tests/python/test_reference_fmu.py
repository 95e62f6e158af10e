"""The reference FMU (forearm_reference, FMI 3.0 and 2.0): its outputs against the minimum-jerk
formula of Flash & Hogan (1985) evaluated here in numpy, fmpy's own simulation of it, and the
durations it refuses."""

from __future__ import annotations

import math

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException

from fmu_instance import Instance

pytestmark = pytest.mark.rust

VERSIONS = ("3.0", "2.0")
OUTPUTS = ["reference.angle", "reference.velocity", "reference.acceleration"]
#: A movement other than the defaults: every parameter matters.
MOVEMENT = {"start_angle": 0.2, "target_angle": 1.0, "start_time": 0.3, "duration": 0.8}


def minimum_jerk(t: np.ndarray, start_angle, target_angle, start_time, duration) -> np.ndarray:
    """θ, θ̇, θ̈ (rows) at the times t: the quintic through rest at both ends, as the
    polynomial in τ = t − start_time over the movement (a form the FMU does not use)."""
    tau = np.clip(t - start_time, 0.0, duration)
    d, big_t = target_angle - start_angle, duration
    angle = start_angle + d * (10 * tau**3 / big_t**3 - 15 * tau**4 / big_t**4 + 6 * tau**5 / big_t**5)
    velocity = d * (30 * tau**2 / big_t**3 - 60 * tau**3 / big_t**4 + 30 * tau**4 / big_t**5)
    acceleration = d * (60 * tau / big_t**3 - 180 * tau**2 / big_t**4 + 120 * tau**3 / big_t**5)
    return np.array([angle, velocity, acceleration])


@pytest.fixture
def new_reference(reference_fmus, tmp_path_factory):
    """new_reference(version) -> a fresh instance, freed at the end of the test."""
    made = []
    unzipped = {}

    def make(version: str) -> Instance:
        path = reference_fmus[version]
        if version not in unzipped:
            unzipped[version] = extract(str(path), str(tmp_path_factory.mktemp(f"reference{version}")))
        instance = Instance(read_model_description(str(path)), unzipped[version], "reference")
        made.append(instance)
        return instance

    yield make
    for instance in made:
        instance.free()


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("movement", [{}, MOVEMENT], ids=["defaults", "other"])
def test_the_outputs_follow_the_minimum_jerk_formula(new_reference, version, movement):
    """At every communication point from 0 to 1.5 s (steps of 10 ms, and one that ends inside
    the movement) the outputs equal the formula within rounding: 1e-12 in units of the peak
    (|Δθ| ≤ 0.8 rad, T ≥ 0.5 s: |θ̈| ≤ 19 rad/s²)."""
    reference = new_reference(version)
    reference.initialize(movement)
    parameters = reference.get(MOVEMENT)
    if not movement:
        # The description's defaults: a reach from 0 to −π/4 in 0.5 s from t = 0.
        np.testing.assert_array_equal(parameters, [0.0, -math.pi / 4, 0.0, 0.5])
    times = [0.0, *np.arange(1, 151) * 0.01]
    times.insert(40, 0.3957)
    measured = [reference.get(OUTPUTS)]
    for t0, t1 in zip(times, times[1:]):
        reference.fmu.doStep(t0, t1 - t0)
        measured.append(reference.get(OUTPUTS))
    expected = minimum_jerk(np.array(times), *parameters).T
    np.testing.assert_allclose(np.array(measured), expected, rtol=0, atol=1e-12 * 19)


@pytest.mark.parametrize("version", VERSIONS)
def test_fmpy_simulates_the_reach(reference_fmus, version):
    """fmpy validates the description and simulates it: the default reach peaks at
    1.875 Δθ/T in the middle and rests at −π/4 after 0.5 s."""
    result = simulate_fmu(str(reference_fmus[version]), stop_time=1.0, output_interval=1e-3, output=OUTPUTS)
    middle = np.argmin(np.abs(result["time"] - 0.25))
    assert result["reference.velocity"][middle] == pytest.approx(1.875 * (-math.pi / 4) / 0.5, rel=1e-12)
    after = result["time"] >= 0.5
    np.testing.assert_allclose(result["reference.angle"][after], -math.pi / 4, rtol=1e-15)
    assert np.all(result["reference.velocity"][after] == 0.0)


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize(
    "value, message",
    [(-0.5, "duration = -0.5 is outside its range"), (math.nan, "duration = NaN is not finite")],
)
def test_a_negative_or_nan_duration_is_refused_when_set(new_reference, version, value, message):
    reference = new_reference(version)
    with pytest.raises(FMICallException):
        reference.set({"duration": value})
    assert reference.logged(message), reference.messages


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("duration", [0.0, 1e-300])
def test_a_duration_under_a_millisecond_fails_initialisation_naming_it(new_reference, version, duration):
    reference = new_reference(version)
    reference.set({"duration": duration})
    reference.enter_initialization_mode()
    with pytest.raises(FMICallException):
        reference.fmu.exitInitializationMode()
    assert reference.logged("duration = ", " s: a movement needs at least 0.001 s"), reference.messages


@pytest.mark.parametrize("version", VERSIONS)
def test_a_saved_state_brings_back_the_time_and_the_movement(new_reference, version):
    """The FMU state (in memory and serialized) holds the communication point and the
    movement: restored, the outputs are those of the time it was saved at."""
    reference = new_reference(version)
    reference.initialize(MOVEMENT)
    reference.fmu.doStep(0.0, 0.5)
    saved = reference.get(OUTPUTS)
    state = reference.fmu.getFMUState()
    blob = reference.fmu.serializeFMUState(state)
    reference.fmu.doStep(0.5, 0.2)
    assert not np.array_equal(reference.get(OUTPUTS), saved)
    reference.fmu.setFMUState(state)
    np.testing.assert_array_equal(reference.get(OUTPUTS), saved)
    reference.fmu.doStep(0.5, 0.2)
    reference.fmu.setFMUState(reference.fmu.deserializeFMUState(blob))
    np.testing.assert_array_equal(reference.get(OUTPUTS), saved)
    np.testing.assert_allclose(saved, minimum_jerk(np.array(0.5), *MOVEMENT.values()), rtol=1e-14)
