"""What ``fmi3_raw`` and ``fmi2_raw`` share: an FMU's library bound through ctypes, every call
returning its status instead of raising.

``Fmu`` extracts an FMU, reads its model description and capability flags, lets fmpy load the
library and binds every instance function of the version's ``SIGNATURES``. ``RawInstance`` is
one co-simulation instance with typed helpers under version-neutral names (``get_float64``,
``set_int64``, ``initialize``, ``get_state``, ``serialize``, ...). Each version's module
subclasses both with its function names, C types, and the calls that differ (instantiation,
the experiment's start and stop, doStep).
"""

from __future__ import annotations

import math
import struct
import xml.etree.ElementTree as ET
import zipfile
from ctypes import CFUNCTYPE, byref, c_double, c_size_t, c_void_p
from pathlib import Path

from fmpy import extract, read_model_description

import model_variables

#: The statuses both versions have (FMI 2 adds fmi2Pending).
OK, WARNING, DISCARD, ERROR, FATAL = 0, 1, 2, 3, 4


def array(ctype, values):
    """A C array of ``values``."""
    values = list(values)
    return (ctype * max(len(values), 1))(*values)


def non_finite(values: dict[str, float]) -> dict[str, float]:
    """The entries of ``values`` that are NaN or infinite."""
    return {name: value for name, value in values.items() if not math.isfinite(value)}


def bits(values) -> tuple[int, ...]:
    """The IEEE 754 bit patterns of ``values``: equal exactly when bit for bit equal."""
    values = list(values)
    return struct.unpack(f"<{len(values)}Q", struct.pack(f"<{len(values)}d", *values))


class Fmu:
    """An extracted FMU: its model description, capability flags and bound library."""

    #: What each version's subclass sets: its fmiVersion, the prefix of its function names,
    #: fmpy's class that loads the library, the (restype, argtypes) of every instance
    #: function, the name of its Float64 type, its status names, and its ``RawInstance``.
    version: str
    prefix: str
    SLAVE: type
    SIGNATURES: dict[str, tuple[object, list]]
    FLOAT_TYPE: str
    STATUS_NAMES: tuple[str, ...]
    INSTANCE: type
    #: The functions the version-neutral tests call by their FMI 3 name (without "fmi3")
    #: that this version names otherwise; "Experiment" is the one that receives startTime
    #: and stopTime.
    RENAMED: dict[str, str] = {}
    #: The arguments of FMI 3 functions that this version names otherwise (in messages).
    ARGUMENTS: dict[str, str] = {}
    #: Whether fmiGet may read the variables of an instance just instantiated.
    readable_when_instantiated: bool

    def __init__(self, fmu_path: Path, unzip_dir: str):
        self.description = read_model_description(str(fmu_path))
        assert self.description.fmiVersion == self.version, fmu_path
        self.dir = extract(str(fmu_path), unzipdir=unzip_dir)
        with zipfile.ZipFile(fmu_path) as archive:
            root = ET.fromstring(archive.read("modelDescription.xml"))
        #: The <CoSimulation> attributes as written (the version's names).
        self.flags = dict(root.find("CoSimulation").attrib)
        #: The <ModelVariables> elements: the variable type's tag, the attributes.
        self.xml_variables = [self._xml_variable(element) for element in root.find("ModelVariables")]
        self.token = self.description.guid
        self.identifier = self.description.coSimulation.modelIdentifier
        self._slave = self.SLAVE(
            guid=self.token,
            unzipDirectory=self.dir,
            modelIdentifier=self.identifier,
            instanceName="loader",
        )
        self.dll = self._slave.dll
        self.functions = {
            name: CFUNCTYPE(restype, *argtypes)((name, self.dll))
            for name, (restype, argtypes) in self.SIGNATURES.items()
        }
        self.variables = {v.name: v for v in self.description.modelVariables}
        self.by_vr = {v.valueReference: v for v in self.description.modelVariables}

    @staticmethod
    def _xml_variable(element) -> tuple[str, dict]:
        return element.tag, dict(element.attrib)

    def flag(self, name: str) -> bool:
        """A boolean capability flag of <CoSimulation>; absent means false."""
        return self.flags.get(name, "false") == "true"

    def float64(self, causality: str | None = None):
        """The Float64 variables (FMI 2: Real), of one causality if given, in value-reference
        order."""
        return sorted(
            (v for v in self.variables.values()
             if v.type == self.FLOAT_TYPE and causality in (None, v.causality)),
            key=lambda v: v.valueReference,
        )

    def enumerations(self):
        return sorted(
            (v for v in self.variables.values() if v.type == "Enumeration"),
            key=lambda v: v.valueReference,
        )

    def name(self, function: str) -> str:
        """This version's name of a function that the version-neutral tests call by its FMI 3
        name without "fmi3" (``GetFloat64``, ``DoStep``, ``Experiment``, ...)."""
        name = self.RENAMED.get(function, self.prefix + function)
        assert name in self.SIGNATURES, f"{function}: {name} is no instance function"
        return name

    def argument(self, name: str) -> str:
        """This version's name of an FMI 3 function argument (``valueReferences``, ...)."""
        return self.ARGUMENTS.get(name, name)

    def new(self, name: str = "raw", logging_on: bool = False) -> "RawInstance":
        return self.INSTANCE(self, name, logging_on)


class RawInstance:
    """One co-simulation instance; every call returns its status.

    ``messages`` keeps every logged (status, category, text).
    """

    #: What each version's subclass sets: the C types of value references, of the values
    #: ``get_int64`` and ``set_int64`` pass (the Enumerations and Int64s), of Booleans, and of
    #: a serialized state's bytes; whether inputs are set once in initialization mode (FMI
    #: 2.0, 4.2.4).
    VR: type
    INTEGER: type
    BOOLEAN: type
    BYTE: type
    INPUTS_IN_INITIALIZATION_MODE = False

    def __init__(self, fmu: Fmu, name: str = "raw", logging_on: bool = False):
        self.fmu = fmu
        self.messages: list[tuple[int, str, str]] = []
        self.pointer = self._instantiate(name, logging_on)
        if not self.pointer:
            raise RuntimeError(f"instantiation failed: {self.messages}")
        self.freed = False

    def _instantiate(self, name: str, logging_on: bool):
        """A new co-simulation instance's pointer (NULL if refused), its messages kept."""
        raise NotImplementedError

    def _keep(self, status, category, text: str) -> None:
        self.messages.append((status, category.decode() if category else "", text))

    def call(self, name: str, *args) -> int:
        """Calls the function ``name`` on this instance with ``args`` after the instance
        argument."""
        return self.fmu.functions[name](self.pointer, *args)

    def logged(self, *parts: str, status: int | None = None, since: int = 0) -> list[str]:
        """Messages (from index ``since`` on) that contain every one of ``parts``."""
        return [
            text
            for s, _, text in self.messages[since:]
            if all(p in text for p in parts) and (status is None or s == status)
        ]

    # --- Typed helpers, named as in FMI 3 ------------------------------------------------------

    def arrays(self, vrs, n_vrs: int, values, n_values: int) -> tuple:
        """The arguments of a get or set call after the instance (FMI 2 has one count)."""
        raise NotImplementedError

    def _get(self, function: str, ctype, vrs) -> tuple[int, list]:
        vrs = list(vrs)
        values = (ctype * max(len(vrs), 1))()
        status = self.call(self.fmu.name(function), *self.arrays(array(self.VR, vrs), len(vrs), values, len(vrs)))
        return status, list(values)[: len(vrs)]

    def _set(self, function: str, ctype, vrs, values) -> int:
        vrs, values = list(vrs), list(values)
        arguments = self.arrays(array(self.VR, vrs), len(vrs), array(ctype, values), len(values))
        return self.call(self.fmu.name(function), *arguments)

    def get_float64(self, vrs) -> tuple[int, list[float]]:
        return self._get("GetFloat64", c_double, vrs)

    def set_float64(self, vrs, values) -> int:
        return self._set("SetFloat64", c_double, vrs, values)

    def get_int64(self, vrs) -> tuple[int, list[int]]:
        return self._get("GetInt64", self.INTEGER, vrs)

    def set_int64(self, vrs, values) -> int:
        return self._set("SetInt64", self.INTEGER, vrs, values)

    def get_boolean(self, vrs) -> tuple[int, list]:
        return self._get("GetBoolean", self.BOOLEAN, vrs)

    def set_boolean(self, vrs, values) -> int:
        return self._set("SetBoolean", self.BOOLEAN, vrs, values)

    def set(self, values: dict) -> int:
        """Sets variables by name (an Enumeration by item name and an Int64 through
        ``set_int64``, a Boolean, a Python bool, through ``set_boolean``); the worst status."""
        worst = OK
        for name, value in values.items():
            v = self.fmu.variables[name]
            value = model_variables.fmi_value(v, value)
            if v.type == "Boolean":
                status = self.set_boolean([v.valueReference], [value])
            elif v.type == "Enumeration" or v.type in model_variables.INTEGERS:
                status = self.set_int64([v.valueReference], [value])
            else:
                status = self.set_float64([v.valueReference], [float(value)])
            worst = max(worst, status)
        return worst

    def get(self, names) -> list[float]:
        """Float64 values by name; asserts the call succeeded."""
        status, values = self.get_float64(self.fmu.variables[n].valueReference for n in names)
        assert status == OK, (
            f"{self.fmu.name('GetFloat64')} returned {self.fmu.STATUS_NAMES[status]}: {self.messages[-3:]}"
        )
        return values

    def snapshot(self) -> dict[str, float]:
        """Every Float64 variable by name; asserts the call succeeded."""
        variables = self.fmu.float64()
        return dict(zip((v.name for v in variables), self.get(v.name for v in variables)))

    def enter_initialization_mode(self, start: float = 0.0, stop: float | None = None) -> int:
        raise NotImplementedError

    def exit_initialization_mode(self) -> int:
        return self.call(self.fmu.name("ExitInitializationMode"))

    def initialize(self, values: dict | None = None, start: float = 0.0) -> None:
        """Sets ``values`` (inputs once in initialization mode where the version requires
        it), enters and exits initialization mode; asserts each succeeded."""
        values = values or {}
        inputs = {
            n: x for n, x in values.items()
            if self.INPUTS_IN_INITIALIZATION_MODE and self.fmu.variables[n].causality == "input"
        }
        others = {n: x for n, x in values.items() if n not in inputs}
        assert self.set(others) <= WARNING, self.messages[-3:]
        assert self.enter_initialization_mode(start) == OK, self.messages[-3:]
        assert self.set(inputs) <= WARNING, self.messages[-3:]
        assert self.exit_initialization_mode() == OK, self.messages[-3:]

    def do_step(self, t: float, h: float) -> tuple[int, float | None]:
        """doStep; returns the status and the last successful time."""
        raise NotImplementedError

    def get_state(self) -> tuple[int, c_void_p]:
        state = c_void_p()
        return self.call(self.fmu.name("GetFMUState"), byref(state)), state

    def set_state(self, state: c_void_p) -> int:
        return self.call(self.fmu.name("SetFMUState"), state)

    def free_state(self, state: c_void_p) -> int:
        return self.call(self.fmu.name("FreeFMUState"), byref(state))

    def serialize(self, state: c_void_p) -> tuple[int, bytes]:
        size = c_size_t()
        status = self.call(self.fmu.name("SerializedFMUStateSize"), state, byref(size))
        if status != OK:
            return status, b""
        buffer = (self.BYTE * size.value)()
        status = self.call(self.fmu.name("SerializeFMUState"), state, buffer, size.value)
        return status, bytes(buffer)

    def deserialize(self, blob: bytes) -> tuple[int, c_void_p]:
        state = c_void_p()
        buffer = (self.BYTE * max(len(blob), 1)).from_buffer_copy(blob.ljust(1, b"\0"))
        return self.call(self.fmu.name("DeserializeFMUState"), buffer, len(blob), byref(state)), state

    def free(self) -> None:
        if not self.freed:
            self.freed = True
            self.fmu.functions[self.fmu.name("FreeInstance")](self.pointer)
