"""Runs per second of the Monte Carlo study on Dask, for `cargo xtask bench`.

Usage: bench_sweep.py PLANT_FMU LQR_FMU [--samples N] [--fmpy-samples M] [--loops K].
Prints one JSON object:

- compiled_1_worker, compiled_2_workers: xtask/studies/monte_carlo.toml cut to its first N
  subjects (default 400, the whole study), run through the compiled master (forearm_master)
  on a LocalCluster of 1 and of 2 worker processes of one thread: the runs/s that
  ``cargo xtask sweep`` reports (wall time from the cluster being up to the last row
  written: the FMUs sent to and unpacked on each worker, the runs, the results), and the
  share of that time the workers spent in runs (``busy``: the sum of the runs' own seconds
  over workers × wall time; the rest is Dask's and the runner's);
  ``worker_cpu_per_run_s``, the workers' processor time per run, and
  ``runs_per_s_a_core_each``, the rate that gives with a core to each worker (what the
  study does on a machine whose other work leaves it the cores; the client and scheduler
  process's processor time is beside it);
- fmpy_2_workers: the first M subjects (default 100) through the fmpy master, 2 workers; and
  whether its rows equal the compiled master's rows of the same subjects bit for bit;
- closed_loop: one 3 s closed loop at 1 ms through ``forearm_master.closed_loop`` from
  Python (the nominal subject, instances reset between loops), over K loops (default 30):
  wall and processor seconds, median and min, and the real-time factor of each median;
- estimate_100000: the minutes a 100 000-subject study would take at the 2-worker rate, and
  at the rate with a core each.

The machine's other load counts in every figure: see the load average printed beside them.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import logging
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
from distributed import Client, LocalCluster
from fmpy import read_model_description

sys.path.insert(0, str(Path(__file__).parent))
import demo  # noqa: E402
from forearm_sweep import runner, study, worker  # noqa: E402

STUDY = Path(__file__).resolve().parent.parent / "studies" / "monte_carlo.toml"
#: Columns that say where and how fast a run went, not what it gave.
CIRCUMSTANCES = ("seconds", "worker")


def on_cluster(spec: study.Study, fmus: dict, workers: int, master: str, out: Path) -> tuple[dict, Path]:
    with LocalCluster(
        n_workers=workers, threads_per_worker=1, processes=True, dashboard_address="127.0.0.1:0",
        silence_logs=logging.ERROR,
    ) as cluster, Client(cluster) as client:
        before, here = client.run(time.process_time), time.process_time()
        summary = runner.run_study(spec, fmus, out, client=client, master=master)
        after, here = client.run(time.process_time), time.process_time() - here
    busy = sum(pq.read_table(summary.results, columns=["seconds"]).column("seconds").to_pylist())
    worker_cpu = sum(after[w] - before[w] for w in after)
    figures = {
        "runs": summary.ran,
        "failed": summary.failed,
        "seconds": round(summary.seconds, 3),
        "runs_per_s": round(summary.ran / summary.seconds, 1),
        "busy": round(busy / (workers * summary.seconds), 3),
        "worker_cpu_per_run_s": round(worker_cpu / summary.ran, 6),
        "runs_per_s_a_core_each": round(workers * summary.ran / worker_cpu, 1),
        "client_and_scheduler_cpu_s": round(here, 3),
    }
    return figures, summary.results


def exact_rows(path: Path, count: int) -> list[dict]:
    rows = pq.read_table(path).to_pylist()[:count]
    return [
        {k: np.float64(v).view(np.int64).item() if isinstance(v, float) else v for k, v in row.items()
         if k not in CIRCUMSTANCES}
        for row in rows
    ]


def closed_loop_seconds(fmus: dict, loops: int) -> dict:
    pool = worker.FmuPool(runner.read_fmus(fmus), "compiled")
    compiled = pool.compiled
    seconds, cpu = [], []
    try:
        for _ in range(loops + 1):  # the first loads the libraries
            plant, lqr = pool.acquire("plant"), pool.acquire("lqr")
            start, processor = time.perf_counter(), time.process_time()
            worker.compiled_couple(compiled, plant, lqr, demo.DURATION, demo.STEP, demo.PERTURBATION, demo.RECORDED)
            seconds.append(time.perf_counter() - start)
            cpu.append(time.process_time() - processor)
            pool.release(plant)
            pool.release(lqr)
    finally:
        pool.close()
    figures = {"loops": loops}
    for name, values in (("wall", seconds), ("cpu", cpu)):
        values = sorted(values[1:])
        median = values[len(values) // 2]
        figures[name] = {"median_s": round(median, 6), "min_s": round(values[0], 6),
                         "real_time_factor": round(demo.DURATION / median, 1)}
    return figures


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("plant", type=Path)
    parser.add_argument("lqr", type=Path)
    parser.add_argument("--samples", type=int, default=400)
    parser.add_argument("--fmpy-samples", type=int, default=100)
    parser.add_argument("--loops", type=int, default=30)
    args = parser.parse_args()
    fmus = {"plant": args.plant, "lqr": args.lqr}
    descriptions = {role: read_model_description(str(path)) for role, path in fmus.items()}
    monte_carlo = study.load(STUDY, descriptions)
    report = {"study": STUDY.name, "cpus": os.cpu_count(), "load_average_before": os.getloadavg()[0]}
    report["closed_loop"] = closed_loop_seconds(fmus, args.loops)
    with tempfile.TemporaryDirectory() as directory:
        out = Path(directory)
        spec = dataclasses.replace(monte_carlo, samples=args.samples)
        report["compiled_1_worker"], _ = on_cluster(spec, fmus, 1, "compiled", out / "compiled1")
        report["compiled_2_workers"], compiled = on_cluster(spec, fmus, 2, "compiled", out / "compiled2")
        count = min(args.fmpy_samples, args.samples)
        fmpy_spec = dataclasses.replace(monte_carlo, samples=count)
        report["fmpy_2_workers"], reference = on_cluster(fmpy_spec, fmus, 2, "fmpy", out / "fmpy2")
        report["fmpy_2_workers"]["rows_equal_compiled"] = exact_rows(reference, count) == exact_rows(compiled, count)
    two = report["compiled_2_workers"]
    report["estimate_100000"] = {
        "minutes": round(100_000 / two["runs_per_s"] / 60, 2),
        "minutes_a_core_each": round(100_000 / two["runs_per_s_a_core_each"] / 60, 2),
        "basis": f"{args.samples} runs on 2 workers, at the measured rate and at a core each",
    }
    report["load_average_after"] = os.getloadavg()[0]
    print(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
