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
    gravity: float = Field(9.81, gt=0)  # m/s^2


class Tire(_Table):
    radius: float = Field(0.622, gt=0)  # m, unloaded
    mass: float = Field(110.0, ge=0)  # kg
    vertical_stiffness: float = Field(1.7e6, gt=0)  # N/m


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
    vertical_load: Literal["gear", "static"] = "gear"
    rolling_radius: Literal["dynamic", "static"] = "dynamic"
    friction_limit: float | Literal["none"] = 1.0
    wear_slip: Literal["abs", "signed", "positive"] = "abs"
    wear_coefficient: float | None = Field(None, gt=0)  # K [-]
    hardness: float | None = Field(None, gt=0)  # H [Pa]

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
        radius = tire.rolling_radius(load, self.tire.radius, self.tire.vertical_stiffness)
        if radius <= 0:
            raise ValueError(
                f"tire.vertical_stiffness: the static load m g / n = {load:.4g} N "
                "(aircraft.mass, gravity, main_gear_wheels) flattens the tire to a rolling "
                f"radius of {radius:.3g} m; raise tire.vertical_stiffness or tire.radius, or "
                "check the aircraft"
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
    if overrides and name in overrides:
        return ConfigError(f"--set {overrides[name]}", None, message)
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
    "aircraft.gravity": ("m/s^2", "gravitational acceleration g"),
    "tire.radius": ("m", "unloaded tire radius R"),
    "tire.mass": ("kg", "tire mass"),
    "tire.vertical_stiffness": ("N/m", "tire vertical stiffness k_t"),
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
}
#: Parameter axes of strings: each value runs in a kernel of its own.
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
    kept, parameters = {}, []
    for key, value in sweep.items():
        if "." in key:
            parameters.append((key, value))
        elif isinstance(value, dict) and key in Config.model_fields and key not in AXES:
            parameters += [(f"{key}.{sub}", v) for sub, v in value.items()]
        else:
            kept[key] = value
    return {**data, "sweep": kept}, parameters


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


def _sweep_line(text, name):
    for written in (f'"{name}"', f"'{name}'", name):
        line = _find_line(text, "sweep", written)
        if line is not None:
            return line
    return _find_line(text, "sweep", None)


def _parameter_axes(parameters, data, text, source, given):
    """Validate the parameter axes: dotted name -> values, in the order written."""
    axes = {}
    for name, raw in parameters:
        where = f'sweep."{name}"'

        def fail(message, name=name, where=where):
            if f"sweep.{name}" in given:
                return ConfigError(f"--set {given[f'sweep.{name}']}", None, message)
            return ConfigError(source, where, message, _sweep_line(text, name))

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


def _check_corners(config, data, axes, text, source):
    """Validate the whole config at every corner of its parameter axes."""
    crossed = [name for name in axes if name in _CROSS_CHECKED]
    corners = itertools.product(*(axis_extremes(axes[name]) for name in crossed))
    for corner in corners if crossed else ():
        values = dict(zip(crossed, corner, strict=True))
        tables = {name.partition(".")[0] for name in values}
        changed = {table: dict(data.get(table) or {}) for table in tables}
        for name, value in values.items():
            table, _, key = name.partition(".")
            changed[table][key] = value
        try:
            Config.model_validate({**data, **changed})
        except ValidationError as exc:
            at = ", ".join(f"{name} = {value:g}" for name, value in values.items())
            message = _describe(exc.errors()[0], "", source).message
            line = _find_line(text, "sweep", None)
            raise ConfigError(source, "sweep", f"at {at}: {message}", line) from None
    points = math.prod(len(v) for v in axes.values()) * math.prod(
        len(config.axis(name)) for name in AXES
    )
    if points > MAX_POINTS:
        raise ConfigError(
            source,
            "sweep",
            f"the grid has {points:.3g} points, more than can be indexed ({MAX_POINTS:.3g}); "
            "make its axes shorter",
        )


def parse_override(override):
    """``KEY=VALUE`` of ``--set`` as ``(table, key, value)``; raise ConfigError.

    KEY is a dotted name, its table first (``aircraft.mass``); VALUE is
    written as in TOML (``250000.0``, ``"static"``, ``[0.0, 1.0]``), and a bare
    word that is no TOML value is read as a string (``static``).
    """
    name, sep, raw = override.partition("=")
    name = name.strip()
    table, dot, key = name.partition(".")
    if not sep or not dot or not table or not key:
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
    return table, key.strip('"'), value


def apply_overrides(data, overrides):
    """``data`` (parsed TOML) with each ``--set KEY=VALUE`` applied, and the
    overridden names -> the ``--set`` as given (for messages)."""
    given = {}
    for override in overrides:
        table, key, value = parse_override(override)
        section = data.setdefault(table, {})
        if not isinstance(section, dict):
            raise ConfigError(f"--set {override}", None, f"{table} is a value, not a table")
        section[key] = value
        given[f"{table}.{key}"] = override
    return data, given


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
    try:
        config = Config.model_validate(data)
    except ValidationError as exc:
        raise _describe(exc.errors()[0], text, source, given) from None
    axes = _parameter_axes(parameters, data, text, str(source), given)
    _check_corners(config, data, axes, text, str(source))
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
