"""A study's results folder: one row per run, written as it comes, resumable.

OUT/study.json records what the results depend on (the study's fingerprint and the SHA-256
of each FMU); a folder made by another study or another FMU build is refused rather than
mixed. Rows wait in memory and go to a new Parquet part file under OUT/parts/ when a row
comes back FLUSH_SECONDS or more after the last write (the waiting rows with it), and at
the end, also of a study stopped by ^C or an error; a killed process (SIGTERM, SIGKILL)
loses the runs in flight and the rows waiting, and keeps the parts written. A re-run skips
the run ids the parts hold (failed runs too, unless asked to retry them). At the end the parts are compacted into one (the last row of
each run id kept) and OUT/results.parquet is written: the study's runs in order, the
parameters beside the metrics and outputs, then status, message (why a run failed),
warnings (what the FMUs warned of), seconds and worker.
"""

from __future__ import annotations

import json
import os
import time
from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq

from . import metrics
from .study import Study, StudyError

FLUSH_SECONDS = 5.0
#: The column type of a parameter by its FMI type (Float64: float64); enumerations by item name.
COLUMN_TYPES = {"Enumeration": pa.string, "Boolean": pa.bool_, "Int64": pa.int64}
RESULTS = "results.parquet"


def schema(study: Study) -> pa.Schema:
    fields = [pa.field("index", pa.int64()), pa.field("run_id", pa.string())]
    fields += [pa.field(p.name, COLUMN_TYPES.get(p.type, pa.float64)()) for p in (*study.parameters, *study.cross)]
    fields += [pa.field(c, pa.float64()) for m in study.metrics for c in metrics.columns(m)]
    fields += [pa.field(o.name, pa.float64()) for o in study.outputs]
    fields += [pa.field(n, pa.string()) for n in ("status", "message", "warnings")]
    fields += [pa.field("seconds", pa.float64()), pa.field("worker", pa.string())]
    return pa.schema(fields)


def _write(table: pa.Table, path: Path) -> None:
    """Writes ``table`` to ``path`` whole or not at all."""
    temporary = path.with_suffix(".tmp")
    pq.write_table(table, temporary)
    os.replace(temporary, path)


class Store:
    def __init__(self, out: Path, study: Study, fmu_hashes: dict[str, str]):
        self.out = Path(out)
        self.parts = self.out / "parts"
        self.schema = schema(study)
        self.buffer: list[dict] = []
        self.flushed = time.monotonic()
        manifest = {"fingerprint": study.fingerprint(), "fmus": fmu_hashes}
        manifest = json.loads(json.dumps(manifest))
        path = self.out / "study.json"
        if path.exists():
            found = json.loads(path.read_text())
            differ = [k for k in manifest["fingerprint"] if found["fingerprint"].get(k) != manifest["fingerprint"][k]]
            differ += [f"the {r} FMU" for r in manifest["fmus"] if found["fmus"].get(r) != manifest["fmus"][r]]
            if differ:
                raise StudyError(
                    f"{self.out} holds results of another study or FMU build (differing: "
                    f"{', '.join(differ)}): give another --out, or delete it to start over"
                )
        self.parts.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(manifest, indent=2, ensure_ascii=False) + "\n")

    def _part_files(self) -> list[Path]:
        return sorted(self.parts.glob("part-*.parquet"))

    def _read(self) -> pa.Table:
        tables = [pq.read_table(p, schema=self.schema) for p in self._part_files()]
        return pa.concat_tables(tables) if tables else self.schema.empty_table()

    def done(self, retry_failed: bool = False) -> set[str]:
        """The run ids already done (with status ok, or any status)."""
        table = self._read()
        ids = table.column("run_id").to_pylist()
        statuses = table.column("status").to_pylist()
        latest = dict(zip(ids, statuses))
        return {i for i, s in latest.items() if s == "ok" or not retry_failed}

    def add(self, rows: list[dict]) -> None:
        self.buffer.extend(rows)
        if time.monotonic() - self.flushed >= FLUSH_SECONDS:
            self.flush()

    def flush(self) -> None:
        if self.buffer:
            numbers = [int(p.stem.split("-")[1]) for p in self._part_files()]
            path = self.parts / f"part-{max(numbers, default=0) + 1:06d}.parquet"
            _write(pa.Table.from_pylist(self.buffer, schema=self.schema), path)
            self.buffer = []
        self.flushed = time.monotonic()

    def finish(self, runs) -> Path:
        """Compacts the parts and writes OUT/results.parquet, the rows of ``runs`` in order."""
        self.flush()
        old = self._part_files()
        table = self._read()
        latest = {run_id: k for k, run_id in enumerate(table.column("run_id").to_pylist())}
        compact = table.take(pa.array(sorted(latest.values()), pa.int64()))
        if len(old) > 1:
            _write(compact, self.parts / f"part-{int(old[-1].stem.split('-')[1]) + 1:06d}.parquet")
            for path in old:
                path.unlink()
        ordered = table.take(pa.array([latest[r.id] for r in runs if r.id in latest], pa.int64()))
        index = pa.array([r.index for r in runs if r.id in latest], pa.int64())
        ordered = ordered.set_column(0, "index", index)
        path = self.out / RESULTS
        _write(ordered, path)
        return path
