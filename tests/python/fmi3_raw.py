"""Every fmi3 function of an FMU's library through ctypes, returning statuses instead of raising.

fmpy's FMU3Slave loads the library (and owns it); the functions are bound here with the
prototypes of fmi3FunctionTypes.h (FMI 3.0), independently of fmpy's wrappers, so that a
test can pass any argument, NULL included, and read the status of every call. Shared by
test_call_sequences.py, test_bad_values.py and test_faults.py; what it shares with
``fmi2_raw`` is in ``fmi_raw``.
"""

from __future__ import annotations

import math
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

from fmpy.fmi3 import FMU3Slave, fmi3IntermediateUpdateCallback, fmi3LogMessageCallback

import fmi_raw
from fmi_raw import DISCARD, ERROR, FATAL, OK, WARNING, array, bits, non_finite  # noqa: F401

#: The names of the fmi3Status values OK … FATAL.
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


class RawInstance(fmi_raw.RawInstance):
    """One co-simulation instance; every call returns its fmi3Status.

    ``messages`` keeps every logged (status, category, text).
    """

    VR = c_uint32
    INTEGER = c_int64
    BOOLEAN = c_bool
    BYTE = c_uint8

    def _instantiate(self, name: str, logging_on: bool):
        self._callback = fmi3LogMessageCallback(self._log)
        self._intermediate = fmi3IntermediateUpdateCallback()
        return self.fmu.instantiate_co_simulation(
            name.encode(), self.fmu.token.encode(), None, False, logging_on, False, False,
            None, 0, None, self._callback, self._intermediate,
        )

    def _log(self, environment, status, category, message):
        self._keep(status, category, message.decode() if message else "")

    def arrays(self, vrs, n_vrs: int, values, n_values: int) -> tuple:
        return vrs, n_vrs, values, n_values

    def enter_initialization_mode(self, start: float = 0.0, stop: float | None = None) -> int:
        return self.call(
            "fmi3EnterInitializationMode", False, 0.0, start, stop is not None,
            0.0 if stop is None else stop,
        )

    def do_step(self, t: float, h: float) -> tuple[int, float]:
        """fmi3DoStep; returns the status and lastSuccessfulTime."""
        flags = [c_bool(), c_bool(), c_bool()]
        last = c_double(math.nan)
        status = self.call("fmi3DoStep", t, h, True, *(byref(f) for f in flags), byref(last))
        return status, last.value


class Fmu(fmi_raw.Fmu):
    """An extracted FMU: its model description, capability flags and bound library."""

    version = "3.0"
    prefix = "fmi3"
    SLAVE = FMU3Slave
    SIGNATURES = SIGNATURES
    FLOAT_TYPE = "Float64"
    STATUS_NAMES = STATUS_NAMES
    INSTANCE = RawInstance
    RENAMED = {"Experiment": "fmi3EnterInitializationMode"}
    readable_when_instantiated = True

    def __init__(self, fmu_path: Path, unzip_dir: str):
        super().__init__(fmu_path, unzip_dir)
        self.instantiate_co_simulation = _INSTANTIATE_CO_SIMULATION(("fmi3InstantiateCoSimulation", self.dll))
