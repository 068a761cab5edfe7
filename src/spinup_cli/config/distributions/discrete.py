"""The kinds that draw from a list of values: a weighted choice, a file's column."""

from __future__ import annotations

import hashlib
import math
import numbers
from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import Field, model_validator

from .base import Discrete, Distribution


class Choice(Discrete):
    ENDS = "its {} choice"

    distribution: Literal["choice"]
    values: list = Field(min_length=1)  # each checked as the input's own table checks it
    weights: list[float] | None = None

    @model_validator(mode="after")
    def _weights(self):
        if self.weights is not None:
            if len(self.weights) != len(self.values):
                raise ValueError(
                    f"weights must be a list of {len(self.values)} numbers, one per value"
                )
            if min(self.weights) < 0 or sum(self.weights) <= 0:
                raise ValueError("weights must be >= 0 and not all 0")
        return self

    @classmethod
    def validated(cls, name, model, spec, check, base):
        values = tuple(check(v) for v in model.values)
        return Distribution(cls.name(), (), values, tuple(model.weights or ()))

    def weighted(self):
        """``(value, weight)`` pairs, equal weights where none are given."""
        given = self.given
        weights = given.weights or (1.0,) * len(given.values)
        return list(zip(given.values, weights, strict=True))

    def drawn(self):
        """The values with a weight above 0: a value of weight 0 is never drawn."""
        return tuple(value for value, weight in self.weighted() if weight > 0)

    def reach(self, far_quantile):
        return self.drawn(), {}

    def median(self):
        """Of numbers the value at half the weight, in increasing order; of names
        the most likely one."""
        pairs = self.weighted()
        if not all(isinstance(value, numbers.Number) for value, _ in pairs):
            return max(pairs, key=lambda pair: pair[1])[0]
        total, running = math.fsum(weight for _, weight in pairs), 0.0
        for number, weight in sorted(pairs):
            running += weight
            if running >= total / 2:
                return number

    def sample(self, uniforms):
        """The values at uniform numbers in (0, 1), each over its share of the weights."""
        given = self.given
        weights = np.asarray(given.weights or [1.0] * len(given.values), dtype=np.float64)
        edges = np.cumsum(weights) / weights.sum()
        index = np.minimum(np.searchsorted(edges, uniforms, side="right"), len(edges) - 1)
        return np.asarray(given.values, dtype=object)[index]  # axes.axis_array types them

    def describe(self):
        pairs = self.weighted()
        total = math.fsum(weight for _, weight in pairs)
        return "choice of " + ", ".join(f"{v} ({w / total:.0%})" for v, w in pairs)

    def recorded(self):
        given = self.given
        weights = {"weights": list(given.weights)} if given.weights else {}
        return {"values": list(given.values), **weights}


class Empirical(Discrete):
    ENDS = "the {} value in its file"

    distribution: Literal["empirical"]
    path: str  # a CSV or Parquet file, relative to the config
    column: str

    @classmethod
    def validated(cls, name, model, spec, check, base):
        values = _empirical_values(spec, base)
        check(float(values.min()))
        check(float(values.max()))
        return Distribution(cls.name(), (("path", model.path), ("column", model.column)), values)

    def reach(self, far_quantile):
        return self.support(), {}

    def median(self):
        """The file's median: the lower one of an even count, a value of the file."""
        values = sorted(self.given.values)
        return values[(len(values) - 1) // 2]

    def sample(self, uniforms):
        """The file's values resampled: value ``floor(u n)`` at uniform number u."""
        values = np.asarray(self.given.values, dtype=np.float64)
        index = np.minimum((uniforms * len(values)).astype(np.int64), len(values) - 1)
        return values[index]

    def describe(self):
        return f"empirical, {len(self.given.values)} values resampled"

    def recorded(self):
        """The data's digest, not only its file name."""
        digest = hashlib.sha256(np.asarray(self.given.values, dtype=np.float64).tobytes())
        return {"values_sha256": digest.hexdigest()}


def _empirical_values(spec, base):
    """The numbers of an empirical input's file column; a path is relative to the config."""
    path = Path(spec["path"])
    if not path.is_absolute() and base is not None:
        path = Path(base).parent / path
    try:
        if path.suffix.lower() == ".parquet":
            import pyarrow.parquet as pq

            table = pq.read_table(path)
            names = table.column_names
            column = table.column(spec["column"]).to_numpy() if spec["column"] in names else None
        else:
            import csv

            with path.open(newline="") as handle:
                reader = csv.DictReader(handle)
                rows = list(reader)
                names = list(reader.fieldnames or [])
            column = [row[spec["column"]] for row in rows] if spec["column"] in names else None
    except (OSError, ValueError) as exc:
        raise ValueError(f"cannot read {path}: {exc}") from None
    if not names:
        raise ValueError(f"{path} is empty: no header, no rows")
    if column is None:
        raise ValueError(f"{path} has no column {spec['column']!r}; it has {', '.join(names)}")
    if len(column) == 0:
        raise ValueError(f"{path} has no rows, only its header: give it the values to resample")
    try:
        values = np.asarray(column, dtype=np.float64)
    except ValueError:
        raise ValueError(f"column {spec['column']!r} of {path} is not all numbers") from None
    if values.size == 0 or not np.isfinite(values).all():
        raise ValueError(f"column {spec['column']!r} of {path} is empty or not all finite")
    return values
