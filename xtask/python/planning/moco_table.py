"""Moco's figures for issue 17: the reach and its reverse on the peer elbow (compliant and
rigid tendons, several meshes) and the reach on arm26, one solve after the other.

Each case runs moco_plan.py or moco_arm26.py as a subprocess (one at a time, so the solves do
not share the cores with each other) and the table is assembled from the plan JSONs:

  ARM26_OSIM=/path/to/arm26.osim /work/opensim-venv/bin/python \
      xtask/python/planning/moco_table.py --dir target/moco_table

Writes DIR/<case>.csv/.json for every case and DIR/moco_table.md, DIR/moco_table.json.
--arm26 none skips arm26.
"""

import argparse
import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
REACH = (0.0, -math.pi / 4)


def cases(args):
    """(name, script, arguments) of every case."""
    for direction, (start, end) in (("reach", REACH), ("reverse", REACH[::-1])):
        for tendon in args.tendons:
            for k in args.intervals:
                name = f"elbow_{args.geometry}_{direction}_{tendon}_{args.end}_K{k}"
                yield name, "moco_plan.py", [
                    "--from", repr(start), "--to", repr(end), "--intervals", str(k),
                    "--tendon", tendon, "--end", args.end, "--geometry", args.geometry,
                ]
    if args.arm26 != "none":
        for tendon in args.tendons:
            for k in args.arm26_intervals:
                name = f"arm26_reach_{tendon}_{args.end}_K{k}"
                yield name, "moco_arm26.py", [
                    "--from", repr(REACH[0]), "--to", repr(REACH[1]), "--intervals",
                    str(k), "--tendon", tendon, "--end", args.end, "--osim", args.arm26,
                ]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dir", required=True)
    parser.add_argument("--intervals", type=int, nargs="+", default=[25, 50, 100])
    parser.add_argument("--arm26-intervals", type=int, nargs="+", default=[25, 50])
    parser.add_argument("--tendons", nargs="+", default=["compliant", "rigid"])
    parser.add_argument("--end", choices=("equilibrium", "rest"), default="equilibrium")
    parser.add_argument("--tol", type=float, default=1e-4)
    parser.add_argument("--geometry", choices=("peer", "thesis"), default="peer")
    parser.add_argument("--arm26", default=os.environ.get("ARM26_OSIM", "none"),
                        help="arm26.osim, default $ARM26_OSIM; 'none' skips it")
    args = parser.parse_args()
    directory = Path(args.dir)
    directory.mkdir(parents=True, exist_ok=True)
    rows = []
    load = {"start": list(os.getloadavg())}
    for name, script, arguments in cases(args):
        out = directory / f"{name}.csv"
        command = [sys.executable, str(HERE / script), *arguments, "--tol", repr(args.tol),
                   "--out", str(out)]
        start = time.perf_counter()
        done = subprocess.run(command, capture_output=True, text=True)
        summary_path = out.with_suffix(".json")
        if not summary_path.is_file():
            rows.append({"case": name, "error": done.stderr[-1000:]})
            print(f"{name}: failed", file=sys.stderr)
            continue
        summary = json.loads(summary_path.read_text())
        rows.append({
            "case": name,
            "solve_seconds": summary["solve_seconds"],
            "solve_cpu_seconds": summary.get("solve_cpu_seconds"),
            "process_seconds": time.perf_counter() - start,
            "iterations": summary["iterations"],
            "objective": summary["objective"],
            "status": summary["solver_status"],
            "loadavg": list(os.getloadavg()),
        })
        print(f"{name}: {rows[-1]['solve_seconds']:.2f} s", file=sys.stderr)
    load["end"] = list(os.getloadavg())
    lines = ["| case | solve s (wall) | solve s (CPU) | iterations | objective | status | "
             "load (1 min) |", "|---|---|---|---|---|---|---|"]
    for row in rows:
        if "error" in row:
            lines.append(f"| {row['case']} | failed | | | | | |")
            continue
        cpu = row["solve_cpu_seconds"]
        cpu = "" if cpu is None else f"{cpu:.2f}"
        lines.append(f"| {row['case']} | {row['solve_seconds']:.2f} | {cpu} | {row['iterations']} | "
                     f"{row['objective']:.6g} | {row['status']} | {row['loadavg'][0]:.2f} |")
    (directory / "moco_table.md").write_text("\n".join(lines) + "\n")
    (directory / "moco_table.json").write_text(
        json.dumps({"load": load, "rows": rows}, indent=2) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
