"""Value references and Enumeration items by name, as the FMU's model description declares them;
the FMI value of a Python value for a variable of any of the FMUs' types.

The Python tests address a variable by its name and an Enumeration value by its item's name;
the numbers come from the modelDescription.xml that fmpy's ``read_model_description`` parsed:
``modelVariables`` with their ``valueReference``, and an Enumeration's ``declaredType`` with
its items (name -> value). A number is written in a test only where the number itself is
under test (a value reference no variable has, a value that is no item), and a comment on
it says "raw number"; ``test_no_literal_value_references.py`` holds the sources to that.
"""

from __future__ import annotations


def by_name(description) -> dict:
    """The model variables of ``description`` by name."""
    return {v.name: v for v in description.modelVariables}


def items(variable) -> dict[str, int]:
    """The items of the Enumeration ``variable``: name -> value."""
    if variable.type != "Enumeration":
        raise TypeError(f"{variable.name} is a {variable.type}, not an Enumeration")
    return {item.name: int(item.value) for item in variable.declaredType.items}


def item_value(variable, item: str) -> int:
    """The value of the item ``item`` of the Enumeration ``variable``; an item is named, never
    given as its number."""
    choices = items(variable)
    if not isinstance(item, str):
        raise TypeError(f"{variable.name} = {item!r}: name the item, one of {', '.join(choices)}")
    if item not in choices:
        raise KeyError(f"{item!r} is no item of {variable.name}: {', '.join(choices)}")
    return choices[item]


def item_of(description, name: str, item: str) -> int:
    """The value of the item ``item`` of the Enumeration variable ``name``."""
    return item_value(by_name(description)[name], item)


INTEGERS = ("Int64", "Integer")  # FMI 3, FMI 2
FLOATS = ("Float64", "Real")


def fmi_value(variable, value):
    """``value`` as the FMI value of ``variable``: an Enumeration's item (named) as its value, a
    Boolean as a Python bool, an Int64 (FMI 2: Integer) as an int, a float as is. A value of
    another Python type is a TypeError naming the variable: 1 is no Boolean, 2.0 no Int64."""
    if variable.type == "Enumeration":
        return item_value(variable, value)
    if variable.type == "Boolean" and not isinstance(value, bool):
        raise TypeError(f"{variable.name} = {value!r}: a Boolean takes true or false")
    if variable.type in INTEGERS and (isinstance(value, bool) or not isinstance(value, int)):
        raise TypeError(f"{variable.name} = {value!r}: an {variable.type} takes a whole number")
    return value


def numeric(description, values: dict) -> dict:
    """``values`` (variable name -> value, an Enumeration's value as its item's name) as FMI
    values (``fmi_value``): start values as fmpy's ``simulate_fmu`` takes them."""
    variables = by_name(description)
    return {name: fmi_value(variables[name], value) for name, value in values.items()}
