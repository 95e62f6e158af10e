"""A co-simulation instance through fmpy's FMU3Slave or FMU2Slave, addressed by variable name.

Shared by the FMU test suites. The FMI version is the model description's; the methods
hide what differs (fmi3SetFloat64 or fmi2SetReal, fmi3EnterInitializationMode or
fmi2SetupExperiment and fmi2EnterInitializationMode, ...), and ``fmu`` is the fmpy slave
itself for everything else. The logger callback keeps every message as (status, category,
text), an FMI 2 text as a printf-style logger prints it.
"""

from __future__ import annotations

import numpy as np
from ctypes import c_uint32
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.fmi3 import FMU3Slave, fmi3Float64

import fmi2_raw
import model_variables


class Instance:
    def __init__(self, description, unzip_dir: str, name: str):
        self.variables = {v.name: v for v in description.modelVariables}
        self.messages: list[tuple[int, str, str]] = []
        self.version = description.fmiVersion
        slave = FMU2Slave if self.version == "2.0" else FMU3Slave
        self.fmu = slave(
            guid=description.guid,
            unzipDirectory=unzip_dir,
            modelIdentifier=description.coSimulation.modelIdentifier,
            instanceName=name,
        )
        if self.version == "2.0":
            self.callbacks = fmi2CallbackFunctions()
            self.callbacks.logger = fmi2CallbackLoggerTYPE(self._log2)
            self.fmu.instantiate(callbacks=self.callbacks)
        else:
            self.fmu.instantiate(logMessage=self._log)
        self.freed = False

    def _log(self, environment, status, category, message):
        self.messages.append((status, category.decode(), message.decode()))

    def _log2(self, environment, instance_name, status, category, message):
        self.messages.append((status, category.decode(), fmi2_raw.printf(message.decode())))

    def vr(self, name: str) -> int:
        return self.variables[name].valueReference

    def vrs(self, names) -> list[int]:
        return [self.vr(n) for n in names]

    def set_floats(self, vrs, values) -> None:
        if self.version == "2.0":
            self.fmu.setReal(list(vrs), list(values))
        else:
            self.fmu.setFloat64(list(vrs), list(values))

    def get_floats(self, vrs) -> list[float]:
        if self.version == "2.0":
            return self.fmu.getReal(list(vrs))
        return self.fmu.getFloat64(list(vrs))

    def set_float_status(self, name: str, value: float) -> int:
        """Sets one float through the raw C function and returns its status (fmpy's wrappers
        raise only from fmiDiscard on, so a warning is visible this way only)."""
        vr = (c_uint32 * 1)(self.vr(name))
        if self.version == "2.0":
            return self.fmu.fmi2SetReal(self.fmu.component, vr, 1, (fmi3Float64 * 1)(value))
        return self.fmu.fmi3SetFloat64(self.fmu.component, vr, 1, (fmi3Float64 * 1)(value), 1)

    def set(self, values: dict) -> None:
        """Floats with fmi3SetFloat64 / fmi2SetReal, Enumerations (by item name) and Int64s
        with fmi3SetInt64 / fmi2SetInteger, Booleans (Python bools) with fmi3SetBoolean /
        fmi2SetBoolean."""
        for name, value in values.items():
            variable = self.variables[name]
            value = model_variables.fmi_value(variable, value)
            if variable.type == "Boolean":
                self.fmu.setBoolean([variable.valueReference], [value])
            elif variable.type == "Enumeration" or variable.type in model_variables.INTEGERS:
                self.set_integers([variable.valueReference], [value])
            else:
                self.set_floats([variable.valueReference], [float(value)])

    def set_integers(self, vrs, values) -> None:
        if self.version == "2.0":
            self.fmu.setInteger(list(vrs), list(values))
        else:
            self.fmu.setInt64(list(vrs), list(values))

    def get_integers(self, vrs) -> list[int]:
        if self.version == "2.0":
            return self.fmu.getInteger(list(vrs))
        return self.fmu.getInt64(list(vrs))

    def get(self, names) -> np.ndarray:
        """The values of ``names``: floats, and Booleans, Int64s and Enumerations as numbers."""
        names = list(names)
        if all(self.variables[n].type in model_variables.FLOATS for n in names):
            return np.array(self.get_floats(self.vrs(names)))
        return np.array([self.get_one(n) for n in names])

    def get_one(self, name: str):
        """The value of ``name``: a float, a bool or an int (an Enumeration's item value)."""
        variable = self.variables[name]
        if variable.type == "Boolean":
            return bool(self.fmu.getBoolean([variable.valueReference])[0])
        if variable.type == "Enumeration" or variable.type in model_variables.INTEGERS:
            return self.get_integers([variable.valueReference])[0]
        return self.get_floats([variable.valueReference])[0]

    def enter_initialization_mode(self, stop_time: float | None = None) -> None:
        """Initialization Mode at t = 0 (with ``stop_time`` defined if given)."""
        if self.version == "2.0":
            self.fmu.setupExperiment(startTime=0.0, stopTime=stop_time)
            self.fmu.enterInitializationMode()
        else:
            self.fmu.enterInitializationMode(startTime=0.0, stopTime=stop_time)

    def initialize(self, values: dict | None = None, stop_time: float | None = None) -> None:
        """Sets ``values`` in Instantiated (inputs in Initialization Mode for FMI 2.0, which
        allows them only there), then enters and exits initialization mode at t = 0 (with
        ``stop_time`` defined if given)."""
        values = values or {}
        later = {}
        if self.version == "2.0":
            later = {n: x for n, x in values.items() if self.variables[n].causality == "input"}
        self.set({n: x for n, x in values.items() if n not in later})
        self.enter_initialization_mode(stop_time)
        self.set(later)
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
