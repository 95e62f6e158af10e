"""The checked-in CARE reference data is what its generator produces.

Reruns ``make_care_cases.py`` into a temporary file and compares it with
``tests/data/care_cases.json``, which the Rust tests of ``src/control/riccati.rs``
read. The metadata (seed, numpy, scipy and OpenBLAS kernel, limits, rejection
counts) and the inputs A, B, Q, R must be identical; the LAPACK-computed
solutions P (and scipy's own P of the ``hard`` cases) must agree to P_RTOL in
the Frobenius norm. The generator pins OpenBLAS's kernels, so on any x86-64 CPU
they are in fact identical too (see its docstring).

After a change of the generator (or of numpy/scipy), regenerate with
``.venv/bin/python tests/python/make_care_cases.py``.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
GENERATOR = HERE / "make_care_cases.py"
CHECKED_IN = HERE.parent / "data" / "care_cases.json"
#: Relative Frobenius agreement of the LAPACK-computed matrices.
P_RTOL = 1e-15
SOLUTIONS = ("p", "p_scipy")


def regenerate(tmp_path: Path) -> dict:
    out = tmp_path / "care_cases.json"
    done = subprocess.run([sys.executable, str(GENERATOR), "--out", str(out)], capture_output=True, text=True)
    assert done.returncode == 0, f"{GENERATOR.name} failed:\n{done.stderr}"
    return json.loads(out.read_text())


def test_checked_in_care_cases_are_what_the_generator_writes(tmp_path):
    fresh = regenerate(tmp_path)
    stored = json.loads(CHECKED_IN.read_text())
    hint = f"{CHECKED_IN.name} is stale: rerun {GENERATOR.name}"
    head = lambda data: {k: v for k, v in data.items() if k != "cases"}  # noqa: E731
    assert head(fresh) == head(stored), hint
    assert [c["name"] for c in fresh["cases"]] == [c["name"] for c in stored["cases"]], hint
    for new, old in zip(fresh["cases"], stored["cases"]):
        name = old["name"]
        assert new.keys() == old.keys(), f"{name}: {hint}"
        for key in new.keys() - set(SOLUTIONS):
            assert new[key] == old[key], f"{name}: {key} differs; {hint}"
        for key in set(SOLUTIONS) & new.keys():
            p_new, p_old = np.array(new[key]), np.array(old[key])
            error = np.linalg.norm(p_new - p_old) / np.linalg.norm(p_old)
            assert error <= P_RTOL, f"{name}: {key} differs by {error:.1e} relative; {hint}"
