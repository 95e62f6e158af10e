"""The FMI Cross-Check tree of ``cargo xtask cross-check``, checked as the cross-check does.

1. fmpy's validator for vendor repositories (``fmpy.cross_check.validate_vendor_repo``, what
   the fmi-cross-check repository runs on a submission) finds no problem. It walks only the
   FMI 1.0 and 2.0 directories, so the 3.0 ones go through its per-FMU check
   (``validate_test_fmu``) directly. The tree has exactly the directories the rules ask for.
2. Each FMU, simulated by fmpy as an importer would (its ``_ref.opt``, its ``_in.csv``),
   passes the cross-check's own result check (``fmpy.cross_check.validate_result``) against
   its ``_ref.csv``, and a tighter bound stated below. The references are independent (the
   Python reference model; the independent LQR design), so this can fail: a run without the
   input file does.
3. The validator does reject a broken model directory (the checks are live).
"""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.cross_check import validate_result
from fmpy.cross_check.validate_vendor_repo import read_csv, validate_repo, validate_test_fmu
from fmpy.util import read_ref_opt_file

from conftest import _run_cargo

pytestmark = [
    pytest.mark.rust,
    # fmpy 0.3's validate_result imports from scipy.ndimage.filters, deprecated since 1.8.
    pytest.mark.filterwarnings("ignore:Please import .* from the `scipy.ndimage`"),
]

VERSION = "0.1.0"
#: (FMI version, interface, platform, model) of the native packages.
EXPECTED = {
    (version, interface, platform, model)
    for version, platform in (("2.0", "linux64"), ("3.0", "x86_64-linux"))
    for interface, model in (("cs", "forearm_plant"), ("me", "forearm_plant"),
                             ("cs", "forearm_lqr"))
}
#: Largest difference from the reference at the output points, over the signal's range (over
#: 1 for a constant signal, the triceps' activation). The CS plant integrates at its default
#: rtol 1e-6, fmpy's CVode at the opt file's 1e-8, the reference at 1e-10: measured 2e-6 (CS)
#: and 2e-6 (ME); 1e-4 leaves room for the slack switches, located to the solvers'
#: tolerances, and is still 1000 times tighter than the cross-check's own 10 % band. The
#: controller is a static law: equal to rounding (measured 5e-12).
RANGE_TOLERANCE = {"forearm_plant": 1e-4, "forearm_lqr": 1e-9}
#: Output samples by which fmpy's result lags the reference. fmpy's Co-Simulation loop sets
#: the inputs at t_k, steps, and records the outputs at t_k+1: a direct-feedthrough output
#: (the controller's u) is recorded one step after the input that made it. The plant's
#: outputs depend on its state only, and the state at t_k+1 is what the reference has.
LAG = {"forearm_plant": 0, "forearm_lqr": 1}


@pytest.fixture(scope="module")
def tree(plant_fmu, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("cross_check")
    fmus = str(plant_fmu.parent)
    _run_cargo(["cargo", "xtask", "cross-check", "--fmus", fmus, "--out", str(out)])
    return out


def model_dirs(tree: Path) -> dict[tuple[str, str, str, str], Path]:
    dirs = {}
    for path in tree.glob("fmus/*/*/*/*/*/*"):
        version, interface, platform, tool, tool_version, model = path.relative_to(tree).parts[1:]
        assert (tool, tool_version) == ("ForearmFMU", VERSION), path
        dirs[(version, interface, platform, model)] = path
    return dirs


def test_the_tree_has_the_directories_and_files_of_the_rules(tree):
    dirs = model_dirs(tree)
    assert set(dirs) == EXPECTED
    for (_, _, _, model), path in dirs.items():
        files = {p.name for p in path.iterdir()}
        suffixes = (".fmu", "_in.csv", "_ref.csv", "_ref.opt")
        assert files == {f"{model}{s}" for s in suffixes} | {"README.md"}
    assert sorted(p.name for p in tree.iterdir()) == ["fmus"]


def test_fmpys_vendor_repository_validator_finds_no_problem(tree):
    fmu_count, result_count, problems = validate_repo(str(tree))
    print(f"validate_repo: {fmu_count} FMUs, {result_count} results, problems: {problems}")
    assert problems == []
    assert (fmu_count, result_count) == (len(EXPECTED), 0)
    fmi3 = [path for key, path in model_dirs(tree).items() if key[0] == "3.0"]
    assert len(fmi3) == 3
    for path in fmi3:
        assert validate_test_fmu(str(path)) == [], path


def simulate(path: Path, with_input: bool = True) -> np.ndarray:
    """The FMU of a model directory through fmpy, with the directory's options and input."""
    model = path.name
    opts = read_ref_opt_file(str(path / f"{model}_ref.opt"))
    reference = read_csv(str(path / f"{model}_ref.csv"))
    me = path.parts[-5] == "me"
    return simulate_fmu(
        str(path / f"{model}.fmu"),
        start_time=opts["StartTime"],
        stop_time=opts["StopTime"],
        fmi_type="ModelExchange" if me else "CoSimulation",
        step_size=None if me else opts["StepSize"],
        relative_tolerance=opts["RelTol"],
        output_interval=opts["OutputIntervalLength"],
        input=read_csv(str(path / f"{model}_in.csv")) if with_input else None,
        output=list(reference.dtype.names[1:]),
    )


@pytest.mark.parametrize("key", sorted(EXPECTED), ids="-".join)
def test_each_fmu_reproduces_its_reference_in_fmpy(tree, key):
    path = model_dirs(tree)[key]
    model = path.name
    reference = read_csv(str(path / f"{model}_ref.csv"))
    opts = read_ref_opt_file(str(path / f"{model}_ref.opt"))
    result = simulate(path)
    assert validate_result(result, reference, opts["StartTime"], opts["StopTime"]) is None
    lag = LAG[model] if key[1] == "cs" else 0
    for name in reference.dtype.names[1:]:
        # ME results hold the event instants too: compare on the reference's grid.
        actual = np.interp(reference["time"], result["time"], result[name])[lag:]
        expected = reference[name][: len(reference) - lag]
        error = np.max(np.abs(actual - expected)) / (np.ptp(expected) or 1.0)
        print(f"{'/'.join(key)} {name}: max |fmpy − ref| / range = {error:.2e}")
        assert error < RANGE_TOLERANCE[model], name


def test_a_run_without_the_input_file_fails_the_check(tree):
    path = model_dirs(tree)[("2.0", "cs", "linux64", "forearm_plant")]
    reference = read_csv(str(path / "forearm_plant_ref.csv"))
    result = simulate(path, with_input=False)
    assert validate_result(result, reference, 0.0, 3.0) is not None


def test_the_validator_rejects_a_broken_model_directory(tree, tmp_path):
    source = model_dirs(tree)[("2.0", "cs", "linux64", "forearm_lqr")]
    broken = tmp_path / source.relative_to(tree)
    shutil.copytree(source, broken)
    ref = broken / "forearm_lqr_ref.csv"
    ref.write_text(ref.read_text().replace('"u2"', '"u3"', 1))
    (broken / "forearm_lqr_ref.opt").write_text("StartTime, 0.0\nStopTime, 3.0\n")
    problems = validate_test_fmu(str(broken))
    assert len(problems) == 2, problems
    assert "Missing element 'StepSize'" in problems[0]
    assert "Variable 'u3' does not exist" in problems[1]
