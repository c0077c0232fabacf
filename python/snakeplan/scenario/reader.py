"""Scenario files (TOML) → a Scenario, every field checked by the field table.

Every problem found is reported at once in a ``ScenarioError`` whose lines read
``FILE: FIELD: PROBLEM`` (for example ``tank.toml: manipulator.theta_max_deg: must be in
(0, 180) degrees, got 200``).
"""
from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping, Optional

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    import tomli as tomllib

from snakeplan.manipulator import Manipulator
from snakeplan.planner_settings import PlannerSettings
from snakeplan.scenario.errors import ScenarioError
from snakeplan.scenario.fields import MANIPULATOR, PLANNER, SAFETY_MARGIN, TANK, Field, Problems, kind, read_field, read_fields
from snakeplan.scenario.geometry_checks import check_geometry
from snakeplan.scenario.model import Scenario
from snakeplan.scenario.obstacles_reader import OBSTACLE_KINDS, read_obstacles, unknown_keys
from snakeplan.tank import Tank
from snakeplan.targets import Targets

_TOP_KEYS = ("name", "description", "units", "manipulator", "tank", "obstacles", "targets", "planner")
_POINT = Field("", "vector", (0.0, 0.0, 0.0))


def parse_scenario(text: str, file: str = "<string>", base_dir: Optional[Path] = None) -> Scenario:
    """Parses and validates TOML text; ``file`` names it in errors, ``base_dir`` resolves
    mesh paths."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise ScenarioError(file, [("", f"not valid TOML (truncated or malformed?): {error}")]) from None
    if not data:
        raise ScenarioError(file, [("", "the file is empty (no settings found)")])
    problems: Problems = []
    scenario = _build(data, file, problems, base_dir)
    if problems or scenario is None:
        raise ScenarioError(file, problems)
    return scenario


def _table(data: Mapping[str, Any], key: str, known: tuple[str, ...], problems: Problems) -> dict[str, Any]:
    value = data.get(key, {})
    if not isinstance(value, dict):
        problems.append((key, f"must be a table, got {kind(value)}"))
        return {}
    unknown_keys(value, key, known, problems)
    return value


def _names(fields: tuple[Field, ...]) -> tuple[str, ...]:
    return tuple(f.name for f in fields)


def _targets(data: Mapping[str, Any], problems: Problems) -> list[tuple[float, ...]]:
    if "targets" not in data:
        problems.append(("targets", "missing (required): a [targets] table with points = [[x, y, z], ...]"))
    section = _table(data, "targets", ("points",), problems)
    if "targets" not in data or not isinstance(data["targets"], dict):
        return []
    raw = section.get("points")
    if raw is None:
        problems.append(("targets.points", "missing (required): a list of [x, y, z] points"))
    elif not isinstance(raw, list) or not raw:
        problems.append(("targets.points", f"must be a non-empty list of [x, y, z] points, got {kind(raw)}"))
    else:
        return [_POINT.read(p, f"targets.points[{k}]", problems) for k, p in enumerate(raw)]
    return []


def _build(data: Mapping[str, Any], file: str, problems: Problems, base_dir: Optional[Path]) -> Optional[Scenario]:
    unknown_keys(data, "", _TOP_KEYS, problems)
    top = read_fields(data, "", (Field("name", "text", Path(file).stem), Field("description", "text", ""),
                                 Field("units", "text", "cm")), problems)
    arm = read_fields(_table(data, "manipulator", _names(MANIPULATOR), problems), "manipulator", MANIPULATOR, problems)
    tank = read_fields(_table(data, "tank", _names(TANK), problems), "tank", TANK, problems)
    section = _table(data, "obstacles", (SAFETY_MARGIN.name,) + tuple(OBSTACLE_KINDS), problems)
    obstacles = read_obstacles(section, problems, base_dir)
    points = _targets(data, problems)
    planner = read_fields(_table(data, "planner", _names(PLANNER), problems), "planner", PLANNER, problems)
    if problems:
        return None
    manipulator = Manipulator(**arm)
    problems.extend(check_geometry(tank, manipulator, obstacles, points))
    if problems:
        return None
    return Scenario(name=top["name"], description=top["description"], units=top["units"], manipulator=manipulator,
                    tank=Tank.from_dict(tank), obstacles=obstacles, targets=Targets(tuple(points)),
                    planner=PlannerSettings(**planner), source=file)
