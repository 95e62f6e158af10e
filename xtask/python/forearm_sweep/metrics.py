"""Summary metrics of one run, from its sampled trajectory (every communication point).

- ``settling_time`` (s): the first communication point from which |θ − θ_op| stays within
  the band b = settling_band · |θ(0) − θ_op| up to the end of the run (settling_band 0.02
  by default: the 2 % band of the initial deviation that docs/reproduction.md uses); NaN if
  it is outside the band at the end (not settled). θ_op is the angle of the controller's
  operating point x_op. A loop starts outside the band (a study needs a θ perturbation),
  so its settling time is at least one step.
- ``final_error`` (rad): θ(T) − θ_op at the end of the run, signed.
- ``overshoot`` (rad): the largest excursion of θ − θ_op past θ_op to the side opposite the
  initial deviation θ(0) − θ_op, over the run (a steady error on that side counts too);
  0 if θ never crosses θ_op, NaN if θ is NaN somewhere.
- ``peak_tendon_strain``: the largest tendon strain εt of each muscle over the run
  (columns ``peak(biceps.tendon_strain)``, ``peak(triceps.tendon_strain)``; 0.1 is the
  rupture limit).
- ``peak_excitation``: the largest excitation of each muscle the controller sent
  (``peak(u1)``, ``peak(u2)``): the u of every step, not the u computed at the end T, which
  no step applies.
"""

from __future__ import annotations

import numpy as np

ALL = ("settling_time", "peak_tendon_strain", "peak_excitation", "final_error", "overshoot")
SETTLING_BAND = 0.02
STRAINS = ("biceps.tendon_strain", "triceps.tendon_strain")
EXCITATIONS = ("u1", "u2")
#: The plant outputs the metrics read, by name (the loop's master records them).
RECORDED = ("elbow.angle", *STRAINS)


def columns(metric: str) -> list[str]:
    """The result columns of ``metric``."""
    if metric == "peak_tendon_strain":
        return [f"peak({s})" for s in STRAINS]
    if metric == "peak_excitation":
        return [f"peak({u})" for u in EXCITATIONS]
    return [metric]


def settling_time(time: np.ndarray, error: np.ndarray, band_fraction: float) -> float:
    """The first time from which |error| stays within band_fraction · |error[0]|."""
    outside = np.flatnonzero(~(np.abs(error) <= band_fraction * abs(error[0])))  # NaN is outside
    if outside.size == 0:
        return 0.0
    last = outside[-1]
    return float(time[last + 1]) if last + 1 < time.size else float("nan")


def overshoot(error: np.ndarray) -> float:
    """The largest excursion of ``error`` past 0 to the side opposite ``error[0]`` (0 if none)."""
    past = -np.sign(error[0]) * error
    return float("nan") if np.isnan(error).any() else max(0.0, float(np.max(past)))


def evaluate(wanted, trajectory: dict, target_angle: float | None, band_fraction: float) -> dict:
    """The columns of the metrics ``wanted`` from ``trajectory`` (time and the RECORDED
    outputs, u1 and u2 in a loop, as arrays)."""
    values = {}
    for metric in wanted:
        if metric == "peak_tendon_strain":
            values.update({f"peak({s})": float(np.max(trajectory[s])) for s in STRAINS})
        elif metric == "peak_excitation":
            values.update({f"peak({u})": float(np.max(trajectory[u][:-1])) for u in EXCITATIONS})
        elif metric == "final_error":
            values[metric] = float(trajectory["elbow.angle"][-1] - target_angle)
        elif metric == "overshoot":
            values[metric] = overshoot(trajectory["elbow.angle"] - target_angle)
        else:
            error = trajectory["elbow.angle"] - target_angle
            values[metric] = settling_time(trajectory["time"], error, band_fraction)
    return values
