"""A study file: read, checked against the FMUs' model descriptions, and turned into the plan
that every run follows.

The format is in docs/sweeps.md. Every problem of a file is reported at once, each naming
its field (``parameters."forearm.mass".relative``, ``sampling.samples``, …), before anything
runs.
"""

from __future__ import annotations

import difflib
import math
import re
import tomllib
from dataclasses import dataclass
from pathlib import Path

from demo import PERTURBATION

from . import metrics

ROLES = ("plant", "lqr")
KINDS = ("loop", "fmu")
METHODS = ("grid", "random")
DESIGNS = ("matched", "nominal")
PLOTS = ("gains", "monte_carlo", "cross")
#: Sampling keys of a parameter: those of a grid, those of random sampling.
GRID_SPECS = ("value", "values", "linspace", "logspace")
RANDOM_SPECS = ("value", "values", "uniform", "normal", "relative")
#: The types of settable variables, and for the discrete ones what a value must be.
TYPES = ("Float64", "Enumeration", "Boolean", "Int64")
DISCRETE = {
    "Boolean": (lambda x: isinstance(x, bool), "true or false"),
    "Int64": (lambda x: isinstance(x, int) and not isinstance(x, bool), "a whole number"),
}
#: Plant variables the closed loop sets itself.
LOOP_SETS = ("u1", "u2", "initialization")
LOOP_SETS_PREFIX = "initial."

KEYS = {
    "": ("name", "description", "run", "sampling", "parameters", "results"),
    "run": ("kind", "fmu", "duration", "step", "perturbation", "controller_design"),
    "sampling": ("method", "samples", "seed", "cross"),
    "results": ("outputs", "metrics", "settling_band", "plot"),
}


class StudyError(ValueError):
    """A study file that cannot run; the message lists every problem, one a line."""


@dataclass(frozen=True)
class Parameter:
    name: str
    #: The FMUs it is set on, with its value reference in each.
    targets: dict[str, int]
    #: Enumeration items (name -> value); None for another type.
    items: dict[str, int] | None
    #: The FMU's start value (an item name for an enumeration, a bool for a Boolean, an int
    #: for an Int64).
    nominal: float | str | bool | int
    #: How it is sampled: one of GRID_SPECS or RANDOM_SPECS, and its argument.
    spec: str
    argument: object
    #: Its FMI 3 type: Float64, Enumeration, Boolean or Int64.
    type: str = "Float64"


@dataclass(frozen=True)
class Output:
    """A variable read at the end of every run, in the column ``name``."""

    name: str
    role: str
    vr: int


@dataclass(frozen=True)
class Study:
    name: str
    description: str
    kind: str
    fmu: str | None
    duration: float
    step: float
    perturbation: tuple[float, ...]
    controller_design: str
    method: str
    samples: int | None
    seed: int | None
    parameters: tuple[Parameter, ...]
    #: Parameters run at each of their values for every random sample (sampling.cross).
    cross: tuple[Parameter, ...]
    outputs: tuple[Output, ...]
    metrics: tuple[str, ...]
    settling_band: float
    plot: str | None

    @property
    def roles(self) -> tuple[str, ...]:
        """The FMUs every run instantiates."""
        return ROLES if self.kind == "loop" else (self.fmu,)

    def plan(self) -> dict:
        """What a worker needs to run any of the study's runs, in plain values."""
        return {
            "kind": self.kind,
            "roles": list(self.roles),
            "duration": self.duration,
            "step": self.step,
            "perturbation": list(self.perturbation),
            "parameters": {
                p.name: {"targets": dict(p.targets), "items": p.items, "type": p.type}
                for p in (*self.parameters, *self.cross)
            },
            "outputs": [(o.name, o.role, o.vr) for o in self.outputs],
            "metrics": list(self.metrics),
            "settling_band": self.settling_band,
        }

    def fingerprint(self) -> dict:
        """Everything a run's result depends on besides its parameter values: results made
        under another fingerprint are not this study's."""
        plan = self.plan()
        plan["controller_design"] = self.controller_design
        plan["parameters"] = sorted(plan["parameters"])
        if self.cross:  # (a key of its own only then: results of studies without stay valid)
            plan["cross"] = [p.name for p in self.cross]
        return plan


class _Problems(list):
    def add(self, field: str, message: str) -> None:
        self.append(f"{field}: {message}")


def load(path: Path, descriptions: dict) -> Study:
    """Reads the study file at ``path``; ``descriptions`` maps "plant" and "lqr" to fmpy
    model descriptions. Raises StudyError listing every problem."""
    try:
        document = tomllib.loads(Path(path).read_text())
    except (OSError, tomllib.TOMLDecodeError) as error:
        raise StudyError(f"{path}: {error}") from None
    problems = _Problems()
    study = _parse(document, descriptions, problems)
    if problems:
        raise StudyError(f"{path}:\n" + "\n".join(f"  {p}" for p in problems))
    return study


def _table(document: dict, key: str, problems: _Problems) -> dict:
    value = document.get(key, {})
    if not isinstance(value, dict):
        problems.add(key, "must be a table")
        return {}
    for unknown in sorted(set(value) - set(KEYS[key])):
        problems.add(f"{key}.{unknown}", f"unknown key; one of {', '.join(KEYS[key])}")
    return value


def _choice(table: dict, field: str, key: str, choices, default, problems: _Problems):
    value = table.get(key, default)
    if value not in choices:
        problems.add(field, f"{value!r} is not one of {', '.join(map(repr, choices))}")
        return default
    return value


def _number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _parse(document: dict, descriptions: dict, problems: _Problems) -> Study:
    for unknown in sorted(set(document) - set(KEYS[""])):
        problems.add(unknown, f"unknown key; one of {', '.join(KEYS[''])}")
    name = document.get("name")
    if not isinstance(name, str) or not re.fullmatch(r"[A-Za-z0-9_-]+", name):
        problems.add("name", "required: letters, digits, '_' or '-' (it names the output folder)")
    description = document.get("description", "")
    run = _table(document, "run", problems)
    sampling = _table(document, "sampling", problems)
    results = _table(document, "results", problems)
    parameters = document.get("parameters", {})
    if not isinstance(parameters, dict) or not parameters:
        problems.add("parameters", "required: a table of at least one parameter")
        parameters = {}

    kind = _choice(run, "run.kind", "kind", KINDS, "loop", problems)
    fmu = None
    if kind == "fmu":
        fmu = _choice(run, "run.fmu", "fmu", ROLES, "plant", problems)
    elif "fmu" in run:
        problems.add("run.fmu", 'only for kind = "fmu"')
    design = _choice(run, "run.controller_design", "controller_design", DESIGNS, "matched", problems)
    if kind != "loop" and "controller_design" in run:
        problems.add("run.controller_design", 'only for kind = "loop"')
    experiment = descriptions[fmu or "plant"].defaultExperiment
    duration = run.get("duration", float(experiment.stopTime))
    step = run.get("step", float(experiment.stepSize))
    if not _number(step) or step <= 0:
        problems.add("run.step", f"{step!r}: must be a positive number of seconds")
        step = 1.0
    if not _number(duration) or duration < 0 or (kind == "loop" and duration == 0):
        problems.add("run.duration", f"{duration!r}: must be a number of seconds, >= 0 (> 0 for a loop)")
        duration = 0.0
    elif abs(round(duration / step) * step - duration) > 1e-9 * max(duration, 1.0):
        problems.add("run.duration", f"{duration} s is not a whole number of steps of {step} s")
    perturbation = run.get("perturbation", list(PERTURBATION))
    if kind != "loop" and "perturbation" in run:
        problems.add("run.perturbation", 'only for kind = "loop"')
    if not (isinstance(perturbation, list) and len(perturbation) == 8 and all(map(_number, perturbation))):
        problems.add("run.perturbation", "must be 8 numbers, on [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2]")
        perturbation = list(PERTURBATION)

    method = _choice(sampling, "sampling.method", "method", METHODS, "grid", problems)
    samples = seed = None
    if method == "random":
        samples, seed = sampling.get("samples"), sampling.get("seed")
        if not isinstance(samples, int) or isinstance(samples, bool) or samples < 1:
            problems.add("sampling.samples", f"{samples!r}: required, a whole number >= 1")
        if not isinstance(seed, int) or isinstance(seed, bool) or seed < 0:
            problems.add("sampling.seed", f"{seed!r}: required, a whole number >= 0")
    else:
        for key in ("samples", "seed"):
            if key in sampling:
                problems.add(f"sampling.{key}", 'only for method = "random"')

    roles = ROLES if kind == "loop" else (fmu,)
    parsed = tuple(
        p
        for name, spec in parameters.items()
        if (p := _parameter(f'parameters."{name}"', name, spec, kind, roles, design, method, descriptions, problems))
    )
    crossed = _cross(sampling.get("cross", {}), parameters, kind, roles, design, method, descriptions, problems)
    outputs = _outputs(results.get("outputs", []), roles, descriptions, problems)
    wanted = results.get("metrics", [])
    allowed = metrics.ALL if kind == "loop" else (("peak_tendon_strain",) if fmu == "plant" else ())
    if not isinstance(wanted, list):
        problems.add("results.metrics", "must be a list")
        wanted = []
    for m in wanted:
        if m not in metrics.ALL:
            problems.add("results.metrics", f"{m!r} is not one of {', '.join(metrics.ALL)}")
        elif m not in allowed or (kind == "fmu" and duration == 0):
            problems.add("results.metrics", f"{m!r} needs a closed loop (peak_tendon_strain: the plant stepped)")
    for m in ("settling_time", "overshoot"):
        if m in wanted and kind == "loop" and perturbation[0] == 0:
            problems.add("results.metrics", f"{m} needs a perturbation of θ (run.perturbation[0] != 0)")
    band = results.get("settling_band", metrics.SETTLING_BAND)
    if not _number(band) or not 0 < band < 1:
        problems.add("results.settling_band", f"{band!r}: a fraction of the initial deviation, in (0, 1)")
    plot = results.get("plot")
    names = {p.name for p in (*parsed, *crossed)}
    if plot is not None and plot not in PLOTS:
        problems.add("results.plot", f"{plot!r} is not one of {', '.join(PLOTS)}")
    elif plot == "gains" and not ({"strategy", "r"} <= names and any(o.name.startswith("K[") for o in outputs)):
        problems.add("results.plot", '"gains" needs the parameters strategy and r and the output K')
    elif plot == "monte_carlo" and not wanted:
        problems.add("results.plot", '"monte_carlo" needs metrics')
    elif plot == "cross" and not (any(len(p.argument) > 1 for p in crossed)
                                  and {"final_error", "overshoot", "settling_time"} <= set(wanted)):
        problems.add("results.plot", '"cross" needs a sampling.cross parameter of several values and the metrics '
                     "final_error, overshoot and settling_time")
    columns = [*names, *(o.name for o in outputs), *(c for m in wanted if m in metrics.ALL for c in metrics.columns(m))]
    for clash in sorted({c for c in columns if columns.count(c) > 1}):
        problems.add("results.outputs", f"{clash!r} would name two columns (parameters, outputs and metrics share the table)")
    if not results.get("outputs") and not wanted:
        problems.add("results", "nothing to report: give outputs or metrics")
    return Study(
        name=name if isinstance(name, str) else "",
        description=str(description),
        kind=kind,
        fmu=fmu,
        duration=float(duration),
        step=float(step),
        perturbation=tuple(float(x) for x in perturbation),
        controller_design=design,
        method=method,
        samples=samples,
        seed=seed,
        parameters=parsed,
        cross=crossed,
        outputs=outputs,
        metrics=tuple(wanted),
        settling_band=float(band) if _number(band) else metrics.SETTLING_BAND,
        plot=plot,
    )


def _variables(description) -> dict:
    return {v.name: v for v in description.modelVariables}


def _suggest(name: str, names) -> str:
    close = difflib.get_close_matches(name, list(names), n=3)
    return f" (did you mean {', '.join(close)}?)" if close else ""


def _cross(cross, parameters, kind, roles, design, method, descriptions, problems) -> tuple[Parameter, ...]:
    """The parameters of sampling.cross (name -> list of values), checked like a grid's values."""
    if not isinstance(cross, dict):
        problems.add("sampling.cross", "must be a table of parameter names and lists of values")
        return ()
    if cross and method != "random":
        problems.add("sampling.cross", 'only for method = "random" (a grid runs every combination already)')
        return ()
    crossed = []
    for name, values in cross.items():
        field = f'sampling.cross."{name}"'
        if name in parameters:
            problems.add(field, "is in [parameters] too: give each parameter in one place")
        elif not isinstance(values, list) or not values:
            problems.add(field, "must be a non-empty list of values")
        elif p := _parameter(field, name, {"values": values}, kind, roles, design, "grid", descriptions, problems):
            if len(set(p.argument)) < len(p.argument):
                problems.add(field, f"{p.argument}: lists a value twice")
            crossed.append(p)
    return tuple(crossed)


def _parameter(field, name, spec, kind, roles, design, method, descriptions, problems) -> Parameter | None:
    found = {role: _variables(descriptions[role]).get(name) for role in roles}
    found = {role: v for role, v in found.items() if v is not None}
    if not found:
        names = set().union(*(_variables(descriptions[r]) for r in roles))
        fmus = " or ".join(descriptions[r].coSimulation.modelIdentifier + ".fmu" for r in roles)
        problems.add(field, f"no such variable in {fmus}{_suggest(name, names)}")
        return None
    if kind == "loop" and "plant" in found and (name in LOOP_SETS or name.startswith(LOOP_SETS_PREFIX)):
        problems.add(field, "the closed loop sets it (the start is x_op + run.perturbation)")
        return None
    if kind == "loop" and name == "formulation":
        problems.add(field, "the closed loop starts the plant at x_op + run.perturbation in the states of "
                     "force_velocity, the default formulation; another formulation would not start")
        return None
    settable = ("parameter", "input") if kind == "fmu" else ("parameter",)
    for role, v in found.items():
        if v.causality not in settable:
            problems.add(field, f"is a {v.causality} of the {role} FMU, not settable")
            return None
    if kind == "loop" and len(found) == 2 and design == "nominal":
        found = {"plant": found["plant"]}
    variable = next(iter(found.values()))
    items = None
    if variable.type not in TYPES:
        problems.add(field, f"is a {variable.type}: a study sets {', '.join(TYPES)} variables")
        return None
    if variable.type == "Enumeration":
        items = {item.name: int(item.value) for item in variable.declaredType.items}
        nominal = next(n for n, v in items.items() if v == int(variable.start))
    elif variable.type == "Boolean":
        nominal = variable.start == "true"
    elif variable.type == "Int64":
        nominal = int(variable.start)
    else:
        nominal = float(variable.start)
    if not isinstance(spec, dict) or len(spec) != 1:
        problems.add(field, "must be a table of one sampling key, e.g. { values = [...] }")
        return None
    ((key, argument),) = spec.items()
    allowed = GRID_SPECS if method == "grid" else RANDOM_SPECS
    if key not in allowed:
        problems.add(f"{field}.{key}", f"not a key of method = {method!r}; one of {', '.join(allowed)}")
        return None
    if variable.type in DISCRETE:
        checked = _discrete(f"{field}.{key}", key, argument, variable.type, problems)
    else:
        checked = _spec(f"{field}.{key}", key, argument, items, nominal, problems)
    if checked is None:
        return None
    for role, v in found.items():
        _in_range(f"{field}.{key}", key, checked, items, nominal, v, descriptions[role], problems)
    return Parameter(
        name=name,
        targets={role: v.valueReference for role, v in found.items()},
        items=items,
        nominal=nominal,
        spec=key,
        argument=checked,
        type=variable.type,
    )


def _discrete(field, key, argument, type_, problems):
    """The value or values of a Boolean (TOML true, false) or an Int64 (whole numbers), or
    None (with a problem) if they are wrong."""
    values = [argument] if key == "value" else argument
    takes = DISCRETE[type_]
    if key not in ("value", "values") or not isinstance(values, list) or not values:
        problems.add(field, f"{type_} variables take only value or values ({takes[1]})")
        return None
    for x in values:
        if not takes[0](x):
            problems.add(field, f"{x!r} is not {takes[1]}")
            return None
    return values[0] if key == "value" else list(values)


def _spec(field, key, argument, items, nominal, problems):
    """The sampling argument in canonical form, or None (with a problem) if it is wrong."""
    if items is not None:
        values = [argument] if key == "value" else argument
        if key not in ("value", "values") or not isinstance(values, list) or not values:
            problems.add(field, f"an enumeration takes value = item or values = [items]: {', '.join(items)}")
            return None
        by_value = {v: n for n, v in items.items()}
        names = []
        for x in values:
            if isinstance(x, str):
                item = x if x in items else None
            else:  # an item's value (a bool, list or table is none)
                item = by_value.get(x) if type(x) is int else None
            if item is None:
                problems.add(field, f"{x!r} is not an item: {', '.join(items)}")
                return None
            names.append(item)
        return names[0] if key == "value" else names
    if key == "value":
        if not _number(argument):
            problems.add(field, f"{argument!r}: must be a number")
            return None
        return float(argument)
    if key == "values":
        if not isinstance(argument, list) or not argument or not all(map(_number, argument)):
            problems.add(field, "must be a non-empty list of numbers")
            return None
        return [float(x) for x in argument]
    if key in ("linspace", "logspace"):
        if not (isinstance(argument, list) and len(argument) == 3 and all(map(_number, argument))):
            problems.add(field, "must be [first, last, count]")
            return None
        first, last, count = argument
        if not isinstance(count, int) or count < 1:
            problems.add(field, f"count {count!r} must be a whole number >= 1")
            return None
        if key == "logspace" and (first <= 0 or last <= 0):
            problems.add(field, "first and last must be positive (they are the values, not exponents)")
            return None
        return [float(first), float(last), count]
    if key in ("uniform", "normal"):
        if not (isinstance(argument, list) and len(argument) == 2 and all(map(_number, argument))):
            problems.add(field, "must be [low, high]" if key == "uniform" else "must be [mean, standard deviation]")
            return None
        a, b = map(float, argument)
        if (key == "uniform" and not a < b) or (key == "normal" and b < 0):
            problems.add(field, "needs low < high" if key == "uniform" else "needs a standard deviation >= 0")
            return None
        return [a, b]
    # relative: uniform within ±argument of the nominal value.
    if not _number(argument) or not 0 < argument < 1:
        problems.add(field, f"{argument!r}: a fraction in (0, 1), e.g. 0.2 for ±20 %")
        return None
    if nominal == 0:
        problems.add(field, "the nominal value is 0: a relative spread is empty (use uniform)")
        return None
    return float(argument)


def _bounds(key, argument, nominal) -> list[float]:
    """The extreme values a float parameter's sampling can give (none for normal)."""
    if key == "value":
        return [argument]
    if key in ("values", "uniform"):
        return list(argument)
    if key in ("linspace", "logspace"):
        return argument[:2]
    if key == "relative":
        return [nominal * (1 - argument), nominal * (1 + argument)]
    return []


def _in_range(field, key, argument, items, nominal, variable, description, problems) -> None:
    if items is not None or variable.type == "Boolean":
        return
    number = int if variable.type == "Int64" else float
    low = number(variable.min) if variable.min is not None else -math.inf
    high = number(variable.max) if variable.max is not None else math.inf
    for x in _bounds(key, argument, nominal):
        if not low <= x <= high:
            fmu = description.coSimulation.modelIdentifier
            problems.add(field, f"{x} is outside the range [{low}, {high}] that {fmu}.fmu declares")


def _outputs(names, roles, descriptions, problems) -> tuple[Output, ...]:
    if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
        problems.add("results.outputs", "must be a list of variable names")
        return ()
    outputs = []
    for name in names:
        for role in roles:
            variables = _variables(descriptions[role])
            matches = [v for n, v in variables.items() if n == name or n.startswith(name + "[")]
            if matches:
                for v in matches:
                    if v.type == "Float64":
                        outputs.append(Output(v.name, role, v.valueReference))
                    else:
                        problems.add("results.outputs", f"{v.name!r} has type {v.type}: only Float64 variables are read")
                break
        else:
            known = set().union(*(_variables(descriptions[r]) for r in roles))
            problems.add("results.outputs", f"{name!r}: no such variable{_suggest(name, known)}")
    return tuple(outputs)
