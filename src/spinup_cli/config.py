"""TOML sweep configs: loading, validation, resolved parameters.

Validation is pydantic's: every table forbids unknown keys (a typo must not
fall back to a default silently), numbers are strict and finite (a string, a
boolean or ``inf`` is not a mass), and every missing key takes the Boeing
747-400 baseline (docs/configuration.md lists them all). Any problem becomes
one :class:`ConfigError` naming the file, the key, its line where it can be
found, and what to change.
"""

from __future__ import annotations

import difflib
import hashlib
import itertools
import json
import math
import os
import re
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    PrivateAttr,
    ValidationError,
    field_validator,
    model_validator,
)

from .physics import gear, tire


class ConfigError(ValueError):
    """A config that cannot be used: where, which key, what is wrong."""

    def __init__(self, source, key, message, line=None):
        self.source = str(source)
        self.key = key
        self.line = line
        self.message = message
        where = self.source if line is None else f"{self.source}:{line}"
        super().__init__(f"{where}: {key}: {message}" if key else f"{where}: {message}")


DOCS = "docs/configuration.md"  # every key, its unit and default: named in messages
MAX_POINTS = 2**63 - 1  # grid indices are int64
LISTED_VALUES = 100_000  # a longer range is written as its three numbers, not its values


class _Table(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True, frozen=True, allow_inf_nan=False)


class Aircraft(_Table):
    name: str = "Boeing 747-400"
    mass: float = Field(295743.0, gt=0)  # kg
    main_gear_wheels: int = Field(16, ge=1)
    gear_stiffness: float = Field(5.0e6, gt=0)  # N/m, all struts together
    gear_damping: float = Field(5.473e6, ge=0)  # N s/m
    # kg, all legs: axles, wheels, tires, brakes (vertical_load = "tire"; docs/model.md)
    unsprung_mass: float = Field(6000.0, gt=0)
    gravity: float = Field(9.81, gt=0)  # m/s^2


class Tire(_Table):
    radius: float = Field(0.622, gt=0)  # m, unloaded
    mass: float = Field(110.0, ge=0)  # kg
    vertical_stiffness: float = Field(1.7e6, gt=0)  # N/m
    tread_density: float | None = Field(None, gt=0)  # kg/m^3: adds the rubber mass worn


class Rim(_Table):
    radius: float = Field(0.255, ge=0)  # m
    mass: float = Field(74.4, ge=0)  # kg


class Wheel(_Table):
    inertia: float | None = Field(None, gt=0)  # kg m^2, overrides tire and rim


class Friction(_Table):
    sigma0: float = Field(1.0, gt=0)  # 1/m
    sigma1: float = Field(0.1487, ge=0)  # s/m
    sigma2: float = Field(0.0038, ge=0)  # s/m
    mu_coulomb: float = Field(0.5, gt=0)
    mu_static: float = Field(0.9, gt=0)
    stribeck_velocity: float = Field(12.5, gt=0)  # m/s


class Model(_Table):
    vertical_load: Literal["gear", "static", "tire"] = "gear"
    rolling_radius: Literal["dynamic", "static"] = "dynamic"
    friction_limit: float | Literal["none"] = 1.0
    wear_slip: Literal["abs", "signed", "positive"] = "abs"
    wear_coefficient: float | None = Field(None, gt=0)  # K [-]
    hardness: float | None = Field(None, gt=0)  # H [Pa]
    energy_wear_coefficient: float | None = Field(None, gt=0)  # k_E [m^3/J]

    @field_validator("friction_limit", mode="before")
    @classmethod
    def _limit(cls, value):
        if value == "none":
            return value
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not value > 0:
            raise ValueError(f'must be a positive number or "none", got {value!r}')
        return float(value)

    @model_validator(mode="after")
    def _archard_pair(self):
        if (self.wear_coefficient is None) != (self.hardness is None):
            raise ValueError(
                "hardness: wear_coefficient and hardness go together; give both or neither"
            )
        return self


class Solver(_Table):
    method: Literal["adaptive", "fixed"] = "adaptive"
    duration: float = Field(2.0, gt=0)  # s
    rtol: float = Field(1e-3, gt=0)
    atol: float = Field(1e-3, gt=0)
    min_step: float = Field(1e-6, gt=0)  # s
    max_step: float = Field(1e-3, gt=0)  # s
    step: float = Field(1e-4, gt=0)  # s, for method = "fixed"
    # Accepted and rejected steps one landing may take before it fails: a
    # landing that cannot finish (a tolerance it cannot meet, a duration
    # far too long) ends with a status instead of running for ever.
    max_steps: int = Field(1_000_000, ge=1)

    @model_validator(mode="after")
    def _steps(self):
        if self.min_step > self.max_step:
            raise ValueError(
                f"min_step: {self.min_step} is larger than max_step ({self.max_step}); "
                "make min_step <= max_step"
            )
        if self.method == "fixed":
            if self.step > self.duration:
                raise ValueError(
                    f"step: the fixed step {self.step} s is longer than the duration "
                    f"{self.duration} s; make step <= duration"
                )
            needed, what = math.ceil(self.duration / self.step), "fixed steps of step"
        else:
            needed, what = math.ceil(self.duration / self.max_step), "steps of at most max_step"
        if needed > self.max_steps:
            raise ValueError(
                f"duration: {self.duration} s needs {needed:.3g} {what}, more than "
                f"max_steps ({self.max_steps}); shorten the duration, lengthen the step "
                "or raise max_steps"
            )
        return self


# Each grid axis: (lower bound, lower inclusive, upper bound, upper inclusive, unit).
AXES = {
    "slip_ratio": (-1.0, False, 1.0, True, "-"),
    "touchdown_speed": (0.0, False, math.inf, False, "m/s"),
    "sink_rate": (0.0, True, math.inf, False, "m/s"),
}


def check_axis_value(axis, value):
    """Raise ValueError unless ``value`` is a valid number for grid axis ``axis``."""
    low, low_in, high, high_in, _ = AXES[axis]
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"must be a number, got {value!r}")
    ok = math.isfinite(value) and (value >= low if low_in else value > low)
    ok = ok and (value <= high if high_in else value < high)
    if not ok:
        lo = f"{'>=' if low_in else '>'} {low:g}"
        hi = "" if math.isinf(high) else f" and {'<=' if high_in else '<'} {high:g}"
        raise ValueError(f"must be {lo}{hi}, got {value!r}")
    return float(value)


class Landing(_Table):
    slip_ratio: float = 1.0
    touchdown_speed: float = 75.6  # m/s
    sink_rate: float = 2.0  # m/s

    @field_validator("slip_ratio", "touchdown_speed", "sink_rate", mode="before")
    @classmethod
    def _value(cls, value, info):
        return check_axis_value(info.field_name, value)


@dataclass(frozen=True)
class AxisRange:
    """``{start, stop, num}`` of [sweep]: ``num`` values, both ends included.

    Kept as its three numbers and computed where the grid needs them, so
    that an axis of a million values costs no memory until its points run.
    """

    start: float
    stop: float
    num: int

    def __len__(self):
        return self.num

    def at(self, index):
        """The values at integer positions ``index`` (a numpy array), float64."""
        if self.num == 1:
            return np.full(len(index), self.start)
        # Like numpy.linspace, computed point by point: the same IEEE operations
        # as start + (stop - start) * i / (num - 1) in Python, so the values do not
        # depend on how many of them are asked for at once.
        return self.start + (self.stop - self.start) * index.astype(np.float64) / (self.num - 1)

    def __iter__(self):
        return iter(self.at(np.arange(self.num)).tolist())

    def as_data(self):
        """Its values as a list, as a list axis gives them (the same grid, the
        same config hash), unless there are too many to write out."""
        if self.num <= LISTED_VALUES:
            return list(self)
        return {"start": self.start, "stop": self.stop, "num": self.num}


def axis_extremes(values):
    """``(smallest, largest)`` of an axis, without computing a range's values."""
    if isinstance(values, AxisRange):
        return min(values.start, values.stop), max(values.start, values.stop)
    return min(values), max(values)


def axis_at(values, index):
    """Values of an axis (a tuple or an :class:`AxisRange`) at positions ``index``."""
    if isinstance(values, AxisRange):
        return values.at(index)
    if isinstance(values, np.ndarray):  # as the grid keeps it (strings, integers)
        return values[index]
    return np.asarray(values, dtype=np.float64)[index]


def _axis_values(axis, value, check=None, ranges=True):
    """Expand an axis of [sweep]: a number, a list, or {start, stop, num}.

    check(value) returns the value validated or raises ValueError; by default
    that of grid axis ``axis``. ranges: whether {start, stop, num} is allowed.
    """
    check = check or (lambda v: check_axis_value(axis, v))
    if isinstance(value, dict):
        if not ranges:
            raise ValueError("takes a value or a list of values, not a range")
        extra = set(value) - {"start", "stop", "num"}
        if extra or set(value) != {"start", "stop", "num"}:
            raise ValueError(
                "a range needs exactly the keys start, stop and num"
                + (f" (unknown: {', '.join(sorted(extra))})" if extra else "")
            )
        num = value["num"]
        if isinstance(num, bool) or not isinstance(num, int) or num < 1:
            raise ValueError(f"num must be a whole number >= 1, got {num!r}")
        start = check(value["start"])
        stop = check(value["stop"])
        if num == 1 and start != stop:
            raise ValueError(
                f"num = 1 gives one value but start ({start:g}) and stop ({stop:g}) differ; "
                "give num >= 2, or a single number"
            )
        if num > 1 and abs(stop - start) / (num - 1) <= 4 * np.spacing(max(abs(start), abs(stop))):
            raise ValueError(
                f"{num} values from {start:g} to {stop:g} are not distinct numbers; "
                "widen the range or lower num"
            )
        return AxisRange(start, stop, num)
    if isinstance(value, list):
        if not value:
            raise ValueError("an empty list gives a grid of zero points: give at least one value")
        values = tuple(check(v) for v in value)
        repeated = [v for i, v in enumerate(values) if v in values[:i]]
        if repeated:
            raise ValueError(
                f"{', '.join(f'{v:g}' if isinstance(v, float) else str(v) for v in repeated)} "
                "given more than once; each value once (a repeated value would repeat rows)"
            )
        return values
    return (check(value),)


class Sweep(_Table):
    slip_ratio: Any = None
    touchdown_speed: Any = None
    sink_rate: Any = None

    @field_validator("slip_ratio", "touchdown_speed", "sink_rate", mode="before")
    @classmethod
    def _axis(cls, value, info):
        return None if value is None else _axis_values(info.field_name, value)


class Output(_Table):
    path: str = "results/sweep.parquet"

    @field_validator("path")
    @classmethod
    def _parquet(cls, value):
        if not value.lower().endswith(".parquet"):
            raise ValueError(
                f"a sweep writes Parquet: give a path ending in .parquet, got {value!r}"
            )
        return value


class Config(_Table):
    aircraft: Aircraft = Aircraft()
    tire: Tire = Tire()
    rim: Rim = Rim()
    wheel: Wheel = Wheel()
    friction: Friction = Friction()
    model: Model = Model()
    solver: Solver = Solver()
    landing: Landing = Landing()
    sweep: Sweep | None = None
    output: Output = Output()
    _text: str | None = PrivateAttr(None)  # the TOML it was read from, if any
    _source: str | None = PrivateAttr(None)  # the file it was read from, if any
    _overrides: tuple = PrivateAttr(())  # the --set KEY=VALUE applied over it
    _parameters: dict = PrivateAttr(default_factory=dict)  # parameter axes of [sweep]
    _campaign: Any = PrivateAttr(None)  # the [campaign], a CampaignSpec
    _sensitivity: Any = PrivateAttr(None)  # the [sensitivity], a SensitivitySpec

    @model_validator(mode="after")
    def _physically_possible(self):
        if self.tire.radius <= self.rim.radius:
            raise ValueError(
                f"tire.radius: the tire ({self.tire.radius} m) must be larger than its rim "
                f"(rim.radius = {self.rim.radius} m)"
            )
        load = gear.static_tire_load(
            self.aircraft.mass, self.aircraft.gravity, self.aircraft.main_gear_wheels
        )
        compliance = tire.rolling_compliance(self.tire.vertical_stiffness)
        radius = tire.rolling_radius(load, self.tire.radius, compliance)
        if radius <= 0:
            raise ValueError(
                f"tire.vertical_stiffness: the static load m g / n = {load:.4g} N "
                "(aircraft.mass, gravity, main_gear_wheels) flattens the tire to a rolling "
                f"radius of {radius:.3g} m, where R - delta/3 must stay > 0; raise "
                "tire.vertical_stiffness or tire.radius, or check the aircraft"
            )
        if self.wheel.inertia is None and self.tire.mass + self.rim.mass <= 0:
            raise ValueError("wheel.inertia: tire and rim have no mass; give [wheel] inertia")
        points = math.prod(len(self.axis(name)) for name in AXES)
        if points > MAX_POINTS:
            raise ValueError(
                f"sweep: the grid has {points:.3g} points, more than can be indexed "
                f"({MAX_POINTS:.3g}); make its axes shorter"
            )
        return self

    @property
    def text(self):
        """The TOML text this config was read from (None if built in code)."""
        return self._text

    @property
    def overrides(self):
        """The ``--set KEY=VALUE`` strings applied over :attr:`text`."""
        return self._overrides

    @property
    def source(self):
        """Where it was read from: a file name, or None."""
        return self._source

    @property
    def parameter_axes(self):
        """The parameter axes of [sweep], in the order written: dotted name ->
        values (a tuple, or an :class:`AxisRange`). Empty without any."""
        return dict(self._parameters)

    @property
    def campaign(self):
        """The [campaign] (a :class:`CampaignSpec`), or None for a grid."""
        return self._campaign

    @property
    def sensitivity(self):
        """The [sensitivity] (a :class:`SensitivitySpec`), or None."""
        return self._sensitivity

    @property
    def sampled(self):
        """What its rows sample, a campaign or an analysis: its spec (both have
        ``landings``, ``names``, ``inputs`` and ``compare``), or None for a grid."""
        return self._campaign if self._campaign is not None else self._sensitivity

    @property
    def varied(self):
        """The dotted names of the parameters its rows vary: parameter axes, or
        a campaign's or an analysis's parameter inputs and compare key."""
        if self.sampled is not None:
            return tuple(n for n in self.sampled.names if n not in AXES)
        return tuple(self._parameters)

    def axis(self, name):
        """The values of grid axis ``name``: from [sweep], else the [landing] point.

        A tuple of numbers, or an :class:`AxisRange`.
        """
        values = getattr(self.sweep, name) if self.sweep is not None else None
        return values if values is not None else (getattr(self.landing, name),)

    def resolved(self):
        """Every parameter with its defaults filled in, as plain data."""
        data = self.model_dump(mode="json")
        axes = {**self._parameters, **{name: self.axis(name) for name in AXES}}
        data["sweep"] = {
            axis: values.as_data() if isinstance(values, AxisRange) else list(values)
            for axis, values in axes.items()
        }
        if self._parameters:  # the grid's order, which sorted keys would lose
            data["grid_order"] = list(axes)
        for kind, spec in (("campaign", self._campaign), ("sensitivity", self._sensitivity)):
            if spec is not None:
                data.pop("sweep")
                data[kind] = spec.as_data()
        return data

    def digest(self):
        """Hash of everything that decides a sweep's results (not where they go)."""
        data = self.resolved()
        data.pop("output")
        text = json.dumps(data, sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode()).hexdigest()


def _find_line(text, table, key):
    """Line number of ``key = ...`` inside ``[table]`` of TOML source, or None."""
    current = None
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.split("#", 1)[0].strip()
        header = re.fullmatch(r"\[\s*([A-Za-z0-9_.-]+)\s*\]", line)
        if header:
            current = header.group(1)
            if key is None and current == table:
                return number
            continue
        if current == table and key is not None and re.match(rf"{re.escape(key)}\s*=", line):
            return number
    return None


def _unknown_key(table, key):
    """What to say of an unknown key: the nearest valid one, and where they are listed."""
    if key is None:
        where, name, valid = "a table", table, list(Config.model_fields)
    else:
        model = Config.model_fields[table].annotation
        model = next(
            (t for t in getattr(model, "__args__", (model,)) if isinstance(t, type)), model
        )
        where, name, valid = f"[{table}]", key, list(model.model_fields)
    near = difflib.get_close_matches(name, valid, n=1, cutoff=0.6)
    hint = f"did you mean {near[0]!r}? " if near else ""
    return (
        f"unknown key in {where if key else 'the top level'}; {hint}"
        f"valid: {', '.join(valid)} (see {DOCS})"
    )


def _set_of(given, name, deeper=False):
    """The ``--set`` that gave dotted ``name`` (or a table above it): ``(its
    dotted name, the --set as written)``, or None when the file did.

    deeper: also one that gave a key below ``name`` (an unknown table that
    only a --set could have written).
    """
    if not given:
        return None
    parts = name.split(".")
    for end in range(len(parts), 0, -1):
        above = ".".join(parts[:end])
        if above in given:
            return above, given[above]
    if deeper:
        below = next((set_ for set_ in given if set_.startswith(f"{name}.")), None)
        if below is not None:
            return below, given[below]
    return None


def _describe(error, text, source, overrides=None):
    loc = [str(part) for part in error["loc"]]
    table, key = (loc[0], loc[1] if len(loc) > 1 else None) if loc else (None, None)
    message = error["msg"].removeprefix("Value error, ")
    if error["type"] == "extra_forbidden":
        message = _unknown_key(table, key)
        if not key:
            key, table = table, None
    elif error["type"] == "finite_number":
        message = f"must be a finite number, got {error.get('input')!r}"
    elif error["type"] != "value_error" and not isinstance(error.get("input"), dict):
        message += f" (got {error.get('input')!r})"
    named = re.match(r"([a-z_]+)(?:\.([a-z_]+))?: (.*)", message, re.DOTALL)
    if key is None and named:
        # A check across keys names its key in its message ("tire.radius: ...").
        first, second, message = named.groups()
        if second:
            table, key = first, second
        else:  # a key of the table in error, or (at the top level) a table
            table, key = (table, first) if table else (first, None)
    name = ".".join(part for part in (table, key) if part)
    setting = _set_of(overrides, name, deeper=error["type"] == "extra_forbidden")
    if setting is None and not error["loc"] and overrides:
        # A check across tables (the tire against its rim, the static load
        # against the tire) fails where a --set changed one of its keys: the
        # file's line of the key it is reported at may hold a valid value.
        keys = _CHECKED_TOGETHER.get(name, ())
        setting = next(((n, o) for n, o in overrides.items() if n in keys), None)
    if setting is not None:
        return ConfigError(f"--set {setting[1]}", None if setting[0] == name else name, message)
    line = _find_line(text, table, key) if table else None
    if line is None and table and key:
        line = _find_line(text, table, None)
    return ConfigError(source, name, message, line)


#: The parameters [sweep] takes as axes, by dotted name: (unit, meaning).
PARAMETERS = {
    "aircraft.mass": ("kg", "aircraft mass m"),
    "aircraft.main_gear_wheels": ("-", "main-gear wheels n"),
    "aircraft.gear_stiffness": ("N/m", "stiffness k of all main-gear struts together"),
    "aircraft.gear_damping": ("N s/m", "damping c of all main-gear struts together"),
    "aircraft.unsprung_mass": ("kg", "unsprung mass m_u of all main-gear legs (two-mass gear)"),
    "aircraft.gravity": ("m/s^2", "gravitational acceleration g"),
    "tire.radius": ("m", "unloaded tire radius R"),
    "tire.mass": ("kg", "tire mass"),
    "tire.vertical_stiffness": ("N/m", "tire vertical stiffness k_t"),
    "tire.tread_density": ("kg/m^3", "density of the tread rubber"),
    "rim.radius": ("m", "rim radius"),
    "rim.mass": ("kg", "rim mass"),
    "wheel.inertia": ("kg m^2", "wheel inertia I, given"),
    "friction.sigma0": ("1/m", "LuGre bristle stiffness sigma0"),
    "friction.sigma1": ("s/m", "LuGre bristle damping sigma1"),
    "friction.sigma2": ("s/m", "LuGre viscous friction sigma2"),
    "friction.mu_coulomb": ("-", "Coulomb friction coefficient mu_C"),
    "friction.mu_static": ("-", "static friction coefficient mu_S"),
    "friction.stribeck_velocity": ("m/s", "Stribeck velocity v_s"),
    "model.vertical_load": ("-", "model switch: the vertical load on the tire"),
    "model.rolling_radius": ("-", "model switch: the rolling radius"),
    "model.friction_limit": ("-", "model switch: the saturation of |mu| (inf for none)"),
    "model.wear_slip": ("-", "model switch: the slip in the wear integrand"),
    "model.wear_coefficient": ("-", "Archard wear coefficient K"),
    "model.hardness": ("Pa", "tire hardness H"),
    "model.energy_wear_coefficient": ("m^3/J", "wear volume per joule of friction energy k_E"),
}
#: Parameter axes of strings: the points of each value run in kernel calls of their own.
SWITCH_AXES = ("model.vertical_load", "model.rolling_radius", "model.wear_slip")
#: Parameter axes of whole numbers; all others are floats.
INTEGER_AXES = ("aircraft.main_gear_wheels",)
# The parameters in checks across keys (tire against rim, the static load
# against the tire): each check is monotonic in each, so the corners of the
# grid are where it can fail.
_CROSS_CHECKED = (
    "aircraft.mass",
    "aircraft.main_gear_wheels",
    "aircraft.gravity",
    "tire.radius",
    "tire.mass",
    "tire.vertical_stiffness",
    "rim.radius",
    "rim.mass",
)
# The keys of each check across tables, by the key it is reported at.
_CHECKED_TOGETHER = {
    "tire.radius": ("tire.radius", "rim.radius"),
    "tire.vertical_stiffness": (
        "aircraft.mass", "aircraft.gravity", "aircraft.main_gear_wheels", "tire.radius",
        "tire.vertical_stiffness",
    ),
    "wheel.inertia": ("tire.mass", "rim.mass", "wheel.inertia"),
}  # fmt: skip
_LANDING_TABLES = ("landing", "sweep")


def _split_sweep(data):
    """``data`` with the parameter axes taken out of [sweep], and those axes
    as (dotted name, raw value) pairs in the order written.

    A parameter is a dotted key, quoted (``"aircraft.mass" = ...``) or not
    (TOML then nests it: ``aircraft = {mass = ...}``).
    """
    sweep = data.get("sweep")
    if not isinstance(sweep, dict):
        return data, []
    pairs = _dotted(sweep, lambda value: set(value) <= {"start", "stop", "num"})
    kept = {name: value for name, value in pairs if "." not in name}
    return {**data, "sweep": kept}, [(name, value) for name, value in pairs if "." in name]


def _not_sweepable(name):
    """Why ``name`` cannot be a parameter axis, and what to write instead."""
    table, _, key = name.partition(".")
    if table in _LANDING_TABLES and key in AXES:
        return f"the landing axes are written without a table: {key} = ..."
    if table == "solver":
        return "solver settings are not parameter axes; run one sweep per setting"
    if name == "aircraft.name":
        return "is a label, not a number"
    near = difflib.get_close_matches(name, list(PARAMETERS), n=1, cutoff=0.6)
    hint = f"did you mean {near[0]!r}? " if near else ""
    return f"not a parameter that can be swept; {hint}they are listed in {DOCS}"


def _parameter_check(name, data, text, source):
    """check(value) for axis ``name``: the value as its own table validates it."""
    table, _, key = name.partition(".")
    model = Config.model_fields[table].annotation
    base = dict(data.get(table) or {})

    def check(value):
        try:
            validated = model.model_validate({**base, key: value})
        except ValidationError as exc:
            error = exc.errors()[0]
            error = {**error, "loc": (table, *error["loc"])}
            raise ValueError(_describe(error, text, source).message) from None
        return getattr(validated, key)

    return check


def _key_line(text, table, name):
    """The line of a dotted key in ``[table]``, quoted or not; else the table's line."""
    for written in (f'"{name}"', f"'{name}'", name):
        line = _find_line(text, table, written)
        if line is not None:
            return line
    return _find_line(text, table, None)


def _parameter_axes(parameters, data, text, source, given):
    """Validate the parameter axes: dotted name -> values, in the order written."""
    axes = {}
    for name, raw in parameters:
        where = f'sweep."{name}"'

        def fail(message, name=name, where=where):
            if f"sweep.{name}" in given:
                return ConfigError(f"--set {given[f'sweep.{name}']}", None, message)
            return ConfigError(source, where, message, _key_line(text, "sweep", name))

        if name not in PARAMETERS:
            raise fail(_not_sweepable(name))
        if name in axes:
            raise fail("given twice; give each parameter axis once")
        check = _parameter_check(name, data, text, source)
        ranges = name not in SWITCH_AXES and name not in INTEGER_AXES
        try:
            axes[name] = _axis_values(name, raw, check, ranges)
        except ValueError as exc:
            raise fail(str(exc)) from None
    return axes


def _check_corners(data, ends, blame):
    """Validate the whole config at every corner of the values its rows take.

    ends: dotted name -> its ends, each ``(value, words)``: a grid axis's
    smallest and largest value, the support of a campaign input's
    distribution (after truncation), an analysis input's range, the levels of
    a compare key; one end for a value that does not vary. Each check across
    keys is monotonic in each of :data:`_CROSS_CHECKED` (the tire against its
    rim, the static load against the tire), so a config valid at every corner
    is valid inside. blame(names, message) gives the ConfigError of a corner
    that fails, ``names`` the keys that make it fail: those whose other end
    would mend it (all of them, where none alone would).
    """
    crossed = [name for name in ends if name in _CROSS_CHECKED]

    def error_at(corner):
        changed = {}
        for name, (value, _) in zip(crossed, corner, strict=True):
            table, _, key = name.partition(".")
            changed.setdefault(table, dict(data.get(table) or {}))[key] = value
        try:
            Config.model_validate({**data, **changed})
        except ValidationError as exc:
            return _describe(exc.errors()[0], "", "").message
        return None

    for corner in itertools.product(*(ends[name] for name in crossed)) if crossed else ():
        message = error_at(corner)
        if message is None:
            continue
        causes = [
            i
            for i, name in enumerate(crossed)
            if any(
                error_at((*corner[:i], end, *corner[i + 1 :])) is None
                for end in ends[name]
                if end != corner[i]
            )
        ] or range(len(crossed))
        at = ", ".join(corner[i][1] for i in causes)
        raise blame([crossed[i] for i in causes], f"at {at}: {message}")


def _extremes(name, values):
    """The ends of a list of values (or a range) for :func:`_check_corners`."""
    low, high = axis_extremes(values)
    return [(low, f"{name} = {low:g}")] + ([(high, f"{name} = {high:g}")] if high != low else [])


def _check_grid(config, data, axes, text, source, given):
    """A grid valid at every corner of its parameter axes, and small enough
    to be indexed, its parameter axes included."""
    fail = _table_errors(text, source, "sweep", given)

    def blame(names, message):
        if len(names) == 1:
            return fail(f'sweep."{names[0]}"', message, "sweep", names[0])
        setting = next((f"sweep.{n}" for n in names if f"sweep.{n}" in given), None)
        return fail(setting or "sweep", message)

    crossed = {name: values for name, values in axes.items() if name in _CROSS_CHECKED}
    _check_corners(data, {name: _extremes(name, values) for name, values in crossed.items()}, blame)
    shape = [len(v) for v in axes.values()] + [len(config.axis(name)) for name in AXES]
    points = math.prod(shape)
    if points > MAX_POINTS:
        raise fail(
            "sweep",
            f"the grid has {points:.3g} points, more than can be indexed ({MAX_POINTS:.3g}); "
            "make its axes shorter",
        )


SAMPLERS = ("random", "sobol", "halton", "lhs")
# Each distribution's parameters: (required, optional). min and max truncate
# the continuous ones that do not have them as parameters.
DISTRIBUTIONS = {
    "normal": (("mean", "sd"), ("min", "max")),
    "lognormal": (("median", "sigma"), ("min", "max")),
    "uniform": (("min", "max"), ()),
    "triangular": (("min", "mode", "max"), ()),
    "weibull": (("shape", "scale"), ("min", "max")),
    "choice": (("values",), ("weights",)),
    "empirical": (("path", "column"), ()),
}
# Where each continuous kind reaches without truncation: (lowest, highest).
_SUPPORT = {
    "normal": (-math.inf, math.inf),
    "lognormal": (0.0, math.inf),
    "weibull": (0.0, math.inf),
}


@dataclass(frozen=True)
class CampaignSpec:
    """A validated [campaign]: inputs are name -> campaign.Distribution or a number."""

    landings: int
    seed: int
    sampler: str
    inputs: dict
    compare: tuple  # (key, levels) or ()

    @property
    def names(self):
        return (*self.inputs, *self.compare[:1])

    def as_data(self):
        from .campaign import Distribution

        inputs = {}
        for name, value in self.inputs.items():
            if isinstance(value, Distribution):
                entry = {"distribution": value.kind, **dict(value.parameters)}
                if value.kind == "choice":
                    entry["values"] = list(value.values)
                    if value.weights:
                        entry["weights"] = list(value.weights)
                if value.kind == "empirical":  # the data, not only its file name
                    digest = hashlib.sha256(np.asarray(value.values, dtype=np.float64).tobytes())
                    entry["values_sha256"] = digest.hexdigest()
                inputs[name] = entry
            else:
                inputs[name] = value
        data = {
            "landings": self.landings,
            "seed": self.seed,
            "sampler": self.sampler,
            "inputs": inputs,
        }
        if self.compare:
            data["compare"] = {self.compare[0]: list(self.compare[1])}
        return data


def _key_check(name, data, text, source):
    """check(value) for a landing axis or a parameter, as [sweep] validates it."""
    if name in AXES:
        return lambda value: check_axis_value(name, value)
    return _parameter_check(name, data, text, source)


def _number_of(spec, key):
    value = spec.get(key)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ValueError(f"{key} must be a finite number, got {value!r}")
    return float(value)


def _distribution(name, spec, check, base):
    """A validated campaign.Distribution from its TOML table."""
    from .campaign import Distribution

    if "distribution" not in spec:
        near = difflib.get_close_matches("distribution", list(spec), n=1, cutoff=0.6)
        hint = f" ({near[0]!r} looks like a typo of it)" if near else ""
        raise ValueError(
            f"the key distribution is missing{hint}: give distribution = one of "
            f"{', '.join(DISTRIBUTIONS)}, with its parameters"
        )
    kind = spec["distribution"]
    if kind not in DISTRIBUTIONS:
        raise ValueError(f"distribution must be one of {', '.join(DISTRIBUTIONS)}, got {kind!r}")
    required, optional = DISTRIBUTIONS[kind]
    takes = (*required, *optional)
    unknown = [key for key in spec if key != "distribution" and key not in takes]
    if unknown:
        near = difflib.get_close_matches(unknown[0], takes, n=1, cutoff=0.6)
        hint = f"; did you mean {near[0]!r}?" if near else ""
        raise ValueError(
            f"a {kind} distribution takes {', '.join(takes)}; "
            f"unknown: {', '.join(sorted(unknown))}{hint}"
        )
    missing = [key for key in required if key not in spec]
    if missing:
        raise ValueError(f"a {kind} distribution needs {', '.join(missing)}")
    if kind == "choice":
        values = spec["values"]
        if not isinstance(values, list) or not values:
            raise ValueError("values must be a non-empty list")
        values = tuple(check(v) for v in values)
        weights = spec.get("weights", [])
        if "weights" in spec:
            if not isinstance(weights, list) or len(weights) != len(values):
                raise ValueError(f"weights must be a list of {len(values)} numbers, one per value")
            weights = [_number_of({"weights": w}, "weights") for w in weights]
            if min(weights) < 0 or sum(weights) <= 0:
                raise ValueError("weights must be >= 0 and not all 0")
        return Distribution(kind, (), values, tuple(weights))
    if kind == "empirical":
        values = _empirical_values(spec, base)
        check(float(values.min()))
        check(float(values.max()))
        return Distribution(kind, (("path", spec["path"]), ("column", spec["column"])), values)
    numbers = {key: _number_of(spec, key) for key in (*required, *optional) if key in spec}
    for key in ("sd", "sigma", "shape", "scale", "median"):
        if key in numbers and numbers[key] <= 0:
            raise ValueError(f"{key} must be > 0, got {numbers[key]:g}")
    if "min" in numbers and "max" in numbers and numbers["min"] >= numbers["max"]:
        raise ValueError(f"min ({numbers['min']:g}) must be below max ({numbers['max']:g})")
    if kind == "triangular" and not numbers["min"] <= numbers["mode"] <= numbers["max"]:
        raise ValueError("mode must lie between min and max")
    parameters = tuple((key, numbers[key]) for key in spec if key in numbers)
    distribution = Distribution(kind, parameters)
    low, high = _SUPPORT.get(kind, (numbers.get("min"), numbers.get("max")))
    low, high = max(low, numbers.get("min", low)), min(high, numbers.get("max", high))
    for end, side, far in ((low, "min", -1e300), (high, "max", 1e300)):
        if math.isinf(end):
            try:
                check(far)
            except ValueError:
                raise ValueError(
                    f"a {kind} distribution reaches {end:g}, where {name} is not valid: give {side}"
                ) from None
        elif end == 0.0 and side == "min" and kind in _SUPPORT:
            check(5e-324)  # the support's open end: values above it
        else:
            check(end)
    window = distribution.window()
    if not window[1] > window[0]:
        raise ValueError(
            "min and max leave no probability to draw from: widen them towards the "
            "distribution's centre"
        )
    return distribution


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


def _table_errors(text, source, table, given=None):
    """fail(where, message, section=table, key=None): a ConfigError at a key's
    line, or naming the ``--set`` that gave the key (``given``: dotted name ->
    the --set, from :func:`apply_overrides`), since the file's line does not
    hold the value in error."""

    def fail(where, message, section=table, key=None):
        name = where.replace('"', "")
        setting = _set_of(given, name)
        if setting is not None:
            return ConfigError(
                f"--set {setting[1]}", None if setting[0] == name else where, message
            )
        line = _find_line(text, section, None) if key is None else _key_line(text, section, key)
        return ConfigError(source, where, message, line)

    return fail


def _whole_number(raw, table, key, least, default, fail):
    """A whole number >= ``least`` at ``raw[key]`` (``default`` if absent; None: required)."""
    value = raw.get(key, default)
    if value is None:
        raise fail(f"{table}.{key}", f"is missing: give it, a whole number >= {least}")
    if isinstance(value, bool) or not isinstance(value, int) or value < least:
        raise fail(f"{table}.{key}", f"must be a whole number >= {least}, got {value!r}", key=key)
    return value


def _refuse_unknown(raw, table, valid, fail):
    """Refuse a key of [table] not in ``valid``, naming the nearest valid one."""
    unknown = [key for key in raw if key not in valid]
    if not unknown:
        return
    key = unknown[0]
    head, dot, rest = key.partition(".")
    if dot and head in valid:  # a quoted "inputs.x": one key, not x in [table.inputs]
        hint = f"write {rest!r} in [{table}.{head}]; "
    else:
        near = difflib.get_close_matches(key, list(valid), n=1, cutoff=0.6)
        hint = f"did you mean {near[0]!r}? " if near else ""
    raise fail(
        f"{table}.{key}",
        f"unknown key in [{table}]; {hint}valid: {', '.join(valid)} (see {DOCS})",
        key=key,
    )


def _compare(raw_compare, table, inputs, data, text, source, fail):
    """The ``[TABLE.compare]`` of a campaign or an analysis: ``(key, levels)``, or ()."""
    if raw_compare is None:
        return ()
    section = f"{table}.compare"
    pairs = _dotted(raw_compare, lambda value: False) if isinstance(raw_compare, dict) else []
    if len(pairs) != 1:
        raise fail(section, "give exactly one key, its levels a list", section)
    ((key, levels),) = pairs
    where = f'{section}."{key}"'
    if key not in AXES and key not in PARAMETERS:
        raise fail(where, _not_sweepable(key), section, key)
    if key in inputs:
        raise fail(
            where,
            "is also an input; a compare key is run at each of its levels for every "
            "landing, so it cannot be sampled too",
            section,
            key,
        )
    if not isinstance(levels, list):
        raise fail(where, "give its levels as a list", section, key)
    try:
        levels = _axis_values(key, levels, _key_check(key, data, text, source), False)
    except ValueError as exc:
        raise fail(where, str(exc), section, key) from None
    return (key, levels)


def _campaign(raw, config, data, text, source, given):
    """Validate [campaign] into a :class:`CampaignSpec`; raise ConfigError."""
    if not isinstance(raw, dict):
        raise ConfigError(source, "campaign", "must be a table", _find_line(text, "campaign", None))
    fail = _table_errors(text, source, "campaign", given)
    _refuse_unknown(raw, "campaign", ("landings", "seed", "sampler", "inputs", "compare"), fail)
    landings = _whole_number(raw, "campaign", "landings", 1, None, fail)
    seed = _whole_number(raw, "campaign", "seed", 0, 0, fail)
    sampler = raw.get("sampler", "random")
    if sampler not in SAMPLERS:
        raise fail(
            "campaign.sampler", f"must be one of {', '.join(SAMPLERS)}, got {sampler!r}",
            key="sampler",
        )  # fmt: skip
    inputs = {}
    raw_inputs = raw.get("inputs", {})
    if not isinstance(raw_inputs, dict):
        raise fail("campaign.inputs", "must be a table of inputs")
    for name, spec in _dotted(raw_inputs, lambda value: "distribution" in value):
        where = f'campaign.inputs."{name}"'
        if name not in AXES and name not in PARAMETERS:
            raise fail(where, _not_sweepable(name), "campaign.inputs", name)
        if name in inputs:
            raise fail(where, "given twice; give each input once", "campaign.inputs", name)
        check = _key_check(name, data, text, source)
        try:
            if isinstance(spec, dict):
                inputs[name] = _distribution(name, spec, check, source)
            else:
                inputs[name] = check(spec)
        except ValueError as exc:
            raise fail(where, str(exc), "campaign.inputs", name) from None
    compare = _compare(raw.get("compare"), "campaign", inputs, data, text, source, fail)
    ends = {name: _input_ends(name, value) for name, value in inputs.items()}
    _check_sampled(data, ends, compare, "campaign", fail, given)
    levels = len(compare[1]) if compare else 1
    _check_rows(
        f"{landings} landings", landings * levels, levels, _table_width(config, inputs, compare),
        "campaign.landings", "spinup summarize", fail,
    )  # fmt: skip
    return CampaignSpec(landings, seed, sampler, inputs, compare)


_FAR = 1e300  # where an unbounded distribution's end is checked: any value beyond is as bad


def _input_ends(name, value):
    """The ends of a campaign input for :func:`_check_corners`: its fixed value,
    or the support of its distribution after truncation (choice and empirical:
    their smallest and largest values). An end the distribution only tends to
    (infinity, a lognormal's or a Weibull's 0) is checked at a value that far."""
    from .campaign import Distribution

    if name not in _CROSS_CHECKED:
        return []  # not checked across keys: its own table's check is enough
    if not isinstance(value, Distribution):
        return [(value, f"{name} = {value:g} (fixed)")]
    if value.kind in ("choice", "empirical"):
        what = "its {} choice" if value.kind == "choice" else "the {} value in its file"
        low, high = (v.item() if hasattr(v, "item") else v for v in axis_extremes(value.values))
        ends = [(low, f"{name} = {low:g} ({what.format('smallest')})")]
        return ends + (
            [(high, f"{name} = {high:g} ({what.format('largest')})")] if high != low else []
        )
    low, high = _SUPPORT.get(value.kind, (value.get("min"), value.get("max")))
    low, high = max(low, value.get("min", low)), min(high, value.get("max", high))
    ends = []
    for end, side in ((low, "min"), (high, "max")):
        unbounded = f"{name} -> {end:g} (its {value.kind} distribution has no {side}: give one)"
        if math.isinf(end):
            ends.append((math.copysign(_FAR, end), unbounded))
        elif end == 0.0 and side == "min" and value.kind in _SUPPORT:
            # An open end, as _distribution checks it: the values above it.
            written = value.get("min") is not None
            ends.append((5e-324, f"{name} = 0 (its distribution's min)" if written else unbounded))
        else:
            ends.append((end, f"{name} = {end:g} (its distribution's {side})"))
    return ends


def _check_sampled(data, ends, compare, table, fail, given):
    """The corners of a campaign's or an analysis's inputs and compare levels
    (:func:`_check_corners`), a corner's error at the input that makes it, or
    the --set that gave one."""
    sections = dict.fromkeys(ends, f"{table}.inputs")
    if compare and compare[0] in _CROSS_CHECKED:
        key, levels = compare
        ends = {**ends, key: [(v, f"{w} (a compare level)") for v, w in _extremes(key, levels)]}
        sections[key] = f"{table}.compare"

    def blame(names, message):
        if len(names) > 1:  # the one a --set gave, if any: what changed
            names = [n for n in names if _set_of(given, f"{sections[n]}.{n}")] or [None]
        name = names[0]
        if name is None:
            return fail(f"{table}.inputs", message, f"{table}.inputs")
        return fail(f'{sections[name]}."{name}"', message, sections[name], name)

    _check_corners(data, {name: e for name, e in ends.items() if e}, blame)


def physical_memory():
    """This machine's physical memory in bytes, or None where the system does not say."""
    try:
        pages, size = os.sysconf("SC_PHYS_PAGES"), os.sysconf("SC_PAGE_SIZE")
    except (AttributeError, ValueError, OSError):
        return None
    return pages * size if pages > 0 and size > 0 else None


def _in_bytes(count):
    """A number of bytes in words: 48 TiB."""
    for unit, size in (("EiB", 2**60), ("PiB", 2**50), ("TiB", 2**40), ("GiB", 2**30),
                       ("MiB", 2**20), ("KiB", 2**10)):  # fmt: skip
        if count >= size:
            return f"{count / size:.3g} {unit}"
    return f"{count} bytes"


def _table_width(config, inputs, compare):
    """Columns of a campaign's or an analysis's results table: landing, its
    inputs and compare key, the result columns."""
    from .landing import result_columns

    names = (*inputs, *compare[:1])
    varied = tuple(name for name in names if name not in AXES)
    return 1 + len(names) + sum(c not in names for c in result_columns(config, varied))


def _check_rows(landings, rows, levels, columns, key, reader, fail):
    """Refuse rows that cannot be indexed (int64) or held: the table of
    ``rows`` x ``columns`` numbers of 8 bytes, which ``reader`` holds whole
    (a sampler's design, ``rows`` x its inputs, is smaller), must fit in this
    machine's physical memory. ``landings``: how they come, in words."""
    counted = landings + (f" x {levels} compare levels = {rows} rows" if levels > 1 else "")
    smaller = f"lower {key}" + (" or the compare levels" if levels > 1 else "")
    if rows > MAX_POINTS:
        raise fail(
            key,
            f"{counted}: more rows than can be indexed ({MAX_POINTS}, int64); {smaller}",
            key=key.rpartition(".")[2],
        )
    memory, size = physical_memory(), rows * columns * 8
    if memory is not None and size > memory:
        raise fail(
            key,
            f"{counted}: their results, {rows} rows x {columns} columns x 8 bytes = "
            f"{_in_bytes(size)}, are held whole by {reader}, more than this machine's memory "
            f"({_in_bytes(memory)}); {smaller}",
            key=key.rpartition(".")[2],
        )


METHODS = ("sobol", "morris")


@dataclass(frozen=True)
class SensitivitySpec:
    """A validated [sensitivity]: inputs are name -> (min, max).

    Its rows are SALib's sample matrix, a row a landing, each at every
    compare level: Sobol' (Saltelli's scheme, first and total order)
    evaluates ``samples`` groups of D + 2 rows, Morris ``samples``
    trajectories of D + 1, D the number of inputs.
    """

    method: str
    samples: int
    seed: int
    levels: int  # Morris's grid levels p
    outputs: tuple
    inputs: dict
    compare: tuple  # (key, levels) or ()

    @property
    def group(self):
        """Rows of one Saltelli group or Morris trajectory."""
        return len(self.inputs) + (2 if self.method == "sobol" else 1)

    @property
    def landings(self):
        return self.samples * self.group

    @property
    def names(self):
        return (*self.inputs, *self.compare[:1])

    def as_data(self):
        data = {
            "method": self.method,
            "samples": self.samples,
            "seed": self.seed,
            "outputs": list(self.outputs),
            "inputs": {name: {"min": lo, "max": hi} for name, (lo, hi) in self.inputs.items()},
            # The rows are SALib's: another version may sample other points.
            "sampler": f"SALib {_version_of('SALib')}",
        }
        if self.method == "morris":
            data["levels"] = self.levels
        if self.compare:
            data["compare"] = {self.compare[0]: list(self.compare[1])}
        return data


def _version_of(distribution):
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version(distribution)
    except PackageNotFoundError:
        return "not installed"


def _sensitivity(raw, config, data, text, source, given):
    """Validate [sensitivity] into a :class:`SensitivitySpec`; raise ConfigError."""
    if not isinstance(raw, dict):
        raise ConfigError(
            source, "sensitivity", "must be a table", _find_line(text, "sensitivity", None)
        )
    fail = _table_errors(text, source, "sensitivity", given)
    valid = ("method", "samples", "seed", "levels", "outputs", "inputs", "compare")
    _refuse_unknown(raw, "sensitivity", valid, fail)
    method = raw.get("method", "sobol")
    if method not in METHODS:
        raise fail(
            "sensitivity.method",
            f"must be one of {', '.join(METHODS)} (Sobol' indices or Morris's elementary "
            f"effects), got {method!r}",
            key="method",
        )
    samples = _whole_number(raw, "sensitivity", "samples", 2, 1024, fail)
    seed = _whole_number(raw, "sensitivity", "seed", 0, 0, fail)
    if "levels" in raw and method != "morris":
        raise fail("sensitivity.levels", "is Morris's grid levels; give it with method = "
                   '"morris"', key="levels")  # fmt: skip
    levels = _whole_number(raw, "sensitivity", "levels", 2, 4, fail)
    raw_inputs = raw.get("inputs")
    if not isinstance(raw_inputs, dict) or not raw_inputs:
        raise fail(
            "sensitivity.inputs",
            'give the inputs to vary, each with its range: "friction.sigma0" = '
            "{ min = 0.5, max = 2.0 }",
            key=None if raw_inputs is None else "inputs",
        )
    inputs = {}
    section = "sensitivity.inputs"
    for name, spec in _dotted(raw_inputs, lambda value: set(value) <= {"min", "max"}):
        where = f'{section}."{name}"'
        if name not in AXES and name not in PARAMETERS:
            raise fail(where, _not_sweepable(name), section, name)
        if name in SWITCH_AXES or name in INTEGER_AXES or name == "model.friction_limit":
            raise fail(
                where,
                "has no continuous range to sample; compare its values in "
                "[sensitivity.compare], or run one analysis per value with --set",
                section,
                name,
            )
        check = _key_check(name, data, text, source)
        try:
            if not isinstance(spec, dict) or set(spec) != {"min", "max"}:
                unknown = sorted(set(spec) - {"min", "max"}) if isinstance(spec, dict) else []
                near = [difflib.get_close_matches(k, ["min", "max"], n=1) for k in unknown]
                hint = "".join(f"; did you mean {n[0]!r}?" for n in near[:1] if n)
                extra = f" (unknown: {', '.join(unknown)}{hint})" if unknown else ""
                raise ValueError("give its range as { min = ..., max = ... }" + extra)
            low, high = _number_of(spec, "min"), _number_of(spec, "max")
            if not low < high:
                raise ValueError(f"min ({low:g}) must be below max ({high:g})")
            inputs[name] = (check(low), check(high))
        except ValueError as exc:
            raise fail(where, str(exc), section, name) from None
    compare = _compare(raw.get("compare"), "sensitivity", inputs, data, text, source, fail)
    outputs = raw.get("outputs", ["wear"])
    if not isinstance(outputs, list) or not outputs:
        raise fail("sensitivity.outputs", "give a list of result columns, e.g. "
                   '["wear", "spinup_time"]', key="outputs")  # fmt: skip
    results = _result_columns(config, (*inputs, *compare[:1]))
    for output in outputs:
        if output not in results:
            raise fail(
                "sensitivity.outputs",
                f"{output!r} is not a result column of this config; give some of "
                f"{', '.join(results)}",
                key="outputs",
            )
    if len(set(outputs)) < len(outputs):
        raise fail("sensitivity.outputs", "names a column twice; each once", key="outputs")
    ends = {
        name: [(low, f"{name} = {low:g} (the min of its range)"),
               (high, f"{name} = {high:g} (the max of its range)")]
        for name, (low, high) in inputs.items()
        if name in _CROSS_CHECKED
    }  # fmt: skip
    _check_sampled(data, ends, compare, "sensitivity", fail, given)
    spec = SensitivitySpec(method, samples, seed, levels, tuple(outputs), inputs, compare)
    compared = len(compare[1]) if compare else 1
    group = "Saltelli groups" if method == "sobol" else "trajectories"
    _check_rows(
        f"{samples} {group} of {spec.group} landings = {spec.landings} landings",
        spec.landings * compared, compared, _table_width(config, inputs, compare),
        "sensitivity.samples", "the analysis", fail,
    )  # fmt: skip
    memory, grid = physical_memory(), levels // 2 * 8
    if method == "morris" and memory is not None and grid > memory:
        raise fail(
            "sensitivity.levels",
            f"{levels} levels: SALib draws each trajectory's start from a grid of levels / 2 "
            f"numbers, {_in_bytes(grid)}, more than this machine's memory "
            f"({_in_bytes(memory)}); lower levels",
            key="levels",
        )
    return spec


def _result_columns(config, varied):
    """The number columns of results an analysis can take as outputs."""
    from .landing import column_kind, result_columns

    return [
        name
        for name in result_columns(config, varied)
        if name not in AXES and column_kind(name) in ("float", "int")
    ]


def _dotted(table, is_value):
    """(name, value) pairs of a TOML table whose keys may be dotted names.

    An unquoted dotted key (``aircraft.mass = ...``) reaches us nested, as a
    table named like one of the config's; it is flattened back to its name,
    unless ``is_value`` says the table is a value itself (a range, a
    distribution).
    """
    pairs = []
    for key, value in table.items():
        if isinstance(value, dict) and key in Config.model_fields and not is_value(value):
            pairs += [(f"{key}.{sub}", v) for sub, v in value.items()]
        else:
            pairs.append((key, value))
    return pairs


def parse_override(override):
    """``KEY=VALUE`` of ``--set`` as ``(table, key, value)``; raise ConfigError.

    KEY is a dotted name, its table first (``aircraft.mass``), its parts
    bare or quoted as in TOML (``sweep."aircraft.mass"``); ``key`` is the rest
    of it, its parts joined by dots. VALUE is written as in TOML
    (``250000.0``, ``"static"``, ``[0.0, 1.0]``), and a bare word that is no
    TOML value is read as a string (``static``).
    """
    name, sep, raw = override.partition("=")
    parts = _key_parts(name.strip()) if sep else None
    if not parts or len(parts) < 2:
        raise ConfigError(
            f"--set {override}", None, "give TABLE.KEY=VALUE, e.g. --set aircraft.mass=250000.0"
        )
    try:
        value = tomllib.loads(f"value = {raw.strip()}")["value"]
    except tomllib.TOMLDecodeError:
        if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_-]*", raw.strip()):
            raise ConfigError(
                f"--set {override}", None, "the value is not TOML (quote a string: '\"...\"')"
            ) from None
        value = raw.strip()
    return parts[0], ".".join(parts[1:]), value


def _key_parts(name):
    """The parts of a TOML dotted key (``a."b.c"`` -> ``["a", "b.c"]``), or None."""
    try:
        data = tomllib.loads(f"{name} = 0")
    except tomllib.TOMLDecodeError:
        return None
    parts = []
    while isinstance(data, dict) and len(data) == 1:
        ((key, data),) = data.items()
        parts.append(key)
    return parts


#: Tables of a campaign or an analysis whose entries --set reaches one by one
#: (``campaign.inputs.sink_rate=...``): an entry is a dotted name itself.
_ENTRY_TABLES = ("inputs", "compare")


def apply_overrides(data, overrides):
    """``data`` (parsed TOML) with each ``--set KEY=VALUE`` applied, and the
    overridden names -> the ``--set`` as given (for messages).

    An entry of ``[campaign.inputs]``, ``[sensitivity.inputs]`` or either's
    ``compare`` is set by its name (``campaign.inputs."aircraft.mass"``, or
    unquoted), replacing the file's entry of that name where it stands, as
    it is written (quoted or not). A compare takes one key, so a --set of one
    replaces the file's.
    """
    given, replaced = {}, set()
    for override in overrides:
        table, key, value = parse_override(override)
        section = data.setdefault(table, {})
        if not isinstance(section, dict):
            raise ConfigError(f"--set {override}", None, f"{table} is a value, not a table")
        head, dot, entry = key.partition(".")
        if table in ("campaign", "sensitivity") and head in _ENTRY_TABLES and dot:
            entries = section.setdefault(head, {})
            if not isinstance(entries, dict):
                raise ConfigError(
                    f"--set {override}", None, f"{table}.{head} is a value, not a table"
                )
            if head == "compare" and (table, head) not in replaced:
                entries.clear()
                replaced.add((table, head))
            _set_entry(entries, entry, value)
        else:
            section[key] = value
        given[f"{table}.{key}"] = override
    return data, given


def _set_entry(entries, name, value):
    """Set entry ``name`` (a dotted name) of a table, where the file has it:
    quoted (``"aircraft.mass" = ...``), or nested as TOML reads an unquoted
    dotted key (``aircraft.mass = ...``); else after the others."""
    table, dot, key = name.partition(".")
    nested = entries.get(table) if dot and name not in entries else None
    if isinstance(nested, dict) and key in nested:
        nested[key] = value
    else:
        entries[name] = value


def parse_config(text, source="<config>", overrides=()):
    """Validate TOML text into a :class:`Config`; raise :class:`ConfigError`.

    overrides: ``KEY=VALUE`` strings, as ``--set`` gives them, applied over
    the text before validation: the config is the text with them.
    """
    text = text.removeprefix("\ufeff")  # a byte-order mark, as some editors write
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(source, None, f"not valid TOML: {exc}") from None
    data, given = apply_overrides(data, overrides)
    data, parameters = _split_sweep(data)
    raw_campaign = data.pop("campaign", None)
    raw_sensitivity = data.pop("sensitivity", None)
    present = {
        "sweep": "sweep" in data,
        "campaign": raw_campaign is not None,
        "sensitivity": raw_sensitivity is not None,
    }
    kinds = [name for name, given_ in present.items() if given_]
    if len(kinds) > 1:
        raise ConfigError(
            source,
            None,
            "a config has [sweep] (a grid), [campaign] (sampled landings) or [sensitivity] "
            f"(an analysis), not both: this one has [{kinds[0]}] and [{kinds[1]}]",
            _find_line(text, kinds[1], None),
        )
    try:
        config = Config.model_validate(data)
    except ValidationError as exc:
        raise _describe(exc.errors()[0], text, source, given) from None
    if raw_campaign is not None:
        config._campaign = _campaign(raw_campaign, config, data, text, str(source), given)
    if raw_sensitivity is not None:
        config._sensitivity = _sensitivity(raw_sensitivity, config, data, text, str(source), given)
    axes = _parameter_axes(parameters, data, text, str(source), given)
    _check_grid(config, data, axes, text, str(source), given)
    config._text, config._source, config._overrides = text, str(source), tuple(overrides)
    config._parameters = axes
    return config


def load_config(path, overrides=()):
    """Read and validate a TOML config file into a :class:`Config`.

    overrides: ``KEY=VALUE`` strings applied over the file (``--set``).
    Raises :class:`ConfigError`. The file's text is kept (``config.text``):
    a sweep writes it, and the overrides, into its output's metadata.
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError(path, None, f"cannot read the config: {exc}") from None
    return parse_config(text, str(path), overrides)


def as_config(config_or_path):
    """A :class:`Config` as given, or loaded from the path given."""
    return config_or_path if isinstance(config_or_path, Config) else load_config(config_or_path)
