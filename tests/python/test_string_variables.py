"""String variables through fmi3Get/SetString and fmi2Get/SetString: the controller's
``movement.file`` (issue 17), on both FMI versions of the built controller.

The standards say an FMU copies a String it is given (the importer may free its buffer at
once) and that the pointers fmiGetString returns stay valid until the next call of the
instance; a String is read only through its own getter and written only through its own
setter, a fixed parameter only before initialisation ends.
"""

from __future__ import annotations

import ctypes

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.fmi3 import FMU3Slave

pytestmark = pytest.mark.rust


class Controller:
    """A controller instance with the messages it logs."""

    def __init__(self, path):
        description = read_model_description(str(path))
        self.fmi2 = description.fmiVersion == "2.0"
        self.vr = {v.name: v.valueReference for v in description.modelVariables}
        self.types = {v.name: v.type for v in description.modelVariables}
        self.starts = {v.name: v.start for v in description.modelVariables}
        kind = FMU2Slave if self.fmi2 else FMU3Slave
        self.fmu = kind(
            guid=description.guid,
            unzipDirectory=extract(str(path)),
            modelIdentifier=description.coSimulation.modelIdentifier,
            instanceName="lqr",
        )
        self.messages: list[str] = []
        log = lambda *args: self.messages.append(args[-1].decode())  # noqa: E731
        if self.fmi2:
            self._callbacks = fmi2CallbackFunctions()
            self._callbacks.logger = fmi2CallbackLoggerTYPE(log)
            self.fmu.instantiate(callbacks=self._callbacks)
        else:
            self.fmu.instantiate(logMessage=log)

    def strings(self, vrs) -> list[str]:
        """fmiGetString's values as text (fmpy's FMI 2 getter returns bytes)."""
        return [v.decode() if isinstance(v, bytes) else v for v in self.fmu.getString(vrs)]

    def initialize(self):
        if self.fmi2:
            self.fmu.setupExperiment(startTime=0.0)
            self.fmu.enterInitializationMode()
        else:
            self.fmu.enterInitializationMode(startTime=0.0)
        self.fmu.exitInitializationMode()


@pytest.fixture(params=["3", "2"])
def controller(request, lqr_fmu, lqr_fmu2):
    c = Controller(lqr_fmu if request.param == "3" else lqr_fmu2)
    yield c
    c.fmu.freeInstance()


def test_the_description_declares_a_string_parameter_with_an_empty_start(controller):
    assert controller.types["movement.file"] == "String"
    assert controller.starts["movement.file"] in ("", None)


def set_raw(controller, vr: int, text: bytes | ctypes.Array) -> int:
    """fmiSetString of one value from a C buffer the caller owns; the status."""
    set_string = controller.fmu.fmi2SetString if controller.fmi2 else controller.fmu.fmi3SetString
    vrs = (ctypes.c_uint32 * 1)(vr)
    pointer = ctypes.addressof(text) if isinstance(text, ctypes.Array) else text
    values = (ctypes.c_char_p * 1)(pointer)
    args = (controller.fmu.component, vrs, 1, values) + (() if controller.fmi2 else (1,))
    try:
        return set_string(*args)
    except FMICallException as e:
        return e.status


def test_a_string_set_is_kept_as_a_copy(controller):
    vr = controller.vr["movement.file"]
    text = "/nonexistent/π plan, with spaces.csv"
    buffer = ctypes.create_string_buffer(text.encode())
    assert set_raw(controller, vr, buffer) == 0
    # The importer's buffer is overwritten and gone: the FMU kept its own copy, which the
    # controller reads at the end of initialisation and names in its error.
    ctypes.memset(buffer, ord("x"), len(buffer) - 1)
    del buffer
    if not controller.fmi2:
        assert controller.strings([vr, vr]) == [text, text]
    with pytest.raises(FMICallException):
        controller.initialize()
    assert any(f"movement.file = {text!r}".replace("'", '"') in m for m in controller.messages), (
        controller.messages
    )


def test_a_string_reads_its_start_value(controller):
    controller.initialize()
    vr = controller.vr["movement.file"]
    # Two values in one call: both pointers are valid together.
    assert controller.strings([vr, vr]) == ["", ""]


def test_a_string_is_refused_through_another_types_getter_naming_it(controller):
    if controller.fmi2:  # FMI 2 reads parameters only after initialisation
        controller.initialize()
    vr = controller.vr["movement.file"]
    get = controller.fmu.getReal if controller.fmi2 else controller.fmu.getFloat64
    with pytest.raises(FMICallException):
        get([vr])
    assert any(f"movement.file (value reference {vr}) is of type String" in m for m in controller.messages), (
        controller.messages
    )


def test_a_float_is_refused_through_the_string_setter_naming_it(controller):
    vr = controller.vr["r"]
    assert set_raw(controller, vr, b"0.1") != 0
    assert any(f"r (value reference {vr}) is of type" in m for m in controller.messages), controller.messages


def test_text_that_is_not_utf8_is_refused(controller):
    assert set_raw(controller, controller.vr["movement.file"], b"\xffplan.csv") != 0
    assert any("values[0]" in m and "is not UTF-8" in m for m in controller.messages), controller.messages


def test_a_fixed_string_parameter_cannot_be_set_after_initialization(controller):
    controller.initialize()
    assert set_raw(controller, controller.vr["movement.file"], b"plan.csv") != 0
    assert any("movement.file cannot be set" in m for m in controller.messages), controller.messages
