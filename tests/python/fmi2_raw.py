"""Every fmi2 function of an FMU's library through ctypes, returning statuses instead of raising.

The FMI 2 counterpart of ``fmi3_raw``: fmpy's FMU2Slave loads the library (and owns it);
the functions are bound here with the prototypes of fmi2FunctionTypes.h (FMI 2.0.4),
independently of fmpy's wrappers, so that a test can pass any argument, NULL included, and
read the status of every call. ``RawInstance`` offers the helpers of
``fmi3_raw.RawInstance`` under the same names (``set_float64`` is fmi2SetReal,
``set_int64`` fmi2SetInteger, ``enter_initialization_mode`` fmi2SetupExperiment then
fmi2EnterInitializationMode, ...), so that a test can run on either version; both are
``fmi_raw``'s, with this version's names and C types.
"""

from __future__ import annotations

import math
from ctypes import (
    CFUNCTYPE,
    POINTER,
    byref,
    c_char,
    c_char_p,
    c_double,
    c_int,
    c_size_t,
    c_uint,
    c_void_p,
)
from pathlib import Path

from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE

import fmi_raw
from fmi_raw import DISCARD, ERROR, FATAL, OK, WARNING, array, bits, non_finite  # noqa: F401

#: fmi2Status values: fmi_raw's OK … FATAL, and fmi2Pending.
PENDING = 5
STATUS_NAMES = ("OK", "Warning", "Discard", "Error", "Fatal", "Pending")

#: fmi2Type and fmi2StatusKind values.
MODEL_EXCHANGE, CO_SIMULATION = 0, 1
DO_STEP_STATUS, PENDING_STATUS, LAST_SUCCESSFUL_TIME, TERMINATED = 0, 1, 2, 3

# The C types of fmi2TypesPlatform.h.
Component = c_void_p
Status = c_int
VR = c_uint
VRs = POINTER(c_uint)
Real = c_double
Reals = POINTER(c_double)
Integer = c_int
Integers = POINTER(c_int)
Boolean = c_int
Booleans = POINTER(c_int)
String = c_char_p
Size = c_size_t
Sizes = POINTER(c_size_t)
Bytes = POINTER(c_char)

#: (restype, argtypes) of every instance function of fmi2FunctionTypes.h (FMI 2.0.4), in
#: the order of fmi2Functions.h. fmi2Instantiate is bound apart; fmi2GetTypesPlatform and
#: fmi2GetVersion take no instance.
SIGNATURES: dict[str, tuple[object, list]] = {
    "fmi2SetDebugLogging": (Status, [Component, Boolean, Size, POINTER(String)]),
    "fmi2FreeInstance": (None, [Component]),
    "fmi2SetupExperiment": (Status, [Component, Boolean, Real, Real, Boolean, Real]),
    "fmi2EnterInitializationMode": (Status, [Component]),
    "fmi2ExitInitializationMode": (Status, [Component]),
    "fmi2Terminate": (Status, [Component]),
    "fmi2Reset": (Status, [Component]),
    "fmi2GetReal": (Status, [Component, VRs, Size, Reals]),
    "fmi2GetInteger": (Status, [Component, VRs, Size, Integers]),
    "fmi2GetBoolean": (Status, [Component, VRs, Size, Booleans]),
    "fmi2GetString": (Status, [Component, VRs, Size, POINTER(String)]),
    "fmi2SetReal": (Status, [Component, VRs, Size, Reals]),
    "fmi2SetInteger": (Status, [Component, VRs, Size, Integers]),
    "fmi2SetBoolean": (Status, [Component, VRs, Size, Booleans]),
    "fmi2SetString": (Status, [Component, VRs, Size, POINTER(String)]),
    "fmi2GetFMUstate": (Status, [Component, POINTER(c_void_p)]),
    "fmi2SetFMUstate": (Status, [Component, c_void_p]),
    "fmi2FreeFMUstate": (Status, [Component, POINTER(c_void_p)]),
    "fmi2SerializedFMUstateSize": (Status, [Component, c_void_p, Sizes]),
    "fmi2SerializeFMUstate": (Status, [Component, c_void_p, Bytes, Size]),
    "fmi2DeSerializeFMUstate": (Status, [Component, Bytes, Size, POINTER(c_void_p)]),
    "fmi2GetDirectionalDerivative": (Status, [Component, VRs, Size, VRs, Size, Reals, Reals]),
    "fmi2EnterEventMode": (Status, [Component]),
    "fmi2NewDiscreteStates": (Status, [Component, c_void_p]),
    "fmi2EnterContinuousTimeMode": (Status, [Component]),
    "fmi2CompletedIntegratorStep": (Status, [Component, Boolean, Booleans, Booleans]),
    "fmi2SetTime": (Status, [Component, Real]),
    "fmi2SetContinuousStates": (Status, [Component, Reals, Size]),
    "fmi2GetDerivatives": (Status, [Component, Reals, Size]),
    "fmi2GetEventIndicators": (Status, [Component, Reals, Size]),
    "fmi2GetContinuousStates": (Status, [Component, Reals, Size]),
    "fmi2GetNominalsOfContinuousStates": (Status, [Component, Reals, Size]),
    "fmi2SetRealInputDerivatives": (Status, [Component, VRs, Size, Integers, Reals]),
    "fmi2GetRealOutputDerivatives": (Status, [Component, VRs, Size, Integers, Reals]),
    "fmi2DoStep": (Status, [Component, Real, Real, Boolean]),
    "fmi2CancelStep": (Status, [Component]),
    "fmi2GetStatus": (Status, [Component, c_int, POINTER(c_int)]),
    "fmi2GetRealStatus": (Status, [Component, c_int, Reals]),
    "fmi2GetIntegerStatus": (Status, [Component, c_int, Integers]),
    "fmi2GetBooleanStatus": (Status, [Component, c_int, Booleans]),
    "fmi2GetStringStatus": (Status, [Component, c_int, POINTER(String)]),
}

#: The 44 functions that fmi2Functions.h of FMI 2.0.4 declares (FMI2_Export ... ;), in its order.
FMI2_FUNCTIONS = (
    "fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging",
    "fmi2Instantiate", "fmi2FreeInstance",
    "fmi2SetupExperiment", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode",
    "fmi2Terminate", "fmi2Reset",
    "fmi2GetReal", "fmi2GetInteger", "fmi2GetBoolean", "fmi2GetString",
    "fmi2SetReal", "fmi2SetInteger", "fmi2SetBoolean", "fmi2SetString",
    "fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate", "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2EnterEventMode", "fmi2NewDiscreteStates", "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime", "fmi2SetContinuousStates",
    "fmi2GetDerivatives", "fmi2GetEventIndicators", "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
    "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives",
    "fmi2DoStep", "fmi2CancelStep",
    "fmi2GetStatus", "fmi2GetRealStatus", "fmi2GetIntegerStatus", "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
)

_INSTANTIATE = CFUNCTYPE(Component, String, c_int, String, String, POINTER(fmi2CallbackFunctions), Boolean, Boolean)

#: The FMI 2 names of the functions the version-neutral tests call by their FMI 3 names,
#: where the name is not "fmi2" and the FMI 3 one.
NAMES = {
    "GetFloat64": "fmi2GetReal",
    "SetFloat64": "fmi2SetReal",
    "GetInt64": "fmi2GetInteger",
    "SetInt64": "fmi2SetInteger",
    "GetFMUState": "fmi2GetFMUstate",
    "SetFMUState": "fmi2SetFMUstate",
    "FreeFMUState": "fmi2FreeFMUstate",
    "SerializedFMUStateSize": "fmi2SerializedFMUstateSize",
    "SerializeFMUState": "fmi2SerializeFMUstate",
    "DeserializeFMUState": "fmi2DeSerializeFMUstate",
    # The function that receives startTime and stopTime.
    "Experiment": "fmi2SetupExperiment",
}


def printf(message: str) -> str:
    """What a printf-style logger prints for ``message`` used as the format (the FMU
    doubles every ``%`` and uses no conversion)."""
    return message.replace("%%", "%")



class RawInstance(fmi_raw.RawInstance):
    """One co-simulation instance; every call returns its fmi2Status.

    ``messages`` keeps every logged (status, category, text), the text as a printf-style
    logger prints it; ``formats`` the message arguments as passed, ``instance_names`` the
    instanceName argument of each.
    """

    VR = c_uint
    INTEGER = c_int
    BOOLEAN = c_int  # fmi2Boolean
    BYTE = c_char
    INPUTS_IN_INITIALIZATION_MODE = True

    def _instantiate(self, name: str, logging_on: bool):
        self.instance_names: list[str] = []
        self.formats: list[str] = []
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(self._log)
        self.callbacks.componentEnvironment = None
        return self.fmu.instantiate(
            name.encode(), CO_SIMULATION, self.fmu.token.encode(), None, byref(self.callbacks), False,
            logging_on,
        )

    def _log(self, environment, instance_name, status, category, message):
        self.instance_names.append(instance_name.decode() if instance_name else "")
        self.formats.append(message.decode() if message else "")
        self._keep(status, category, printf(message.decode()) if message else "")

    def arrays(self, vrs, n_vrs: int, values, n_values: int) -> tuple:
        assert n_vrs == n_values, "FMI 2 has one count for both arrays"
        return vrs, n_vrs, values

    def setup_experiment(self, start: float = 0.0, stop: float | None = None) -> int:
        return self.call(
            "fmi2SetupExperiment", False, 0.0, start, stop is not None, 0.0 if stop is None else stop
        )

    def enter_initialization_mode(self, start: float = 0.0, stop: float | None = None) -> int:
        """fmi2SetupExperiment, then (if it succeeded) fmi2EnterInitializationMode."""
        status = self.setup_experiment(start, stop)
        if status != OK:
            return status
        return self.call("fmi2EnterInitializationMode")

    def last_successful_time(self) -> tuple[int, float]:
        value = c_double(math.nan)
        status = self.call("fmi2GetRealStatus", LAST_SUCCESSFUL_TIME, byref(value))
        return status, value.value

    def do_step(self, t: float, h: float) -> tuple[int, float | None]:
        """fmi2DoStep; returns the status and, after fmi2OK or fmi2Discard, the
        fmi2LastSuccessfulTime (None after an error: the error state allows no status query)."""
        status = self.call("fmi2DoStep", t, h, True)
        if status not in (OK, DISCARD):
            return status, None
        query, last = self.last_successful_time()
        assert query == OK, self.messages[-2:]
        return status, last


class Fmu(fmi_raw.Fmu):
    """An extracted FMI 2 FMU: its model description, capability flags and bound library."""

    version = "2.0"
    prefix = "fmi2"
    SLAVE = FMU2Slave
    SIGNATURES = SIGNATURES
    FLOAT_TYPE = "Real"
    STATUS_NAMES = STATUS_NAMES
    INSTANCE = RawInstance
    RENAMED = NAMES
    ARGUMENTS = {"valueReferences": "vr", "values": "value", "nValueReferences": "nvr", "FMUState": "FMUstate"}
    #: fmi2GetXXX is not allowed in instantiated (4.2.4).
    readable_when_instantiated = False

    def __init__(self, fmu_path: Path, unzip_dir: str):
        super().__init__(fmu_path, unzip_dir)
        #: The <ScalarVariable> attributes by name, as written (fmpy fills in FMI 3's
        #: defaults of ``initial``, also for inputs, which have none in FMI 2.0).
        self.xml_attributes = {attributes["name"]: attributes for _, attributes in self.xml_variables}
        self.instantiate = _INSTANTIATE(("fmi2Instantiate", self.dll))
        #: Variables fmi2Get may read in initializationMode (4.2.4, footnote 2): outputs and
        #: the initial unknowns.
        self.initial_unknowns = {u.variable.name for u in self.description.initialUnknowns}

    @staticmethod
    def _xml_variable(element) -> tuple[str, dict]:
        """A <ScalarVariable>: the tag of its type element, its attributes."""
        return element[0].tag, dict(element.attrib)
