"""Generates ``tests/data/care_cases.json``: CARE test cases solved by scipy.

Each case is a system of the LQR design's size (n = 8 states, m = 2 inputs) with
R = r * diag(100, 150), and the stabilising solution P of

    A^T P + P A - P B R^-1 B^T P + Q = 0

from ``scipy.linalg.solve_continuous_are``. The Rust tests of
``src/control/riccati.rs`` hold their solver to these P.

Kinds of cases (``kind`` in the JSON), with r cycling through 1 ... 1e-4:

- ``generic``: A, B with standard normal entries; Q = C^T C with C 8x8 (full rank)
  or 1x8 (rank 1).
- ``scaled``: badly scaled like the musculoskeletal model, A = D^-1 A0 D with
  D = diag(1 ... 1e5) and A0 = U T U^T (U orthogonal, T quasi-triangular with
  eigenvalues from about -800 to +30, some complex); B = D^-1 B0, either dense or
  with two nonzero rows of size ~100; Q = C^T C in the original or in the
  well-scaled coordinates (D C0^T C0 D).
- ``rank1``: A, B as in ``scaled``; Q = e_k e_k^T / pi (one weighted state), with k
  drawn among the states that keep (Q, A) detectable.
- ``thesis``: the printed linearisation (7.1) of the thesis (entries as decoded in
  ``shared/spec/model.md``; eigenvalues +27.3, -39.0, -209.9 +- 816.3i,
  -255.3 +- 606.5i, -20.46, -20), B(7,1) = B(8,2) = 100, the joint-position weight
  Q(1,1) = 1/pi, r = 1 ... 1e-4.
- ``hard``: drawn like ``rank1``, but kept only where scipy is *not* accurate
  (its error estimate, below, exceeds HARD_SCIPY_ERROR = 1e-8). Their reference
  ``p`` is scipy's P refined by Newton steps whose residuals are exact (until the
  step is below REFINED_ERROR), and ``p_scipy`` is scipy's own answer.

Every candidate is screened before it is kept:

1. (A, B) stabilisable and (Q, A) detectable with margin: for every eigenvalue of
   A0 with Re >= 0 the PBH matrices [A0 - lambda I, B0] and [A0 - lambda I; C0]
   (in the well-scaled coordinates, B0 and C0 normalised to the norm of A0) have
   a smallest singular value above PBH_MARGIN times their norm.
2. scipy's answer is trustworthy: P is symmetric to 1e-11 (its symmetric part
   is kept), A - B K is Hurwitz, the residual of P computed in exact rational
   arithmetic (``fractions``) is below RESIDUAL_LIMIT relative to the sum of the
   terms' norms, and one Newton step from P (a Lyapunov equation with that
   exact residual as right-hand side) changes P by less than ERROR_LIMIT
   relative: that step estimates scipy's forward error to first order, so P is
   accurate to ~1e-11 and the Rust tolerance (1e-9) measures the Rust solver,
   not scipy.

Every kept case has ``reference`` "scipy" (``p`` is scipy's P) except the
``hard`` ones ("scipy+newton"). In this stream about half of the scaled and
rank-1 candidates fail check 2 (scipy's residual or error estimate above 1e-11,
up to ~1e-7 on badly scaled rank-1 cases: its balanced QZ method loses accuracy
there although these problems are well conditioned), so the scipy-referenced
cases are those that scipy gets right, and ``hard`` covers the others.

Rejected candidates are counted in the JSON (``rejected``) and replaced by new
draws from the same random stream, so the file is a pure function of SEED and
the numpy/scipy versions (recorded in the JSON).

Reproducibility: the inputs are built without BLAS or LAPACK (products by
``math.fsum`` of correctly rounded terms, orthogonal factors from Householder
reflections, powers by Python's libm), so A, B, Q and R are the same bits on
every IEEE-754 machine. LAPACK's results are not: OpenBLAS picks its kernels by
CPU, and its AVX-512 and AVX2 kernels change scipy's P here by up to ~1e-11
relative, enough to flip the screening of some candidates and so the case set.
The script therefore pins both OpenBLAS libraries (numpy's and scipy's) to their
baseline x86-64 kernels and one thread before numpy is imported, which makes
its output the same on every x86-64 CPU (not on other architectures). Run it by
hand, never from a test or CI (which must keep the machine's OpenBLAS settings):
``test_care_cases.py`` instead checks the stored cases against scipy directly.

Usage: python tests/python/make_care_cases.py [--out PATH]  (as a script: the
pin must precede the first import of numpy in the process).
"""

from __future__ import annotations

import os

OPENBLAS_CORETYPE = "Prescott"
os.environ["OPENBLAS_CORETYPE"] = OPENBLAS_CORETYPE
os.environ["OPENBLAS_NUM_THREADS"] = "1"

# Imported after the pin.
import argparse
import json
import math
from fractions import Fraction
from pathlib import Path

import numpy as np
import scipy
import scipy.linalg as sla

SEED = 19680201
N, M = 8, 2
#: R = r * R_BASE.
R_BASE = (100.0, 150.0)
#: The r of successive cases.
R_SWEEP = (1.0, 0.3, 0.1, 3e-2, 1e-2, 3e-3, 1e-3, 1e-4)
#: Diagonal of D in the scaled cases (in a random order per case): 1 ... 1e5.
SCALES = (1.0, 5.0, 30.0, 200.0, 1e3, 6e3, 3e4, 1e5)
#: Cases per kind.
COUNTS = (("generic", 6), ("scaled", 8), ("rank1", 6), ("thesis", 4), ("hard", 4))
#: r of the thesis cases.
THESIS_R = (1.0, 1e-2, 1e-3, 1e-4)
PBH_MARGIN = 1e-3
RESIDUAL_LIMIT = 1e-11
ERROR_LIMIT = 1e-11
HARD_SCIPY_ERROR = 1e-8
REFINED_ERROR = 1e-15
MAX_DRAWS = 1000

DEFAULT_OUT = Path(__file__).resolve().parents[1] / "data" / "care_cases.json"


# --- Deterministic arithmetic (no BLAS) ------------------------------------------------------


def matmul(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """x @ y with each entry the correctly rounded sum of its (rounded) products."""
    return np.array(
        [[math.fsum(x[i, k] * y[k, j] for k in range(x.shape[1])) for j in range(y.shape[1])]
         for i in range(x.shape[0])]
    )


def random_orthogonal(rng: np.random.Generator, n: int) -> np.ndarray:
    """A product of n Householder reflections of random normal vectors."""
    u = np.eye(n)
    for _ in range(n):
        v = rng.standard_normal(n)
        vv = math.fsum(v * v)
        h = np.array([[float(i == j) - 2.0 * v[i] * v[j] / vv for j in range(n)] for i in range(n)])
        u = matmul(u, h)
    return u


# --- Systems ----------------------------------------------------------------------------------

#: The thesis's printed A (7.1), 1-based (row, column): entry; the rest is zero.
THESIS_A = {
    (1, 2): 1.0, (2, 1): 730.61, (2, 2): -7.153, (2, 3): -0.4934, (2, 4): 0.1942,
    (3, 2): 6888.09, (3, 5): -173242.99, (4, 2): -2112.68, (4, 6): -203274.94,
    (5, 1): 1305.93, (5, 3): 2.4911, (5, 5): -514.82, (5, 7): -3995.87,
    (6, 1): -1461.59, (6, 4): 3.493, (6, 6): -420.17, (6, 8): -5990.77,
    (7, 7): -20.463, (8, 8): -20.0,
}


def thesis_system() -> dict:
    """The printed (7.1) with B(7,1) = B(8,2) = 1/tau = 100 and Q(1,1) = 1/pi."""
    a = np.zeros((N, N))
    for (i, j), v in THESIS_A.items():
        a[i - 1, j - 1] = v
    b = np.zeros((N, M))
    b[6, 0] = b[7, 1] = 100.0
    q = np.zeros((N, N))
    q[0, 0] = 1.0 / math.pi
    # Well-scaled coordinates for the PBH check only: x0 = D^-1 x with D from balancing A.
    a0, d = sla.matrix_balance(a, permute=False, separate=True)
    d = d[0]
    return {"a": a, "b": b, "q": q, "a0": a0, "b0": b / d[:, None], "c0": np.eye(N)[[0], :] * d[None, :]}


def spectrum_block(rng: np.random.Generator) -> np.ndarray:
    """Quasi-upper-triangular T with eigenvalues from about -800 to +30."""
    n_unstable = int(rng.integers(1, 3))
    # Powers by Python's float ** (libm), not numpy's (whose SIMD kernels vary by CPU).
    unstable = [30.0 * 10.0 ** -float(x) for x in rng.uniform(0.0, 1.5, n_unstable)]
    # Stable magnitudes log-uniform in [0.5, 800], the fastest near -800.
    stable = [-800.0 * float(rng.uniform(0.9, 1.0))]
    stable += [-(10.0 ** float(x)) for x in rng.uniform(math.log10(0.5), math.log10(800.0), N - 1 - n_unstable)]
    diag = unstable + stable
    rng.shuffle(diag)
    t = np.triu(rng.standard_normal((N, N)) * 20.0, 1)
    np.fill_diagonal(t, diag)
    # Turn one pair of neighbouring stable reals into a complex pair.
    stable_at = [i for i in range(N - 1) if t[i, i] < 0 and t[i + 1, i + 1] < 0]
    if stable_at and rng.uniform() < 0.7:
        i = stable_at[int(rng.integers(len(stable_at)))]
        re = 0.5 * (t[i, i] + t[i + 1, i + 1])
        im = float(rng.uniform(1.0, 100.0))
        t[i, i] = t[i + 1, i + 1] = re
        beta = float(rng.uniform(0.5, 2.0))
        t[i, i + 1] = im * beta
        t[i + 1, i] = -im / beta
    return t


def draw(kind: str, rng: np.random.Generator) -> dict:
    """One candidate: A, B, Q and the well-scaled A0, B0, C0 (A = D^-1 A0 D) for the checks."""
    if kind == "generic":
        a = rng.standard_normal((N, N))
        b = rng.standard_normal((N, M))
        c = rng.standard_normal((N if rng.uniform() < 0.5 else 1, N))
        return {"a": a, "b": b, "q": matmul(c.T, c), "a0": a, "b0": b, "c0": c}
    d = np.array(SCALES)[rng.permutation(N)]
    u = random_orthogonal(rng, N)
    a0 = matmul(matmul(u, spectrum_block(rng)), u.T)
    a = a0 * d[None, :] / d[:, None]
    if rng.uniform() < 0.5:
        b0 = rng.standard_normal((N, M))
        b = b0 / d[:, None]
    else:
        rows = rng.choice(N, size=M, replace=False)
        b = np.zeros((N, M))
        b[rows, np.arange(M)] = 100.0 * rng.uniform(0.5, 1.5, M)
        b0 = b * d[:, None]
    if kind in ("rank1", "hard"):
        k = int(rng.integers(N))
        q = np.zeros((N, N))
        q[k, k] = 1.0 / math.pi
        c0 = np.eye(N)[[k], :] / d[k]
    elif rng.uniform() < 0.5:
        c = rng.standard_normal((N, N))
        q = matmul(c.T, c)
        c0 = c / d[None, :]
    else:
        c0 = rng.standard_normal((N, N))
        q0 = matmul(c0.T, c0)
        q = q0 * d[:, None] * d[None, :]
    return {"a": a, "b": b, "q": q, "a0": a0, "b0": b0, "c0": c0}


# --- Checks -----------------------------------------------------------------------------------


def pbh_margin(a0: np.ndarray, b0: np.ndarray, c0: np.ndarray) -> float:
    """Smallest relative PBH distance over the eigenvalues of A0 with Re >= 0."""
    norm = np.linalg.norm(a0)
    b = b0 * norm / np.linalg.norm(b0)
    c = c0 * norm / np.linalg.norm(c0)
    margin = math.inf
    for lam in np.linalg.eigvals(a0):
        if lam.real < 0:
            continue
        shifted = a0 - lam * np.eye(N)
        for pbh in (np.hstack([shifted, b]), np.vstack([shifted, c])):
            s = np.linalg.svd(pbh, compute_uv=False)
            margin = min(margin, s[-1] / s[0])
    return margin


def to_fractions(x: np.ndarray) -> list[list[Fraction]]:
    return [[Fraction(float(v)) for v in row] for row in x]


def frac_matmul(x: list[list[Fraction]], y: list[list[Fraction]]) -> list[list[Fraction]]:
    return [[sum((x[i][k] * y[k][j] for k in range(len(y))), Fraction(0)) for j in range(len(y[0]))]
            for i in range(len(x))]


def frac_inverse(x: list[list[Fraction]]) -> list[list[Fraction]]:
    """Gauss-Jordan inverse in exact arithmetic (x nonsingular)."""
    n = len(x)
    aug = [row[:] + [Fraction(int(i == j)) for j in range(n)] for i, row in enumerate(x)]
    for col in range(n):
        piv = next(i for i in range(col, n) if aug[i][col] != 0)
        aug[col], aug[piv] = aug[piv], aug[col]
        inv = 1 / aug[col][col]
        aug[col] = [v * inv for v in aug[col]]
        for i in range(n):
            if i != col and aug[i][col] != 0:
                f = aug[i][col]
                aug[i] = [v - f * w for v, w in zip(aug[i], aug[col])]
    return [row[n:] for row in aug]


def fnorm(x: list[list[Fraction]]) -> float:
    return math.sqrt(sum(float(v) ** 2 for row in x for v in row))


def exact_residual(a, b, q, r, p) -> tuple[np.ndarray, float]:
    """The residual of P in exact arithmetic (rounded), and its norm relative to the sum of
    the terms' norms, ||Q|| + 2 ||A^T P|| + ||P G P|| (Frobenius), as the Rust solver reports it."""
    fa, fb, fq, fp = map(to_fractions, (a, b, q, p))
    g = frac_matmul(frac_matmul(fb, frac_inverse(to_fractions(r))), [list(col) for col in zip(*fb)])
    atp = frac_matmul([list(col) for col in zip(*fa)], fp)
    pgp = frac_matmul(frac_matmul(fp, g), fp)
    res = [[atp[i][j] + atp[j][i] - pgp[i][j] + fq[i][j] for j in range(N)] for i in range(N)]
    scale = fnorm(fq) + 2.0 * fnorm(atp) + fnorm(pgp)
    return np.array([[float(v) for v in row] for row in res]), fnorm(res) / scale


def newton_step(a, b, q, r, p) -> tuple[np.ndarray, float]:
    """(dP, relative residual of P): one Newton (Kleinman) step from P with the exact residual,
    (A - G P)^T dP + dP (A - G P) = -Res(P). ||dP|| / ||P|| estimates P's forward error."""
    res, rel_res = exact_residual(a, b, q, r, p)
    closed = a - b @ np.linalg.solve(r, b.T @ p)
    return sla.solve_continuous_lyapunov(closed.T, -res), rel_res


def scipy_solution(case: dict, r: np.ndarray) -> tuple[str | None, dict]:
    """(reason to reject or None, scipy's symmetrised P and figures of merit)."""
    margin = pbh_margin(case["a0"], case["b0"], case["c0"])
    if margin < PBH_MARGIN:
        return "not stabilisable/detectable with margin", {}
    a, b, q = case["a"], case["b"], case["q"]
    try:
        p = sla.solve_continuous_are(a, b, q, r)
    except (np.linalg.LinAlgError, ValueError):
        return "scipy failed", {}
    if not np.all(np.isfinite(p)):
        return "scipy returned a non-finite P", {}
    # scipy does not symmetrise its P: keep the symmetric part, if the rest is negligible.
    if np.linalg.norm(p - p.T) > ERROR_LIMIT * np.linalg.norm(p):
        return "scipy's P too far from symmetric", {}
    p = 0.5 * (p + p.T)
    abscissa = max(np.linalg.eigvals(a - b @ np.linalg.solve(r, b.T @ p)).real)
    if abscissa >= 0:
        return "scipy's P is not stabilising", {}
    dp, rel_res = newton_step(a, b, q, r, p)
    merit = {"pbh": margin, "residual": rel_res, "error": np.linalg.norm(dp) / np.linalg.norm(p),
             "abscissa": abscissa, "p": p}
    return None, merit


def accept(kind: str, case: dict, r: np.ndarray) -> tuple[str | None, dict]:
    """(reason to reject or None, the case's reference P and figures of merit)."""
    reason, merit = scipy_solution(case, r)
    if reason is not None:
        return reason, merit
    if kind != "hard":
        if merit["residual"] > RESIDUAL_LIMIT:
            return "scipy's residual too large", merit
        if merit["error"] > ERROR_LIMIT:
            return "scipy's forward error too large", merit
        return None, merit
    if merit["error"] <= HARD_SCIPY_ERROR:
        return "scipy accurate", merit
    a, b, q = case["a"], case["b"], case["q"]
    p = merit["p"]
    for _ in range(6):
        dp, _ = newton_step(a, b, q, r, p)
        p = p + dp
        p = 0.5 * (p + p.T)
        if np.linalg.norm(dp) <= REFINED_ERROR * np.linalg.norm(p):
            break
    else:
        return "refinement did not converge", merit
    dp, rel_res = newton_step(a, b, q, r, p)
    error = np.linalg.norm(dp) / np.linalg.norm(p)
    if rel_res > 1e-14 or error > REFINED_ERROR:
        return "refinement not accurate", merit
    merit.update(p_scipy=merit["p"], p=p, scipy_error=merit["error"], residual=rel_res, error=error)
    return None, merit


def build() -> dict:
    rng = np.random.default_rng(SEED)
    cases, rejected, index = [], {}, 0
    for kind, count in COUNTS:
        for i in range(count):
            if kind == "thesis":
                r_scale = THESIS_R[i]
            else:
                r_scale = R_SWEEP[index % len(R_SWEEP)]
                index += 1
            r = r_scale * np.diag(R_BASE)
            for _ in range(MAX_DRAWS):
                case = thesis_system() if kind == "thesis" else draw(kind, rng)
                reason, merit = accept(kind, case, r)
                if reason is None:
                    break
                if kind == "thesis":
                    raise RuntimeError(f"thesis case with r = {r_scale}: {reason}")
                key = f"{kind}: {reason}"
                rejected[key] = rejected.get(key, 0) + 1
            else:
                raise RuntimeError(f"no acceptable {kind} case in {MAX_DRAWS} draws")
            entry = {
                "name": f"{kind}-{i}",
                "kind": kind,
                "reference": "scipy+newton" if kind == "hard" else "scipy",
                "r_scale": r_scale,
                "a": case["a"].tolist(),
                "b": case["b"].tolist(),
                "q": case["q"].tolist(),
                "r": r.tolist(),
                "p": merit["p"].tolist(),
            }
            note = ""
            if kind == "hard":
                entry["p_scipy"] = merit["p_scipy"].tolist()
                note = f", scipy's own error {merit['scipy_error']:.1e}"
            cases.append(entry)
            print(f"{entry['name']}: r = {r_scale:g}, |P| = {np.linalg.norm(merit['p']):.3e}, "
                  f"PBH margin {merit['pbh']:.1e}, residual {merit['residual']:.1e}, "
                  f"error estimate {merit['error']:.1e}{note}, closed-loop abscissa {merit['abscissa']:.3g}")
    return {
        "description": "CARE A^T P + P A - P B R^-1 B^T P + Q = 0: inputs and the stabilising P "
                       "(scipy.linalg.solve_continuous_are, checked; see make_care_cases.py)",
        "generator": "tests/python/make_care_cases.py",
        "seed": SEED,
        "numpy": np.__version__,
        "scipy": scipy.__version__,
        "openblas_coretype": OPENBLAS_CORETYPE,
        "limits": {"pbh_margin": PBH_MARGIN, "residual": RESIDUAL_LIMIT, "forward_error": ERROR_LIMIT,
                   "hard_scipy_error": HARD_SCIPY_ERROR, "refined_error": REFINED_ERROR},
        "rejected": dict(sorted(rejected.items())),
        "cases": cases,
    }


def write(data: dict, out: Path) -> None:
    """One line per case (matrices row by row), so diffs stay readable."""
    head = {k: v for k, v in data.items() if k != "cases"}
    lines = [json.dumps(case, separators=(",", ":")) for case in data["cases"]]
    text = json.dumps(head, indent=1)[:-2] + ',\n "cases": [\n  ' + ",\n  ".join(lines) + "\n ]\n}\n"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help=f"output file (default {DEFAULT_OUT})")
    args = parser.parse_args()
    write(build(), args.out)


if __name__ == "__main__":
    main()
