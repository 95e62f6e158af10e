"""The main job's FMUs are unpacked once per process (xtask/python/unpacked.py)."""

from __future__ import annotations

import os
import shutil
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "xtask" / "python"))
import unpacked  # noqa: E402

pytestmark = pytest.mark.rust


def test_an_fmu_is_unpacked_once_and_again_when_repackaged(plant_fmu, tmp_path):
    copy = tmp_path / "plant.fmu"
    shutil.copy(plant_fmu, copy)
    description, folder = unpacked.unpack(copy)
    assert (Path(folder) / "modelDescription.xml").is_file()
    assert description.modelName
    assert unpacked.unpack(str(copy)) == (description, folder)
    # A newer archive at the same path is a different FMU: unpacked afresh.
    stat = os.stat(copy)
    os.utime(copy, ns=(stat.st_atime_ns, stat.st_mtime_ns + 1_000_000_000))
    _, again = unpacked.unpack(copy)
    assert again != folder and (Path(again) / "modelDescription.xml").is_file()


def test_the_main_job_loop_unpacks_nothing_at_instantiate(plant_fmu, lqr_fmu, monkeypatch):
    import demo

    unpacked.unpack(plant_fmu)
    unpacked.unpack(lqr_fmu)

    def refuse(*args, **kwargs):
        raise AssertionError("extract called after the FMUs were unpacked")

    monkeypatch.setattr(unpacked, "extract", refuse)
    columns = demo.closed_loop(str(plant_fmu), str(lqr_fmu), duration=0.01)
    assert len(columns["time"]) == 11
