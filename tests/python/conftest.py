"""Fixtures for the reference-model and FMU tests.

``reference`` integrates the Python reference model (once per scenario per
session). ``rust_run`` runs ``cargo xtask simulate`` from the repository root
(the parent of ``tests/``) and caches each (scenario, formulation) CSV for the
session. ``plant_fmu`` runs ``cargo xtask fmu`` once per session and returns the
path of ``target/fmu/forearm_plant.fmu``; ``lqr_fmu`` the controller's
``target/fmu/forearm_lqr.fmu`` of the same run; ``plant_fmu2`` and ``lqr_fmu2`` their FMI 2.0
packages ``forearm_plant_fmi2.fmu`` and ``forearm_lqr_fmi2.fmu``; ``reference_fmus`` the
reference FMU's two packages by fmiVersion; ``raw_fmus`` both FMI 3
FMUs, extracted once with their libraries bound through ctypes (``fmi3_raw.Fmu``),
``raw_fmus2`` the FMI 2 ones (``fmi2_raw.Fmu``) and ``raw_by_version`` both sets by
fmiVersion ("3.0", "2.0"). ``rust_closed_loop`` runs ``cargo
xtask closed-loop`` and ``rust_linearization`` ``cargo xtask linearization`` (each
cached for the session). Tests that need the Rust build are
marked ``rust``; deselect them with ``-m "not rust"`` (or ``-k "not rust"``).
"""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import fmi2_raw
import fmi3_raw
import reference_model

REPO_ROOT = Path(__file__).resolve().parents[2]

#: Tolerance passed to the Rust integrator for the comparisons.
RUST_RTOL = 1e-10


def pytest_configure(config):
    config.addinivalue_line(
        "markers", "rust: needs `cargo xtask simulate` or `cargo xtask fmu` (builds the Rust crates)"
    )


class RustRun:
    """A trajectory CSV written by ``cargo xtask simulate``, one array per column."""

    def __init__(self, path: Path):
        with path.open() as f:
            header = f.readline().strip().split(",")
        data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
        self.columns = {name: data[:, k] for k, name in enumerate(header)}

    def __getitem__(self, name: str) -> np.ndarray:
        return self.columns[name]


@pytest.fixture(scope="session")
def reference():
    """reference(scenario) -> Trajectory of the reference model at rtol 1e-10."""
    cache = {}

    def get(scenario: str) -> reference_model.Trajectory:
        if scenario not in cache:
            cache[scenario] = reference_model.simulate_scenario(scenario, rtol=1e-10)
        return cache[scenario]

    return get


def _run_cargo(command: list[str]) -> None:
    """Runs a cargo command in the repository root; fails the test with its stderr."""
    if shutil.which("cargo") is None:
        pytest.fail("cargo is not on PATH: the Rust comparisons cannot run")
    done = subprocess.run(command, cwd=REPO_ROOT, capture_output=True, text=True)
    if done.returncode != 0:
        pytest.fail(f"{' '.join(command)} failed ({done.returncode}):\n{done.stderr}")


@pytest.fixture(scope="session")
def rust_run(tmp_path_factory):
    """rust_run(scenario, formulation) -> RustRun at --rtol RUST_RTOL."""
    out_dir = tmp_path_factory.mktemp("rust_runs")
    cache = {}

    def get(scenario: str, formulation: str) -> RustRun:
        key = (scenario, formulation)
        if key not in cache:
            out = out_dir / f"{scenario}_{formulation}.csv"
            command = [
                "cargo", "xtask", "simulate",
                "--scenario", scenario,
                "--formulation", formulation,
                "--rtol", repr(RUST_RTOL),
                "--out", str(out),
            ]
            _run_cargo(command)
            cache[key] = RustRun(out)
        return cache[key]

    return get


@pytest.fixture(scope="session")
def plant_fmu() -> Path:
    """Path of the plant FMU, built and packaged by ``cargo xtask fmu`` (once per session;
    seconds when the build is up to date)."""
    _run_cargo(["cargo", "xtask", "fmu"])
    path = REPO_ROOT / "target" / "fmu" / "forearm_plant.fmu"
    if not path.is_file():
        pytest.fail(f"`cargo xtask fmu` succeeded but wrote no {path}")
    return path


@pytest.fixture(scope="session")
def lqr_fmu(plant_fmu) -> Path:
    """Path of the controller FMU, packaged by the same ``cargo xtask fmu`` run as ``plant_fmu``."""
    path = plant_fmu.parent / "forearm_lqr.fmu"
    if not path.is_file():
        pytest.fail(f"`cargo xtask fmu` succeeded but wrote no {path}")
    return path


def _packaged(plant_fmu: Path, file_name: str) -> Path:
    """Another package of the ``cargo xtask fmu`` run that wrote ``plant_fmu``."""
    path = plant_fmu.parent / file_name
    if not path.is_file():
        pytest.fail(f"`cargo xtask fmu` succeeded but wrote no {path}")
    return path


@pytest.fixture(scope="session")
def plant_fmu2(plant_fmu) -> Path:
    """Path of the plant's FMI 2.0 package, written by the same run as ``plant_fmu``."""
    return _packaged(plant_fmu, "forearm_plant_fmi2.fmu")


@pytest.fixture(scope="session")
def lqr_fmu2(plant_fmu) -> Path:
    """Path of the controller's FMI 2.0 package, written by the same run as ``plant_fmu``."""
    return _packaged(plant_fmu, "forearm_lqr_fmi2.fmu")


@pytest.fixture(scope="session")
def reference_fmus(plant_fmu) -> dict[str, Path]:
    """The reference FMU's packages by fmiVersion ("3.0", "2.0"), from the same run as
    ``plant_fmu``."""
    return {
        "3.0": _packaged(plant_fmu, "forearm_reference.fmu"),
        "2.0": _packaged(plant_fmu, "forearm_reference_fmi2.fmu"),
    }


@pytest.fixture(scope="session")
def raw_fmus(plant_fmu, lqr_fmu, tmp_path_factory) -> dict[str, fmi3_raw.Fmu]:
    """{"plant": ..., "lqr": ...}: both FMUs extracted once, every fmi3 function bound."""
    return {
        name: fmi3_raw.Fmu(path, str(tmp_path_factory.mktemp(f"raw_{name}")))
        for name, path in (("plant", plant_fmu), ("lqr", lqr_fmu))
    }


@pytest.fixture(scope="session")
def raw_fmus2(plant_fmu2, lqr_fmu2, tmp_path_factory) -> dict[str, fmi2_raw.Fmu]:
    """{"plant": ..., "lqr": ...}: both FMI 2 FMUs extracted once, every fmi2 function bound."""
    return {
        name: fmi2_raw.Fmu(path, str(tmp_path_factory.mktemp(f"raw2_{name}")))
        for name, path in (("plant", plant_fmu2), ("lqr", lqr_fmu2))
    }


@pytest.fixture(scope="session")
def raw_by_version(raw_fmus, raw_fmus2) -> dict[str, dict]:
    """{"3.0": raw_fmus, "2.0": raw_fmus2}."""
    return {"3.0": raw_fmus, "2.0": raw_fmus2}


@pytest.fixture(scope="session")
def rust_closed_loop(tmp_path_factory):
    """rust_closed_loop(strategy, scale) -> RustRun of ``cargo xtask closed-loop``: the plant
    under continuous LQR feedback from xn + scale·z0, sampled every 1 ms over 3 s."""
    out_dir = tmp_path_factory.mktemp("rust_closed_loops")
    cache = {}

    def get(strategy: str, scale: float) -> RustRun:
        key = (strategy, scale)
        if key not in cache:
            out = out_dir / f"{strategy}_{scale!r}.csv"
            _run_cargo([
                "cargo", "xtask", "closed-loop",
                "--strategy", strategy,
                "--scale", repr(scale),
                "--duration", "3",
                "--interval", "1e-3",
                "--out", str(out),
            ])
            cache[key] = RustRun(out)
        return cache[key]

    return get


@pytest.fixture(scope="session")
def rust_linearization(tmp_path_factory) -> dict:
    """The JSON document of ``cargo xtask linearization`` (A, B, C, x_op, u_op, R, and per
    strategy K, Q, closed_loop_abscissa)."""
    out = tmp_path_factory.mktemp("rust_linearization") / "linearization.json"
    _run_cargo(["cargo", "xtask", "linearization", "--out", str(out)])
    return json.loads(out.read_text())
