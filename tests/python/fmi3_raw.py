"""Every fmi3 function of an FMU's library through ctypes, returning statuses instead of raising.

fmpy's FMU3Slave loads the library (and owns it); the functions are bound here with the
prototypes of fmi3FunctionTypes.h (FMI 3.0), independently of fmpy's wrappers, so that a
test can pass any argument, NULL included, and read the status of every call. Shared by
test_call_sequences.py, test_bad_values.py and test_faults.py.
"""

from __future__ import annotations

import math
import struct
import xml.etree.ElementTree as ET
import zipfile
from ctypes import (
    CFUNCTYPE,
    POINTER,
    byref,
    c_bool,
    c_char_p,
    c_double,
    c_float,
    c_int,
    c_int8,
    c_int16,
    c_int32,
    c_int64,
    c_size_t,
    c_uint8,
    c_uint16,
    c_uint32,
    c_uint64,
    c_void_p,
)
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi3 import FMU3Slave, fmi3IntermediateUpdateCallback, fmi3LogMessageCallback

#: fmi3Status values.
OK, WARNING, DISCARD, ERROR, FATAL = 0, 1, 2, 3, 4
STATUS_NAMES = ("OK", "Warning", "Discard", "Error", "Fatal")

# The C types of fmi3PlatformTypes.h.
Instance = c_void_p
Status = c_int
VR = c_uint32
VRs = POINTER(c_uint32)
Bool = c_bool
Size = c_size_t
Sizes = POINTER(c_size_t)
Float64s = POINTER(c_double)
UInt64s = POINTER(c_uint64)
Bools = POINTER(c_bool)
Binary = POINTER(c_uint8)
String = c_char_p

#: The scalar C type of each fmi3Get/Set{VariableType} other than Binary and Clock.
VALUE_TYPES = {
    "Float32": c_float,
    "Float64": c_double,
    "Int8": c_int8,
    "UInt8": c_uint8,
    "Int16": c_int16,
    "UInt16": c_uint16,
    "Int32": c_int32,
    "UInt32": c_uint32,
    "Int64": c_int64,
    "UInt64": c_uint64,
    "Boolean": c_bool,
    "String": c_char_p,
}

_DERIVATIVE = [Instance, VRs, Size, VRs, Size, Float64s, Size, Float64s, Size]

#: (restype, argtypes) of every instance function of fmi3FunctionTypes.h (FMI 3.0), in the
#: order of fmi3Functions.h. fmi3InstantiateCoSimulation is bound apart; fmi3GetVersion and
#: the other two fmi3Instantiate functions take no instance (test_plant_fmu.py covers them).
SIGNATURES: dict[str, tuple[object, list]] = {
    "fmi3SetDebugLogging": (Status, [Instance, Bool, Size, POINTER(String)]),
    "fmi3FreeInstance": (None, [Instance]),
    "fmi3EnterInitializationMode": (Status, [Instance, Bool, c_double, c_double, Bool, c_double]),
    "fmi3ExitInitializationMode": (Status, [Instance]),
    "fmi3EnterEventMode": (Status, [Instance]),
    "fmi3Terminate": (Status, [Instance]),
    "fmi3Reset": (Status, [Instance]),
    **{
        f"fmi3Get{name}": (Status, [Instance, VRs, Size, POINTER(ctype), Size])
        for name, ctype in VALUE_TYPES.items()
    },
    "fmi3GetBinary": (Status, [Instance, VRs, Size, Sizes, POINTER(Binary), Size]),
    "fmi3GetClock": (Status, [Instance, VRs, Size, Bools]),
    **{
        f"fmi3Set{name}": (Status, [Instance, VRs, Size, POINTER(ctype), Size])
        for name, ctype in VALUE_TYPES.items()
    },
    "fmi3SetBinary": (Status, [Instance, VRs, Size, Sizes, POINTER(Binary), Size]),
    "fmi3SetClock": (Status, [Instance, VRs, Size, Bools]),
    "fmi3GetNumberOfVariableDependencies": (Status, [Instance, VR, Sizes]),
    "fmi3GetVariableDependencies": (
        Status, [Instance, VR, Sizes, VRs, Sizes, POINTER(c_int), Size]
    ),
    "fmi3GetFMUState": (Status, [Instance, POINTER(c_void_p)]),
    "fmi3SetFMUState": (Status, [Instance, c_void_p]),
    "fmi3FreeFMUState": (Status, [Instance, POINTER(c_void_p)]),
    "fmi3SerializedFMUStateSize": (Status, [Instance, c_void_p, Sizes]),
    "fmi3SerializeFMUState": (Status, [Instance, c_void_p, POINTER(c_uint8), Size]),
    "fmi3DeserializeFMUState": (Status, [Instance, POINTER(c_uint8), Size, POINTER(c_void_p)]),
    "fmi3GetDirectionalDerivative": (Status, _DERIVATIVE),
    "fmi3GetAdjointDerivative": (Status, _DERIVATIVE),
    "fmi3EnterConfigurationMode": (Status, [Instance]),
    "fmi3ExitConfigurationMode": (Status, [Instance]),
    "fmi3GetIntervalDecimal": (Status, [Instance, VRs, Size, Float64s, POINTER(c_int)]),
    "fmi3GetIntervalFraction": (Status, [Instance, VRs, Size, UInt64s, UInt64s, POINTER(c_int)]),
    "fmi3GetShiftDecimal": (Status, [Instance, VRs, Size, Float64s]),
    "fmi3GetShiftFraction": (Status, [Instance, VRs, Size, UInt64s, UInt64s]),
    "fmi3SetIntervalDecimal": (Status, [Instance, VRs, Size, Float64s]),
    "fmi3SetIntervalFraction": (Status, [Instance, VRs, Size, UInt64s, UInt64s]),
    "fmi3SetShiftDecimal": (Status, [Instance, VRs, Size, Float64s]),
    "fmi3SetShiftFraction": (Status, [Instance, VRs, Size, UInt64s, UInt64s]),
    "fmi3EvaluateDiscreteStates": (Status, [Instance]),
    "fmi3UpdateDiscreteStates": (Status, [Instance, Bools, Bools, Bools, Bools, Bools, Float64s]),
    "fmi3EnterContinuousTimeMode": (Status, [Instance]),
    "fmi3CompletedIntegratorStep": (Status, [Instance, Bool, Bools, Bools]),
    "fmi3SetTime": (Status, [Instance, c_double]),
    "fmi3SetContinuousStates": (Status, [Instance, Float64s, Size]),
    "fmi3GetContinuousStateDerivatives": (Status, [Instance, Float64s, Size]),
    "fmi3GetEventIndicators": (Status, [Instance, Float64s, Size]),
    "fmi3GetContinuousStates": (Status, [Instance, Float64s, Size]),
    "fmi3GetNominalsOfContinuousStates": (Status, [Instance, Float64s, Size]),
    "fmi3GetNumberOfEventIndicators": (Status, [Instance, Sizes]),
    "fmi3GetNumberOfContinuousStates": (Status, [Instance, Sizes]),
    "fmi3EnterStepMode": (Status, [Instance]),
    "fmi3GetOutputDerivatives": (Status, [Instance, VRs, Size, POINTER(c_int32), Float64s, Size]),
    "fmi3DoStep": (Status, [Instance, c_double, c_double, Bool, Bools, Bools, Bools, Float64s]),
    "fmi3ActivateModelPartition": (Status, [Instance, VR, c_double]),
}

#: The 75 functions that fmi3Functions.h of FMI 3.0 declares (FMI3_Export ... ;), in its order.
FMI3_FUNCTIONS = (
    "fmi3GetVersion", "fmi3SetDebugLogging",
    "fmi3InstantiateModelExchange", "fmi3InstantiateCoSimulation", "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode", "fmi3ExitInitializationMode", "fmi3EnterEventMode", "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32", "fmi3GetFloat64", "fmi3GetInt8", "fmi3GetUInt8", "fmi3GetInt16", "fmi3GetUInt16",
    "fmi3GetInt32", "fmi3GetUInt32", "fmi3GetInt64", "fmi3GetUInt64", "fmi3GetBoolean", "fmi3GetString",
    "fmi3GetBinary", "fmi3GetClock",
    "fmi3SetFloat32", "fmi3SetFloat64", "fmi3SetInt8", "fmi3SetUInt8", "fmi3SetInt16", "fmi3SetUInt16",
    "fmi3SetInt32", "fmi3SetUInt32", "fmi3SetInt64", "fmi3SetUInt64", "fmi3SetBoolean", "fmi3SetString",
    "fmi3SetBinary", "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies", "fmi3GetVariableDependencies",
    "fmi3GetFMUState", "fmi3SetFMUState", "fmi3FreeFMUState", "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState", "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative", "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode", "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal", "fmi3GetIntervalFraction", "fmi3GetShiftDecimal", "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal", "fmi3SetIntervalFraction", "fmi3SetShiftDecimal", "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates", "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode", "fmi3CompletedIntegratorStep", "fmi3SetTime", "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives", "fmi3GetEventIndicators", "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates", "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3EnterStepMode", "fmi3GetOutputDerivatives", "fmi3DoStep", "fmi3ActivateModelPartition",
)

_INSTANTIATE_CO_SIMULATION = CFUNCTYPE(
    Instance,
    String, String, String, Bool, Bool, Bool, Bool, VRs, Size, c_void_p,
    fmi3LogMessageCallback, fmi3IntermediateUpdateCallback,
)


def array(ctype, values):
    """A C array of ``values``."""
    values = list(values)
    return (ctype * max(len(values), 1))(*values)


class Fmu:
    """An extracted FMU: its model description, capability flags and bound library."""

    version = "3.0"

    def __init__(self, fmu_path: Path, unzip_dir: str):
        self.description = read_model_description(str(fmu_path))
        self.dir = extract(str(fmu_path), unzipdir=unzip_dir)
        with zipfile.ZipFile(fmu_path) as archive:
            root = ET.fromstring(archive.read("modelDescription.xml"))
        #: The <CoSimulation> attributes as written (FMI 3.0 names).
        self.flags = dict(root.find("CoSimulation").attrib)
        #: The <ModelVariables> elements: tag (type), attributes.
        self.xml_variables = [(element.tag, dict(element.attrib)) for element in root.find("ModelVariables")]
        self.token = self.description.guid
        self.identifier = self.description.coSimulation.modelIdentifier
        self._slave = FMU3Slave(
            guid=self.token,
            unzipDirectory=self.dir,
            modelIdentifier=self.identifier,
            instanceName="loader",
        )
        dll = self._slave.dll
        self.functions = {
            name: CFUNCTYPE(restype, *argtypes)((name, dll))
            for name, (restype, argtypes) in SIGNATURES.items()
        }
        self.instantiate_co_simulation = _INSTANTIATE_CO_SIMULATION(("fmi3InstantiateCoSimulation", dll))
        self.variables = {v.name: v for v in self.description.modelVariables}
        self.by_vr = {v.valueReference: v for v in self.description.modelVariables}

    def flag(self, name: str) -> bool:
        """A boolean capability flag of <CoSimulation>; absent means false."""
        return self.flags.get(name, "false") == "true"

    def float64(self, causality: str | None = None):
        """The Float64 variables (of one causality, if given), in value-reference order."""
        return sorted(
            (v for v in self.variables.values()
             if v.type == "Float64" and causality in (None, v.causality)),
            key=lambda v: v.valueReference,
        )

    def enumerations(self):
        return sorted(
            (v for v in self.variables.values() if v.type == "Enumeration"),
            key=lambda v: v.valueReference,
        )

    def name(self, function: str) -> str:
        """The name of a function that the version-neutral tests call by its FMI 3 name
        (``fmi2_raw.Fmu.name`` gives the FMI 2 one)."""
        return "fmi3EnterInitializationMode" if function == "Experiment" else f"fmi3{function}"

    def new(self, name: str = "raw", logging_on: bool = False) -> "RawInstance":
        return RawInstance(self, name, logging_on)


class RawInstance:
    """One co-simulation instance; every call returns its fmi3Status.

    ``messages`` keeps every logged (status, category, text).
    """

    def __init__(self, fmu: Fmu, name: str = "raw", logging_on: bool = False):
        self.fmu = fmu
        self.messages: list[tuple[int, str, str]] = []
        self._callback = fmi3LogMessageCallback(self._log)
        self._intermediate = fmi3IntermediateUpdateCallback()
        self.pointer = fmu.instantiate_co_simulation(
            name.encode(), fmu.token.encode(), None, False, logging_on, False, False,
            None, 0, None, self._callback, self._intermediate,
        )
        if not self.pointer:
            raise RuntimeError(f"instantiation failed: {self.messages}")
        self.freed = False

    def _log(self, environment, status, category, message):
        self.messages.append(
            (status, category.decode() if category else "", message.decode() if message else "")
        )

    def call(self, name: str, *args) -> int:
        """Calls fmi3<name> on this instance with ``args`` after the instance argument."""
        return self.fmu.functions[name](self.pointer, *args)

    def logged(self, *parts: str, status: int | None = None, since: int = 0) -> list[str]:
        """Messages (from index ``since`` on) that contain every one of ``parts``."""
        return [
            text
            for s, _, text in self.messages[since:]
            if all(p in text for p in parts) and (status is None or s == status)
        ]

    # --- Typed helpers -----------------------------------------------------------------------

    def get_float64(self, vrs) -> tuple[int, list[float]]:
        vrs = list(vrs)
        values = (c_double * max(len(vrs), 1))()
        status = self.call("fmi3GetFloat64", array(c_uint32, vrs), len(vrs), values, len(vrs))
        return status, list(values)[: len(vrs)]

    def set_float64(self, vrs, values) -> int:
        vrs, values = list(vrs), list(values)
        return self.call(
            "fmi3SetFloat64", array(c_uint32, vrs), len(vrs), array(c_double, values), len(values)
        )

    def get_int64(self, vrs) -> tuple[int, list[int]]:
        vrs = list(vrs)
        values = (c_int64 * max(len(vrs), 1))()
        status = self.call("fmi3GetInt64", array(c_uint32, vrs), len(vrs), values, len(vrs))
        return status, list(values)[: len(vrs)]

    def set_int64(self, vrs, values) -> int:
        vrs, values = list(vrs), list(values)
        return self.call(
            "fmi3SetInt64", array(c_uint32, vrs), len(vrs), array(c_int64, values), len(values)
        )

    def set(self, values: dict) -> int:
        """Sets variables by name (Enumeration through fmi3SetInt64); the worst status."""
        worst = OK
        for name, value in values.items():
            v = self.fmu.variables[name]
            if v.type == "Enumeration":
                status = self.set_int64([v.valueReference], [int(value)])
            else:
                status = self.set_float64([v.valueReference], [float(value)])
            worst = max(worst, status)
        return worst

    def get(self, names) -> list[float]:
        """Float64 values by name; asserts the call succeeded."""
        status, values = self.get_float64(self.fmu.variables[n].valueReference for n in names)
        assert status == OK, f"fmi3GetFloat64 returned {STATUS_NAMES[status]}: {self.messages[-3:]}"
        return values

    def snapshot(self) -> dict[str, float]:
        """Every Float64 variable by name; asserts the call succeeded."""
        variables = self.fmu.float64()
        return dict(zip((v.name for v in variables), self.get(v.name for v in variables)))

    def enter_initialization_mode(self, start: float = 0.0, stop: float | None = None) -> int:
        return self.call(
            "fmi3EnterInitializationMode", False, 0.0, start, stop is not None,
            0.0 if stop is None else stop,
        )

    def exit_initialization_mode(self) -> int:
        return self.call("fmi3ExitInitializationMode")

    def initialize(self, values: dict | None = None, start: float = 0.0) -> None:
        """Sets ``values``, enters and exits initialization mode; asserts each succeeded."""
        assert self.set(values or {}) <= WARNING, self.messages[-3:]
        assert self.enter_initialization_mode(start) == OK, self.messages[-3:]
        assert self.exit_initialization_mode() == OK, self.messages[-3:]

    def do_step(self, t: float, h: float) -> tuple[int, float]:
        """fmi3DoStep; returns the status and lastSuccessfulTime."""
        flags = [c_bool(), c_bool(), c_bool()]
        last = c_double(math.nan)
        status = self.call("fmi3DoStep", t, h, True, *(byref(f) for f in flags), byref(last))
        return status, last.value

    def get_state(self) -> tuple[int, c_void_p]:
        state = c_void_p()
        return self.call("fmi3GetFMUState", byref(state)), state

    def set_state(self, state: c_void_p) -> int:
        return self.call("fmi3SetFMUState", state)

    def free_state(self, state: c_void_p) -> int:
        return self.call("fmi3FreeFMUState", byref(state))

    def serialize(self, state: c_void_p) -> tuple[int, bytes]:
        size = c_size_t()
        status = self.call("fmi3SerializedFMUStateSize", state, byref(size))
        if status != OK:
            return status, b""
        buffer = (c_uint8 * size.value)()
        status = self.call("fmi3SerializeFMUState", state, buffer, size.value)
        return status, bytes(buffer)

    def deserialize(self, blob: bytes) -> tuple[int, c_void_p]:
        state = c_void_p()
        buffer = (c_uint8 * max(len(blob), 1)).from_buffer_copy(blob.ljust(1, b"\0"))
        return self.call("fmi3DeserializeFMUState", buffer, len(blob), byref(state)), state

    def free(self) -> None:
        if not self.freed:
            self.freed = True
            self.fmu.functions["fmi3FreeInstance"](self.pointer)


def non_finite(values: dict[str, float]) -> dict[str, float]:
    """The entries of ``values`` that are NaN or infinite."""
    return {name: value for name, value in values.items() if not math.isfinite(value)}


def bits(values) -> tuple[int, ...]:
    """The IEEE 754 bit patterns of ``values``: equal exactly when bit for bit equal."""
    values = list(values)
    return struct.unpack(f"<{len(values)}Q", struct.pack(f"<{len(values)}d", *values))
