"""The checked-in CARE reference data (tests/data/care_cases.json) is scipy's answer.

The Rust tests of ``src/control/riccati.rs`` read the cases; ``make_care_cases.py``
wrote them (rerun it by hand after changing it: it pins OpenBLAS's kernels in its own
process so that its case selection is the same on every x86-64 CPU, which a test must
not do here). This test recomputes ``scipy.linalg.solve_continuous_are`` for every
stored case with the machine's own OpenBLAS and checks the stored solution against it,
and that the stored reference solves the equation, so the data cannot go stale.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
from scipy.linalg import solve_continuous_are

CHECKED_IN = Path(__file__).resolve().parents[1] / "data" / "care_cases.json"
#: OpenBLAS's kernels move scipy's P by up to 1e-11 relative on these cases (generator
#: docstring); 1e-9 is the bound the Rust solver is held to against scipy.
SCIPY_RTOL = 1e-9
#: On the ``hard`` cases scipy itself is wrong from the 8th digit (1.3e-8 to 1.4e-7 against
#: the refined reference, and it moves with the kernels): it must stay within 1e-6 of it.
HARD_SCIPY_RTOL = 1e-6
#: The stored references are refined to rounding (the generator checks exact residuals);
#: evaluated here in double precision, the relative residual in the norm of riccati.rs
#: (‖Res‖ / (‖Q‖ + 2‖AᵀP‖ + ‖PGP‖)) is at most 6e-12 on the badly scaled cases, a wrong P
#: gives 1e-8 or more.
RESIDUAL_TOL = 5e-11


def test_stored_solutions_are_scipys_and_solve_the_equation():
    data = json.loads(CHECKED_IN.read_text())
    cases = data["cases"]
    assert len(cases) >= 20
    for case in cases:
        a, b, q, r = (np.array(case[k]) for k in ("a", "b", "q", "r"))
        scipy_p = solve_continuous_are(a, b, q, r)
        p = np.array(case["p"])
        error = np.linalg.norm(scipy_p - p) / np.linalg.norm(p)
        bound = HARD_SCIPY_RTOL if case["kind"] == "hard" else SCIPY_RTOL
        assert error <= bound, f"{case['name']}: stored P differs from scipy's by {error:.1e}"
        g = b @ np.linalg.solve(r, b.T)
        residual = a.T @ p + p @ a - p @ g @ p + q
        scale = np.linalg.norm(q) + 2 * np.linalg.norm(a.T @ p) + np.linalg.norm(p @ g @ p)
        relative = np.linalg.norm(residual) / scale
        assert relative <= RESIDUAL_TOL, f"{case['name']}: residual {relative:.1e}"
        closed_loop = a - b @ np.linalg.solve(r, b.T @ p)
        assert np.max(np.linalg.eigvals(closed_loop).real) < 0, f"{case['name']}: not stabilising"
