"""Fixtures for the reference-model tests.

``reference`` integrates the Python reference model (once per scenario per
session). ``rust_run`` runs ``cargo xtask simulate`` from the repository root
(the parent of ``tests/``) and caches each (scenario, formulation) CSV for the
session. Tests that need the Rust build are marked ``rust``; deselect them with
``-m "not rust"`` (or ``-k "not rust"``).
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import reference_model

REPO_ROOT = Path(__file__).resolve().parents[2]

#: Tolerance passed to the Rust integrator for the comparisons.
RUST_RTOL = 1e-10


def pytest_configure(config):
    config.addinivalue_line("markers", "rust: needs `cargo xtask simulate` (builds the Rust crates)")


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


@pytest.fixture(scope="session")
def rust_run(tmp_path_factory):
    """rust_run(scenario, formulation) -> RustRun at --rtol RUST_RTOL."""
    if shutil.which("cargo") is None:
        pytest.fail("cargo is not on PATH: the Rust comparisons cannot run")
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
            done = subprocess.run(command, cwd=REPO_ROOT, capture_output=True, text=True)
            if done.returncode != 0:
                pytest.fail(f"{' '.join(command)} failed ({done.returncode}):\n{done.stderr}")
            cache[key] = RustRun(out)
        return cache[key]

    return get
