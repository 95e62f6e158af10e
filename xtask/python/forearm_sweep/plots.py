"""The figures of the shipped studies, from their results.parquet (runs with status ok).

- ``gains`` (xtask/studies/r_sweep.toml): |K(i, j)| against r on log axes, a panel per
  strategy and excitation, a line per state; K as the controller FMU publishes it
  (u = un − K (x − xn); the thesis's figures plot −K).
- ``monte_carlo`` (xtask/studies/monte_carlo.toml): the distribution of each metric over
  the population, and the sensitivity of settling time and peak biceps strain to each
  parameter as Spearman's rank correlation over the samples.
- ``cross`` (xtask/studies/monte_carlo_integral.toml): a random study with ``sampling.cross``
  compared along its last crossed parameter of several values (the "law", e.g.
  integral_action), a row of panels per combination of the other crossed values (e.g.
  hand_mass): the distributions of |final error| and overshoot (in degrees, log axes) and,
  subject by subject, the overshoot and the settling time under each later value against
  the first.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pyarrow.parquet as pq  # noqa: E402
from scipy.stats import spearmanr  # noqa: E402

from . import metrics  # noqa: E402
from .study import Study  # noqa: E402

STATES = ["θ", "dθ/dt", "Ft1", "Ft2", "dlm1/dt", "dlm2/dt", "a1", "a2"]
STRATEGIES = ["joint_position", "muscle_length", "full_state"]
#: Metric column -> axis label of its histogram ({band}: the study's settling band in %).
LABELS = {
    "settling_time": "settling time (s), {band:g} % band",
    "final_error": "final error θ(T) − θ_op (rad)",
    "peak(biceps.tendon_strain)": "peak biceps tendon strain",
    "peak(triceps.tendon_strain)": "peak triceps tendon strain",
    "peak(u1)": "peak biceps excitation u1",
    "peak(u2)": "peak triceps excitation u2",
}


def _columns(results: Path) -> dict[str, np.ndarray]:
    """The columns of the runs with status ok (floats as float arrays); "failed" holds the
    number of the others."""
    table = pq.read_table(results)
    ok = table.column("status").to_numpy(zero_copy_only=False) == "ok"
    data = {name: table.column(name).to_numpy(zero_copy_only=False)[ok] for name in table.column_names}
    data["failed"] = int((~ok).sum())
    return data


def gains(study: Study, data: dict, path: Path) -> None:
    figure, axes = plt.subplots(2, 3, sharex=True, figsize=(14, 8))
    for col, strategy in enumerate(STRATEGIES):
        rows = data["strategy"] == strategy
        order = np.argsort(data["r"][rows])
        r = data["r"][rows][order]
        for i in range(2):
            axis = axes[i, col]
            for j, state in enumerate(STATES):
                axis.loglog(r, np.abs(data[f"K[{i + 1},{j + 1}]"][rows][order]), label=state)
            axis.set_title(f"{strategy}: gains to u{i + 1}")
            axis.grid(True, which="both", alpha=0.3)
    for axis in axes[:, 0]:
        axis.set_ylabel("|K(i, j)| (SI units of the state)")
    for axis in axes[1]:
        axis.set_xlabel("r (R = r·diag(R1, R2))")
    handles, labels = axes[0, 0].get_legend_handles_labels()
    figure.legend(handles, labels, title="state", loc="center right")
    figure.suptitle(f"{study.description}: forearm_lqr.fmu")
    figure.tight_layout(rect=(0, 0, 0.92, 1))
    figure.savefig(path, dpi=110)
    plt.close(figure)


def monte_carlo(study: Study, data: dict, path: Path) -> None:
    columns = [c for m in study.metrics for c in metrics.columns(m)]
    figure = plt.figure(figsize=(15, 12))
    grid = figure.add_gridspec(3, 3, height_ratios=[1, 1, 1.6])
    for k, column in enumerate(columns[:6]):
        axis = figure.add_subplot(grid[k // 3, k % 3])
        values = data[column]
        finite = values[np.isfinite(values)]
        axis.hist(finite, bins=30)
        unsettled = values.size - finite.size
        note = f", {unsettled} not settled" if unsettled else ""
        spread = f"median {np.median(finite):.4g}, range [{finite.min():.4g}, {finite.max():.4g}]" if finite.size else "no value"
        label = LABELS[column].format(band=100 * study.settling_band)
        axis.set_title(f"{label}\n{spread}{note}", fontsize="medium")
        axis.set_ylabel("runs")
    varied = [p.name for p in study.parameters if p.items is None and p.spec != "value"]
    targets = [c for c in ("settling_time", "peak(biceps.tendon_strain)") if c in data]
    axis = figure.add_subplot(grid[2, :])
    width = 0.8 / max(len(targets), 1)
    for k, target in enumerate(targets):
        finite = np.isfinite(data[target])
        rho = [spearmanr(data[p][finite], data[target][finite]).statistic for p in varied]
        axis.bar(np.arange(len(varied)) + (k - (len(targets) - 1) / 2) * width, rho, width, label=target)
    axis.set_xticks(np.arange(len(varied)), varied, rotation=45, ha="right")
    axis.axhline(0.0, color="black", linewidth=0.8)
    axis.set_ylabel("Spearman rank correlation")
    axis.set_title("sensitivity: rank correlation of each parameter with the metric over the samples")
    axis.legend()
    failed = f", {data['failed']} failed (see their messages)" if data["failed"] else ""
    figure.suptitle(f"{study.description}: {data['index'].size} runs{failed}")
    figure.tight_layout()
    figure.savefig(path, dpi=100)
    plt.close(figure)


def _ecdf(axis, values: np.ndarray, label: str) -> None:
    """The empirical distribution of the positive values on a log axis; the label counts
    the zeros and NaNs it cannot show."""
    shown = np.sort(values[np.isfinite(values) & (values > 0)])
    left = [f"{n} {what}" for n, what in ((np.sum(values == 0), "at 0"), (np.sum(np.isnan(values)), "NaN")) if n]
    note = f" ({', '.join(left)})" if left else ""
    axis.step(shown, np.arange(1, shown.size + 1) / values.size, where="post", label=f"{label}{note}")
    axis.set_xscale("log")


def _paired(axis, first: np.ndarray, later: np.ndarray, never: float, label: str) -> None:
    """Subject by subject: ``later`` against ``first``; NaN (never settled) drawn at ``never``."""
    x, y = (np.where(np.isnan(v), never, v) for v in (first, later))
    worse = np.sum(later > first) + np.sum(np.isnan(later) & ~np.isnan(first))
    axis.scatter(x, y, s=6, label=f"{label}: {worse} of {first.size} above the diagonal")
    top = max(np.max(x), np.max(y))
    axis.plot([0, top], [0, top], color="black", linewidth=0.8)


def cross(study: Study, data: dict, path: Path) -> None:
    """The study's runs compared along its last crossed parameter of several values."""
    crossed = [p for p in study.cross if len(p.argument) > 1]
    law, others = crossed[-1], crossed[:-1]
    combinations = int(np.prod([len(p.argument) for p in study.cross]))
    sample = data["index"] // combinations
    groups = sorted({tuple(data[p.name][k] for p in others) for k in range(sample.size)})
    figure, axes = plt.subplots(len(groups), 4, figsize=(20, 4.8 * len(groups)), squeeze=False)
    never = 1.1 * study.duration
    for row, group in zip(axes, groups):
        in_group = np.all([data[p.name] == v for p, v in zip(others, group)], axis=0)
        by_value = {}
        for value in law.argument:
            rows = in_group & (data[law.name] == value)
            order = np.argsort(sample[rows])
            by_value[value] = {c: data[c][rows][order] for c in ("final_error", "overshoot", "settling_time")}
            by_value[value]["sample"] = sample[rows][order]
            label = f"{law.name} = {value}"
            _ecdf(row[0], np.degrees(np.abs(by_value[value]["final_error"])), label)
            _ecdf(row[1], np.degrees(by_value[value]["overshoot"]), label)
        first, *later = law.argument
        for value in later:
            both = np.intersect1d(by_value[first]["sample"], by_value[value]["sample"])
            pick = {v: np.isin(by_value[v]["sample"], both) for v in (first, value)}
            label = f"{law.name} = {value} against {first}"
            for axis, column, scale, missing in ((row[2], "overshoot", np.degrees, np.nan),
                                                 (row[3], "settling_time", np.asarray, never)):
                _paired(axis, scale(by_value[first][column][pick[first]]), scale(by_value[value][column][pick[value]]),
                        missing, label)
        where = ", ".join(f"{p.name} = {v}" for p, v in zip(others, group))
        titles = ("|final error| |θ(T) − θ_op| (°)", "overshoot past θ_op (°)", "overshoot (°), subject by subject",
                  f"settling time (s, {100 * study.settling_band:g} % band) by subject; never: {never:g}")
        for axis, title in zip(row, titles):
            axis.set_title(title, fontsize="medium")
            axis.grid(True, which="both", alpha=0.3)
            axis.legend(fontsize="small", loc="upper left")
        row[0].set_ylabel(f"{where}\nfraction of the runs" if where else "fraction of the runs")
        row[1].set_ylabel("fraction of the runs")
        for axis in row[2:]:
            axis.set_xlabel(f"{law.name} = {first}")
            axis.set_ylabel(", ".join(f"{law.name} = {v}" for v in later))
    failed = f", {data['failed']} failed (see their messages)" if data["failed"] else ""
    figure.suptitle(f"{study.description}: {data['index'].size} runs{failed}")
    figure.tight_layout()
    figure.savefig(path, dpi=90)
    plt.close(figure)


def draw(study: Study, results: Path, path: Path) -> None:
    """Draws the plot the study names from its results into ``path``."""
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    {"gains": gains, "monte_carlo": monte_carlo, "cross": cross}[study.plot](study, _columns(results), path)
