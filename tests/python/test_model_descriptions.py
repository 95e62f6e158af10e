"""Every variable of both FMUs, in both FMI versions, says what it is and in which unit."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

DESCRIPTIONS = Path(__file__).resolve().parents[2] / "modelDescription"
FILES = ["forearm_plant.xml", "forearm_lqr.xml", "forearm_plant_fmi2.xml", "forearm_lqr_fmi2.xml"]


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


@pytest.mark.parametrize("file", FILES)
def test_every_variable_has_a_description_and_every_real_a_unit(file):
    root = ET.parse(DESCRIPTIONS / file).getroot()
    found = list(variables(root))
    assert len(found) > 50, f"{file}: {len(found)} variables read"
    missing = [name for name, description, _, _ in found if not (description or "").strip()]
    assert not missing, f"{file}: no description: {missing}"
    no_unit = [name for name, _, unit, real in found if real and not unit]
    assert not no_unit, f"{file}: no unit: {no_unit}"
