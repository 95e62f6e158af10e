"""python -m forearm_sweep.summary OUT --law NAME [--held OUT2]: two control laws compared
subject by subject, from the results folders of a crossed study (docs/sweeps.md).

OUT holds the results of a study whose ``sampling.cross`` has the parameter ``--law`` (e.g.
integral_action) and perhaps others (e.g. hand_mass, whose values make the groups): runs
with the same values of the sampled parameters are one subject. ``--held`` is the results
folder of a study of the plant alone over the same subjects (monte_carlo_operating_points.toml):
a run of it that failed marks a subject with no operating point, left out of the figures and
counted. For each group (values of the other crossed parameters) and law it prints the
|final error| in degrees (median, 5–95 %, largest), the settled count, and per subject how
many do worse under a later law than under the first on overshoot and on settling time
(a settling time NaN, never settled, is the worst; overshoots within 1e-9 rad are equal),
naming the worst by the indices of their two runs in OUT/results.parquet.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq

#: Overshoots closer than this (rad) count as equal: a difference of rounding, not of the law.
OVERSHOOT_TOLERANCE = 1e-9


def _read(out: Path) -> tuple[dict, list[str], list[str]]:
    """The rows of OUT/results.parquet as columns, the study's parameter names and its
    crossed parameters."""
    fingerprint = json.loads((out / "study.json").read_text())["fingerprint"]
    return pq.read_table(out / "results.parquet").to_pydict(), fingerprint["parameters"], fingerprint.get("cross", [])


def _keys(rows: dict, names: list[str]) -> list[tuple]:
    return list(zip(*(rows[n] for n in names)))


def compare(out: Path, law: str, held: Path | None = None) -> list[dict]:
    """One record per group and law value: the figures printed by ``main``."""
    rows, names, crossed = _read(out)
    if law not in crossed:
        raise ValueError(f"{law!r} is not a crossed parameter of {out}: one of {', '.join(crossed)}")
    laws = sorted(set(rows[law]))
    groups = [n for n in crossed if n != law]
    subject_names = [n for n in names if n not in crossed]
    without_point: set[tuple] = set()
    if held is not None:
        points, point_names, _ = _read(held)
        shared = [n for n in point_names if n in names]
        without_point = {k for k, s in zip(_keys(points, shared), points["status"]) if s != "ok"}
        shared_of_run = _keys(rows, shared)
    else:
        shared_of_run = [()] * len(rows[law])
    table = {}
    for k, status in enumerate(rows["status"]):
        group = tuple(rows[n][k] for n in groups)
        subject = tuple(rows[n][k] for n in subject_names)
        held_key = shared_of_run[k] if held is not None else None
        table[group, subject, rows[law][k]] = {
            "ok": status == "ok",
            "no_point": held_key in without_point,
            **{m: rows[m][k] for m in ("final_error", "overshoot", "settling_time")},
            "index": rows["index"][k],
        }
    records = []
    for group in sorted({g for g, _, _ in table}):
        subjects = sorted({s for g, s, _ in table if g == group})
        first = laws[0]
        for value in laws:
            runs = [table[group, s, value] for s in subjects if (group, s, value) in table]
            kept = [r for r in runs if r["ok"] and not r["no_point"]]
            error = np.degrees(np.abs(np.array([r["final_error"] for r in kept], float)))
            settled = np.isfinite(np.array([r["settling_time"] for r in kept], float))
            record = {
                "group": dict(zip(groups, group)), law: value, "runs": len(runs),
                "failed": sum(not r["ok"] for r in runs), "no_operating_point": sum(r["no_point"] for r in runs),
                "subjects": len(kept), "settled": int(settled.sum()),
                "final_error_deg": {"median": float(np.median(error)), "p5": float(np.percentile(error, 5)),
                                    "p95": float(np.percentile(error, 95)), "max": float(error.max())},
            }
            if value != first:
                record.update(_worse(table, group, subjects, first, value))
            records.append(record)
    return records


def _worse(table, group, subjects, first, value) -> dict:
    """Subjects (with an operating point, run under both laws) worse under ``value``."""
    overshoot, settling, both = [], [], 0
    for s in subjects:
        a, b = table.get((group, s, first)), table.get((group, s, value))
        if not (a and b and a["ok"] and b["ok"]) or a["no_point"]:
            continue
        both += 1
        if b["overshoot"] > a["overshoot"] + OVERSHOOT_TOLERANCE:
            overshoot.append((b["overshoot"] - a["overshoot"], a["index"], b["index"]))
        ta, tb = (np.nan if t is None else t for t in (a["settling_time"], b["settling_time"]))
        if (np.isnan(tb) and not np.isnan(ta)) or tb > ta:
            settling.append((np.inf if np.isnan(tb) else tb - ta, a["index"], b["index"], ta, tb))
    return {
        "compared": both,
        "worse_overshoot": len(overshoot),
        "worst_overshoot": [{"indices": [i, j], "more_deg": float(np.degrees(d))}
                            for d, i, j in sorted(overshoot, reverse=True)[:5]],
        "worse_settling": len(settling),
        "worst_settling": [{"indices": [i, j], "seconds": [ta, tb]} for _, i, j, ta, tb in sorted(settling, reverse=True)[:5]],
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="forearm_sweep.summary", description=__doc__.split("\n")[0])
    parser.add_argument("out", type=Path, help="results folder of the crossed study")
    parser.add_argument("--law", required=True, help="the parameter whose values are compared")
    parser.add_argument("--held", type=Path, help="results folder of the operating-point study")
    args = parser.parse_args(argv)
    for record in compare(args.out, args.law, args.held):
        print(json.dumps(record))
    return 0


if __name__ == "__main__":
    sys.exit(main())
