"""A co-simulation instance through fmpy's FMU3Slave, addressed by variable name.

Shared by the FMU test suites. The logger callback keeps every message as
(status, category, text).
"""

from __future__ import annotations

import numpy as np
from fmpy.fmi3 import FMU3Slave


class Instance:
    def __init__(self, description, unzip_dir: str, name: str):
        self.variables = {v.name: v for v in description.modelVariables}
        self.messages: list[tuple[int, str, str]] = []
        self.fmu = FMU3Slave(
            guid=description.guid,
            unzipDirectory=unzip_dir,
            modelIdentifier=description.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.fmu.instantiate(logMessage=self._log)
        self.freed = False

    def _log(self, environment, status, category, message):
        self.messages.append((status, category.decode(), message.decode()))

    def vr(self, name: str) -> int:
        return self.variables[name].valueReference

    def vrs(self, names) -> list[int]:
        return [self.vr(n) for n in names]

    def set(self, values: dict) -> None:
        """Float64 with fmi3SetFloat64, Enumeration with fmi3SetInt64."""
        for name, value in values.items():
            if self.variables[name].type == "Enumeration":
                self.fmu.setInt64([self.vr(name)], [int(value)])
            else:
                self.fmu.setFloat64([self.vr(name)], [float(value)])

    def get(self, names) -> np.ndarray:
        return np.array(self.fmu.getFloat64(self.vrs(names)))

    def initialize(self, values: dict | None = None, stop_time: float | None = None) -> None:
        """Sets ``values`` in Instantiated, then enters and exits initialization mode at t = 0
        (with ``stop_time`` defined if given)."""
        self.set(values or {})
        self.fmu.enterInitializationMode(startTime=0.0, stopTime=stop_time)
        self.fmu.exitInitializationMode()

    def logged(self, *parts: str, status: int | None = None) -> list[str]:
        """The messages that contain every one of ``parts`` (and have ``status``, if given)."""
        return [
            text
            for s, _, text in self.messages
            if all(p in text for p in parts) and (status is None or s == status)
        ]

    def free(self) -> None:
        if not self.freed:
            self.freed = True
            self.fmu.freeInstance()
