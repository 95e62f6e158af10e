"""An FMU's variables by name, as its model description declares them.

The fmpy masters of xtask/python (the main job's loop, the figures, the parameter studies,
the solver table) address variables by name, Enumeration values by item name, Booleans as
Python bools and Int64s as ints; the value
references and the items' values come from the modelDescription.xml that fmpy's
``read_model_description`` parsed (``modelVariables`` and each Enumeration's
``declaredType``), never from numbers written here
(``tests/python/test_no_literal_value_references.py`` holds the sources to that).
"""

from __future__ import annotations


class Variables:
    """The variables of one model description, by name."""

    def __init__(self, description):
        self.model = description.modelName
        self.by_name = {v.name: v for v in description.modelVariables}

    def variable(self, name: str):
        if name not in self.by_name:
            raise KeyError(f"{self.model} has no variable {name!r}")
        return self.by_name[name]

    def vrs(self, names) -> list[int]:
        """The value references of the variables ``names``, in order."""
        return [self.variable(name).valueReference for name in names]

    def item(self, name: str, item: str) -> int:
        """The value of the item ``item`` of the Enumeration variable ``name``."""
        variable = self.variable(name)
        if variable.type != "Enumeration":
            raise TypeError(f"{name} is a {variable.type}, not an Enumeration")
        items = {i.name: int(i.value) for i in variable.declaredType.items}
        if item not in items:
            raise KeyError(f"{item!r} is no item of {name}: {', '.join(items)}")
        return items[item]

    def value(self, name: str, value):
        """``value`` as the FMI value of the variable ``name``: an Enumeration's item (named) as
        its value, a Boolean as a Python bool, an Int64 as an int, a String as a str, a float
        as is; a value of another Python type is a TypeError naming the variable."""
        variable = self.variable(name)
        if variable.type == "Enumeration":
            return self.item(name, value)
        if variable.type == "Boolean" and not isinstance(value, bool):
            raise TypeError(f"{name} = {value!r}: a Boolean takes true or false")
        if variable.type == "Int64" and (isinstance(value, bool) or not isinstance(value, int)):
            raise TypeError(f"{name} = {value!r}: an Int64 takes a whole number")
        if variable.type == "String" and not isinstance(value, str):
            raise TypeError(f"{name} = {value!r}: a String takes text")
        return value

    def numeric(self, values: dict) -> dict:
        """``values`` (name -> value, an Enumeration's value as its item's name) as FMI values
        (``value``), as fmpy's ``simulate_fmu`` takes start values."""
        return {name: self.value(name, value) for name, value in values.items()}
