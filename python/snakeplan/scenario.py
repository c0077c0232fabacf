"""Scenario files (TOML): the arm, the tank, the obstacles, the targets and the planner
settings, validated on load.

Every problem found is reported at once in a ``ScenarioError`` whose lines read
``FILE: FIELD: PROBLEM`` (for example ``tank.toml: manipulator.theta_max_deg: must be in
(0, 180) degrees, got 200``). Built-in scenarios (the paper's three cases) are loaded by name.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from importlib import resources
from pathlib import Path
from typing import Any, Callable, Mapping, Optional, Sequence, Union

import numpy as np

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    import tomli as tomllib

from snakeplan import shapes
from snakeplan.limits import BEND_SIGNS, MODULES, MotionLimits
from snakeplan.mesh_files import read_mesh

OBSTACLE_KINDS = {"spheres": "sphere", "boxes": "box", "cylinders": "cylinder", "capsules": "capsule", "meshes": "mesh"}
STOP_RULES = ("converged", "first-feasible")
SAMPLINGS = ("uniform_t", "arc_length")
INITIALIZERS = ("arches", "uniform")
BUILTIN_DIR = "builtin_scenarios"


class ScenarioError(ValueError):
    """A scenario that cannot be used; ``errors`` holds (field, problem) pairs."""

    def __init__(self, file: str, errors: Sequence[tuple[str, str]]):
        self.file = file
        self.errors = list(errors)
        super().__init__("\n".join(f"{file}: {name}: {problem}" if name else f"{file}: {problem}"
                                   for name, problem in self.errors))


@dataclass(frozen=True)
class ManipulatorSpec:
    """The arm (paper Table 1). Lengths in the scenario's unit; ``feed_limit`` 0 = arm length."""

    num_links: int = 12
    link_length: float = 9.0
    diameter: float = 4.0
    theta_max_deg: float = 30.0
    feed_limit: float = 0.0
    sample_period: float = 1.0
    module: str = "roll-bend"      # "roll-bend" (roll then bend) or "pitch-yaw" (universal joint)
    bend_sign: str = "positive"    # "positive" (theta >= 0, the paper) or "signed" (either way)

    @property
    def arm_length(self) -> float:
        return self.num_links * self.link_length


@dataclass(frozen=True)
class TankSpec:
    """The tank box, the entrance hole in its floor and the clearance kept from its walls."""

    min: tuple[float, float, float] = (-60.0, -40.0, 0.0)
    max: tuple[float, float, float] = (60.0, 40.0, 30.0)
    entrance: tuple[float, float, float] = (0.0, 0.0, 0.0)
    entrance_diameter: float = 10.0
    wall_clearance: float = 0.0


@dataclass(frozen=True)
class ObstacleSpec:
    """One obstacle; the world position of a local point p is ``center + rotation @ p``.
    ``length`` is the full length along the local z axis (cylinder, capsule's straight part);
    mesh ``vertices`` are local (already scaled)."""

    id: int
    type: str
    center: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rotation: tuple[tuple[float, ...], ...] = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))
    radius: float = 0.0
    half_extents: tuple[float, float, float] = (0.0, 0.0, 0.0)
    length: float = 0.0
    vertices: Optional[np.ndarray] = field(default=None, compare=False, repr=False)
    triangles: Optional[np.ndarray] = field(default=None, compare=False, repr=False)
    source: str = ""

    def as_dict(self) -> dict[str, Any]:
        """The plan.json form."""
        return {
            "id": self.id, "type": self.type, "center": list(self.center),
            "rotation": [list(row) for row in self.rotation], "radius": self.radius,
            "half_extents": list(self.half_extents), "length": self.length,
            "vertices": None if self.vertices is None else self.vertices.tolist(),
            "triangles": None if self.triangles is None else self.triangles.tolist(),
        }


@dataclass(frozen=True)
class ObstaclesSpec:
    """The obstacles and the smallest distance kept between a link body and any of them."""

    safety_margin: float = 1.0
    items: tuple[ObstacleSpec, ...] = ()


@dataclass(frozen=True)
class TargetsSpec:
    """Points the tip passes through, in order; the last is where the arm stops."""

    points: tuple[tuple[float, float, float], ...] = ()


@dataclass(frozen=True)
class PlannerSettings:
    """Path shape and optimiser settings. ``threads`` 0 = all cores."""

    bezier_order: int = 4
    portions_per_segment: int = 60
    sampling: str = "uniform_t"
    tangent_entry: bool = False
    swarm_size: Optional[int] = None   # None: the planner's tuned default
    iterations: Optional[int] = None   # None: the planner's tuned default
    stop: str = "converged"
    seed: int = 1
    threads: int = 0
    dense_substeps: int = 10
    initializer: str = "arches"        # or "uniform" (the paper)
    search_margin: float = 0.0         # extra clearance demanded during the search only


@dataclass(frozen=True)
class Scenario:
    name: str
    description: str = ""
    units: str = "cm"
    manipulator: ManipulatorSpec = ManipulatorSpec()
    tank: TankSpec = TankSpec()
    obstacles: ObstaclesSpec = ObstaclesSpec()
    targets: TargetsSpec = TargetsSpec()
    planner: PlannerSettings = PlannerSettings()
    limits: MotionLimits = MotionLimits()
    source: str = "<memory>"

    def with_overrides(self, **overrides: Any) -> "Scenario":
        """A copy with planner settings (``swarm_size=...``) or manipulator fields
        (``theta_max_deg=...``, ``num_links=...``) replaced, validated again."""
        planner_names = set(PlannerSettings.__dataclass_fields__)
        arm_names = set(ManipulatorSpec.__dataclass_fields__)
        unknown = sorted(set(overrides) - planner_names - arm_names)
        if unknown:
            raise ScenarioError(self.source, [(name, f"unknown setting (known: {', '.join(sorted(planner_names | arm_names))})")
                                              for name in unknown])
        planner = replace(self.planner, **{k: v for k, v in overrides.items() if k in planner_names})
        arm = replace(self.manipulator, **{k: v for k, v in overrides.items() if k in arm_names})
        changed = replace(self, planner=planner, manipulator=arm)
        errors = _check_settings(changed)
        if errors:
            raise ScenarioError(self.source, errors)
        return changed


# ---------------------------------------------------------------------------------------
# Loading


def _builtin_dir():
    return resources.files("snakeplan").joinpath(BUILTIN_DIR)


def builtin_names() -> list[str]:
    return sorted(p.name[:-5] for p in _builtin_dir().iterdir() if p.name.endswith(".toml"))


def builtin_text(name: str) -> str:
    if name not in builtin_names():
        raise ScenarioError(name, [("", f"no built-in scenario '{name}' (built-ins: {', '.join(builtin_names())})")])
    return _builtin_dir().joinpath(f"{name}.toml").read_text(encoding="utf-8")


def load_scenario(source: Union["Scenario", str, Path]) -> Scenario:
    """A Scenario from itself, a built-in name (``paper-5.1``) or a TOML file path."""
    if isinstance(source, Scenario):
        return source
    text = str(source)
    if not isinstance(source, Path) and text in builtin_names():
        return parse_scenario(builtin_text(text), f"{text} (built-in)", base_dir=None)
    path = Path(source)
    if not path.exists():
        raise ScenarioError(text, [("", f"no such file or built-in scenario (built-ins: {', '.join(builtin_names())})")])
    if path.is_dir():
        raise ScenarioError(text, [("", "is a directory, not a scenario file")])
    try:
        raw = path.read_bytes()
    except OSError as error:
        raise ScenarioError(text, [("", f"cannot be read: {error.strerror}")]) from None
    try:
        content = raw.decode("utf-8")
    except UnicodeDecodeError as error:
        raise ScenarioError(text, [("", f"is not UTF-8 text (byte {error.start})")]) from None
    return parse_scenario(content, text, base_dir=path.resolve().parent)


def parse_scenario(text: str, file: str = "<string>", base_dir: Optional[Path] = None) -> Scenario:
    """Parses and validates TOML text; ``file`` names it in errors, ``base_dir`` resolves
    mesh paths."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise ScenarioError(file, [("", f"not valid TOML (truncated or malformed?): {error}")]) from None
    if not data:
        raise ScenarioError(file, [("", "the file is empty (no settings found)")])
    reader = _Reader(file)
    scenario = _build(data, reader, base_dir)
    if not reader.errors:
        reader.errors.extend(_check_settings(scenario))
    if not reader.errors:
        reader.errors.extend(_check_geometry(scenario))
    if reader.errors:
        raise ScenarioError(file, reader.errors)
    return scenario


# ---------------------------------------------------------------------------------------
# Field readers: each records (field, problem) and returns a default so checking continues.


class _Reader:
    def __init__(self, file: str):
        self.file = file
        self.errors: list[tuple[str, str]] = []

    def fail(self, name: str, problem: str) -> None:
        self.errors.append((name, problem))

    def table(self, data: Mapping[str, Any], key: str, prefix: str, known: Sequence[str]) -> dict[str, Any]:
        value = data.get(key, {})
        name = _join(prefix, key)
        if not isinstance(value, dict):
            self.fail(name, f"must be a table, got {_kind(value)}")
            return {}
        self.unknown(value, name, known)
        return value

    def unknown(self, data: Mapping[str, Any], prefix: str, known: Sequence[str]) -> None:
        for key in data:
            if key not in known:
                self.fail(_join(prefix, key), f"unknown key (expected one of: {', '.join(known)})")

    def number(self, data: Mapping[str, Any], key: str, prefix: str, default: float, check: Optional[Callable[[float], Optional[str]]] = None) -> float:
        name = _join(prefix, key)
        if key not in data:
            return default
        value = data[key]
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.fail(name, f"must be a number, got {_kind(value)}")
            return default
        value = float(value)
        if not math.isfinite(value):
            self.fail(name, f"must be finite, got {value}")
            return default
        problem = check(value) if check else None
        if problem:
            self.fail(name, f"{problem}, got {_fmt(value)}")
            return default
        return value

    def integer(self, data: Mapping[str, Any], key: str, prefix: str, default: Optional[int], low: Optional[int] = None, high: Optional[int] = None) -> int:
        name = _join(prefix, key)
        if key not in data:
            return default
        value = data[key]
        if isinstance(value, bool) or not isinstance(value, int):
            self.fail(name, f"must be an integer, got {_kind(value)}")
            return default
        if (low is not None and value < low) or (high is not None and value > high):
            bound = f">= {low}" if high is None else f"in [{low}, {high}]"
            self.fail(name, f"must be {bound}, got {value}")
            return default
        return value

    def choice(self, data: Mapping[str, Any], key: str, prefix: str, default: str, options: Sequence[str]) -> str:
        name = _join(prefix, key)
        if key not in data:
            return default
        value = data[key]
        if not isinstance(value, str) or value not in options:
            self.fail(name, f"must be one of {', '.join(repr(o) for o in options)}, got {value!r}")
            return default
        return value

    def text(self, data: Mapping[str, Any], key: str, prefix: str, default: str) -> str:
        if key not in data:
            return default
        value = data[key]
        if not isinstance(value, str):
            self.fail(_join(prefix, key), f"must be a string, got {_kind(value)}")
            return default
        return value

    def boolean(self, data: Mapping[str, Any], key: str, prefix: str, default: bool) -> bool:
        if key not in data:
            return default
        value = data[key]
        if not isinstance(value, bool):
            self.fail(_join(prefix, key), f"must be true or false, got {_kind(value)}")
            return default
        return value

    def vector(self, data: Mapping[str, Any], key: str, prefix: str, default: Optional[Sequence[float]], size: int = 3) -> tuple[float, ...]:
        name = _join(prefix, key)
        if key not in data:
            if default is None:
                self.fail(name, "missing (required)")
                return (0.0,) * size
            return tuple(default)
        return self.vector_value(data[key], name, default or (0.0,) * size, size)

    def vector_value(self, value: Any, name: str, default: Sequence[float], size: int = 3) -> tuple[float, ...]:
        if not isinstance(value, list) or len(value) != size:
            self.fail(name, f"must be a list of {size} numbers, got {_kind(value)}")
            return tuple(default)
        for index, item in enumerate(value):
            if isinstance(item, bool) or not isinstance(item, (int, float)):
                self.fail(f"{name}[{index}]", f"must be a number, got {_kind(item)}")
                return tuple(default)
            if not math.isfinite(item):
                self.fail(f"{name}[{index}]", f"must be finite, got {item}")
                return tuple(default)
        return tuple(float(v) for v in value)


def _join(prefix: str, key: str) -> str:
    return f"{prefix}.{key}" if prefix else key


def _kind(value: Any) -> str:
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


def _fmt(value: float) -> str:
    return f"{value:g}"


def _positive(value: float) -> Optional[str]:
    return None if value > 0 else "must be > 0"


def _non_negative(value: float) -> Optional[str]:
    return None if value >= 0 else "must be >= 0 (a length cannot be negative)"


def _theta(value: float) -> Optional[str]:
    return None if 0 < value < 180 else "must be in (0, 180) degrees"


# ---------------------------------------------------------------------------------------
# Sections

_TOP_KEYS = ("name", "description", "units", "manipulator", "tank", "obstacles", "targets", "planner", "limits")


def _build(data: Mapping[str, Any], r: _Reader, base_dir: Optional[Path]) -> Scenario:
    r.unknown(data, "", _TOP_KEYS)
    name = r.text(data, "name", "", Path(r.file).stem)
    description = r.text(data, "description", "", "")
    units = r.text(data, "units", "", "cm")

    arm_data = r.table(data, "manipulator", "", tuple(ManipulatorSpec.__dataclass_fields__))
    arm = ManipulatorSpec(
        num_links=r.integer(arm_data, "num_links", "manipulator", 12, low=1, high=10000),
        link_length=r.number(arm_data, "link_length", "manipulator", 9.0, _positive),
        diameter=r.number(arm_data, "diameter", "manipulator", 4.0, _positive),
        theta_max_deg=r.number(arm_data, "theta_max_deg", "manipulator", 30.0, _theta),
        feed_limit=r.number(arm_data, "feed_limit", "manipulator", 0.0, _non_negative),
        sample_period=r.number(arm_data, "sample_period", "manipulator", 1.0, _positive),
        module=r.choice(arm_data, "module", "manipulator", "roll-bend", MODULES),
        bend_sign=r.choice(arm_data, "bend_sign", "manipulator", "positive", BEND_SIGNS),
    )
    limit_data = r.table(data, "limits", "", tuple(MotionLimits.__dataclass_fields__))
    default_limits = MotionLimits()
    limits = MotionLimits(**{name: r.number(limit_data, name, "limits", getattr(default_limits, name), _positive)
                             for name in MotionLimits.__dataclass_fields__})

    tank_data = r.table(data, "tank", "", tuple(TankSpec.__dataclass_fields__))
    default_tank = TankSpec()
    tank = TankSpec(
        min=r.vector(tank_data, "min", "tank", default_tank.min),
        max=r.vector(tank_data, "max", "tank", default_tank.max),
        entrance=r.vector(tank_data, "entrance", "tank", default_tank.entrance),
        entrance_diameter=r.number(tank_data, "entrance_diameter", "tank", 10.0, _positive),
        wall_clearance=r.number(tank_data, "wall_clearance", "tank", 0.0, _non_negative),
    )

    obstacles = _obstacles(data, r, base_dir)

    if "targets" not in data:
        r.fail("targets", "missing (required): a [targets] table with points = [[x, y, z], ...]")
    target_data = r.table(data, "targets", "", ("points",))
    points: list[tuple[float, ...]] = []
    if "targets" in data and isinstance(target_data, dict):
        raw = target_data.get("points")
        if raw is None:
            r.fail("targets.points", "missing (required): a list of [x, y, z] points")
        elif not isinstance(raw, list) or not raw:
            r.fail("targets.points", f"must be a non-empty list of [x, y, z] points, got {_kind(raw)}")
        else:
            points = [r.vector_value(p, f"targets.points[{k}]", (0.0, 0.0, 0.0)) for k, p in enumerate(raw)]

    planner_data = r.table(data, "planner", "", tuple(PlannerSettings.__dataclass_fields__))
    p = "planner"
    planner = PlannerSettings(
        bezier_order=r.integer(planner_data, "bezier_order", p, 4, low=2, high=24),
        portions_per_segment=r.integer(planner_data, "portions_per_segment", p, 60, low=1, high=100000),
        sampling=r.choice(planner_data, "sampling", p, "uniform_t", SAMPLINGS),
        tangent_entry=r.boolean(planner_data, "tangent_entry", p, False),
        swarm_size=r.integer(planner_data, "swarm_size", p, None, low=1, high=1000000),
        iterations=r.integer(planner_data, "iterations", p, None, low=1, high=10000000),
        stop=r.choice(planner_data, "stop", p, "converged", STOP_RULES),
        seed=r.integer(planner_data, "seed", p, 1, low=0, high=2**63 - 1),
        threads=r.integer(planner_data, "threads", p, 0, low=0, high=4096),
        dense_substeps=r.integer(planner_data, "dense_substeps", p, 10, low=1, high=10000),
        initializer=r.choice(planner_data, "initializer", p, "arches", INITIALIZERS),
        search_margin=r.number(planner_data, "search_margin", p, 0.0, _non_negative),
    )
    return Scenario(name=name, description=description, units=units, manipulator=arm, tank=tank,
                    obstacles=obstacles, targets=TargetsSpec(tuple(points)), planner=planner, limits=limits,
                    source=r.file)


_SHAPE_KEYS = {
    "sphere": ("id", "center", "radius"),
    "box": ("id", "center", "half_extents", "rotation_deg"),
    "cylinder": ("id", "center", "radius", "length", "axis", "rotation_deg"),
    "capsule": ("id", "center", "radius", "length", "axis", "rotation_deg"),
    "mesh": ("id", "file", "scale", "center", "rotation_deg"),
}


def _obstacles(data: Mapping[str, Any], r: _Reader, base_dir: Optional[Path]) -> ObstaclesSpec:
    section = r.table(data, "obstacles", "", ("safety_margin",) + tuple(OBSTACLE_KINDS))
    margin = r.number(section, "safety_margin", "obstacles", 1.0, _non_negative)
    items: list[ObstacleSpec] = []
    first_use: dict[int, str] = {}
    for group, kind in OBSTACLE_KINDS.items():
        entries = section.get(group, [])
        prefix = f"obstacles.{group}"
        if not isinstance(entries, list) or not all(isinstance(e, dict) for e in entries):
            r.fail(prefix, f"must be a list of tables ({{ id = 1, ... }}), got {_kind(entries)}")
            continue
        for index, entry in enumerate(entries):
            name = f"{prefix}[{index}]"
            r.unknown(entry, name, _SHAPE_KEYS[kind])
            obstacle = _obstacle(entry, kind, name, r, base_dir)
            if obstacle is None:
                continue
            if obstacle.id in first_use:
                r.fail(f"{name}.id", f"duplicate id {obstacle.id} (already used by {first_use[obstacle.id]})")
            else:
                first_use[obstacle.id] = name
            items.append(obstacle)
    return ObstaclesSpec(safety_margin=margin, items=tuple(items))


def _obstacle(entry: Mapping[str, Any], kind: str, name: str, r: _Reader, base_dir: Optional[Path]) -> Optional[ObstacleSpec]:
    errors_before = len(r.errors)
    if "id" not in entry:
        r.fail(f"{name}.id", "missing (required): an integer id")
    identifier = r.integer(entry, "id", name, -1, low=0, high=2**31 - 1)
    center = r.vector(entry, "center", name, None if kind != "mesh" else (0.0, 0.0, 0.0))
    rotation = _rotation(entry, kind, name, r)
    radius = length = 0.0
    half_extents = (0.0, 0.0, 0.0)
    vertices = triangles = None
    source = ""
    if kind in ("sphere", "cylinder", "capsule"):
        if "radius" not in entry:
            r.fail(f"{name}.radius", "missing (required)")
        radius = r.number(entry, "radius", name, 1.0, _positive)
    if kind in ("cylinder", "capsule"):
        if "length" not in entry:
            r.fail(f"{name}.length", "missing (required)")
        length = r.number(entry, "length", name, 1.0, _positive if kind == "cylinder" else _non_negative)
    if kind == "box":
        half_extents = r.vector(entry, "half_extents", name, None)
        for axis, value in enumerate(half_extents):
            if value <= 0:
                r.fail(f"{name}.half_extents[{axis}]", f"must be > 0, got {_fmt(value)}")
    if kind == "mesh":
        vertices, triangles, source = _mesh(entry, name, r, base_dir)
    if len(r.errors) > errors_before:
        return None
    return ObstacleSpec(id=identifier, type=kind, center=center, rotation=rotation, radius=radius,
                        half_extents=half_extents, length=length, vertices=vertices, triangles=triangles, source=source)


def _rotation(entry: Mapping[str, Any], kind: str, name: str, r: _Reader) -> tuple[tuple[float, ...], ...]:
    if "axis" in entry and "rotation_deg" in entry:
        r.fail(f"{name}.axis", "give either axis or rotation_deg, not both")
        return tuple(map(tuple, np.eye(3)))
    if "axis" in entry:
        axis = np.asarray(r.vector(entry, "axis", name, (0.0, 0.0, 1.0)))
        norm = np.linalg.norm(axis)
        if norm == 0:
            r.fail(f"{name}.axis", "must be a non-zero direction, got [0, 0, 0]")
            return tuple(map(tuple, np.eye(3)))
        return tuple(map(tuple, rotation_to_axis(axis / norm)))
    angles = r.vector(entry, "rotation_deg", name, (0.0, 0.0, 0.0))
    return tuple(map(tuple, rotation_from_euler_deg(angles)))


def rotation_from_euler_deg(angles: Sequence[float]) -> np.ndarray:
    """R = Rz(c) Ry(b) Rx(a) for ``rotation_deg = [a, b, c]`` (fixed-axis x, then y, then z)."""
    a, b, c = np.radians(np.asarray(angles, dtype=float))
    rx = np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])
    ry = np.array([[np.cos(b), 0, np.sin(b)], [0, 1, 0], [-np.sin(b), 0, np.cos(b)]])
    rz = np.array([[np.cos(c), -np.sin(c), 0], [np.sin(c), np.cos(c), 0], [0, 0, 1]])
    return rz @ ry @ rx


def rotation_to_axis(axis: np.ndarray) -> np.ndarray:
    """A rotation taking the local z axis onto ``axis`` (unit)."""
    z = np.asarray(axis, dtype=float)
    helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = helper - z * (helper @ z)
    x /= np.linalg.norm(x)
    return np.stack([x, np.cross(z, x), z], axis=1)


def _mesh(entry: Mapping[str, Any], name: str, r: _Reader, base_dir: Optional[Path]):
    file = r.text(entry, "file", name, "")
    scale = r.number(entry, "scale", name, 1.0, _positive)
    if not file:
        r.fail(f"{name}.file", "missing (required): path of an .stl or .obj file, relative to the scenario file")
        return None, None, ""
    if base_dir is None and not Path(file).is_absolute():
        r.fail(f"{name}.file", f"'{file}' is relative but this scenario has no directory (load it from a file)")
        return None, None, file
    path = Path(file) if Path(file).is_absolute() else base_dir / file
    if not path.is_file():
        r.fail(f"{name}.file", f"no such file: {path}")
        return None, None, file
    try:
        vertices, triangles = read_mesh(path)
    except (ValueError, OSError) as error:
        r.fail(f"{name}.file", f"cannot read mesh {path}: {error}")
        return None, None, file
    return vertices * scale, triangles, file


# ---------------------------------------------------------------------------------------
# Cross-field checks


def _check_settings(s: Scenario) -> list[tuple[str, str]]:
    errors: list[tuple[str, str]] = []
    for field_name, value in ((f, getattr(s.planner, f)) for f in ("bezier_order", "portions_per_segment", "swarm_size", "iterations", "threads", "dense_substeps", "seed")):
        if value is None and field_name in ("swarm_size", "iterations"):
            continue
        if isinstance(value, bool) or not isinstance(value, int):
            errors.append((f"planner.{field_name}", f"must be an integer, got {_kind(value)}"))
    if s.planner.initializer not in INITIALIZERS:
        errors.append(("planner.initializer", f"must be one of {', '.join(INITIALIZERS)}, got {s.planner.initializer!r}"))
    margin = s.planner.search_margin
    if isinstance(margin, bool) or not isinstance(margin, (int, float)) or not math.isfinite(margin) or margin < 0:
        errors.append(("planner.search_margin", f"must be a finite number >= 0, got {margin!r}"))
    if s.planner.stop not in STOP_RULES:
        errors.append(("planner.stop", f"must be one of {', '.join(STOP_RULES)}, got {s.planner.stop!r}"))
    for name in ("swarm_size", "iterations", "portions_per_segment", "dense_substeps"):
        value = getattr(s.planner, name)
        if isinstance(value, int) and not isinstance(value, bool) and value < 1:
            errors.append((f"planner.{name}", f"must be >= 1, got {value}"))
    if isinstance(s.planner.bezier_order, int) and not 2 <= s.planner.bezier_order <= 24:
        errors.append(("planner.bezier_order", f"must be in [2, 24], got {s.planner.bezier_order}"))
    arm = s.manipulator
    if isinstance(arm.num_links, bool) or not isinstance(arm.num_links, int) or arm.num_links < 1:
        errors.append(("manipulator.num_links", f"must be an integer >= 1, got {arm.num_links!r}"))
    for name, check in (("link_length", _positive), ("diameter", _positive), ("theta_max_deg", _theta),
                        ("feed_limit", _non_negative), ("sample_period", _positive)):
        value = getattr(arm, name)
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            errors.append((f"manipulator.{name}", f"must be a finite number, got {value!r}"))
        elif check(value):
            errors.append((f"manipulator.{name}", f"{check(value)}, got {_fmt(value)}"))
    return errors


def _check_geometry(s: Scenario) -> list[tuple[str, str]]:
    errors: list[tuple[str, str]] = []
    low, high = np.asarray(s.tank.min), np.asarray(s.tank.max)
    for axis, letter in enumerate("xyz"):
        if not low[axis] < high[axis]:
            errors.append((f"tank.max[{axis}]", f"must be greater than tank.min[{axis}] ({letter}: {_fmt(high[axis])} <= {_fmt(low[axis])})"))
    if errors:
        return errors
    entrance = np.asarray(s.tank.entrance)
    hole = 0.5 * s.tank.entrance_diameter
    if abs(entrance[2] - low[2]) > 1e-9:
        errors.append(("tank.entrance[2]", f"the entrance must be on the floor z = {_fmt(low[2])}, got {_fmt(entrance[2])}"))
    if np.any(entrance[:2] - hole < low[:2] - 1e-9) or np.any(entrance[:2] + hole > high[:2] + 1e-9):
        errors.append(("tank.entrance", "the entrance hole does not fit inside the tank floor"))
    if s.tank.entrance_diameter <= s.manipulator.diameter:
        errors.append(("tank.entrance_diameter", f"must be larger than manipulator.diameter ({_fmt(s.manipulator.diameter)}), got {_fmt(s.tank.entrance_diameter)}"))
    shrink = s.tank.wall_clearance
    if np.any((high - low)[:2] <= 2 * shrink) or high[2] - low[2] <= shrink:
        errors.append(("tank.wall_clearance", f"leaves no room inside the tank, got {_fmt(shrink)}"))
    for k, target in enumerate(s.targets.points):
        p = np.asarray(target)
        inner_low = low + np.array([shrink, shrink, 0.0])  # the floor carries no clearance: targets may lie on it
        if np.any(p < inner_low - 1e-9) or np.any(p > high - shrink + 1e-9):
            errors.append((f"targets.points[{k}]", f"{list(target)} is outside the tank [{_vec(inner_low)}, {_vec(high - shrink)}]"
                           + (" (after the wall clearance)" if shrink else "")))
        if k > 0 and np.allclose(p, s.targets.points[k - 1]):
            errors.append((f"targets.points[{k}]", f"repeats the previous target {list(target)}"))
    if s.targets.points and np.allclose(s.targets.points[0], entrance):
        errors.append(("targets.points[0]", "is the entrance itself"))
    envelope = 0.5 * s.manipulator.diameter + s.obstacles.safety_margin
    disc = shapes.disc_samples(entrance, hole)
    counters: dict[str, int] = {}
    for obstacle in s.obstacles.items:
        index = counters[obstacle.type] = counters.get(obstacle.type, -1) + 1
        as_dict = obstacle.as_dict()
        far = np.linalg.norm(np.asarray(obstacle.center) - entrance) - shapes.bounding_radius(as_dict) - hole
        if far > envelope:
            continue
        gap = float(shapes.signed_distance(disc, as_dict).min())
        if gap < envelope:
            errors.append((f"obstacles.{_group(obstacle.type)}[{index}]",
                           f"(id {obstacle.id}) overlaps the entrance: it comes within {_fmt(round(gap, 4))} of the entrance hole, "
                           f"less than the arm radius plus the safety margin ({_fmt(envelope)})"))
    return errors


def _group(kind: str) -> str:
    return {v: k for k, v in OBSTACLE_KINDS.items()}[kind]


def _vec(v: np.ndarray) -> str:
    return "[" + ", ".join(_fmt(x) for x in v) + "]"
