"""The reflex-delay study (issue 16, item 4): how large a `feedback_delay` each LQR strategy
survives in the closed loop of forearm_plant.fmu and forearm_lqr.fmu, against the linear
prediction (``cargo xtask delay-margins``), and designs that hold the posture with 50 ms.

Usage: delay_study.py PLANT_FMU LQR_FMU --linearization LIN.json --margins MARGINS.json
[--margins-2ms MARGINS2.json] [--figure-dir DIR] [--out RESULTS.json] prints the markdown
tables of docs/control.md ("Reflex delay"). LIN.json is ``cargo xtask linearization``'s (A, B at the
nominal operating point θ = 0), MARGINS.json ``cargo xtask delay-margins``'s.

The master (``closed_loop``) is the one of reaching.py: every communication point t_k = k h
it reads the plant's y1 … y8, sets them on the controller, reads u1, u2, sets them on the
plant and steps both. The plant starts at x_op + s·z0 (the thesis's perturbation z0, scaled
by s), ``initialization = explicit``.

**Returns.** A run returns (``returns``) when it completes without an FMU error, ends
bounded, and its angle error e = θ − θ_op converges: the peaks of |e| over consecutive
WINDOWs of the last FIT s fall at a fitted exponential rate faster than MIN_RATE (over the
whole fit and over its second half), or have reached the numerical floor. A band on |e| at
the end is no test of stability: just past its margin the loop does not diverge but rings in
a limit cycle (the excitations clamp at 0), of 8e-4 rad at full_state r = 0.01 and 10 ms,
inside 2 % of 0.2 rad, and just inside its margin it decays with time constants of 1 to
245 s (the lifted loop's slowest mode at the last whole step below each margin), which no run
of reasonable length settles. The rate resolves what a band cannot; a delay whose slowest
mode decays slower than 1/MIN_RATE = 200 s is counted as not returning.
``measured_margin`` bisects on whole steps for the largest delay
that returns.

The linear side (``LinearLoop``): Φ, Γ of the zero-order-hold discretisation of A, B and the
FMU's own gain K; the lifted loop's spectral radius (the Rust prediction's, for the plot),
and the same sampled loop simulated with and without the clamp of u to [u_min, u_max], to
tell the clamp's effect on the margin from the plant's nonlinearity. ``delay_aware_lqr`` is
a discrete LQR on the system lifted over the delay (linear model only; the FMU does not
implement it).
"""

from __future__ import annotations

import argparse
import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.linalg import expm, solve_discrete_are

from reaching import Slave

STEP = 1e-3
STRATEGIES = ("joint_position", "muscle_length", "full_state")
R_VALUES = (0.001, 0.01, 0.1, 1.0)
#: The thesis's perturbation of the state [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] from x_op.
Z0 = np.array([0.2, 0.0, 30.0, 30.0, 0.0, 0.0, 0.2, 0.0])
INITIAL_STATE = [
    "initial.elbow.angle",
    "initial.elbow.velocity",
    "initial.biceps.tendon_force",
    "initial.triceps.tendon_force",
    "initial.biceps.fiber_velocity",
    "initial.triceps.fiber_velocity",
    "initial.biceps.activation",
    "initial.triceps.activation",
]
SIGNALS = [f"y{k}" for k in range(1, 9)]
EXCITATIONS = ["u1", "u2"]
#: The settling band: 2 % of z0's angle, times the perturbation's scale.
BAND = 0.02 * Z0[0]
#: The run's length, the envelope's window (longer than the slowest oscillation near a
#: margin, 0.56 s) and the span at the end over which its rate is fitted, in s.
DURATION = 8.0
WINDOW = 0.8
FIT = 4.8
#: An envelope shrinking slower than this (1/s, a time constant of 200 s) counts as not
#: returning: a limit cycle's envelope rate is 0.
MIN_RATE = 5e-3
#: An error this small (rad) has converged: the loop's numerical floor is ~1e-9 rad.
FLOOR = 1e-7
#: The largest delay the controller takes (its parameter's max), s.
MAX_DELAY = 0.2


def gain_names(n: int = 8, m: int = 2) -> list[str]:
    return [f"K[{i},{k}]" for i in range(1, m + 1) for k in range(1, n + 1)]


@dataclass
class Run:
    """One closed-loop run: time, angle error θ − θ_op, excitations; ``failed`` the FMU error
    that ended it early, if any."""

    time: np.ndarray
    error: np.ndarray
    excitations: np.ndarray
    theta_op: float
    failed: str | None = None


def closed_loop(
    plant_path: str,
    lqr_path: str,
    controller: dict,
    scale: float = 1.0,
    duration: float = DURATION,
    step: float = STEP,
    plant: dict | None = None,
) -> Run:
    """The FMU closed loop from x_op + scale·z0 with the controller parameters ``controller``
    (strategy, r, feedback_delay, predictor, …) and plant parameters ``plant``."""
    lqr = Slave(lqr_path, "lqr")
    lqr.set(controller)
    lqr.initialize(duration)
    x_op = np.array(lqr.get_floats(lqr.variables.vrs([f"x_op[{k}]" for k in range(1, 9)])))
    x0 = x_op + scale * Z0
    body = Slave(plant_path, "plant")
    body.set({"initialization": "explicit", **dict(zip(INITIAL_STATE, x0)), **(plant or {})})
    body.initialize(duration)
    y_out, u_in = body.variables.vrs(SIGNALS), body.variables.vrs(EXCITATIONS)
    y_in, u_out = lqr.variables.vrs(SIGNALS), lqr.variables.vrs(EXCITATIONS)
    angle = body.variables.vrs(["elbow.angle"])
    steps = round(duration / step)
    angles, excitations, failed = [], [], None
    for k in range(steps + 1):
        t = k * step
        lqr.set_floats(y_in, body.get_floats(y_out))
        u = lqr.get_floats(u_out)
        angles.append(body.get_floats(angle)[0])
        excitations.append(u)
        if k == steps:
            break
        try:
            body.set_floats(u_in, u)
            body.fmu.doStep(t, step)
            lqr.fmu.doStep(t, step)
        except Exception as error:  # fmpy raises on an FMU's Error status
            failed = f"t = {t:.3f} s: {error}"
            break
    body.free()
    lqr.free()
    error = np.array(angles) - x_op[0]
    return Run(step * np.arange(len(angles)), error, np.array(excitations), x_op[0], failed)


def returns(run: Run, scale: float = 1.0) -> bool:
    """Whether the run converges to the posture (the module's doc): no FMU error, bounded by
    the initial 0.2·scale rad at the end, and its envelope at the numerical floor or
    shrinking at a rate faster than MIN_RATE both over the fit and over its second half."""
    if run.failed is not None or not np.all(np.isfinite(run.error)):
        return False
    peaks = envelope(run)
    if peaks[-1] >= scale * Z0[0]:
        return False
    if peaks[-1] < FLOOR:
        return True
    return rate(peaks) < -MIN_RATE and rate(peaks[len(peaks) // 2 :]) < -MIN_RATE


def envelope(run: Run) -> np.ndarray:
    """The peaks of |θ − θ_op| over consecutive WINDOWs of the run's last FIT seconds."""
    n = round(WINDOW / (run.time[1] - run.time[0]))
    count = round(FIT / WINDOW)
    tail = np.abs(run.error[len(run.error) - 1 - n * count : -1])
    return tail.reshape(count, n).max(axis=1)


def rate(peaks: np.ndarray) -> float:
    """The least-squares slope of log peaks against time, 1/s (the envelope's growth rate)."""
    t = WINDOW * np.arange(len(peaks))
    return float(np.polyfit(t, np.log(np.maximum(peaks, 1e-300)), 1)[0])


def measured_margin(stable_at, step: float = STEP, max_delay: float = MAX_DELAY) -> float | None:
    """The largest delay k·step ≤ max_delay (k whole) with ``stable_at(k·step)``, by bisection
    on k between 0 (must be stable) and the first unstable k (taken to stay unstable);
    None if unstable at 0."""
    if not stable_at(0.0):
        return None
    top = math.floor(max_delay / step + 1e-9)
    if stable_at(top * step):
        return top * step
    good, bad = 0, top
    while bad - good > 1:
        middle = (good + bad) // 2
        good, bad = (middle, bad) if stable_at(middle * step) else (good, middle)
    return good * step


def fmu_margin(plant_path, lqr_path, strategy, r, scale=1.0, step=STEP, **kw) -> float | None:
    def stable_at(delay):
        parameters = {"strategy": strategy, "r": r, "feedback_delay": delay}
        return returns(closed_loop(plant_path, lqr_path, parameters, scale, step=step, **kw), scale)

    return measured_margin(stable_at, step)


def read_design(lqr_path: str, controller: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray, dict]:
    """The FMU's gain K (2 × 8), x_op, u_op and u limits for the parameters ``controller``."""
    lqr = Slave(lqr_path, "lqr")
    lqr.set(controller)
    lqr.initialize(1.0)
    get = lambda names: np.array(lqr.get_floats(lqr.variables.vrs(names)))  # noqa: E731
    gain = get(gain_names()).reshape(2, 8)
    x_op, u_op = get([f"x_op[{k}]" for k in range(1, 9)]), get(["u_op[1]", "u_op[2]"])
    limits = dict(zip(("u_min", "u_max"), get(["u_min", "u_max"])))
    lqr.free()
    return gain, x_op, u_op, limits


def discretize(a: np.ndarray, b: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray]:
    """Φ = e^{Ah}, Γ = ∫₀ʰ e^{As} ds B (Van Loan's block exponential)."""
    n, m = b.shape
    block = np.zeros((n + m, n + m))
    block[:n, :n], block[:n, n:] = a * h, b * h
    e = expm(block)
    return e[:n, :n], e[:n, n:]


class LinearLoop:
    """The sampled linear loop z_{n+1} = Φ z_n + Γ v_n, v_n = −K ẑ_{n−d} (d in samples,
    interpolated as the FMU does), around x_op, u_op."""

    def __init__(self, a, b, gain, x_op, u_op, limits, step=STEP):
        self.phi, self.gamma = discretize(np.asarray(a), np.asarray(b), step)
        self.gain, self.x_op, self.u_op, self.limits, self.step = gain, x_op, u_op, limits, step

    def lifted(self, samples: float) -> np.ndarray:
        """The loop on [z_n, w_{n−1}, …, w_{n−L}], w_j = −K z_j (as control::delay)."""
        n, m = self.gamma.shape
        whole = math.floor(samples)
        fraction = samples - whole
        stored = whole + (fraction > 0)
        size = n + m * stored
        loop = np.zeros((size, size))
        loop[:n, :n] = self.phi
        for j, weight in ((whole, 1.0 - fraction), (whole + 1, fraction)):
            if weight == 0.0:
                continue
            if j == 0:
                loop[:n, :n] -= weight * self.gamma @ self.gain
            else:
                loop[:n, n + m * (j - 1) : n + m * j] += weight * self.gamma
        if stored:
            loop[n : n + m, :n] = -self.gain
            for j in range(1, stored):
                loop[n + m * j : n + m * (j + 1), n + m * (j - 1) : n + m * j] = np.eye(m)
        return loop

    def radius(self, delay: float) -> float:
        return float(np.abs(np.linalg.eigvals(self.lifted(delay / self.step))).max())

    def simulate(self, delay: float, scale: float = 1.0, duration: float = DURATION, clamp: bool = True, law=None) -> Run:
        """The linear loop from scale·z0, u clamped to the limits or not. The law is −K on the
        signals of ``delay`` ago, interpolated between samples as the FMU does, the signals
        before t = 0 being those at 0 (the FMU's convention); or ``law(past_z, past_v)`` with
        the states z_0 … z_n and the applied deviations v_0 … v_{n−1} so far."""
        samples = delay / self.step
        whole = math.floor(samples + 1e-9)
        fraction = max(samples - whole, 0.0)
        steps = round(duration / self.step)
        z = np.zeros((steps + 1, 8))
        z[0] = scale * Z0
        u = np.zeros((steps + 1, 2))
        for n in range(steps + 1):
            if law is None:
                seen = (1 - fraction) * z[max(n - whole, 0)] + fraction * z[max(n - whole - 1, 0)]
                v = -self.gain @ seen
            else:
                v = law(z[: n + 1], u[:n] - self.u_op)
            u[n] = self.u_op + v
            if clamp:
                u[n] = np.clip(u[n], self.limits["u_min"], self.limits["u_max"])
            if not np.isfinite(z[n]).all() or abs(z[n, 0]) > 1e3:
                return Run(self.step * np.arange(n + 1), z[: n + 1, 0], u[: n + 1], self.x_op[0], "diverged")
            if n < steps:
                z[n + 1] = self.phi @ z[n] + self.gamma @ (u[n] - self.u_op)
        return Run(self.step * np.arange(steps + 1), z[:, 0], u, self.x_op[0])

    def margin(self, scale: float = 1.0, clamp: bool = True) -> float | None:
        """The largest whole-step delay at which the simulated loop returns (``returns``)."""
        return measured_margin(lambda d: returns(self.simulate(d, scale, clamp=clamp), scale), self.step)

    def predicted_margin(self, max_delay: float = MAX_DELAY) -> float | None:
        """The first crossing of ρ = 1 (as control::delay::largest_stable_delay): whole steps,
        then bisection on the fraction to 1e-6 of a step."""
        if self.radius(0.0) >= 1:
            return None
        good, last = 0.0, max_delay / self.step
        while True:
            bad = min(good + 1.0, last)
            if bad <= good:
                return max_delay
            if self.radius(bad * self.step) >= 1:
                break
            good = bad
        while bad - good > 1e-6:
            middle = 0.5 * (good + bad)
            good, bad = (middle, bad) if self.radius(middle * self.step) < 1 else (good, middle)
        return good * self.step


def delay_aware_lqr(a, b, q, r_weight, delay: float, step: float = STEP):
    """The discrete LQR on the loop lifted over a whole-step feedback delay of k samples: the
    state s_n = [z_{n−k}, v_{n−k}, …, v_{n−1}] (size N + M·k) is what a controller that sees
    the signals k steps late knows (the delayed state and the excitations it sent since), and
    moves as s_{n+1} = [Φ z_{n−k} + Γ v_{n−k}, v_{n−k+1}, …, v_n]. Cost Σ (z'Q z + v'R v) h
    on the sampled loop, R = r_weight. Returns the gain G (v_n = −G s_n) and the lifted A, B.
    Linear model only: the FMU does not implement it."""
    phi, gamma = discretize(np.asarray(a), np.asarray(b), step)
    n, m = gamma.shape
    k = round(delay / step)
    size = n + m * k
    big_a = np.zeros((size, size))
    big_b = np.zeros((size, m))
    big_a[:n, :n] = phi
    if k == 0:
        big_b[:n] = gamma
    else:
        big_a[:n, n : n + m] = gamma
        for j in range(k - 1):
            big_a[n + m * j : n + m * (j + 1), n + m * (j + 1) : n + m * (j + 2)] = np.eye(m)
        big_b[n + m * (k - 1) :] = np.eye(m)
    big_q = np.zeros((size, size))
    big_q[:n, :n] = np.asarray(q) * step
    weight = np.asarray(r_weight) * step
    # On states of unit size (tendon forces are ~1e2 N), for the conditioning of the DARE.
    d = np.diag(np.concatenate([nominal_scales(), np.ones(m * k)]))
    a_s, b_s = np.linalg.solve(d, big_a @ d), np.linalg.solve(d, big_b)
    p = solve_discrete_are(a_s, b_s, d @ big_q @ d, weight)
    g = np.linalg.solve(weight + b_s.T @ p @ b_s, b_s.T @ p @ a_s) @ np.linalg.inv(d)
    return g, big_a, big_b


def nominal_scales() -> np.ndarray:
    """Sizes of the state's components (rad, rad/s, N, N, m/s, m/s, 1, 1), for conditioning."""
    return np.array([1.0, 1.0, 1e3, 1e3, 1.0, 1.0, 1.0, 1.0])
def nominal_scales() -> np.ndarray:
    """Sizes of the state's components (rad, rad/s, N, N, m/s, m/s, 1, 1), for conditioning."""
    return np.array([1.0, 1.0, 1e3, 1e3, 1.0, 1.0, 1.0, 1.0])


def metrics(run: Run, scale: float = 1.0) -> dict:
    """Settling time into the 2 % band (s, None if it leaves the band at the end or does not
    return), peak excitation, overshoot (the largest swing past θ_op, % of the initial
    0.2·scale rad), final error (°), whether the run returns to θ_op and whether it converges
    to a posture at all (``returns`` of the error about its final value: a load the controller
    does not know of leaves an offset)."""
    outside = np.nonzero(np.abs(run.error) >= BAND * scale)[0]
    settled = outside.size == 0 or outside[-1] < len(run.error) - 1
    settling = None if not settled else (run.time[outside[-1] + 1] if outside.size else 0.0)
    return {
        "settling": None if run.failed or settling is None or not returns(run, scale) else float(settling),
        "peak_u": float(run.excitations.max()),
        "overshoot": float(max(0.0, -run.error.min()) / (scale * Z0[0]) * 100),
        "final": float(math.degrees(abs(run.error[-1]))),
        "returns": bool(returns(run, scale)),
        "converges": bool(returns(Run(run.time, run.error - run.error[-1], run.excitations, run.theta_op, run.failed), scale)),
        "failed": run.failed,
    }


class Study:
    """The study's inputs: the two FMUs and the linear model A, B, Q of
    ``cargo xtask linearization``."""

    def __init__(self, plant_path: str, lqr_path: str, linearization: dict):
        self.plant, self.lqr = plant_path, lqr_path
        self.a, self.b = np.array(linearization["A"]), np.array(linearization["B"])
        self.q = {s: np.array(e["Q"]) for s, e in linearization["strategies"].items()}

    def linear(self, strategy: str, r: float, step: float = STEP) -> LinearLoop:
        gain, x_op, u_op, limits = read_design(self.lqr, {"strategy": strategy, "r": r})
        return LinearLoop(self.a, self.b, gain, x_op, u_op, limits, step)

    def run(self, controller: dict, scale: float = 1.0, **kw) -> Run:
        return closed_loop(self.plant, self.lqr, controller, scale, **kw)

    def fmu_margin(self, strategy: str, r: float, scale: float = 1.0, step: float = STEP) -> float | None:
        return fmu_margin(self.plant, self.lqr, strategy, r, scale, step)

    def fractional_edge(self, strategy: str, r: float, whole: float, step: float = STEP, resolution: float = 5e-5) -> float:
        """The largest delay in [whole, whole + step] at which the FMU loop from 0.1·z0 returns,
        by bisection to ``resolution`` (whole returns, whole + step does not)."""
        good, bad = whole, whole + step
        while bad - good > resolution:
            middle = 0.5 * (good + bad)
            run = self.run({"strategy": strategy, "r": r, "feedback_delay": middle}, 0.1, step=step)
            good, bad = (middle, bad) if returns(run, 0.1) else (good, middle)
        return good

    def smallest_r(self, strategy: str, delay: float, low: float = 1e-3, high: float = 1e3) -> float:
        """The smallest r (to 1 % on a log scale) whose predicted margin is at least ``delay``."""
        ok = lambda r: (self.linear(strategy, r).predicted_margin(delay) or 0) >= delay  # noqa: E731
        if not ok(high):
            raise ValueError(f"{strategy}: no r up to {high} gives a margin of {delay} s")
        while math.log10(high / low) > 0.004:
            middle = math.sqrt(low * high)
            low, high = (low, middle) if ok(middle) else (middle, high)
        return high


#: The perturbation's scales of the measured margins: z0, 0.1·z0, and 0.001·z0, at which the
#: biceps' excitation no longer clamps (its holding value is 0.006, the triceps' 0).
SCALES = (1.0, 0.1, 0.001)


def margin_table(study: Study, rust: dict) -> list[dict]:
    """Per strategy and r: the Rust prediction, this module's lift on the FMU's gain, the
    linear loop simulated without the clamp (a check of ``returns``: it must find the
    prediction's whole steps), the linear loop with the clamp and the FMU loop from each of
    SCALES · z0."""
    predicted = {(m["strategy"], m["r"]): m["largest_stable_delay"] for m in rust["margins"]}
    rows = []
    for strategy in STRATEGIES:
        for r in R_VALUES:
            linear = study.linear(strategy, r)
            row = {
                "strategy": strategy,
                "r": r,
                "rust": predicted[(strategy, r)],
                "lift": linear.predicted_margin(),
                "unclamped": linear.margin(1.0, clamp=False),
            }
            for scale in SCALES:
                row[f"clamped {scale:g}"] = linear.margin(scale)
                row[f"fmu {scale:g}"] = study.fmu_margin(strategy, r, scale)
            rows.append(row)
            print(rows[-1], flush=True)
    return rows


def ms(value: float | None, digits: int = 1) -> str:
    if value is None:
        return "—"
    text = f"{value * 1e3:.{digits}f}"
    return f"≥ {text}" if value >= MAX_DELAY - 1e-12 else text


def margin_markdown(rows: list[dict]) -> str:
    scales = " / ".join(f"{s:g}·z0" for s in SCALES)
    lines = [
        f"| strategy | r | predicted (ms) | linear loop, no clamp | linear + clamp: {scales} | FMU: {scales} |",
        "|---|---|---|---|---|---|",
    ]
    for row in rows:
        clamped = " / ".join(ms(row[f"clamped {s:g}"], 0) for s in SCALES)
        fmu = " / ".join(ms(row[f"fmu {s:g}"], 0) for s in SCALES)
        lines.append(f"| {row['strategy']} | {row['r']:g} | {ms(row['rust'], 2)} | {ms(row['unclamped'], 0)} | {clamped} | {fmu} |")
    return "\n".join(lines)


#: The delay of the 50 ms designs and the safety factor on the gain reduction's margin.
DESIGN_DELAY = 0.05
SAFETY = 1.5
#: The model mismatch of the predictor's check: the plant's forearm 20 % heavier.
MASS_FACTOR = 1.2


def designs_at_delay(study: Study, delay: float = DESIGN_DELAY, r_nominal: float = 0.01) -> list[dict]:
    """The 50 ms designs in the FMU loop from z0: the predictor on each strategy at r_nominal
    (nominal plant and a forearm MASS_FACTOR heavier than the controller's model), the gain
    reduction (the smallest r whose predicted margin is SAFETY · delay), and each strategy's
    r_nominal without either, for contrast."""
    mass = study_start(study.plant, "forearm.mass")
    heavy = {"forearm.mass": MASS_FACTOR * mass}
    rows = []

    def add(name, strategy, controller, plant=None):
        run = study.run({"strategy": strategy, "feedback_delay": delay, **controller}, plant=plant)
        rows.append({"design": name, "strategy": strategy, **controller, "plant": plant or {}, **metrics(run), "run": run})
        print({k: v for k, v in rows[-1].items() if k != "run"}, flush=True)

    for strategy in STRATEGIES:
        add("none", strategy, {"r": r_nominal})
        add("predictor", strategy, {"r": r_nominal, "predictor": True})
        add(f"predictor, forearm mass ×{MASS_FACTOR:g}", strategy, {"r": r_nominal, "predictor": True}, heavy)
        add(
            f"predictor + integral action, forearm mass ×{MASS_FACTOR:g}",
            strategy,
            {"r": r_nominal, "predictor": True, "integral_action": True},
            heavy,
        )
        r = study.smallest_r(strategy, SAFETY * delay)
        add(f"gain reduction (margin ≥ {SAFETY:g} × {delay * 1e3:g} ms)", strategy, {"r": r})
        add(f"gain reduction, forearm mass ×{MASS_FACTOR:g}", strategy, {"r": r}, heavy)
    return rows


def study_start(path: str, name: str) -> float:
    from fmpy import read_model_description

    variable = next(v for v in read_model_description(path).modelVariables if v.name == name)
    return float(variable.start)


def design_markdown(rows: list[dict]) -> str:
    lines = [
        "| strategy | design | r | settling (s) | peak u | overshoot (%) | final error (°) | converges |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for row in rows:
        settling = "does not return" if row["settling"] is None else f"{row['settling']:.2f}"
        lines.append(
            f"| {row['strategy']} | {row['design']} | {row['r']:.3g} | {settling} | {row['peak_u']:.3f} | "
            f"{row['overshoot']:.1f} | {row['final']:.2g} | {'yes' if row['converges'] else 'no'} |"
        )
    return "\n".join(lines)


def delay_aware(study: Study, strategy: str = "full_state", r: float = 0.01, delay: float = DESIGN_DELAY) -> dict:
    """The delay-aware LQR on the linear model (``delay_aware_lqr``) against the FMU's
    continuous gain with an exact predictor on the same linear model, both from z0 with the
    clamp: their runs, metrics, the lifted loop's spectral radius, and how far the lifted gain
    is from the delay-free discrete LQR's applied to the predicted state."""
    linear = study.linear(strategy, r)
    weight = r * np.diag([100.0, 150.0])
    gain, big_a, big_b = delay_aware_lqr(study.a, study.b, study.q[strategy], weight, delay)
    k = round(delay / STEP)
    radius = float(np.abs(np.linalg.eigvals(big_a - big_b @ gain)).max())

    def lifted_law(z, v):
        n = len(z) - 1
        past = [v[j] if j >= 0 else np.zeros(2) for j in range(n - k, n)]
        return -gain @ np.concatenate([z[max(n - k, 0)], *past])

    def predictor_law(z, v):
        n = len(z) - 1
        x = z[max(n - k, 0)]
        for j in range(n - k, n):
            x = linear.phi @ x + linear.gamma @ (v[j] if j >= 0 else np.zeros(2))
        return -linear.gain @ x

    runs = {
        "delay-aware LQR (linear model)": linear.simulate(0.0, law=lifted_law),
        "predictor + K (linear model)": linear.simulate(0.0, law=predictor_law),
    }
    # The delay-free DARE gain applied to the exactly predicted state is the same law.
    free, _, _ = delay_aware_lqr(study.a, study.b, study.q[strategy], weight, 0.0)
    phi, gamma = linear.phi, linear.gamma
    expected = np.hstack([free @ np.linalg.matrix_power(phi, k)] + [free @ np.linalg.matrix_power(phi, k - 1 - j) @ gamma for j in range(k)])
    return {
        "radius": radius,
        "gain": gain,
        "equivalence": float(np.abs(gain - expected).max() / np.abs(expected).max()),
        "discrete_vs_continuous": float(np.abs(free - linear.gain).max() / np.abs(linear.gain).max()),
        "runs": runs,
        "metrics": {name: metrics(run) for name, run in runs.items()},
    }


COLOURS = {"joint_position": "tab:blue", "muscle_length": "tab:orange", "full_state": "tab:green"}


def radius_curves(study: Study, r: float = 0.01, max_delay: float = 0.1, points: int = 201) -> dict:
    """The lifted loop's spectral radius against the delay, per strategy at r."""
    delays = np.linspace(0.0, max_delay, points)
    loops = {s: study.linear(s, r) for s in STRATEGIES}
    return {s: (delays, np.array([loop.radius(d) for d in delays])) for s, loop in loops.items()}


def margin_plot(curves: dict, rows: list[dict], r: float, path: Path) -> None:
    """Left: ρ(delay) per strategy at r with the FMU margins marked; right: margin against r,
    predicted (line) and measured (points)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 4.5))
    for strategy, (delays, radius) in curves.items():
        colour = COLOURS[strategy]
        left.plot(delays * 1e3, radius, color=colour, label=strategy)
        row = next(x for x in rows if x["strategy"] == strategy and x["r"] == r)
        for key, marker in (("fmu 1", "o"), ("fmu 0.001", "x")):
            if row[key] is not None:
                left.plot(row[key] * 1e3, np.interp(row[key], delays, radius), marker, color=colour, ms=8, mfc="none" if marker == "o" else None)
    left.axhline(1.0, color="k", lw=0.8, ls="--")
    left.set_xlabel("feedback delay (ms)")
    left.set_ylabel("spectral radius of the lifted loop")
    left.set_title(f"r = {r:g}: linear loop (lines), largest delay the FMU loop returns from (○ z0, × 0.001·z0)", fontsize=9)
    left.set_ylim(0.97, 1.04)
    left.legend()
    for strategy in STRATEGIES:
        mine = [x for x in rows if x["strategy"] == strategy]
        rs = [x["r"] for x in mine]
        colour = COLOURS[strategy]
        right.plot(rs, [1e3 * (x["rust"] or np.nan) for x in mine], "-", color=colour, label=f"{strategy}: predicted")
        right.plot(rs, [1e3 * (x["fmu 1"] or np.nan) for x in mine], "o", color=colour, mfc="none", ms=9, label=f"{strategy}: FMU, z0")
        right.plot(rs, [1e3 * (x["fmu 0.001"] or np.nan) for x in mine], "x", color=colour, ms=7)
    right.axhline(MAX_DELAY * 1e3, color="k", lw=0.8, ls=":")
    for level, text in ((25, "spinal stretch reflex"), (50, "long-latency")):
        right.axhline(level, color="grey", lw=0.8, ls="--")
        right.text(1.1e-3, level * 1.05, text, fontsize=8, color="grey")
    right.set_xscale("log")
    right.set_yscale("log")
    right.set_xlabel("input weight r")
    right.set_ylabel("largest stable delay (ms)")
    right.set_title("predicted (line, ≥ 200 ms cut at the FMU's limit), FMU (○ z0, × 0.001·z0)", fontsize=9)
    right.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def design_plot(rows: list[dict], lifted: dict, path: Path) -> None:
    """θ(t) − θ_op of the 50 ms designs, one panel per strategy, and the delay-aware LQR's."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 4, figsize=(18, 5), sharey=True, sharex=True)
    for ax, strategy in zip(axes, STRATEGIES):
        for row in (x for x in rows if x["strategy"] == strategy):
            run = row["run"]
            style = {"color": "0.75", "lw": 0.6} if row["design"] == "none" else {"lw": 1.2}
            ax.plot(run.time, np.degrees(run.error), label=f"{row['design']} (r = {row['r']:.3g})", **style)
        ax.set_title(f"{strategy}, FMU loop, 50 ms delay", fontsize=9)
        ax.set_xlabel("t (s)")
        ax.legend(fontsize=6)
    for name, run in lifted["runs"].items():
        axes[3].plot(run.time, np.degrees(run.error), label=name, lw=1)
    axes[3].set_title("full_state r = 0.01, 50 ms: linear model only", fontsize=9)
    axes[3].set_xlabel("t (s)")
    axes[3].legend(fontsize=7)
    axes[0].set_ylabel("θ − θ_op (°)")
    axes[0].set_ylim(-8, 13)
    axes[0].set_xlim(0, 3)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def fractional(study: Study, rust: dict, rust_2ms: dict | None, rows: list[dict]) -> list[dict]:
    """Delays between communication points: per strategy at r = 0.01, the FMU loop's edge
    (from 0.1·z0) bisected inside the step past its whole-step margin at h = 1 ms, against
    the prediction's fractional edge; and at h = 2 ms the whole-step margin against the
    prediction for that step."""
    out = []
    by_design = {(m["strategy"], m["r"]): m["largest_stable_delay"] for m in rust["margins"]}
    two = {(m["strategy"], m["r"]): m["largest_stable_delay"] for m in rust_2ms["margins"]} if rust_2ms else {}
    for strategy in STRATEGIES:
        r = 0.01
        whole = next(x["fmu 0.1"] for x in rows if x["strategy"] == strategy and x["r"] == r)
        entry = {
            "strategy": strategy,
            "r": r,
            "predicted": by_design[(strategy, r)],
            "fmu_whole": whole,
            "fmu_edge": study.fractional_edge(strategy, r, whole) if whole < MAX_DELAY else None,
            "clamped_edge": linear_edge(study.linear(strategy, r), whole),
            "predicted_2ms": two.get((strategy, r)),
            "fmu_2ms": study.fmu_margin(strategy, r, 0.1, step=2e-3),
        }
        print(entry, flush=True)
        out.append(entry)
    return out


def linear_edge(linear: LinearLoop, whole: float, resolution: float = 5e-5) -> float:
    """The largest delay in [whole, whole + step] at which the clamped linear loop from 0.1·z0
    returns (the FMU's interpolation between samples), by bisection to ``resolution``."""
    good, bad = whole, whole + linear.step
    while bad - good > resolution:
        middle = 0.5 * (good + bad)
        good, bad = (middle, bad) if returns(linear.simulate(middle, 0.1), 0.1) else (good, middle)
    return good


def fractional_markdown(rows: list[dict]) -> str:
    lines = [
        "| strategy (r = 0.01) | predicted, h = 1 ms | FMU whole steps | FMU edge between steps | linear + clamp, edge | predicted, h = 2 ms | FMU, h = 2 ms |",
        "|---|---|---|---|---|---|---|",
    ]
    for x in rows:
        lines.append(
            f"| {x['strategy']} | {ms(x['predicted'], 2)} | {ms(x['fmu_whole'], 0)} | {ms(x['fmu_edge'], 2)} | {ms(x['clamped_edge'], 2)} | "
            f"{ms(x['predicted_2ms'], 2)} | {ms(x['fmu_2ms'], 0)} |"
        )
    return "\n".join(lines)


def plain(value):
    """``value`` with numpy arrays and runs left out or made lists, for JSON."""
    if isinstance(value, dict):
        return {k: plain(v) for k, v in value.items() if not isinstance(v, Run)}
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    return value


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("plant")
    parser.add_argument("lqr")
    parser.add_argument("--linearization", required=True, type=Path, help="cargo xtask linearization --out")
    parser.add_argument("--margins", required=True, type=Path, help="cargo xtask delay-margins --max-delay 0.2")
    parser.add_argument("--margins-2ms", type=Path, help="cargo xtask delay-margins --step 2e-3 --max-delay 0.2")
    parser.add_argument("--figure-dir", type=Path)
    parser.add_argument("--out", type=Path, help="the results as JSON")
    args = parser.parse_args(argv)
    study = Study(args.plant, args.lqr, json.loads(args.linearization.read_text()))
    rust = json.loads(args.margins.read_text())
    rust_2ms = json.loads(args.margins_2ms.read_text()) if args.margins_2ms else None
    rows = margin_table(study, rust)
    print(margin_markdown(rows), "\n", flush=True)
    fractions = fractional(study, rust, rust_2ms, rows)
    print(fractional_markdown(fractions), "\n", flush=True)
    designs = designs_at_delay(study)
    print(design_markdown(designs), "\n", flush=True)
    lifted = delay_aware(study)
    print(
        f"delay-aware LQR, full_state r = 0.01, 50 ms (linear model): ρ = {lifted['radius']:.6f}, "
        f"gain vs DARE gain on the predicted state {lifted['equivalence']:.1e}, "
        f"DARE vs continuous K {lifted['discrete_vs_continuous']:.1e}; {lifted['metrics']}"
    )
    if args.figure_dir:
        args.figure_dir.mkdir(parents=True, exist_ok=True)
        margin_plot(radius_curves(study), rows, 0.01, args.figure_dir / "delay_margins.png")
        design_plot(designs, lifted, args.figure_dir / "delay_50ms.png")
    if args.out:
        document = {"margins": rows, "fractional": fractions, "designs": designs, "delay_aware": lifted}
        args.out.write_text(json.dumps(plain(document), indent=1) + "\n")


if __name__ == "__main__":
    main()
