"""What runs on a worker: the FMUs unpacked and instantiated once, reset between runs.

Two masters run the FMUs: "compiled" (the default), the Rust extension module
``forearm_master`` (xtask/pymaster), which loads each FMU's library once per process and
runs a whole closed loop or single-FMU run in one call with the GIL released; and "fmpy",
fmpy's FMU3Slave stepped from Python (``demo.couple``), the reference. They make the same
FMI calls with the same values, so a run's row is the same bit for bit under either
(tests/python/test_compiled_master.py).

``FmuPool`` holds the bytes of the study's .fmu files (sent with the plugin, so that a
remote worker needs no shared file system), unpacks each the first time a run needs it and
keeps the instances that runs give back: a run takes a free instance or makes one, and
gives it back reset with fmi3Reset (start values restored, as after instantiation). An
instance whose reset fails is freed instead, so that the next run gets a new one. Threads
of one worker take separate instances.

``FmuPlugin`` installs one pool on every worker of a Dask cluster (and on workers that join
later); ``run_chunk`` is the task: it runs a list of runs on its worker's pool and returns
one row per run. A run that the FMUs refuse (fmi3Error, fmi3Discard) or that raises returns
status "failed" and the FMUs' messages, never an exception.
"""

from __future__ import annotations

import io
import os
import shutil
import tempfile
import threading
import time
import zipfile
from collections import Counter
from dataclasses import dataclass

import numpy as np
from distributed import WorkerPlugin, get_worker
from fmpy import read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Slave

import demo
from fmu_variables import Variables

from . import metrics

#: fmi3Status values.
WARNING, DISCARD = 1, 2
#: The masters a pool runs the FMUs with (the first is the default).
MASTERS = ("compiled", "fmpy")


class Slave:
    """One co-simulation instance, its variables, and the messages it logged during the
    current run."""

    def __init__(self, role: str, description, directory: str):
        self.role = role
        self.variables = Variables(description)
        self.messages: list[tuple[int, str]] = []
        self.fmu = FMU3Slave(
            guid=description.guid,
            unzipDirectory=directory,
            modelIdentifier=description.coSimulation.modelIdentifier,
            instanceName=role,
        )
        self.fmu.instantiate(logMessage=self._log)

    def _log(self, environment, status, category, message) -> None:
        self.messages.append((status, message.decode(errors="replace")))

    def clear_messages(self) -> None:
        self.messages.clear()

    def set(self, vr: int, value, parameter: dict) -> None:
        """Sets ``value`` through the setter of the parameter's type (an Enumeration's by
        item name)."""
        if parameter["type"] == "Enumeration":
            self.fmu.setInt64([vr], [parameter["items"][value]])
        elif parameter["type"] == "Int64":
            self.fmu.setInt64([vr], [value])
        elif parameter["type"] == "Boolean":
            self.fmu.setBoolean([vr], [value])
        else:
            self.fmu.setFloat64([vr], [value])


class CompiledSlave(Slave):
    """An instance of the compiled master: ``fmu`` is a ``forearm_master.Instance``, whose
    calls have fmpy's names, and which keeps the messages the FMU logged itself."""

    def __init__(self, role: str, description, loaded):
        self.role = role
        self.variables = Variables(description)
        self.fmu = loaded.instantiate(role)

    @property
    def messages(self) -> list[tuple[int, str]]:
        return self.fmu.messages

    def clear_messages(self) -> None:
        self.fmu.clear_messages()


def compiled_master():
    """The module ``forearm_master``, or an ImportError that says how to get it."""
    try:
        import forearm_master
    except ImportError as error:
        raise ImportError(
            f"the compiled master (module forearm_master) is not installed here ({error}): "
            "`cargo xtask sweep` builds it into .venv (maturin develop --release -m xtask/pymaster/Cargo.toml); "
            "or run with --master fmpy"
        ) from None
    return forearm_master


class FmuPool:
    def __init__(self, fmus: dict[str, bytes], master: str = MASTERS[0]):
        if master not in MASTERS:
            raise ValueError(f"master {master!r}: one of {', '.join(MASTERS)}")
        self.fmus = fmus
        #: forearm_master itself for the compiled master (None for fmpy), and each role's
        #: FMU loaded in it (unpacked, its library open) once for the pool.
        self.compiled = compiled_master() if master == "compiled" else None
        self.loaded: dict = {}
        self.directory: str | None = None
        self.descriptions: dict = {}
        self.free: dict[str, list[Slave]] = {role: [] for role in fmus}
        self.instantiations: Counter = Counter()
        self.runs = 0
        self.lock = threading.Lock()

    def acquire(self, role: str) -> Slave:
        with self.lock:
            if self.free[role]:
                return self.free[role].pop()
            if role not in self.descriptions:
                if self.directory is None:
                    self.directory = tempfile.mkdtemp(prefix="forearm-sweep-")
                unpacked = os.path.join(self.directory, role)
                zipfile.ZipFile(io.BytesIO(self.fmus[role])).extractall(unpacked)
                description = read_model_description(unpacked)
                if self.compiled is not None:
                    self.loaded[role] = self.compiled.Fmu(unpacked)
                self.descriptions[role] = (description, unpacked)
            self.instantiations[role] += 1
            description, unpacked = self.descriptions[role]
        if self.compiled is not None:
            return CompiledSlave(role, description, self.loaded[role])
        return Slave(role, description, unpacked)

    def release(self, slave: Slave) -> None:
        slave.clear_messages()
        try:
            slave.fmu.reset()
        except Exception:
            self._free_instance(slave)
            return
        with self.lock:
            self.free[slave.role].append(slave)

    @staticmethod
    def _free_instance(slave: Slave) -> None:
        try:
            slave.fmu.freeInstance()
        except Exception:
            pass  # an instance beyond freeing is dropped all the same

    def close(self) -> None:
        with self.lock:
            for slaves in self.free.values():
                for slave in slaves:
                    self._free_instance(slave)
                slaves.clear()
            self.loaded.clear()
            if self.directory is not None:
                shutil.rmtree(self.directory, ignore_errors=True)
                self.directory = None
                self.descriptions.clear()

    def stats(self) -> dict:
        with self.lock:
            return {"runs": self.runs, "instantiations": dict(self.instantiations)}

    def run(self, plan: dict, run: dict, worker: str) -> dict:
        """One run of ``plan`` with the parameter ``run["values"]``: its result row."""
        start = time.perf_counter()
        slaves: dict[str, Slave] = {}
        row = {"index": run["index"], "run_id": run["id"], **run["values"]}
        try:
            for role in plan["roles"]:
                slaves[role] = self.acquire(role)
            for name, value in run["values"].items():
                parameter = plan["parameters"][name]
                for role, vr in parameter["targets"].items():
                    slaves[role].set(vr, value, parameter)
            row.update(_simulate(plan, slaves, self.compiled))
            row.update(status="ok", message="")
        except Exception as error:
            row.update(status="failed", message=failure_message(error, slaves.values(), self.compiled))
        row["warnings"] = "; ".join(m for s in slaves.values() for status, m in s.messages if status == WARNING)
        for slave in slaves.values():
            self.release(slave)
        with self.lock:
            self.runs += 1
        row["seconds"] = time.perf_counter() - start
        row["worker"] = worker
        return row


def failure_message(error: Exception, slaves, compiled=None) -> str:
    """A failed run's message: the reasons (status Discard or worse) the FMUs logged, else the
    exception; a refused call as fmpy words it under either master (``compiled`` is
    forearm_master, whose FMICallException also names the instance and the reasons), so that
    the rows are the same."""
    reasons = [m for s in slaves for status, m in s.messages if status >= DISCARD]
    if reasons:
        return "; ".join(reasons)
    if compiled is not None and isinstance(error, compiled.FMICallException):
        error = FMICallException(error.function, error.status)
    return f"{type(error).__name__}: {error}"


def _simulate(plan: dict, slaves: dict[str, Slave], compiled=None) -> dict:
    """Runs the loop or the FMU, through ``compiled`` (forearm_master) or else fmpy; returns
    the output and metric columns."""
    duration, step = plan["duration"], plan["step"]
    target = None
    if plan["kind"] == "loop":
        plant, lqr = slaves["plant"], slaves["lqr"]
        if compiled is not None:
            columns = compiled_couple(compiled, plant, lqr, duration, step, plan["perturbation"], metrics.RECORDED)
        else:
            columns = demo.couple(
                plant.fmu, lqr.fmu, plant.variables, lqr.variables,
                duration, step, plan["perturbation"], metrics.RECORDED,
            )
        (target,) = lqr.fmu.getFloat64(lqr.variables.vrs(demo.OPERATING_POINT[:1]))
    else:
        slave = slaves[plan["roles"][0]]
        fmu = slave.fmu
        record = bool(plan["metrics"])  # the plant's strains, for peak_tendon_strain
        vrs = slave.variables.vrs(metrics.RECORDED) if record else []
        if compiled is not None:
            rows = compiled.run(fmu, recorded=vrs, duration=duration, step=step)
        else:
            fmu.enterInitializationMode(startTime=0.0, stopTime=duration if duration > 0 else None)
            fmu.exitInitializationMode()
            rows = [fmu.getFloat64(vrs)] if record else []
            for k in range(round(duration / step)):
                fmu.doStep(k * step, step)
                if record:
                    rows.append(fmu.getFloat64(vrs))
        columns = dict(zip(metrics.RECORDED, np.array(rows).T)) if record else {}
    trajectory = {name: np.asarray(values) for name, values in columns.items()}
    values = metrics.evaluate(plan["metrics"], trajectory, target, plan["settling_band"])
    for name, role, vr in plan["outputs"]:
        (values[name],) = slaves[role].fmu.getFloat64([vr])
    return values


def compiled_couple(compiled, plant: Slave, lqr: Slave, duration, step, perturbation, recorded) -> dict:
    """``demo.couple`` through the compiled master: the same calls on the same variables, in
    one call of ``forearm_master.closed_loop``; the same columns, as numpy arrays."""
    pv, lv = plant.variables, lqr.variables
    (initialization,) = pv.vrs(["initialization"])
    rows = compiled.closed_loop(
        plant.fmu, lqr.fmu,
        duration=duration, step=step, perturbation=list(perturbation),
        operating_point=lv.vrs(demo.OPERATING_POINT),
        initialization=(initialization, pv.item("initialization", "explicit")),
        initial=pv.vrs(demo.INITIAL),
        plant_outputs=pv.vrs(demo.SIGNALS), controller_inputs=lv.vrs(demo.SIGNALS),
        controller_outputs=lv.vrs(demo.EXCITATIONS), plant_inputs=pv.vrs(demo.EXCITATIONS),
        recorded=pv.vrs(recorded),
    )
    return dict(zip(["time", *recorded, *demo.EXCITATIONS], rows.T))


class FmuPlugin(WorkerPlugin):
    """Installs an FmuPool of the study's FMUs, run by ``master``, on every worker."""

    def __init__(self, fmus: dict[str, bytes], master: str = MASTERS[0]):
        self.fmus = fmus
        self.master = master
        self.pool: FmuPool | None = None

    def setup(self, worker) -> None:
        self.pool = FmuPool(self.fmus, self.master)

    def teardown(self, worker) -> None:
        if self.pool is not None:
            self.pool.close()


@dataclass(frozen=True)
class Chunk:
    """A task's runs and the plan they follow, in one object: Dask walks the lists and dicts
    among a task's arguments for keys of other tasks, which cost the client about 30 ms a
    64-run task, and passes other objects as they are."""

    plan: dict
    runs: list[dict]


def run_chunk(plugin: str, chunk: Chunk) -> list[dict]:
    """The task: the runs of ``chunk`` on this worker's pool."""
    pool = get_worker().plugins[plugin].pool
    name = get_worker().address
    return [pool.run(chunk.plan, run, name) for run in chunk.runs]


def pool_stats(plugin: str, dask_worker) -> dict:
    """What the worker's pool did (for ``Client.run``)."""
    return dask_worker.plugins[plugin].pool.stats()
