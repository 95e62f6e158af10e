"""The Python sources never write a value reference or an Enumeration item as a number.

Value references and items are the model descriptions' (``model_variables`` here,
``xtask/python/fmu_variables.py`` for the xtask scripts); a number written in their place
keeps working only until the description changes. This test parses every source of
``tests/python`` and ``xtask/python`` (the sweeps and the peers included) with ``ast`` and
fails, naming the file, the line and the rule, where

1. an FMI getter or setter (fmpy's ``getFloat64``, ``setInt64``, ``getReal``, …, the raw
   helpers' ``get_float64``, …, the directional derivatives) gets value references that are
   integer literals, a ``range`` of them, or a module constant that holds such a list;
2. an Int64 or Integer setter gets integer literals as the values (the Enumerations' items);
3. a variable's name is paired with an integer literal (a dict entry, a subscript
   assignment, a two-element tuple) that is its value reference, or any integer literal when
   the variable is an Enumeration, or a module constant holding one;
4. an Enumeration item's name is paired with its value (``{"full_state": 3}``);
5. ``pytest.mark.parametrize`` gives an Enumeration variable's name integer literals.

The names, value references and items come from the checked-in ``modelDescription/*.xml``
(which a Rust test holds to the variable tables). A number that is itself under test (a
value reference no variable has, a value that is no item) stays legal on a line that says
"raw number" in a comment, or right under such a comment line. Not caught: numbers the
source computes (``index + 1``) or writes as strings.
"""

from __future__ import annotations

import ast
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SOURCES = sorted([*(REPO / "tests" / "python").glob("*.py"), *(REPO / "xtask" / "python").rglob("*.py")])
MARKER = "raw number"

#: Calls whose first argument is a list of value references.
ACCESSORS = {
    f"{verb}{kind}"
    for verb in ("get", "set")
    for kind in ("Float64", "Float32", "Int64", "Int32", "Real", "Integer", "Boolean", "String", "Binary", "Clock")
} | {"get_float64", "set_float64", "get_int64", "set_int64", "get_boolean", "set_boolean", "get_floats", "set_floats",
     "getDirectionalDerivative", "getAdjointDerivative"}
#: Setters whose second argument holds Enumeration values.
ITEM_SETTERS = {"setInt64", "setInteger", "set_int64"}


def _descriptions():
    """({variable name: value references}, the Enumeration variables, {item name: values})
    over every checked-in model description, FMI 3 and FMI 2."""
    vrs, enumerations, items = {}, set(), {}
    for path in sorted((REPO / "modelDescription").glob("*.xml")):
        root = ET.parse(path).getroot()
        for item in root.iter("Item"):
            items.setdefault(item.get("name"), set()).add(int(item.get("value")))
        for variable in root.find("ModelVariables"):
            name = variable.get("name")
            vrs.setdefault(name, set()).add(int(variable.get("valueReference")))
            if variable.tag == "Enumeration" or variable.find("Enumeration") is not None:
                enumerations.add(name)
    return vrs, enumerations, items


VRS, ENUMERATIONS, ITEMS = _descriptions()


def _int(node) -> int | None:
    """The value of an integer literal (not a bool), else None."""
    if isinstance(node, ast.Constant) and type(node.value) is int:
        return node.value
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
        value = _int(node.operand)
        return None if value is None else -value
    return None


def _literal_list(node) -> bool:
    """A list, tuple or set with an integer literal, or ``range``/``list(range)`` of literals."""
    if isinstance(node, (ast.List, ast.Tuple, ast.Set)):
        return any(_int(e) is not None for e in node.elts)
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Name):
        if node.func.id == "range":
            return any(_int(a) is not None for a in node.args)
        if node.func.id in ("list", "tuple") and node.args:
            return _literal_list(node.args[0])
    return False


def _called(node) -> str | None:
    if isinstance(node.func, ast.Attribute):
        return node.func.attr
    if isinstance(node.func, ast.Name):
        return node.func.id
    return None


class Scan(ast.NodeVisitor):
    def __init__(self, source: str, elsewhere: dict[str, set[str]]):
        self.lines = source.splitlines()
        self.found: list[tuple[int, str]] = []
        self.int_constants: set[str] = set()  # module names bound to an integer literal
        self.vr_lists: set[str] = set()  # module names bound to a list of integer literals
        #: The lists of integer literals of the other modules, by module name.
        self.elsewhere = elsewhere

    def report(self, node, rule: str) -> None:
        line = node.lineno
        near = self.lines[line - 1]
        above = self.lines[line - 2].strip() if line > 1 else ""
        if MARKER in near.lower() or (above.startswith("#") and MARKER in above.lower()):
            return
        self.found.append((line, rule))

    def module_constants(self, tree: ast.Module) -> None:
        for statement in tree.body:
            if isinstance(statement, ast.Assign):
                for target in statement.targets:
                    if isinstance(target, ast.Name):
                        if _int(statement.value) is not None:
                            self.int_constants.add(target.id)
                        elif _literal_list(statement.value):
                            self.vr_lists.add(target.id)

    def numeric(self, node) -> bool:
        """An integer literal, or a module constant holding one."""
        return _int(node) is not None or (isinstance(node, ast.Name) and node.id in self.int_constants)

    def pair(self, node, key, value) -> None:
        """Rules 3 and 4 on a (key, value) pair."""
        if not (isinstance(key, ast.Constant) and isinstance(key.value, str)) or not self.numeric(value):
            return
        name, number = key.value, _int(value)
        if name in ENUMERATIONS:
            self.report(node, f"the Enumeration {name} gets a number, not an item's name")
        elif name in VRS and number in VRS[name]:
            self.report(node, f"the value reference of {name} written as {number}")
        elif name in ITEMS and number in ITEMS[name]:
            self.report(node, f"the item {name} written with its value {number}")

    def vr_argument(self, node) -> bool:
        """Rule 1: literal value references, or a module list of them (also as X[...] or
        list(X.values()) or another module's X)."""
        if _literal_list(node):
            return True
        if isinstance(node, ast.Subscript):
            return self.vr_argument(node.value)
        if isinstance(node, ast.Name):
            return node.id in self.vr_lists
        if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name):
            return node.attr in self.elsewhere.get(node.value.id, ())
        return False

    def visit_Call(self, node: ast.Call) -> None:
        called = _called(node)
        if called in ACCESSORS and node.args and self.vr_argument(node.args[0]):
            self.report(node, f"{called} gets value references as numbers")
        if called in ITEM_SETTERS and len(node.args) > 1 and _literal_list(node.args[1]):
            self.report(node, f"{called} gets Enumeration values as numbers")
        if called == "parametrize" and len(node.args) > 1:
            names = node.args[0]
            if isinstance(names, ast.Constant) and names.value in ENUMERATIONS and _literal_list(node.args[1]):
                self.report(node, f"parametrize gives the Enumeration {names.value} numbers")
        self.generic_visit(node)

    def visit_Dict(self, node: ast.Dict) -> None:
        for key, value in zip(node.keys, node.values):
            self.pair(node, key, value)
        self.generic_visit(node)

    def visit_Tuple(self, node: ast.Tuple) -> None:
        if len(node.elts) == 2:
            self.pair(node, *node.elts)
        self.generic_visit(node)

    def visit_Assign(self, node: ast.Assign) -> None:
        for target in node.targets:
            if isinstance(target, ast.Subscript):
                self.pair(node, target.slice, node.value)
        self.generic_visit(node)


def _scanner(source: str, elsewhere: dict[str, set[str]]) -> tuple[Scan, ast.Module]:
    tree = ast.parse(source)
    scanner = Scan(source, elsewhere)
    scanner.module_constants(tree)
    return scanner, tree


def scan(source: str, elsewhere: dict[str, set[str]] | None = None) -> list[tuple[int, str]]:
    """(line, rule) of every literal value reference or item in ``source``; ``elsewhere``:
    the other modules' lists of integer literals, by module name."""
    scanner, tree = _scanner(source, elsewhere or {})
    scanner.visit(tree)
    return sorted(scanner.found)


def module_lists(sources: dict[str, str]) -> dict[str, set[str]]:
    """The module constants holding lists of integer literals, by module name."""
    return {name: _scanner(source, {})[0].vr_lists for name, source in sources.items()}


def test_the_model_descriptions_give_the_scan_its_names():
    """The scan knows the variables it looks for (else it would pass on anything)."""
    assert VRS["u1"] == {1} and VRS["elbow.angle"] and len(VRS) > 100
    assert {"formulation", "initialization", "strategy"} <= ENUMERATIONS
    assert ITEMS["full_state"] and ITEMS["rest_slack"]


def test_no_source_writes_a_value_reference_or_item_as_a_number():
    sources = {path: path.read_text() for path in SOURCES}
    elsewhere = module_lists({path.stem: source for path, source in sources.items()})
    found = [
        f"{path.relative_to(REPO)}:{line}: {rule}"
        for path, source in sources.items()
        for line, rule in scan(source, elsewhere)
    ]
    assert len(SOURCES) > 30, SOURCES
    assert not found, "\n".join(found)


#: What the Python sources wrote before they read the model descriptions, one case per rule.
REMOVED = {
    "a getter's literal list": "u = lqr.getFloat64([1, 2])",
    "a setter's literal list": "fmu.setFloat64([310, 105], [0.1, 0.2])",
    "a module list of value references": "SIGNALS = list(range(11, 19))\nplant.getFloat64(SIGNALS)",
    "a module list, sliced": "OPERATING_POINT = [620]\nlqr.getFloat64(OPERATING_POINT[:1])",
    "an item as the value of setInt64": "plant.setInt64(vrs, [3])",
    "a value reference by name in a dict": 'RECORDED = {"elbow.angle": 21}',
    "a value reference assigned by name": 'RECORDED["triceps.tendon_strain"] = 32',
    "an Enumeration set to a number": 'i.initialize({"initialization": 2, "initial.elbow.angle": 0.3})',
    "an Enumeration set to a module constant": 'EXPLICIT = 3\nplant.initialize({"initialization": EXPLICIT})',
    "an Enumeration in a name-value tuple": 'for name, value in (("initialization", 2),): pass',
    "an item with its value": 'STRATEGIES = {"joint_position": 1, "muscle_length": 2}',
    "a parametrized Enumeration": '@pytest.mark.parametrize("formulation", [1, 2])\ndef test(formulation): pass',
}


@pytest.mark.parametrize("case", tuple(REMOVED))
def test_the_scan_finds_the_literals_that_were_removed(case):
    assert scan(REMOVED[case]), f"{case}: not found in {REMOVED[case]!r}"


def test_the_scan_follows_another_modules_list():
    elsewhere = module_lists({"demo": "OPERATING_POINT = list(range(620, 628))"})
    assert scan("(target,) = lqr.getFloat64(demo.OPERATING_POINT[:1])", elsewhere)


def test_the_scan_accepts_names_and_marked_raw_numbers():
    allowed = "\n".join([
        'plant.getFloat64(variables.vrs(["u1", "u2"]))',
        'plant.initialize({"initialization": "explicit", "hand_mass": 2})',
        "i.set_int64([9999], [1])  # raw number: no variable has this value reference",
        "# A raw number on purpose: one past the last item.",
        "i.set_int64([v.valueReference], [4])",
        'K = {"K[1,1]": 0.1}',
    ])
    assert scan(allowed) == []
