"""A study on a Dask cluster, or serially in this process.

On a cluster the runner first makes the workers able to run it whatever their file system:
unless the cluster is a LocalCluster of this process (whose workers share its sys.path), it
uploads this package, ``demo`` (the closed-loop master), ``fmu_variables`` (which it
addresses the variables with) and ``unpacked`` (which it unpacks the FMUs with) as a zip to the scheduler, which
unpickles the tasks, and the workers (``Client.upload_file``); it registers an
``FmuPlugin`` that carries the .fmu bytes, so each worker unpacks the FMUs into a temporary
folder of its own. Runs go out in chunks, a
bounded number in flight (twice the cluster's threads), and their rows are written as they
come back (``results.Store``). A chunk whose task fails as a whole (a worker lost twice,
…) records each of its runs as failed with the reason. At the end the plugin is
unregistered, which frees the instances and the unpacked FMUs on every worker.
"""

from __future__ import annotations

import hashlib
import math
import tempfile
import time
import uuid
import zipfile
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

from distributed import LocalCluster, as_completed
from tqdm import tqdm

from . import sampling, worker
from .results import Store
from .study import Study, StudyError

#: The most runs in one Dask task by default. A task costs Dask about 5 ms of the client's
#: (and scheduler's) processor time and 4 ms of the worker's, measured here: at 300 runs/s,
#: 16 runs a task would spend 8 % of two cores on it, 64 runs 2 %.
CHUNK_RUNS = 64
#: Seconds to wait for a first worker (one just started, or a cluster scaling up).
WORKER_TIMEOUT = 60
PACKAGE = Path(__file__).resolve().parent
#: The closed-loop master the workers import beside this package, and the modules it reads
#: the model descriptions' value references and items with and unpacks the FMUs with.
BESIDE = [PACKAGE.parent / name for name in ("demo.py", "fmu_variables.py", "unpacked.py")]


@dataclass
class Summary:
    runs: int
    skipped: int
    ran: int
    failed: int
    seconds: float
    results: Path
    #: Worker -> what its FMU pool did: {"runs": n, "instantiations": {role: n}}.
    pools: dict = field(default_factory=dict)

    def __str__(self) -> str:
        rate = f", {self.ran / self.seconds:.1f} runs/s" if self.ran and self.seconds > 0 else ""
        instances = sum(sum(p["instantiations"].values()) for p in self.pools.values())
        return (
            f"{self.runs} runs: {self.ran} run now ({self.failed} failed), {self.skipped} done before; "
            f"{self.seconds:.1f} s{rate} on {len(self.pools)} worker(s), {instances} FMU "
            f"instantiation(s)\nresults: {self.results}"
        )


def read_fmus(paths: dict[str, Path]) -> dict[str, bytes]:
    return {role: Path(path).read_bytes() for role, path in paths.items()}


def _hash(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def _code_archive(directory: str) -> str:
    """A zip of this package and the modules BESIDE it, importable from sys.path."""
    path = Path(directory) / "forearm_sweep.zip"
    with zipfile.ZipFile(path, "w") as archive:
        for source in sorted(PACKAGE.glob("*.py")):
            archive.write(source, f"forearm_sweep/{source.name}")
        for source in BESIDE:
            archive.write(source, source.name)
    return str(path)


@contextmanager
def _installed(client, fmus: dict[str, bytes], master: str = worker.MASTERS[0]):
    """Installs the code and the FMUs on every worker of ``client``'s cluster; yields the
    plugin's name, unique to this study so that studies at once on one cluster keep theirs."""
    name = f"forearm-sweep-{uuid.uuid4().hex}"
    if not isinstance(client.cluster, LocalCluster):  # whose workers have this process's sys.path
        with tempfile.TemporaryDirectory() as directory:
            client.upload_file(_code_archive(directory))
    client.register_plugin(worker.FmuPlugin(fmus, master), name=name)
    try:
        yield name
    finally:
        client.unregister_worker_plugin(name)


def _chunks(todo: list, size: int) -> list[list]:
    return [todo[k : k + size] for k in range(0, len(todo), size)]


def _spec(run: sampling.Run) -> dict:
    return {"index": run.index, "id": run.id, "values": run.values}


def _failed(chunk: list[dict], message: str) -> list[dict]:
    return [
        {"index": r["index"], "run_id": r["id"], **r["values"], "status": "failed", "message": message, "worker": ""}
        for r in chunk
    ]


def run_study(
    study: Study,
    fmu_paths: dict[str, Path],
    out: Path,
    client=None,
    progress: bool = False,
    retry_failed: bool = False,
    chunk_size: int | None = None,
    master: str = worker.MASTERS[0],
) -> Summary:
    """Runs the runs of ``study`` that ``out`` does not hold yet: on ``client``'s cluster,
    or serially here if it is None, through ``master`` (worker.MASTERS). ``chunk_size`` runs
    go in one task (default: enough chunks for 4 a thread, at most CHUNK_RUNS runs each)."""
    runs = sampling.runs(study)
    ids = [r.id for r in runs]
    repeated = len(ids) - len(set(ids))
    if repeated and study.method == "random":
        raise StudyError(
            f"{study.name}: {repeated} of the {len(ids)} samples repeat earlier ones: random draws of discrete "
            'values (value, values) repeat; method = "grid" runs each combination once'
        )
    if repeated:
        raise StudyError(f"{study.name}: some runs have identical parameters (a value listed twice?)")
    fmus = read_fmus({role: fmu_paths[role] for role in study.roles})
    store = Store(out, study, {role: _hash(data) for role, data in fmus.items()})
    done = store.done(retry_failed)
    todo = [_spec(r) for r in runs if r.id not in done]
    plan = study.plan()
    bar = tqdm(total=len(runs), initial=len(runs) - len(todo), unit="run", desc=study.name, disable=None if progress else True)
    failed = 0

    def record(rows: list[dict]) -> None:
        nonlocal failed
        store.add(rows)
        failed += sum(row["status"] != "ok" for row in rows)
        bar.update(len(rows))
        bar.set_postfix(failed=failed, refresh=False)

    start = time.perf_counter()
    try:
        if client is None:
            pool = worker.FmuPool(fmus, master)
            try:
                for run in todo:
                    record([pool.run(plan, run, "serial")])
                pools = {"serial": pool.stats()}
            finally:
                pool.close()
        else:
            pools = _on_cluster(client, fmus, plan, todo, chunk_size, record, master)
    finally:
        bar.close()
        seconds = time.perf_counter() - start
        results = store.finish(runs)
    return Summary(len(runs), len(runs) - len(todo), len(todo), failed, seconds, results, pools)


def _on_cluster(client, fmus, plan, todo, chunk_size, record, master) -> dict:
    try:
        client.wait_for_workers(1, timeout=WORKER_TIMEOUT)
    except TimeoutError:
        raise StudyError(f"no worker joined the Dask cluster at {client.scheduler.address} in {WORKER_TIMEOUT} s") from None
    threads = sum(client.nthreads().values())
    size = chunk_size or max(1, min(CHUNK_RUNS, math.ceil(len(todo) / (4 * threads))))
    chunks = iter(_chunks(todo, size))
    with _installed(client, fmus, master) as plugin:
        pending = as_completed()
        sent = {}

        def submit() -> None:
            chunk = next(chunks, None)
            if chunk is not None:
                future = client.submit(worker.run_chunk, plugin, worker.Chunk(plan, chunk), pure=False)
                sent[future.key] = chunk
                pending.add(future)

        for _ in range(2 * threads):
            submit()
        for future in pending:
            chunk = sent.pop(future.key)
            try:
                rows = future.result()
            except Exception as error:
                rows = _failed(chunk, f"task failed: {type(error).__name__}: {error}")
            record(rows)
            submit()
        return client.run(worker.pool_stats, plugin)
