"""The largest stable feedback delay of ``cargo xtask delay-margins`` (``control::delay``),
checked against two models of its own:

1. the sampled loop lifted on past states [z_n, …, z_{n−L}] (the Rust side lifts on pending
   feedbacks), Φ and Γ from ``scipy.linalg.expm``, K from scipy's CARE for the A, B, Q of
   ``cargo xtask linearization``: stable just below each Rust margin and unstable just above;
2. the continuous loop with each input channel's delay e^{−sd} replaced by its (p, p) Padé
   approximant: its margin, less the h/2 the zero-order hold adds, is the sampled margin up to
   the hold's gain drop and aliasing.

The Padé machinery itself is checked on ż = u, u = −κ z(t − d), stable iff κ d < π/2.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from scipy.linalg import expm, solve_continuous_are
from scipy.signal import tf2ss

import reference_model as rm
from conftest import _run_cargo

STEP = 1e-3
R_VALUES = (0.001, 0.01, 0.1, 1.0)
#: Above every margin but muscle_length's at r = 1 (0.45 s), whose 450-sample scan would take
#: minutes; that one must come back as "stable up to MAX_DELAY".
MAX_DELAY = 0.15
#: The thesis's R1, R2: R = r·diag(R1, R2).
MUSCLE_WEIGHTS = np.diag([100.0, 150.0])
PADE_ORDER = 8
#: Grid of the scan for the continuous loop's first crossing, s.
PADE_SCAN = 5e-4


@pytest.fixture(scope="module")
def rust_margins(tmp_path_factory) -> dict:
    out = tmp_path_factory.mktemp("delay_margins") / "margins.json"
    r_args = [str(r) for r in R_VALUES]
    _run_cargo(["cargo", "xtask", "delay-margins", "--step", str(STEP), "--max-delay", str(MAX_DELAY), "--r", *r_args, "--out", str(out)])
    return json.loads(out.read_text())


def lqr_gain(a, b, q, r):
    """K = R⁻¹BᵀP from scipy's CARE on states scaled to size one (as in test_sweep)."""
    d = np.diag([1.0, 1.0, rm.BICEPS.max_force, rm.TRICEPS.max_force, rm.BICEPS.max_velocity, rm.TRICEPS.max_velocity, 1.0, 1.0])
    weights = r * MUSCLE_WEIGHTS
    a_s, b_s = np.linalg.solve(d, a @ d), np.linalg.solve(d, b)
    p = solve_continuous_are(a_s, b_s, d @ q @ d, weights)
    return np.linalg.solve(weights, b_s.T @ p) @ np.linalg.inv(d)


def discretize(a, b, h):
    """Φ = e^{Ah}, Γ = ∫₀ʰ e^{As} ds B."""
    n, m = b.shape
    block = np.zeros((n + m, n + m))
    block[:n, :n], block[:n, n:] = a * h, b * h
    e = expm(block)
    return e[:n, :n], e[:n, n:]


def past_state_lift(phi, gamma, gain, samples):
    """z_{n+1} = Φ z_n − Γ K ((1 − f) z_{n−k} + f z_{n−k−1}) on [z_n, …, z_{n−L}]."""
    k = math.floor(samples)
    f = samples - k
    stored = k + (f > 0)
    n = phi.shape[0]
    lifted = np.zeros((n * (stored + 1), n * (stored + 1)))
    lifted[:n, :n] = phi
    for j, weight in ((k, 1.0 - f), (k + 1, f)):
        if weight > 0:
            lifted[:n, n * j : n * (j + 1)] -= weight * gamma @ gain
    for j in range(stored):
        lifted[n * (j + 1) : n * (j + 2), n * j : n * (j + 1)] = np.eye(n)
    return lifted


def spectral_radius(m):
    return np.abs(np.linalg.eigvals(m)).max()


def pade_delay(order, d):
    """A state-space realisation of the (order, order) Padé approximant of e^{−sd}."""
    c = [math.factorial(2 * order - j) * math.factorial(order) / (math.factorial(2 * order) * math.factorial(j) * math.factorial(order - j)) for j in range(order + 1)]
    # In σ = s d; then (σI − A)⁻¹ = d (sI − A/d)⁻¹ gives A/d, B/d.
    a, b, cc, dd = tf2ss([c[j] * (-1) ** j for j in reversed(range(order + 1))], [c[j] for j in reversed(range(order + 1))])
    return a / d, b / d, cc, dd


def pade_abscissa(a, b, gain, d, order):
    """Largest real part of the eigenvalues of ż = A z + B u, u = Padé-delayed(−K z)."""
    ad, bd, cd, dd = (np.kron(np.eye(gain.shape[0]), x) for x in pade_delay(order, d))
    loop = np.block([[a - b @ dd @ gain, b @ cd], [-bd @ gain, ad]])
    return np.linalg.eigvals(loop).real.max()


def pade_margin(a, b, gain, order, d_max):
    """The first d ≤ d_max where the Padé loop's abscissa reaches 0 (scan, then bisection)."""
    stable = lambda d: pade_abscissa(a, b, gain, d, order) < 0  # noqa: E731
    good = 0.0
    while good < d_max:
        bad = min(good + PADE_SCAN, d_max)
        if not stable(bad):
            break
        good = bad
    else:
        return d_max
    while bad - good > 1e-12:
        middle = 0.5 * (good + bad)
        good, bad = (middle, bad) if stable(middle) else (good, middle)
    return good


def test_the_pade_loop_recovers_the_integrator_delay_margin():
    # ż = u, u = −κ z(t − d): stable iff κ d < π/2 (the crossing at ω = κ, phase π/2).
    kappa = 2.0
    a, b, gain = np.zeros((1, 1)), np.ones((1, 1)), np.array([[kappa]])
    # The approximant's phase error at ωd = π/2 falls fast with the order: measured 1.4e-6
    # relative for order 4, 4e-11 for 6, 8e-13 for 8.
    for order, tolerance in ((PADE_ORDER - 2, 1e-9), (PADE_ORDER, 1e-11)):
        d = pade_margin(a, b, gain, order, 2.0)
        assert abs(d - math.pi / (2 * kappa)) < tolerance * math.pi / (2 * kappa), (order, d)


def designs(rust_linearization):
    a, b = np.array(rust_linearization["A"]), np.array(rust_linearization["B"])
    for strategy, entry in rust_linearization["strategies"].items():
        for r in R_VALUES:
            yield strategy, r, a, b, lqr_gain(a, b, np.array(entry["Q"]), r)


def margins_by_design(rust_margins):
    assert rust_margins["step"] == STEP and rust_margins["max_delay"] == MAX_DELAY
    return {(m["strategy"], m["r"]): m["largest_stable_delay"] for m in rust_margins["margins"]}


@pytest.mark.rust
def test_the_rust_margins_are_the_edge_of_the_past_state_lift(rust_linearization, rust_margins):
    margins = margins_by_design(rust_margins)
    # The Rust edge is bisected to 1e-9 steps and its K agrees with scipy's to 1e-7 (test_sweep),
    # which moves the margin by about as much relatively; 1e-5 either side moves the radius by
    # 5e-8 or more (measured), far above the eigenvalues' rounding.
    delta = 1e-5
    for strategy, r, a, b, gain in designs(rust_linearization):
        phi, gamma = discretize(a, b, STEP)
        d = margins[(strategy, r)]
        assert d is not None, (strategy, r)
        inside = spectral_radius(past_state_lift(phi, gamma, gain, d * (1 - delta) / STEP))
        assert inside < 1, (strategy, r, d, inside)
        if d < MAX_DELAY:
            outside = spectral_radius(past_state_lift(phi, gamma, gain, d * (1 + delta) / STEP))
            assert outside > 1, (strategy, r, d, outside)


@pytest.mark.rust
def test_the_rust_margins_are_the_pade_margins_less_half_a_step(rust_linearization, rust_margins):
    margins = margins_by_design(rust_margins)
    worst = 0.0
    for strategy, r, a, b, gain in designs(rust_linearization):
        continuous = pade_margin(a, b, gain, PADE_ORDER, MAX_DELAY + STEP)
        # The order is not what limits the comparison: two orders less gives the same margin.
        lower = pade_margin(a, b, gain, PADE_ORDER - 2, MAX_DELAY + STEP)
        assert abs(continuous - lower) < 1e-6, (strategy, r, continuous, lower)
        d = margins[(strategy, r)]
        if d == MAX_DELAY:
            assert continuous - STEP / 2 > MAX_DELAY, (strategy, r, continuous)
            continue
        # The hold is a delay of h/2 to first order; beyond it, its gain drop
        # sinc(ωh/2) and the aliasing: measured 0.045 h at full_state, r = 0.001 (3.5 ms),
        # under 0.015 h for the others.
        error = continuous - STEP / 2 - d
        worst = max(worst, abs(error))
        assert abs(error) < 0.1 * STEP, (strategy, r, d, continuous)
    print(f"sampled margin vs Padé − h/2: max |Δ| = {worst * 1e6:.1f} µs")
