"""The runs of a study: every combination of a grid, or random samples from a seed.

A run's id is a hash of its parameter values alone (names and exact values), so that a
re-run recognises the runs it has done whatever their order or number. Random samples are
drawn as one matrix of uniform numbers from numpy's PCG64 seeded with ``sampling.seed``,
one row per sample and one column per parameter in the file's order: with the same seed,
the first n samples of a larger study are those of a study of n samples. Each sample runs
with every combination of the values of ``sampling.cross`` (last parameter fastest), which
take no column of the matrix: the samples are those of the study without them, and the
runs of sample s are the indices s·C to s·C + C − 1 for C combinations.
"""

from __future__ import annotations

import hashlib
import itertools
import json
from dataclasses import dataclass
from statistics import NormalDist

import numpy as np

from .study import Parameter, Study


@dataclass(frozen=True)
class Run:
    index: int
    id: str
    #: Parameter name -> value (a float, an item name for an enumeration, a bool or an int).
    values: dict


def run_id(values: dict) -> str:
    """16 hex digits of the SHA-256 of the values, floats in their shortest exact form."""
    text = json.dumps(sorted(values.items()), separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _grid_values(p: Parameter) -> list:
    if p.spec == "value":
        return [p.argument]
    if p.spec == "values":
        return list(p.argument)
    first, last, count = p.argument
    space = np.linspace if p.spec == "linspace" else np.geomspace
    return [float(x) for x in space(first, last, count)]


def _from_uniform(p: Parameter, u: float):
    """The value of quantile u in [0, 1) of the parameter's distribution."""
    if p.spec == "value":
        return p.argument
    if p.spec == "values":
        return p.argument[min(int(u * len(p.argument)), len(p.argument) - 1)]
    if p.spec == "uniform":
        low, high = p.argument
        return low + (high - low) * u
    if p.spec == "relative":
        return p.nominal * (1.0 + p.argument * (2.0 * u - 1.0))
    mean, sd = p.argument
    return mean + sd * NormalDist().inv_cdf(u) if sd > 0 and u > 0 else mean


def runs(study: Study) -> list[Run]:
    names = [p.name for p in study.parameters]
    if study.method == "grid":
        rows = itertools.product(*(_grid_values(p) for p in study.parameters))
    else:
        uniform = np.random.Generator(np.random.PCG64(study.seed)).random((study.samples, len(names)))
        samples = ([_from_uniform(p, float(u)) for p, u in zip(study.parameters, row)] for row in uniform)
        names += [p.name for p in study.cross]
        combinations = list(itertools.product(*(p.argument for p in study.cross)))
        rows = (sample + list(combination) for sample in samples for combination in combinations)
    result = []
    for index, row in enumerate(rows):
        values = dict(zip(names, row))
        result.append(Run(index, run_id(values), values))
    return result
