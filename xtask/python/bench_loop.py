"""CPU time of the fmpy closed loop, for `cargo xtask bench`.

Usage: bench_loop.py PLANT_FMU LQR_FMU REPEATS. Prints one JSON object:

- run: demo.closed_loop (the main job's loop: instantiate, initialise, 3000 steps),
  median/min/max over REPEATS runs of process CPU time; both FMUs are unpacked once per
  process (``unpacked.unpack``), before the timing;
- unpack: unzipping both FMUs, which fmpy's own ``extract`` repeats at every call;
- setup: the same loop of one step (instantiate and initialise both FMUs, free them);
- calls: one run with every FMI call of the loop timed, seconds per call site in total.
"""

import json
import platform
import sys
import tempfile
import time
from pathlib import Path

import fmpy

sys.path.insert(0, str(Path(__file__).parent))
import demo  # noqa: E402
import unpacked  # noqa: E402


def spread(seconds: list[float]) -> dict[str, float]:
    ordered = sorted(seconds)
    return {"median": ordered[len(ordered) // 2], "min": ordered[0], "max": ordered[-1]}


def timed(work, repeats: int) -> dict[str, float]:
    seconds = []
    for _ in range(repeats):
        start = time.process_time()
        work()
        seconds.append(time.process_time() - start)
    return spread(seconds)


def unzip_both(plant_path: str, lqr_path: str) -> None:
    """What fmpy's ``extract`` costs at every instantiate: both FMUs unzipped (then removed)."""
    with tempfile.TemporaryDirectory() as folder:
        for k, path in enumerate((plant_path, lqr_path)):
            fmpy.extract(path, unzipdir=f"{folder}/{k}")


def one_step(plant_path: str, lqr_path: str) -> None:
    """demo.closed_loop for a single step: its set-up and freeing, with one step."""
    demo.closed_loop(plant_path, lqr_path, "full_state", duration=demo.STEP)


class Timed:
    """An FMU whose calls add their CPU time to `totals` under `name.method`."""

    def __init__(self, fmu, name: str, totals: dict[str, float]):
        self._fmu, self._name, self._totals = fmu, name, totals

    def __getattr__(self, method: str):
        call = getattr(self._fmu, method)

        def timed_call(*args, **kwargs):
            start = time.process_time()
            result = call(*args, **kwargs)
            key = f"{self._name}.{method}"
            self._totals[key] = self._totals.get(key, 0.0) + time.process_time() - start
            return result

        return timed_call


def instrumented(plant_path: str, lqr_path: str) -> dict[str, float]:
    """demo.closed_loop with each FMU call timed; the set-up calls are left out (its one read
    of x_op and one write of the initial state stay in, 1 of 3000 calls)."""
    totals: dict[str, float] = {}
    original = demo.instantiate

    def instantiate(path, name):
        fmu, variables = original(path, name)
        return Timed(fmu, "plant" if name == "plant" else "lqr", totals), variables

    demo.instantiate = instantiate
    try:
        demo.closed_loop(plant_path, lqr_path, "full_state")
    finally:
        demo.instantiate = original
    setup_calls = (
        "instantiate",
        "setInt64",
        "enterInitializationMode",
        "exitInitializationMode",
        "terminate",
        "freeInstance",
    )
    return {k: v for k, v in totals.items() if k.split(".")[1] not in setup_calls}


def main(plant_path: str, lqr_path: str, repeats: str) -> None:
    n = int(repeats)
    unzip = timed(lambda: unzip_both(plant_path, lqr_path), n)
    for path in (plant_path, lqr_path):
        unpacked.unpack(path)
    result = {
        "python": f"Python {platform.python_version()}",
        "fmpy": f"fmpy {fmpy.__version__}",
        "run": timed(lambda: demo.closed_loop(plant_path, lqr_path, "full_state"), n),
        "unpack": unzip,
        "setup": timed(lambda: one_step(plant_path, lqr_path), n),
        "calls": instrumented(plant_path, lqr_path),
    }
    json.dump(result, sys.stdout)


if __name__ == "__main__":
    main(*sys.argv[1:])
