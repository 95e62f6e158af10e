"""FMUs unpacked once per process.

fmpy's ``extract`` unzips an .fmu into a fresh temporary folder at every call, and the
folders stay behind. ``unpack`` does it once for each archive (keyed by its resolved path,
size and modification time, so a repackaged FMU is unpacked again) and removes the folders
when the process exits. The main job's loop spent about 70 of its 150 ms in the unzipping.
"""

from __future__ import annotations

import atexit
import os
import shutil
import tempfile
import threading

from fmpy import extract, read_model_description

_lock = threading.Lock()
_unpacked: dict[tuple[str, int, int], tuple[object, str]] = {}
_root: str | None = None


def unpack(path: str | os.PathLike) -> tuple[object, str]:
    """The model description of the FMU at ``path`` and the folder it is unpacked in."""
    resolved = os.path.realpath(path)
    status = os.stat(resolved)
    key = (resolved, status.st_size, status.st_mtime_ns)
    with _lock:
        if key not in _unpacked:
            folder = tempfile.mkdtemp(prefix="fmu-", dir=_scratch())
            extract(resolved, unzipdir=folder)
            _unpacked[key] = (read_model_description(folder), folder)
        return _unpacked[key]


def _scratch() -> str:
    """This process's folder of unpacked FMUs (the caller holds the lock)."""
    global _root
    if _root is None:
        _root = tempfile.mkdtemp(prefix="forearm-unpacked-")
        atexit.register(shutil.rmtree, _root, ignore_errors=True)
    return _root
