"""The one table of scenario fields (type, default, range) and the check that reads a value
against it. The TOML reader and ``Scenario.with_overrides`` (so ``snakeplan.plan(**overrides)``)
both go through ``read_field``: a value one rejects, the other rejects too.

Problems are (field, problem) pairs, worded ``must be ..., got ...``.
"""
from __future__ import annotations

import math
import numbers
from dataclasses import dataclass
from typing import Any, Callable, Mapping, Optional, Sequence

from snakeplan.engine_defaults import MAX_MAGNITUDE
from snakeplan.limits import BEND_SIGNS, MODULES, MotionLimits
from snakeplan.inspection_targets import DEFAULT_TOLERANCE_DEG
from snakeplan.manipulator import Manipulator
from snakeplan.obstacle import Obstacles
from snakeplan.planner_settings import INITIALIZERS, OBJECTIVES, SAMPLINGS, STOP_RULES, PlannerSettings
from snakeplan.sizes import MAX_DENSE_SUBSTEPS, MAX_LINKS
from snakeplan.tank import Tank

Problems = list[tuple[str, str]]
_MISSING = object()


def kind(value: Any) -> str:
    """How a problem names a value it got."""
    if isinstance(value, bool):
        return f"boolean {str(value).lower()}"
    if isinstance(value, str):
        return f"string {value!r}"
    if isinstance(value, (int, float)):
        return f"number {value}"
    if isinstance(value, list):
        return f"a list of {len(value)} items"
    if isinstance(value, dict):
        return "a table"
    return type(value).__name__


def fmt(value: float) -> str:
    return f"{value:g}"


def join(prefix: str, key: str) -> str:
    return f"{prefix}.{key}" if prefix else key


def positive(value: float) -> Optional[str]:
    return None if value > 0 else "must be > 0"


def non_negative(value: float) -> Optional[str]:
    return None if value >= 0 else "must be >= 0 (a length cannot be negative)"


def non_negative_duration(value: float) -> Optional[str]:
    return None if value >= 0 else "must be >= 0 (a duration cannot be negative; 0 = none)"


def theta(value: float) -> Optional[str]:
    return None if 0 < value < 180 else "must be in (0, 180) degrees"


def _is_integer(value: Any) -> bool:
    return isinstance(value, numbers.Integral) and not isinstance(value, bool)


def _is_number(value: Any) -> bool:
    return isinstance(value, numbers.Real) and not isinstance(value, bool)


@dataclass(frozen=True)
class Field:
    """One field: ``type`` is "integer", "number", "boolean", "choice", "text" or "vector";
    ``low``/``high`` bound an integer, ``check`` a number, ``options`` a choice. ``required``
    (a hint, possibly "") makes a missing key a problem; ``optional`` lets None through."""

    name: str
    type: str
    default: Any = None
    low: Optional[int] = None
    high: Optional[int] = None
    check: Optional[Callable[[float], Optional[str]]] = None
    options: Sequence[str] = ()
    required: Optional[str] = None
    optional: bool = False

    def read(self, value: Any, name: str, problems: Problems, overriding: bool = False) -> Any:
        """The value checked and converted, or the default after recording a problem."""
        if value is None and self.optional and overriding:
            return None
        if self.type == "vector":
            return self._vector(value, name, problems, overriding)
        problem = self.problem(value, overriding)
        if problem:
            problems.append((name, problem))
            return self.default
        return {"integer": int, "number": float}.get(self.type, lambda v: v)(value)

    def problem(self, value: Any, overriding: bool = False) -> Optional[str]:
        """What is wrong with a (non-vector) value, or None."""
        if self.type == "integer":
            if not _is_integer(value):
                return f"must be an integer, got {kind(value)}"
            if (self.low is not None and value < self.low) or (self.high is not None and value > self.high):
                return f"must be {f'>= {self.low}' if self.high is None else f'in [{self.low}, {self.high}]'}, got {value}"
        elif self.type == "number":
            if not _is_number(value):
                return f"must be a number, got {kind(value)}"
            if not math.isfinite(value):
                return f"must be {'a finite number' if overriding else 'finite'}, got {float(value)}"
            if abs(value) > MAX_MAGNITUDE:
                return f"must be at most {MAX_MAGNITUDE:g} in size (beyond that geometry overflows), got {fmt(float(value))}"
            problem = self.check(float(value)) if self.check else None
            return f"{problem}, got {fmt(float(value))}" if problem else None
        elif self.type == "boolean" and not isinstance(value, bool):
            return f"must be true or false, got {kind(value)}"
        elif self.type == "choice" and not (isinstance(value, str) and value in self.options):
            return f"must be one of {', '.join(repr(o) for o in self.options)}, got {value!r}"
        elif self.type == "text" and not isinstance(value, str):
            return f"must be a string, got {kind(value)}"
        return None

    def _vector(self, value: Any, name: str, problems: Problems, overriding: bool) -> Any:
        size = len(self.default)
        if not isinstance(value, (list, tuple)) or len(value) != size:
            problems.append((name, f"must be a list of {size} numbers, got {kind(value)}"))
            return self.default
        for index, item in enumerate(value):
            problem = NUMBER.problem(item, overriding)
            if problem:
                problems.append((f"{name}[{index}]", problem))
                return self.default
        return tuple(float(v) for v in value)


NUMBER = Field("", "number")


def read_field(data: Mapping[str, Any], prefix: str, spec: Field, problems: Problems) -> Any:
    """``data[spec.name]`` checked (the default when absent; a problem when required)."""
    name = join(prefix, spec.name)
    if spec.name not in data:
        if spec.required is not None:
            problems.append((name, f"missing (required){': ' + spec.required if spec.required else ''}"))
        return spec.default
    return spec.read(data[spec.name], name, problems)


def read_fields(data: Mapping[str, Any], prefix: str, specs: Sequence[Field], problems: Problems) -> dict[str, Any]:
    return {spec.name: read_field(data, prefix, spec, problems) for spec in specs}


_ARM, _TANK, _PLANNER = Manipulator(), Tank(), PlannerSettings()

MANIPULATOR = (
    Field("num_links", "integer", _ARM.num_links, low=1, high=MAX_LINKS),
    Field("link_length", "number", _ARM.link_length, check=positive),
    Field("diameter", "number", _ARM.diameter, check=positive),
    Field("theta_max_deg", "number", _ARM.theta_max_deg, check=theta),
    Field("feed_limit", "number", _ARM.feed_limit, check=non_negative),
    Field("sample_period", "number", _ARM.sample_period, check=positive),
    Field("module", "choice", _ARM.module, options=MODULES),
    Field("bend_sign", "choice", _ARM.bend_sign, options=BEND_SIGNS),
)
_LIMITS = MotionLimits()
LIMITS = tuple(Field(name, "number", getattr(_LIMITS, name), check=positive) for name in MotionLimits.__dataclass_fields__)
TANK = (
    Field("min", "vector", _TANK.min_corner),
    Field("max", "vector", _TANK.max_corner),
    Field("entrance", "vector", _TANK.entrance),
    Field("entrance_diameter", "number", _TANK.entrance_diameter, check=positive),
    Field("wall_clearance", "number", _TANK.wall_clearance, check=non_negative),
)
SAFETY_MARGIN = Field("safety_margin", "number", Obstacles().safety_margin, check=non_negative)
# Optional: how many obstacles the file defines. A file cut short between two complete lines
# can still be valid TOML; with a count, one that lost obstacles is refused (issue 13).
OBSTACLE_COUNT = Field("count", "integer", None, low=0, high=10_000_000, optional=True)
PLANNER = (
    Field("bezier_order", "integer", _PLANNER.bezier_order, low=2, high=24),
    Field("portions_per_segment", "integer", _PLANNER.portions_per_segment, low=1, high=100000),
    Field("sampling", "choice", _PLANNER.sampling, options=SAMPLINGS),
    Field("tangent_entry", "boolean", _PLANNER.tangent_entry),
    Field("swarm_size", "integer", _PLANNER.swarm_size, low=1, high=1000000, optional=True),
    Field("iterations", "integer", _PLANNER.iterations, low=1, high=10000000, optional=True),
    Field("stop", "choice", _PLANNER.stop, options=STOP_RULES),
    Field("seed", "integer", _PLANNER.seed, low=0, high=2**63 - 1),
    Field("threads", "integer", _PLANNER.threads, low=0, high=256),  # more aborts in libgomp
    Field("dense_substeps", "integer", _PLANNER.dense_substeps, low=1, high=MAX_DENSE_SUBSTEPS),
    Field("initializer", "choice", _PLANNER.initializer, options=INITIALIZERS),
    Field("search_margin", "number", _PLANNER.search_margin, check=non_negative),
    Field("objective", "choice", _PLANNER.objective, options=OBJECTIVES),
    Field("max_attempts", "integer", _PLANNER.max_attempts, low=1, high=100000),
    Field("time_limit_s", "number", _PLANNER.time_limit_s, check=non_negative_duration),
    Field("max_via_points", "integer", _PLANNER.max_via_points, low=0, high=8),
    Field("relax_time_s", "number", _PLANNER.relax_time_s, check=non_negative_duration),
)
def tolerance_deg(value: float) -> Optional[str]:
    return None if 0.0 <= value <= 90.0 else "must be in [0, 90] degrees"


TARGET_ENTRY = (  # a [targets] points entry written as a table
    Field("at", "vector", (0.0, 0.0, 0.0), required="the point [x, y, z]"),
    Field("approach", "vector", (0.0, 0.0, 0.0), optional=True),
    Field("approach_tolerance_deg", "number", DEFAULT_TOLERANCE_DEG, check=tolerance_deg),
    Field("standoff", "number", 0.0, check=non_negative),
)
TARGET_ORDER = Field("order", "choice", "given", options=("given", "best"))

OVERRIDABLE = {**{f.name: ("manipulator", f) for f in MANIPULATOR}, **{f.name: ("planner", f) for f in PLANNER}}


def read_overrides(overrides: Mapping[str, Any], problems: Problems) -> dict[str, dict[str, Any]]:
    """Overrides by section ({"manipulator": {...}, "planner": {...}}), checked by the table."""
    sections: dict[str, dict[str, Any]] = {"manipulator": {}, "planner": {}}
    for name in sorted(set(overrides) - set(OVERRIDABLE)):
        problems.append((name, f"unknown setting (known: {', '.join(sorted(OVERRIDABLE))})"))
    for name, value in overrides.items():
        if name in OVERRIDABLE:
            section, spec = OVERRIDABLE[name]
            sections[section][name] = spec.read(value, f"{section}.{name}", problems, overriding=True)
    return sections
