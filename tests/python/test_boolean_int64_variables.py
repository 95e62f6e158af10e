"""Boolean and Int64 variables in the Python helpers and the parameter studies.

No FMU has such a variable yet, so these tests add a Boolean and an Int64 parameter to the
checked-in controller description (modelDescription/forearm_lqr.xml) and need no build:

1. ``model_variables`` and ``fmu_variables`` pass a bool to a Boolean and an int to an Int64
   (FMI 2: Integer) and refuse a value of another Python type, naming the variable, and
   ``fmu_instance.Instance`` and the raw instances set each type through its own function;
2. a study takes ``{ value = true }`` on a Boolean and whole numbers in its range on an Int64,
   keeps their Python types in the runs and the results' columns, and reports anything else
   with its field;
3. the study's worker sets each type through its own setter.
"""

from __future__ import annotations

import sys
from ctypes import c_bool, c_double, c_int, c_int64

import pyarrow as pa
import pytest
from fmpy import read_model_description

import fmi2_raw
import fmi_raw
import fmi3_raw
import model_variables
from conftest import REPO_ROOT
from fmu_instance import Instance

sys.path.insert(0, str(REPO_ROOT / "xtask" / "python"))
from fmu_variables import Variables  # noqa: E402
from forearm_sweep import results, sampling, study, worker  # noqa: E402


def typed_lqr(directory, version: str = "3"):
    """The controller's description (FMI 3, or FMI 2 for ``version = "2"``) with the Boolean
    parameter integral_action (start false) and the Int64 parameter horizon in [1, 10]
    (start 3) after its variables, at value references no variable has."""
    suffix = "" if version == "3" else "_fmi2"
    source = REPO_ROOT / "modelDescription" / f"forearm_lqr{suffix}.xml"
    free = max(v.valueReference for v in read_model_description(str(source)).modelVariables) + 1
    common = 'causality="parameter" variability="fixed" initial="exact"'
    if version == "3":
        added = (
            f'    <Boolean name="integral_action" valueReference="{free}" {common} start="false"/>\n'
            f'    <Int64 name="horizon" valueReference="{free + 1}" {common} min="1" max="10" start="3"/>\n'
        )
    else:
        added = (
            f'    <ScalarVariable name="integral_action" valueReference="{free}" {common}>\n'
            '      <Boolean start="false"/>\n    </ScalarVariable>\n'
            f'    <ScalarVariable name="horizon" valueReference="{free + 1}" {common}>\n'
            '      <Integer min="1" max="10" start="3"/>\n    </ScalarVariable>\n'
        )
    path = directory / f"lqr{suffix}.xml"
    path.write_text(source.read_text().replace("  </ModelVariables>", added + "  </ModelVariables>"))
    return read_model_description(str(path), validate=False)


# --- 1. the helpers -----------------------------------------------------------------------------


@pytest.mark.parametrize("version", ["3", "2"])
def test_the_helpers_pass_bools_and_ints_and_refuse_other_types(tmp_path, version):
    description = typed_lqr(tmp_path, version)
    values = {"integral_action": True, "horizon": 7, "strategy": "full_state"}
    numeric = model_variables.numeric(description, values)
    assert numeric["integral_action"] is True
    assert numeric["horizon"] == 7 and type(numeric["horizon"]) is int
    assert numeric["strategy"] == model_variables.item_of(description, "strategy", "full_state")
    for name, wrong in (("integral_action", 1), ("horizon", 2.0), ("horizon", True)):
        with pytest.raises(TypeError, match=f"{name} = {wrong!r}"):
            model_variables.numeric(description, {name: wrong})


def test_the_xtask_variables_pass_bools_and_ints_and_refuse_other_types(tmp_path):
    variables = Variables(typed_lqr(tmp_path))
    assert variables.numeric({"integral_action": False, "horizon": 10}) == {"integral_action": False, "horizon": 10}
    for name, wrong in (("integral_action", 0), ("horizon", 2.5)):
        with pytest.raises(TypeError, match=f"{name} = {wrong!r}"):
            variables.value(name, wrong)


class RecordingFmu:
    """Records every call as (function, value references, values); a getter returns 1 for
    every value reference."""

    def __init__(self):
        self.calls = []

    def __getattr__(self, function):
        def call(vrs, values=None):
            self.calls.append((function, vrs, values))
            return [1] * len(vrs)

        return call


@pytest.mark.parametrize("version", ["3", "2"])
def test_an_instance_sets_and_gets_each_type_through_its_functions(tmp_path, version):
    description = typed_lqr(tmp_path, version)
    i = object.__new__(Instance)  # its FMU only: no instance is made
    i.variables, i.version, i.fmu = model_variables.by_name(description), description.fmiVersion, RecordingFmu()
    i.set({"integral_action": True, "horizon": 4, "strategy": "full_state", "r": 0.5})
    vr = i.vr
    full_state = model_variables.item_of(description, "strategy", "full_state")
    integer, real = ("setInt64", "setFloat64") if version == "3" else ("setInteger", "setReal")
    assert i.fmu.calls == [
        ("setBoolean", [vr("integral_action")], [True]),
        (integer, [vr("horizon")], [4]),
        (integer, [vr("strategy")], [full_state]),
        (real, [vr("r")], [0.5]),
    ]
    values = i.get(["integral_action", "horizon", "r"])
    assert list(values) == [1, 1, 1]
    getters = [call[0] for call in i.fmu.calls[4:]]
    assert getters == ["getBoolean"] + [integer.replace("set", "get"), real.replace("set", "get")]
    assert i.get_one("integral_action") is True


@pytest.mark.parametrize("version", ["3", "2"])
def test_a_raw_instance_sets_each_type_through_its_function(tmp_path, version):
    description = typed_lqr(tmp_path, version)
    raw = fmi3_raw.RawInstance if version == "3" else fmi2_raw.RawInstance

    class Recording(raw):
        def __init__(self):  # no library: every call is recorded
            self.fmu = type("Fmu", (), {"variables": model_variables.by_name(description), "name": staticmethod(str)})
            self.calls = []

        def call(self, function, *args):
            values = args[2]
            self.calls.append((function, values._type_, list(values)))
            return fmi_raw.OK

    i = Recording()
    i.set({"integral_action": True, "horizon": 4, "r": 0.5})
    boolean, integer = (c_bool, c_int64) if version == "3" else (c_int, c_int)
    assert i.calls == [("SetBoolean", boolean, [True] if version == "3" else [1]),
                       ("SetInt64", integer, [4]), ("SetFloat64", c_double, [0.5])]


# --- 2. studies ---------------------------------------------------------------------------------

STUDY = """
name = "typed"
[run]
kind = "fmu"
fmu = "lqr"
duration = 0.0
[sampling]
method = "grid"
[results]
outputs = ["K"]
[parameters]
"""


@pytest.fixture
def descriptions(tmp_path) -> dict:
    plant = read_model_description(str(REPO_ROOT / "modelDescription" / "forearm_plant.xml"))
    return {"plant": plant, "lqr": typed_lqr(tmp_path)}


def load_text(tmp_path, descriptions, text: str) -> study.Study:
    path = tmp_path / "study.toml"
    path.write_text(text)
    return study.load(path, descriptions)


def test_a_study_sets_a_boolean_and_an_int64_as_bool_and_int(tmp_path, descriptions):
    text = STUDY + "integral_action = { value = true }\nhorizon = { values = [2, 10] }\nr = { value = 0.1 }"
    s = load_text(tmp_path, descriptions, text)
    runs = sampling.runs(s)
    assert [r.values for r in runs] == [
        {"integral_action": True, "horizon": 2, "r": 0.1},
        {"integral_action": True, "horizon": 10, "r": 0.1},
    ]
    assert [type(x) for x in runs[0].values.values()] == [bool, int, float]
    nominal = {p.name: (p.type, p.nominal) for p in s.parameters}
    assert nominal["integral_action"] == ("Boolean", False) and nominal["horizon"] == ("Int64", 3)
    assert nominal["r"][0] == "Float64"
    columns = results.schema(s)
    assert columns.field("integral_action").type == pa.bool_()
    assert columns.field("horizon").type == pa.int64()


MISTAKES = [
    ("integral_action = { value = 1 }", 'parameters."integral_action".value', "1 is not true or false"),
    ('integral_action = { values = [true, "false"] }', 'parameters."integral_action".values', "'false' is not true or false"),
    ("integral_action = { linspace = [0, 1, 2] }", 'parameters."integral_action".linspace',
     "Boolean variables take only value or values"),
    ("horizon = { value = 2.5 }", 'parameters."horizon".value', "2.5 is not a whole number"),
    ("horizon = { values = [true] }", 'parameters."horizon".values', "True is not a whole number"),
    ("horizon = { values = [5, 11] }", 'parameters."horizon".values', "11 is outside the range [1, 10]"),
    ("horizon = { value = 0 }", 'parameters."horizon".value', "0 is outside the range [1, 10]"),
]


@pytest.mark.parametrize("line, field, message", MISTAKES, ids=[m[1] + " " + m[2][:16] for m in MISTAKES])
def test_a_wrong_boolean_or_int64_is_reported_with_its_field(tmp_path, descriptions, line, field, message):
    with pytest.raises(study.StudyError) as error:
        load_text(tmp_path, descriptions, STUDY + line)
    lines = [x for x in str(error.value).splitlines() if x.strip().startswith(field)]
    assert any(message in x for x in lines), str(error.value)


# --- 3. the worker ------------------------------------------------------------------------------


def test_the_worker_sets_each_type_through_its_setter(tmp_path, descriptions):
    text = STUDY + 'integral_action = { value = true }\nhorizon = { value = 4 }\nstrategy = { value = "full_state" }\nr = { value = 0.1 }'
    s = load_text(tmp_path, descriptions, text)
    slave = object.__new__(worker.Slave)  # its FMU only: no instance is made
    slave.fmu = RecordingFmu()
    plan = s.plan()["parameters"]
    (run,) = sampling.runs(s)
    for name, value in run.values.items():
        slave.set(plan[name]["targets"]["lqr"], value, plan[name])
    vr = Variables(descriptions["lqr"]).vrs
    full_state = Variables(descriptions["lqr"]).item("strategy", "full_state")
    assert slave.fmu.calls == [
        ("setBoolean", vr(["integral_action"]), [True]),
        ("setInt64", vr(["horizon"]), [4]),
        ("setInt64", vr(["strategy"]), [full_state]),
        ("setFloat64", vr(["r"]), [0.1]),
    ]
