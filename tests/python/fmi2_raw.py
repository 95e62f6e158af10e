"""Every fmi2 function of an FMU's library through ctypes, returning statuses instead of raising.

The FMI 2 counterpart of ``fmi3_raw``: fmpy's FMU2Slave loads the library (and owns it);
the functions are bound here with the prototypes of fmi2FunctionTypes.h (FMI 2.0.4),
independently of fmpy's wrappers, so that a test can pass any argument, NULL included, and
read the status of every call. ``RawInstance`` offers the helpers of
``fmi3_raw.RawInstance`` under the same names (``set_float64`` is fmi2SetReal,
``set_int64`` fmi2SetInteger, ``enter_initialization_mode`` fmi2SetupExperiment then
fmi2EnterInitializationMode, ...), so that a test can run on either version.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
import zipfile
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

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE

from fmi3_raw import bits, non_finite  # noqa: F401 (the same helpers for FMI 2 values)

#: fmi2Status values.
OK, WARNING, DISCARD, ERROR, FATAL, PENDING = 0, 1, 2, 3, 4, 5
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

#: The FMI 2 names of the functions the version-neutral tests call by their FMI 3 names.
NAMES = {
    "EnterInitializationMode": "fmi2EnterInitializationMode",
    "ExitInitializationMode": "fmi2ExitInitializationMode",
    "DoStep": "fmi2DoStep",
    "GetFloat64": "fmi2GetReal",
    "SetFloat64": "fmi2SetReal",
    "GetInt64": "fmi2GetInteger",
    "SetInt64": "fmi2SetInteger",
    "SetFMUState": "fmi2SetFMUstate",
    "DeserializeFMUState": "fmi2DeSerializeFMUstate",
    # The function that receives startTime and stopTime.
    "Experiment": "fmi2SetupExperiment",
}


def array(ctype, values):
    """A C array of ``values``."""
    values = list(values)
    return (ctype * max(len(values), 1))(*values)


def printf(message: str) -> str:
    """What a printf-style logger prints for ``message`` used as the format (the FMU
    doubles every ``%`` and uses no conversion)."""
    return message.replace("%%", "%")


class Fmu:
    """An extracted FMI 2 FMU: its model description, capability flags and bound library."""

    version = "2.0"

    def __init__(self, fmu_path: Path, unzip_dir: str):
        self.description = read_model_description(str(fmu_path))
        assert self.description.fmiVersion == "2.0", fmu_path
        self.dir = extract(str(fmu_path), unzipdir=unzip_dir)
        with zipfile.ZipFile(fmu_path) as archive:
            root = ET.fromstring(archive.read("modelDescription.xml"))
        #: The <CoSimulation> attributes as written (FMI 2.0 names).
        self.flags = dict(root.find("CoSimulation").attrib)
        #: The <ScalarVariable> elements: attributes and the type element's tag.
        self.xml_variables = [
            (element[0].tag, dict(element.attrib)) for element in root.find("ModelVariables")
        ]
        #: The <ScalarVariable> attributes by name, as written (fmpy fills in FMI 3's
        #: defaults of ``initial``, also for inputs, which have none in FMI 2.0).
        self.xml_attributes = {attributes["name"]: attributes for _, attributes in self.xml_variables}
        self.token = self.description.guid
        self.identifier = self.description.coSimulation.modelIdentifier
        self._slave = FMU2Slave(
            guid=self.token,
            unzipDirectory=self.dir,
            modelIdentifier=self.identifier,
            instanceName="loader",
        )
        dll = self._slave.dll
        self.dll = dll
        self.functions = {
            name: CFUNCTYPE(restype, *argtypes)((name, dll))
            for name, (restype, argtypes) in SIGNATURES.items()
        }
        self.instantiate = _INSTANTIATE(("fmi2Instantiate", dll))
        self.variables = {v.name: v for v in self.description.modelVariables}
        self.by_vr = {v.valueReference: v for v in self.description.modelVariables}
        #: Variables fmi2Get may read in initializationMode (4.2.4, footnote 2): outputs and
        #: the initial unknowns.
        self.initial_unknowns = {u.variable.name for u in self.description.initialUnknowns}

    def flag(self, name: str) -> bool:
        """A boolean capability flag of <CoSimulation>; absent means false."""
        return self.flags.get(name, "false") == "true"

    def float64(self, causality: str | None = None):
        """The Real variables (of one causality, if given), in value-reference order: the
        Float64 variables of the FMI 3 FMU."""
        return sorted(
            (v for v in self.variables.values()
             if v.type == "Real" and causality in (None, v.causality)),
            key=lambda v: v.valueReference,
        )

    def enumerations(self):
        return sorted(
            (v for v in self.variables.values() if v.type == "Enumeration"),
            key=lambda v: v.valueReference,
        )

    def name(self, function: str) -> str:
        """The FMI 2 name of a function the version-neutral tests call by its FMI 3 name."""
        return NAMES[function]

    def new(self, name: str = "raw", logging_on: bool = False) -> "RawInstance":
        return RawInstance(self, name, logging_on)


class RawInstance:
    """One co-simulation instance; every call returns its fmi2Status.

    ``messages`` keeps every logged (status, category, text), the text as a printf-style
    logger prints it; ``formats`` the message arguments as passed, ``instance_names`` the
    instanceName argument of each.
    """

    def __init__(self, fmu: Fmu, name: str = "raw", logging_on: bool = False):
        self.fmu = fmu
        self.messages: list[tuple[int, str, str]] = []
        self.instance_names: list[str] = []
        self.formats: list[str] = []
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(self._log)
        self.callbacks.componentEnvironment = None
        self.pointer = fmu.instantiate(
            name.encode(), CO_SIMULATION, fmu.token.encode(), None, byref(self.callbacks), False,
            logging_on,
        )
        if not self.pointer:
            raise RuntimeError(f"instantiation failed: {self.messages}")
        self.freed = False

    def _log(self, environment, instance_name, status, category, message):
        self.instance_names.append(instance_name.decode() if instance_name else "")
        self.formats.append(message.decode() if message else "")
        self.messages.append(
            (status, category.decode() if category else "", printf(message.decode()) if message else "")
        )

    def call(self, name: str, *args) -> int:
        """Calls fmi2<name> on this instance with ``args`` after the instance argument."""
        return self.fmu.functions[name](self.pointer, *args)

    def logged(self, *parts: str, status: int | None = None, since: int = 0) -> list[str]:
        """Messages (from index ``since`` on) that contain every one of ``parts``."""
        return [
            text
            for s, _, text in self.messages[since:]
            if all(p in text for p in parts) and (status is None or s == status)
        ]

    # --- Typed helpers, named as in fmi3_raw ----------------------------------------------------

    def get_float64(self, vrs) -> tuple[int, list[float]]:
        vrs = list(vrs)
        values = (c_double * max(len(vrs), 1))()
        status = self.call("fmi2GetReal", array(c_uint, vrs), len(vrs), values)
        return status, list(values)[: len(vrs)]

    def set_float64(self, vrs, values) -> int:
        vrs, values = list(vrs), list(values)
        assert len(vrs) == len(values), "FMI 2 has one count for both arrays"
        return self.call("fmi2SetReal", array(c_uint, vrs), len(vrs), array(c_double, values))

    def get_int64(self, vrs) -> tuple[int, list[int]]:
        vrs = list(vrs)
        values = (c_int * max(len(vrs), 1))()
        status = self.call("fmi2GetInteger", array(c_uint, vrs), len(vrs), values)
        return status, list(values)[: len(vrs)]

    def set_int64(self, vrs, values) -> int:
        vrs, values = list(vrs), list(values)
        return self.call("fmi2SetInteger", array(c_uint, vrs), len(vrs), array(c_int, values))

    def set(self, values: dict) -> int:
        """Sets variables by name (Enumeration through fmi2SetInteger); the worst status."""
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
        """Real values by name; asserts the call succeeded."""
        status, values = self.get_float64(self.fmu.variables[n].valueReference for n in names)
        assert status == OK, f"fmi2GetReal returned {STATUS_NAMES[status]}: {self.messages[-3:]}"
        return values

    def snapshot(self) -> dict[str, float]:
        """Every Real variable by name; asserts the call succeeded."""
        variables = self.fmu.float64()
        return dict(zip((v.name for v in variables), self.get(v.name for v in variables)))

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

    def exit_initialization_mode(self) -> int:
        return self.call("fmi2ExitInitializationMode")

    def initialize(self, values: dict | None = None, start: float = 0.0) -> None:
        """Sets ``values`` (inputs once in initializationMode, as FMI 2.0 requires), enters
        and exits initialization mode; asserts each succeeded."""
        values = values or {}
        inputs = {n: x for n, x in values.items() if self.fmu.variables[n].causality == "input"}
        others = {n: x for n, x in values.items() if n not in inputs}
        assert self.set(others) <= WARNING, self.messages[-3:]
        assert self.enter_initialization_mode(start) == OK, self.messages[-3:]
        assert self.set(inputs) <= WARNING, self.messages[-3:]
        assert self.exit_initialization_mode() == OK, self.messages[-3:]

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

    def get_state(self) -> tuple[int, c_void_p]:
        state = c_void_p()
        return self.call("fmi2GetFMUstate", byref(state)), state

    def set_state(self, state: c_void_p) -> int:
        return self.call("fmi2SetFMUstate", state)

    def free_state(self, state: c_void_p) -> int:
        return self.call("fmi2FreeFMUstate", byref(state))

    def serialize(self, state: c_void_p) -> tuple[int, bytes]:
        size = c_size_t()
        status = self.call("fmi2SerializedFMUstateSize", state, byref(size))
        if status != OK:
            return status, b""
        buffer = (c_char * size.value)()
        status = self.call("fmi2SerializeFMUstate", state, buffer, size.value)
        return status, bytes(buffer)

    def deserialize(self, blob: bytes) -> tuple[int, c_void_p]:
        state = c_void_p()
        buffer = (c_char * max(len(blob), 1)).from_buffer_copy(blob.ljust(1, b"\0"))
        return self.call("fmi2DeSerializeFMUstate", buffer, len(blob), byref(state)), state

    def free(self) -> None:
        if not self.freed:
            self.freed = True
            self.fmu.functions["fmi2FreeInstance"](self.pointer)
