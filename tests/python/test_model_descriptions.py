"""Every variable of the FMUs, in both FMI versions, says what it is and in which unit."""

from __future__ import annotations

import subprocess
import xml.etree.ElementTree as ET
import zipfile
from datetime import datetime, timezone
from pathlib import Path

import pytest

DESCRIPTIONS = Path(__file__).resolve().parents[2] / "modelDescription"
FILES = ["forearm_plant.xml", "forearm_lqr.xml", "forearm_plant_fmi2.xml", "forearm_lqr_fmi2.xml"]
#: The reference FMU's: time, three outputs, four parameters.
REFERENCE_FILES = ["forearm_reference.xml", "forearm_reference_fmi2.xml"]


def variables(root: ET.Element):
    """(name, description, unit or None, is real) of every variable, FMI 3 or FMI 2."""
    if root.get("fmiVersion") == "2.0":
        units = {
            t.get("name"): t.find("Real").get("unit")
            for t in root.iter("SimpleType")
            if t.find("Real") is not None
        }
        for v in root.iter("ScalarVariable"):
            real = v.find("Real")
            unit = None
            if real is not None:
                unit = real.get("unit") or units.get(real.get("declaredType"))
            yield v.get("name"), v.get("description"), unit, real is not None
    else:
        units = {t.get("name"): t.get("unit") for t in root.find("TypeDefinitions")}
        for v in root.find("ModelVariables"):
            unit = v.get("unit") or units.get(v.get("declaredType"))
            yield v.get("name"), v.get("description"), unit, v.tag == "Float64"


@pytest.mark.parametrize("file", FILES + REFERENCE_FILES)
def test_every_variable_has_a_description_and_every_real_a_unit(file):
    root = ET.parse(DESCRIPTIONS / file).getroot()
    found = list(variables(root))
    expected = 8 if file in REFERENCE_FILES else 51
    assert len(found) >= expected, f"{file}: {len(found)} variables read"
    missing = [name for name, description, _, _ in found if not (description or "").strip()]
    assert not missing, f"{file}: no description: {missing}"
    no_unit = [name for name, _, unit, real in found if real and not unit]
    assert not no_unit, f"{file}: no unit: {no_unit}"


#: The units of the force–velocity states [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2] (model.md).
STATE_UNITS = ["rad", "rad/s", "N", "N", "m/s", "m/s", "1", "1"]
#: K maps a state deviation onto an excitation (unit 1): column j has 1/unit of state j.
GAIN_UNITS = ["1/rad", "s/rad", "1/N", "1/N", "s/m", "s/m", "1", "1"]


@pytest.mark.parametrize("file", ["forearm_lqr.xml", "forearm_lqr_fmi2.xml"])
def test_the_controller_design_carries_the_units_of_the_states(file):
    units = {name: unit for name, _, unit, _ in variables(ET.parse(DESCRIPTIONS / file).getroot())}
    for j in range(8):
        assert units[f"x_op[{j + 1}]"] == STATE_UNITS[j]
        for i in range(2):
            assert units[f"K[{i + 1},{j + 1}]"] == GAIN_UNITS[j]
    assert units["u_op[1]"] == units["u_op[2]"] == "1"


def test_packages_carry_the_commit_date_as_generation_date(plant_fmu, plant_fmu2, lqr_fmu, lqr_fmu2, reference_fmus):
    committed = subprocess.run(
        ["git", "log", "-1", "--format=%ct"], capture_output=True, text=True, check=True,
        cwd=DESCRIPTIONS.parent,
    ).stdout.strip()
    expected = datetime.fromtimestamp(int(committed), timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
    for fmu in [plant_fmu, plant_fmu2, lqr_fmu, lqr_fmu2, *reference_fmus.values()]:
        with zipfile.ZipFile(fmu) as archive:
            root = ET.fromstring(archive.read("modelDescription.xml"))
        assert root.get("generationDateAndTime") == expected, fmu
    # The checked-in descriptions leave it out: they would change at every commit.
    for file in FILES + REFERENCE_FILES:
        assert ET.parse(DESCRIPTIONS / file).getroot().get("generationDateAndTime") is None
