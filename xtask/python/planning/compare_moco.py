"""Issue 17's side by side: the project's planner against OpenSim Moco, in one run.

For each repeat and each mesh size K, runs the project's planner and then Moco (moco_plan.py
in the OpenSim venv), each as a subprocess writing PLAN.csv + PLAN.json, and reads the
solve time from the JSON (solve_seconds: each solver's own timing of its NLP solve alone;
solve_cpu_seconds too where the JSON has it), with iterations, objective and status. Both are single-threaded (moco_plan.py pins Moco's
`parallel` to 0); other sessions may share the cores, so the CPU model and the load averages
at the start and the end are written too.

Writes DIR/compare_moco.json and DIR/compare_moco.md: per solver and K the solve time median,
min and max over the repeats, iterations, objective, status; per K the RMS difference of the
two angle trajectories (degrees, both resampled by linear interpolation on a uniform grid)
and the speed ratio (Moco's median solve time over the project's).

Command templates (Python format fields: {K}, {tol}, {dir}, {theta0}, {theta1}, {duration},
{rep}, {python} = --moco-python, {tendon}, {geometry}); the project's default is the planned command. Until it
exists, test with any command that writes the plan files, e.g. a second Moco run:

  python3 xtask/python/planning/compare_moco.py --dir target/compare \\
      --project-cmd '{python} xtask/python/planning/moco_plan.py --tendon rigid \\
          --from {theta0} --to {theta1} --duration {duration} --intervals {K} --tol {tol} \\
          --out {dir}/project_{K}.csv'
"""

import argparse
import csv
import json
import math
import os
import platform
import shlex
import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
PROJECT_CMD = (
    "cargo xtask optimize --from {theta0} --to {theta1} --duration {duration} "
    "--intervals {K} --tol {tol} --out {dir}/project_{K}.csv"
)
PROJECT_OUT = "{dir}/project_{K}.csv"
MOCO_CMD = (
    "{python} " + str(HERE / "moco_plan.py") + " --tendon {tendon} --geometry {geometry} "
    "--from {theta0} "
    "--to {theta1} --duration {duration} --intervals {K} --tol {tol} "
    "--out {dir}/moco_{K}.csv"
)
MOCO_OUT = "{dir}/moco_{K}.csv"
GRID = 501  # resampling points for the RMS angle difference


def cpu_model():
    """The CPU's model name (from /proc/cpuinfo where there is one)."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def machine():
    """The machine's figures worth printing beside timings."""
    return {
        "cpu": cpu_model(),
        "cores": os.cpu_count(),
        "loadavg": list(os.getloadavg()),
        "time": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
    }


def run(command, out):
    """Runs `command` (a shell-split string), returns the JSON beside `out` plus its wall."""
    summary_path = Path(out).with_suffix(".json")
    for stale in (Path(out), summary_path):
        stale.unlink(missing_ok=True)
    start = time.perf_counter()
    done = subprocess.run(shlex.split(command), capture_output=True, text=True)
    wall = time.perf_counter() - start
    if done.returncode != 0 and not summary_path.is_file():
        raise RuntimeError(
            f"command failed ({done.returncode}): {command}\n{done.stderr[-2000:]}"
        )
    summary = json.loads(summary_path.read_text())
    summary["process_seconds"] = wall
    summary["returncode"] = done.returncode
    return summary


def read_angle(path):
    """(times, elbow.angle) of a plan CSV."""
    with open(path, newline="") as file:
        rows = list(csv.DictReader(file))
    return [float(r["time"]) for r in rows], [float(r["elbow.angle"]) for r in rows]


def interpolate(times, values, t):
    """Piecewise-linear value at t (times increasing; clamped at the ends)."""
    if t <= times[0]:
        return values[0]
    for i in range(1, len(times)):
        if t <= times[i]:
            span = times[i] - times[i - 1]
            w = (t - times[i - 1]) / span if span > 0 else 1.0
            return values[i - 1] + w * (values[i] - values[i - 1])
    return values[-1]


def rms_angle_difference(path_a, path_b):
    """RMS of the difference of the two plans' angles in degrees, on a uniform grid over the
    common time span."""
    ta, a = read_angle(path_a)
    tb, b = read_angle(path_b)
    start, end = max(ta[0], tb[0]), min(ta[-1], tb[-1])
    grid = [start + (end - start) * i / (GRID - 1) for i in range(GRID)]
    squares = [(interpolate(ta, a, t) - interpolate(tb, b, t)) ** 2 for t in grid]
    return math.degrees(math.sqrt(sum(squares) / len(squares)))


def figures(runs):
    """Median, min, max of the solve times and the last run's other figures."""
    times = [r["solve_seconds"] for r in runs]
    last = runs[-1]
    return {
        "solve_seconds": {
            "median": statistics.median(times),
            "min": min(times),
            "max": max(times),
            "all": times,
        },
        "solve_cpu_seconds": [r.get("solve_cpu_seconds") for r in runs],
        "iterations": [r.get("iterations") for r in runs],
        "objective": last.get("objective"),
        "status": [r.get("status") for r in runs],
        "solver": last.get("solver"),
    }


def compare(args):
    """Runs everything; returns the report as a dict."""
    directory = Path(args.dir)
    directory.mkdir(parents=True, exist_ok=True)
    start = machine()
    runs = {("project", k): [] for k in args.intervals}
    runs.update({("moco", k): [] for k in args.intervals})
    outs = {}
    for rep in range(args.repeats):
        for k in args.intervals:
            fields = {
                "K": k, "tol": args.tol, "dir": directory, "theta0": args.theta0,
                "theta1": args.theta1, "duration": args.duration, "rep": rep,
                "python": args.moco_python, "tendon": args.tendon, "geometry": args.geometry,
            }
            for solver, command, out in (
                ("project", args.project_cmd, args.project_out),
                ("moco", args.moco_cmd, MOCO_OUT),
            ):
                path = out.format(**fields)
                runs[(solver, k)].append(run(command.format(**fields), path))
                outs[(solver, k)] = path
                print(f"rep {rep} K {k} {solver}: "
                      f"{runs[(solver, k)][-1]['solve_seconds']:.3f} s", file=sys.stderr)
    rows = []
    for k in args.intervals:
        project, moco = figures(runs[("project", k)]), figures(runs[("moco", k)])
        rows.append({
            "intervals": k,
            "project": project,
            "moco": moco,
            "rms_angle_difference_deg": rms_angle_difference(outs[("project", k)],
                                                             outs[("moco", k)]),
            "speed_ratio": moco["solve_seconds"]["median"]
            / project["solve_seconds"]["median"],
        })
    return {
        "problem": {
            "from": args.theta0, "to": args.theta1, "duration": args.duration,
            "tol": args.tol, "moco_tendon": args.tendon, "moco_geometry": args.geometry,
            "repeats": args.repeats,
        },
        "commands": {"project": args.project_cmd, "moco": args.moco_cmd},
        "machine_start": start,
        "machine_end": machine(),
        "rows": rows,
    }


def median_cpu(figures_of_one):
    """Median CPU seconds of the solves, None where a JSON lacks them."""
    cpu = figures_of_one["solve_cpu_seconds"]
    return None if None in cpu else statistics.median(cpu)


def fmt(value, spec=".3f"):
    """A number for the table, or "n/a"."""
    return "n/a" if value is None else format(value, spec)


def markdown(report):
    """The report's table."""
    p, start, end = report["problem"], report["machine_start"], report["machine_end"]
    lines = [
        f"Reach theta {p['from']} -> {p['to']} rad in {p['duration']} s, tol {p['tol']}, "
        f"Moco tendon {p['moco_tendon']}, {p['repeats']} repeats, alternating.",
        f"CPU {start['cpu']} ({start['cores']} cores); load average at start "
        f"{', '.join(f'{x:.2f}' for x in start['loadavg'])}, at end "
        f"{', '.join(f'{x:.2f}' for x in end['loadavg'])}.",
        "",
        "| K | solver | solve s median (min-max) | CPU s median | iterations | objective | "
        "status |",
        "|---|---|---|---|---|---|---|",
    ]
    for row in report["rows"]:
        for name in ("project", "moco"):
            f = row[name]
            s = f["solve_seconds"]
            lines.append(
                f"| {row['intervals']} | {name} | {s['median']:.3f} ({s['min']:.3f}-"
                f"{s['max']:.3f}) | {fmt(median_cpu(f))} | "
                f"{'/'.join(str(i) for i in f['iterations'])} | "
                f"{f['objective']:.6g} | {'/'.join(sorted(set(map(str, f['status']))))} |"
            )
    lines += ["", "| K | RMS angle difference (deg) | speed ratio (Moco / project), wall | "
              "CPU |", "|---|---|---|---|"]
    for row in report["rows"]:
        project, moco = median_cpu(row["project"]), median_cpu(row["moco"])
        cpu_ratio = moco / project if project and moco else None
        lines.append(f"| {row['intervals']} | {row['rms_angle_difference_deg']:.4f} | "
                     f"{row['speed_ratio']:.2f} | {fmt(cpu_ratio, '.2f')} |")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dir", required=True, help="directory for plans and the report")
    parser.add_argument("--intervals", type=int, nargs="+", default=[25, 50])
    parser.add_argument("--tol", type=float, default=1e-4)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--from", dest="theta0", type=float, default=0.0)
    parser.add_argument("--to", dest="theta1", type=float, default=-0.7854)
    parser.add_argument("--duration", type=float, default=0.5)
    parser.add_argument("--tendon", choices=("compliant", "rigid"), default="compliant",
                        help="Moco's tendon")
    parser.add_argument("--geometry", choices=("peer", "thesis"), default="peer",
                        help="Moco's muscle paths (moco_plan.py --geometry)")
    parser.add_argument("--project-cmd", default=PROJECT_CMD)
    parser.add_argument("--project-out", default=PROJECT_OUT,
                        help="the plan CSV the project's command writes (template)")
    parser.add_argument("--moco-cmd", default=MOCO_CMD)
    parser.add_argument("--moco-python", default="/work/opensim-venv/bin/python")
    args = parser.parse_args()
    report = compare(args)
    directory = Path(args.dir)
    (directory / "compare_moco.json").write_text(json.dumps(report, indent=2) + "\n")
    table = markdown(report)
    (directory / "compare_moco.md").write_text(table)
    print(table)


if __name__ == "__main__":
    main()
