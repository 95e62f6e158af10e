"""python -m forearm_sweep STUDY --plant FMU --lqr FMU [options]: runs a study file.

Without --scheduler it starts a LocalCluster of --workers processes (one thread each) on
this machine; with --scheduler tcp://host:port it sends the same study to that cluster.
--serial runs it in this process instead, without Dask. Results go to --out
(default out/sweeps/NAME): results.parquet, the parts it is made of, study.json, and the
study's plot if it names one (or --plot FILE). The exit status is 2 if the study or the FMUs
are wrong (nothing runs), 1 if every run of the study failed.
"""

from __future__ import annotations

import argparse
import logging
import os
import sys
import zipfile
from pathlib import Path

import pyarrow.parquet as pq
from fmpy import read_model_description

from . import plots, runner, study, worker


def _descriptions(fmus: dict[str, Path]) -> dict:
    """The model descriptions of ``fmus``, each checked to be the FMI 3 package of its role."""
    descriptions, problems = {}, []
    for role, path in fmus.items():
        try:
            description = read_model_description(str(path))
        except zipfile.BadZipFile:
            problems.append(f"--{role} {path}: not an FMU (not a zip file)")
            continue
        found = description.coSimulation.modelIdentifier if description.coSimulation else "no co-simulation"
        if not description.fmiVersion.startswith("3") or found != f"forearm_{role}":
            problems.append(f"--{role} {path}: an FMI {description.fmiVersion} package of {found}, "
                            f"not the FMI 3 forearm_{role}.fmu")
        descriptions[role] = description
    if problems:
        raise study.StudyError("\n".join(problems))
    return descriptions


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="forearm_sweep", description=__doc__.split("\n")[0])
    parser.add_argument("study", type=Path, help="the study file (TOML)")
    parser.add_argument("--plant", type=Path, required=True, help="forearm_plant.fmu")
    parser.add_argument("--lqr", type=Path, required=True, help="forearm_lqr.fmu")
    parser.add_argument("--out", type=Path, help="results folder (default out/sweeps/NAME)")
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--scheduler", help="address of a running Dask scheduler, tcp://host:port")
    where.add_argument("--workers", type=int, help="LocalCluster worker processes (default: CPUs)")
    where.add_argument("--serial", action="store_true", help="run in this process, without Dask")
    parser.add_argument("--retry-failed", action="store_true", help="run failed runs again")
    parser.add_argument("--chunk", type=int, help="runs per Dask task (default: automatic)")
    parser.add_argument("--master", choices=worker.MASTERS, default=worker.MASTERS[0],
                        help="compiled: the Rust master forearm_master (default); fmpy: the reference")
    parser.add_argument("--plot", type=Path, help="write the study's plot here (default OUT/NAME.png)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = parser.parse_args(argv)
    if args.workers is not None and args.workers < 1:
        parser.error("--workers must be at least 1")
    if args.chunk is not None and args.chunk < 1:
        parser.error("--chunk must be at least 1")
    fmus = {"plant": args.plant, "lqr": args.lqr}
    try:
        descriptions = _descriptions(fmus)
        spec = study.load(args.study, descriptions)
        if args.master == "compiled":
            worker.compiled_master()
    except (OSError, ImportError, study.StudyError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    if args.plot and not spec.plot:
        parser.error(f"{args.study} names no plot (results.plot)")
    out = args.out or Path("out/sweeps") / spec.name
    options = dict(progress=not args.no_progress, retry_failed=args.retry_failed, chunk_size=args.chunk,
                   master=args.master)
    try:
        if args.serial:
            summary = runner.run_study(spec, fmus, out, **options)
        else:
            from distributed import Client, LocalCluster

            if args.scheduler:
                cluster = None
                client = Client(args.scheduler, timeout="30s")
            else:
                workers = args.workers or os.cpu_count() or 1
                cluster = LocalCluster(
                    n_workers=workers,
                    threads_per_worker=1,
                    processes=True,
                    dashboard_address="127.0.0.1:0",
                    silence_logs=logging.ERROR,
                )
                client = Client(cluster)
            try:
                summary = runner.run_study(spec, fmus, out, client=client, **options)
            finally:
                client.close()
                if cluster is not None:
                    cluster.close()
    except study.StudyError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    print(f"{spec.name}: {summary}")
    if "ok" not in pq.read_table(summary.results, columns=["status"]).column("status").to_pylist():
        print(f"error: every run of {spec.name} failed (see the message column of {summary.results})", file=sys.stderr)
        return 1
    if spec.plot:
        path = args.plot or out / f"{spec.name}.png"
        plots.draw(spec, summary.results, path)
        print(f"plot: {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
