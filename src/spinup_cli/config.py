"""TOML sweep configs (INTERFACE.md): loading, validation, resolved parameters.

Validation is pydantic's: every table forbids unknown keys (a typo must not
fall back to a default silently), numbers are strict (a string or a boolean
is not a mass), and every missing key takes the Boeing 747-400 baseline of
MODEL.md. Any problem becomes one :class:`ConfigError` naming the file, the
key, its line where it can be found, and what to change.
"""

from __future__ import annotations

import hashlib
import json
import math
import re
import tomllib
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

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


class _Table(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)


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

    @model_validator(mode="after")
    def _steps(self):
        if self.min_step > self.max_step:
            raise ValueError(
                f"min_step: {self.min_step} is larger than max_step ({self.max_step}); "
                "make min_step <= max_step"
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


def _axis_values(axis, value):
    """Expand an axis of [sweep]: a number, a list, or {start, stop, num}."""
    if isinstance(value, dict):
        extra = set(value) - {"start", "stop", "num"}
        if extra or set(value) != {"start", "stop", "num"}:
            raise ValueError(
                "a range needs exactly the keys start, stop and num"
                + (f" (unknown: {', '.join(sorted(extra))})" if extra else "")
            )
        num = value["num"]
        if isinstance(num, bool) or not isinstance(num, int) or num < 1:
            raise ValueError(f"num must be a whole number >= 1, got {num!r}")
        start = check_axis_value(axis, value["start"])
        stop = check_axis_value(axis, value["stop"])
        if num == 1:
            return (start,)
        # Both ends included, like numpy.linspace, computed point by point so
        # that the grid does not depend on how it is generated.
        return tuple(start + (stop - start) * i / (num - 1) for i in range(num))
    if isinstance(value, list):
        if not value:
            raise ValueError("an empty list gives a grid of zero points: give at least one value")
        return tuple(check_axis_value(axis, v) for v in value)
    return (check_axis_value(axis, value),)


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

    @model_validator(mode="after")
    def _physically_possible(self):
        load = gear.static_tire_load(
            self.aircraft.mass, self.aircraft.gravity, self.aircraft.main_gear_wheels
        )
        radius = tire.rolling_radius(load, self.tire.radius, self.tire.vertical_stiffness)
        if radius <= 0:
            raise ValueError(
                f"tire.vertical_stiffness: the static load of {load:.0f} N flattens the tire "
                f"to a rolling radius of {radius:.3f} m; raise the stiffness or the radius"
            )
        if self.wheel.inertia is None and self.tire.mass + self.rim.mass <= 0:
            raise ValueError("wheel.inertia: tire and rim have no mass; give [wheel] inertia")
        return self

    def axis(self, name):
        """The values of grid axis ``name``: from [sweep], else the [landing] point."""
        values = getattr(self.sweep, name) if self.sweep is not None else None
        return values if values is not None else (getattr(self.landing, name),)

    def resolved(self):
        """Every parameter with its defaults filled in, as plain data."""
        data = self.model_dump(mode="json")
        data["sweep"] = {axis: list(self.axis(axis)) for axis in AXES}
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


def _describe(error, text, source):
    loc = [str(part) for part in error["loc"]]
    table, key = (loc[0], loc[1] if len(loc) > 1 else None) if loc else (None, None)
    message = error["msg"].removeprefix("Value error, ")
    if error["type"] == "extra_forbidden":
        where = f"[{table}]" if key else "the top level"
        message = f"unknown key in {where}; check its spelling against INTERFACE.md"
        if not key:
            key, table = table, None
    elif error["type"] != "value_error" and not isinstance(error.get("input"), dict):
        message += f" (got {error.get('input')!r})"
    named = re.match(r"([a-z_]+)(?:\.([a-z_]+))?: (.*)", message)
    if key is None and named:
        # A check across keys names its key in its message ("tire.radius: ...").
        first, second, message = named.groups()
        table, key = (first, second) if second else (table, first)
    name = ".".join(part for part in (table, key) if part)
    line = _find_line(text, table, key) if table else None
    if line is None and table and key:
        line = _find_line(text, table, None)
    return ConfigError(source, name, message, line)


def parse_config(text, source="<config>"):
    """Validate TOML text into a :class:`Config`; raise :class:`ConfigError`."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(source, None, f"not valid TOML: {exc}") from None
    try:
        return Config.model_validate(data)
    except ValidationError as exc:
        raise _describe(exc.errors()[0], text, source) from None


def load_config(path):
    """Read and validate a TOML config file; raise :class:`ConfigError`."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError(path, None, f"cannot read the config: {exc}") from None
    return parse_config(text, str(path)), text
