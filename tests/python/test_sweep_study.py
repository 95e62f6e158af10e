"""Study files, sampling and metrics of the parameter studies (xtask/python/forearm_sweep).

No FMU runs here: the files are checked against the checked-in model descriptions
(modelDescription/*.xml, the ones the FMUs package), so these tests need no build.

1. the shipped studies (xtask/studies/*.toml) load and expand to the runs they promise, and
   a "nominal" controller design sets the varied Table 5.1 values on the plant only;
2. every kind of mistake in a study file is reported up front, naming its field, all at once;
3. random samples are reproducible from the seed and a larger study starts with the runs of
   a smaller one; run ids depend on the parameter values only;
4. the settling time, the overshoot and the peak excitation follow their definitions on
   trajectories whose answer is known.
"""

from __future__ import annotations

import math
import sys

import numpy as np
import pytest
from fmpy import read_model_description

from conftest import REPO_ROOT

sys.path.insert(0, str(REPO_ROOT / "xtask" / "python"))
from forearm_sweep import metrics, sampling, study  # noqa: E402

STUDIES = REPO_ROOT / "xtask" / "studies"


@pytest.fixture(scope="module")
def descriptions() -> dict:
    return {
        role: read_model_description(str(REPO_ROOT / "modelDescription" / f"forearm_{role}.xml"))
        for role in ("plant", "lqr")
    }


def load_text(tmp_path, descriptions, text: str) -> study.Study:
    path = tmp_path / "study.toml"
    path.write_text(text)
    return study.load(path, descriptions)


def starts(description) -> dict[str, float]:
    return {v.name: float(v.start) for v in description.modelVariables if v.type == "Float64" and v.start}


# --- 1. the shipped studies ---------------------------------------------------------------------


def test_the_r_sweep_is_the_grid_of_the_figures(descriptions):
    """3 strategies × r at 20 points a decade over [1e-3, 1] (xtask/src/figures.rs's grid)."""
    s = study.load(STUDIES / "r_sweep.toml", descriptions)
    runs = sampling.runs(s)
    assert (s.kind, s.fmu, s.duration) == ("fmu", "lqr", 0.0)
    assert len(runs) == 3 * 61
    assert {r.values["strategy"] for r in runs} == {"joint_position", "muscle_length", "full_state"}
    r = sorted({run.values["r"] for run in runs})
    assert len(r) == 61 and math.isclose(r[0], 1e-3) and math.isclose(r[-1], 1.0)
    assert np.allclose(np.diff(np.log10(r)), 1 / 20)
    assert [o.name for o in s.outputs][:16] == [f"K[{i},{j}]" for i in (1, 2) for j in range(1, 9)]


def test_the_monte_carlo_draws_every_table_5_1_parameter_within_20_percent(descriptions):
    s = study.load(STUDIES / "monte_carlo.toml", descriptions)
    runs = sampling.runs(s)
    nominal = starts(descriptions["plant"])
    varied = [p.name for p in s.parameters if p.spec == "relative"]
    # Table 5.1 (model.md): the limb but g and Mw, and the eight properties of each muscle.
    muscle = ["muscle_mass", "optimal_length", "tendon_slack_length", "max_velocity", "damping",
              "max_isometric_force", "activation_time_constant", "activation_ratio"]
    limb = ["forearm.mass", "forearm.length", "forearm.com_from_distal", "forearm.inertia"]
    assert sorted(varied) == sorted(limb + [f"{m}.{p}" for m in ("biceps", "triceps") for p in muscle])
    assert len(runs) == s.samples == 400
    for name in varied:
        ratio = np.array([r.values[name] for r in runs]) / nominal[name]
        assert 0.8 <= ratio.min() < 0.82 and 1.18 < ratio.max() <= 1.2, name
    # The matched design sets the Table 5.1 values on the controller too.
    by_name = {p.name: p for p in s.parameters}
    assert set(by_name["forearm.mass"].targets) == {"plant", "lqr"}
    assert set(by_name["strategy"].targets) == {"lqr"}


def test_the_integral_study_crosses_the_monte_carlo_subjects_with_both_laws_and_loads(descriptions):
    """monte_carlo_integral.toml: the 400 subjects of monte_carlo.toml, each with and without
    integral action, unloaded and with 5 kg in the hand of the plant only; the controller is
    the nominal one. monte_carlo_operating_points.toml draws the same subjects again."""
    s = study.load(STUDIES / "monte_carlo_integral.toml", descriptions)
    subjects = sampling.runs(study.load(STUDIES / "monte_carlo.toml", descriptions))
    runs = sampling.runs(s)
    assert s.controller_design == "nominal" and len(runs) == 4 * len(subjects) == 1600
    assert {p.name: set(p.targets) for p in s.cross} == {
        "hand_mass": {"plant"}, "integral_action": {"lqr"}, "integral_weight": {"lqr"}}
    assert all(set(p.targets) == {"plant"} for p in s.parameters if p.spec == "relative")
    combinations = [(0.0, False), (0.0, True), (5.0, False), (5.0, True)]  # the last fastest
    for k, run in enumerate(runs):
        subject = subjects[k // 4].values
        assert {n: run.values[n] for n in subject} == subject
        assert (run.values["hand_mass"], run.values["integral_action"], run.values["integral_weight"]) == (
            *combinations[k % 4], 1000.0)
    points = sampling.runs(study.load(STUDIES / "monte_carlo_operating_points.toml", descriptions))
    assert len(points) == 800
    for k, run in enumerate(points):
        varied = {n: v for n, v in subjects[k // 2].values.items() if n != "strategy"}
        assert {n: run.values[n] for n in varied} == varied
        assert run.values["hand_mass"] == (0.0, 5.0)[k % 2]


def test_crossed_values_leave_the_samples_as_they_were(tmp_path, descriptions):
    plain = RANDOM.format(samples=5, seed=3)
    crossed = plain.replace("seed = 3", 'seed = 3\ncross = { "R2" = [150.0, 300.0], hand_mass = [1.0] }')
    before, after = (sampling.runs(load_text(tmp_path, descriptions, t)) for t in (plain, crossed))
    assert len(after) == 2 * len(before)
    for k, run in enumerate(after):
        assert run.values == {**before[k // 2].values, "R2": (150.0, 300.0)[k % 2], "hand_mass": 1.0}
    assert len({r.id for r in after}) == 10


def test_a_nominal_design_leaves_the_controller_at_the_fmus_defaults(tmp_path, descriptions):
    text = LOOP.replace('kind = "loop"', 'kind = "loop"\ncontroller_design = "nominal"')
    s = load_text(tmp_path, descriptions, text + '"forearm.mass" = { value = 1.5 }\nr = { value = 0.1 }')
    targets = {p.name: set(p.targets) for p in s.parameters}
    assert targets == {"forearm.mass": {"plant"}, "r": {"lqr"}}


# --- 2. mistakes --------------------------------------------------------------------------------

LOOP = """
name = "bad"
[run]
kind = "loop"
duration = 1.0
[sampling]
method = "grid"
[results]
metrics = ["settling_time"]
[parameters]
"""

RANDOM_LOOP = LOOP.replace('method = "grid"', 'method = "random"\nsamples = 4\nseed = 1')

MISTAKES = [
    (LOOP.replace('method = "grid"', 'method = "grid"\ncross = { r = [0.1] }') + "R1 = { value = 100.0 }",
     "sampling.cross", 'only for method = "random"'),
    (RANDOM_LOOP.replace("seed = 1", "seed = 1\ncross = { r = [0.1, 0.1] }") + "R1 = { value = 100.0 }",
     'sampling.cross."r"', "lists a value twice"),
    (RANDOM_LOOP.replace("seed = 1", "seed = 1\ncross = { r = [0.1, 0.2] }") + "r = { uniform = [0.1, 1.0] }",
     'sampling.cross."r"', "is in [parameters] too"),
    (RANDOM_LOOP.replace("seed = 1", "seed = 1\ncross = { r = [] }") + "R1 = { value = 100.0 }",
     'sampling.cross."r"', "must be a non-empty list"),
    (RANDOM_LOOP.replace("seed = 1", "seed = 1\ncross = { hand_mass = [1.0, 600.0] }") + "R1 = { value = 100.0 }",
     'sampling.cross."hand_mass".values', "600.0 is outside the range [0.0, 500.0]"),
    (RANDOM_LOOP.replace("seed = 1", "seed = 1\ncross = { integral_action = [false, 1] }") + "R1 = { value = 100.0 }",
     'sampling.cross."integral_action".values', "1 is not true or false"),
    (RANDOM_LOOP.replace("seed = 1", "seed = 1\ncross = { \"u1\" = [0.1] }") + "R1 = { value = 100.0 }",
     'sampling.cross."u1"', "the closed loop sets it"),
    (RANDOM_LOOP.replace("seed = 1", "seed = 1\ncross = { hand_masss = [1.0] }") + "R1 = { value = 100.0 }",
     'sampling.cross."hand_masss"', "did you mean hand_mass"),
    (RANDOM_LOOP.replace("seed = 1", "seed = 1\ncross = { hand_mass = [1.0] }").replace(
        "[results]", '[results]\nplot = "cross"') + "R1 = { value = 100.0 }", "results.plot", "a sampling.cross parameter of several values"),
    (LOOP + '"forearm.mas" = { value = 1.0 }', 'parameters."forearm.mas": no such variable', "did you mean forearm.mass"),
    (LOOP + '"forearm.mass" = { values = [1.0, 60.0] }', 'parameters."forearm.mass".values', "60.0 is outside the range [0.0, 50.0]"),
    (LOOP + "r = { linspace = [0.01, 1.0, -3] }", 'parameters."r".linspace', "count -3 must be a whole number >= 1"),
    (LOOP + "r = { logspace = [0.0, 1.0, 3] }", 'parameters."r".logspace', "must be positive"),
    (LOOP + "r = { uniform = [0.01, 1.0] }", 'parameters."r".uniform', "not a key of method = 'grid'"),
    (LOOP + 'strategy = { values = ["full_state", "fastest"] }', 'parameters."strategy".values', "'fastest' is not an item"),
    (LOOP + 'strategy = { value = ["full_state"] }', 'parameters."strategy".value', "['full_state'] is not an item"),
    (LOOP + 'strategy = { values = [["full_state"]] }', 'parameters."strategy".values', "['full_state'] is not an item"),
    (LOOP + "strategy = { values = [true] }", 'parameters."strategy".values', "True is not an item"),
    (LOOP + '"initial.elbow.angle" = { value = 0.1 }', 'parameters."initial.elbow.angle"', "the closed loop sets it"),
    (LOOP + 'formulation = { value = "full" }', 'parameters."formulation"', "another formulation would not start"),
    (LOOP + '"K[1,1]" = { value = 0.1 }', 'parameters."K[1,1]"', "calculatedParameter"),
    (LOOP.replace('method = "grid"', 'method = "random"\nsamples = 0\nseed = 1') + '"hand_mass" = { relative = 0.2 }',
     "sampling.samples", "0: required, a whole number >= 1"),
    (LOOP.replace('method = "grid"', 'method = "random"\nsamples = 4\nseed = 1') + '"hand_mass" = { relative = 0.2 }',
     'parameters."hand_mass".relative', "the nominal value is 0"),
    (LOOP.replace('method = "grid"', 'method = "random"\nsamples = 4') + "r = { relative = 0.2 }", "sampling.seed", "required"),
    (LOOP.replace("duration = 1.0", "duration = 1.0\nsteps = 3") + "r = { value = 0.1 }", "run.steps", "unknown key"),
    (LOOP.replace("duration = 1.0", "duration = 1.0005\nstep = 0.001") + "r = { value = 0.1 }", "run.duration", "whole number of steps"),
    (LOOP.replace('kind = "loop"', 'kind = "fmu"\nfmu = "lqr"') + "r = { value = 0.1 }", "results.metrics", "needs a closed loop"),
    (LOOP.replace("duration = 1.0", "duration = 1.0\nperturbation = [0, 0, 30, 30, 0, 0, 0.2, 0]") + "r = { value = 0.1 }",
     "results.metrics", "settling_time needs a perturbation of θ"),
    (LOOP.replace('["settling_time"]', '["undershoot"]') + "r = { value = 0.1 }", "results.metrics", "'undershoot' is not one of"),
    (LOOP.replace("duration = 1.0", "duration = 1.0\nperturbation = [0, 0, 30, 30, 0, 0, 0.2, 0]").replace(
        '["settling_time"]', '["overshoot"]') + "r = { value = 0.1 }", "results.metrics", "overshoot needs a perturbation of θ"),
    (LOOP.replace('[results]', '[results]\noutputs = ["elbow.angel"]') + "r = { value = 0.1 }", "results.outputs", "did you mean elbow.angle"),
    (LOOP.replace('[results]', '[results]\noutputs = ["strategy", "K"]') + "r = { value = 0.1 }", "results.outputs",
     "'strategy' has type Enumeration: only Float64"),
    (LOOP.replace('metrics = ["settling_time"]', 'outputs = ["strategy"]') + "r = { value = 0.1 }", "results.outputs",
     "'strategy' has type Enumeration: only Float64"),
]


@pytest.mark.parametrize("text, field, message", MISTAKES, ids=[m[1] + " " + m[2][:20] for m in MISTAKES])
def test_a_mistake_is_reported_with_its_field(tmp_path, descriptions, text, field, message):
    with pytest.raises(study.StudyError) as error:
        load_text(tmp_path, descriptions, text)
    lines = [line for line in str(error.value).splitlines() if line.strip().startswith(field)]
    assert any(message in line for line in lines), str(error.value)


def test_every_mistake_of_a_file_is_reported_at_once(tmp_path, descriptions):
    text = LOOP.replace("duration = 1.0", "duration = -1.0") + '"forearm.mas" = { value = 1.0 }\nr = { values = [] }'
    with pytest.raises(study.StudyError) as error:
        load_text(tmp_path, descriptions, text)
    fields = [line.split(":")[0].strip() for line in str(error.value).splitlines()[1:]]
    assert fields == ["run.duration", 'parameters."forearm.mas"', 'parameters."r".values']


# --- 3. sampling --------------------------------------------------------------------------------

RANDOM = """
name = "random"
[run]
kind = "fmu"
fmu = "lqr"
duration = 0.0
[sampling]
method = "random"
samples = {samples}
seed = {seed}
[results]
outputs = ["K"]
[parameters]
r = {{ uniform = [0.001, 1.0] }}
"R1" = {{ normal = [100.0, 10.0] }}
strategy = {{ values = ["joint_position", "full_state"] }}
"forearm.mass" = {{ relative = 0.2 }}
"""


def test_random_samples_are_reproducible_and_grow_by_appending(tmp_path, descriptions):
    def runs(samples: int, seed: int):
        return sampling.runs(load_text(tmp_path, descriptions, RANDOM.format(samples=samples, seed=seed)))

    small, large, again, other = runs(10, 7), runs(25, 7), runs(25, 7), runs(10, 8)
    assert large == again
    assert large[:10] == small
    assert [r.id for r in other] != [r.id for r in small]
    assert len({r.id for r in large}) == 25
    assert {r.values["strategy"] for r in large} == {"joint_position", "full_state"}
    masses = np.array([r.values["forearm.mass"] for r in large])
    assert np.all(np.abs(masses / 1.43 - 1) <= 0.2)


def test_a_run_id_depends_on_the_values_only():
    values = {"r": 0.1, "strategy": "full_state"}
    assert sampling.run_id(values) == sampling.run_id(dict(reversed(values.items())))
    assert sampling.run_id(values) != sampling.run_id({**values, "r": math.nextafter(0.1, 1.0)})


# --- 4. metrics ---------------------------------------------------------------------------------


def test_settling_time_is_the_first_time_from_which_the_error_stays_in_the_band():
    t = np.arange(6) * 0.5
    # Band 0.02 · 1 = 0.02: outside at t = 0, 0.5 and 1.5, inside from t = 2.0 on.
    assert metrics.settling_time(t, np.array([1.0, 0.5, 0.01, -0.03, 0.02, 0.0]), 0.02) == 2.0
    # Outside the band at the end: not settled.
    assert math.isnan(metrics.settling_time(t, np.array([1.0, 0.5, 0.01, 0.0, 0.0, 0.03]), 0.02))
    assert metrics.settling_time(t, np.zeros(6), 0.02) == 0.0
    # NaN (a failed state) is not inside the band.
    assert math.isnan(metrics.settling_time(t[:4], np.array([0.2, math.nan, math.nan, math.nan]), 0.02))
    assert metrics.settling_time(t[:4], np.array([0.2, math.nan, 0.0, 0.0]), 0.02) == 1.0


def test_the_overshoot_is_the_largest_excursion_past_the_target_opposite_the_start():
    # From above (+0.2): the excursions below 0 count, the largest is 0.05.
    assert metrics.overshoot(np.array([0.2, 0.05, -0.03, -0.05, 0.01, -0.02])) == 0.05
    # From below: the excursions above 0 count.
    assert metrics.overshoot(np.array([-0.2, -0.1, 0.04, 0.01])) == 0.04
    # Never past the target, or a deviation that grows on the side it started: no overshoot.
    assert metrics.overshoot(np.array([0.2, 0.1, 0.0, 0.01])) == 0.0
    assert metrics.overshoot(np.array([0.2, 0.3, 0.5])) == 0.0
    # A steady error on the far side is an overshoot too (a controller without integral
    # action that ends past the target).
    assert metrics.overshoot(np.array([0.2, -0.1, -0.1, -0.1])) == 0.1
    assert math.isnan(metrics.overshoot(np.array([0.2, -0.1, math.nan])))
    row = metrics.evaluate(["overshoot"], {"elbow.angle": np.array([1.2, 0.9, 1.1])}, 1.0, 0.02)
    assert row == {"overshoot": pytest.approx(0.1, abs=1e-15)}


def test_the_peak_excitation_leaves_out_the_u_computed_at_the_end():
    """The loop's last u (at T) is never sent to the plant."""
    trajectory = {"u1": np.array([0.1, 0.3, 0.5]), "u2": np.array([0.2, 0.1, 0.4])}
    assert metrics.evaluate(["peak_excitation"], trajectory, None, 0.02) == {"peak(u1)": 0.3, "peak(u2)": 0.2}
