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

from snakeplan.input_files import InputFileError, guarded_parse
from snakeplan.manipulator import Manipulator
from snakeplan.planner_settings import PlannerSettings
from snakeplan.scenario.errors import ScenarioError
from snakeplan.limits import MotionLimits
from snakeplan.scenario.fields import (LIMITS, MANIPULATOR, OBSTACLE_COUNT, PLANNER, SAFETY_MARGIN, TANK, TARGET_ENTRY, TARGET_ORDER, Field,
                                      Problems, kind, read_field, read_fields)
from snakeplan.scenario.geometry_checks import check_geometry
from snakeplan.scenario.model import Scenario
from snakeplan.scenario.obstacles_reader import OBSTACLE_KINDS, read_obstacles, unknown_keys
from snakeplan.tank import Tank
from snakeplan.inspection_targets import InspectionTarget, make_target
from snakeplan.targets import Targets

_TOP_KEYS = ("name", "description", "units", "manipulator", "tank", "obstacles", "targets", "planner", "limits")
_POINT = Field("", "vector", (0.0, 0.0, 0.0))


def parse_scenario(text: str, file: str = "<string>", base_dir: Optional[Path] = None) -> Scenario:
    """Parses and validates TOML text; ``file`` names it in errors, ``base_dir`` resolves
    mesh paths."""
    try:
        data = guarded_parse(tomllib.loads, text.removeprefix("\ufeff"))  # a UTF-8 BOM is fine
    except tomllib.TOMLDecodeError as error:
        raise ScenarioError(file, [("", f"not valid TOML (truncated or malformed?): {error}")]) from None
    except InputFileError as error:
        raise ScenarioError(file, [("", str(error))]) from None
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


def _targets(data: Mapping[str, Any], problems: Problems) -> Targets:
    if "targets" not in data:
        problems.append(("targets", "missing (required): a [targets] table with points = [[x, y, z], ...]"))
    section = _table(data, "targets", ("points", TARGET_ORDER.name), problems)
    if "targets" not in data or not isinstance(data["targets"], dict):
        return Targets()
    order = read_field(section, "targets", TARGET_ORDER, problems)
    raw = section.get("points")
    if raw is None:
        problems.append(("targets.points", "missing (required): a list of [x, y, z] points"))
    elif not isinstance(raw, list) or not raw:
        problems.append(("targets.points", f"must be a non-empty list of [x, y, z] points, got {kind(raw)}"))
    else:
        entries = [_target_entry(p, f"targets.points[{k}]", problems) for k, p in enumerate(raw)]
        details = tuple(entries) if any(t.approach is not None for t in entries) else ()
        return Targets(tuple(t.at for t in entries), details, order)
    return Targets()


def _target_entry(value: Any, name: str, problems: Problems) -> InspectionTarget:
    """``[x, y, z]`` or ``{ at, approach, approach_tolerance_deg, standoff }`` (TARGET_ENTRY)."""
    if not isinstance(value, dict):
        return InspectionTarget(_POINT.read(value, name, problems))
    unknown_keys(value, name, tuple(f.name for f in TARGET_ENTRY), problems)
    fields = read_fields(value, name, TARGET_ENTRY, problems)
    target, more = make_target(fields["at"], fields["approach"] if "approach" in value else None,
                               fields["approach_tolerance_deg"], fields["standoff"], name)
    seen = {field for field, _ in problems}  # a value the table rejected is not judged again
    problems.extend(p for p in more if not any(p[0] == f or f.startswith(p[0] + "[") for f in seen))
    return target or InspectionTarget(fields["at"])


def _build(data: Mapping[str, Any], file: str, problems: Problems, base_dir: Optional[Path]) -> Optional[Scenario]:
    unknown_keys(data, "", _TOP_KEYS, problems)
    top = read_fields(data, "", (Field("name", "text", Path(file).stem), Field("description", "text", ""),
                                 Field("units", "text", "cm")), problems)
    arm = read_fields(_table(data, "manipulator", _names(MANIPULATOR), problems), "manipulator", MANIPULATOR, problems)
    tank = read_fields(_table(data, "tank", _names(TANK), problems), "tank", TANK, problems)
    section = _table(data, "obstacles", (SAFETY_MARGIN.name, OBSTACLE_COUNT.name) + tuple(OBSTACLE_KINDS), problems)
    obstacles = read_obstacles(section, problems, base_dir)
    targets = _targets(data, problems)
    points = list(targets.points)
    planner = read_fields(_table(data, "planner", _names(PLANNER), problems), "planner", PLANNER, problems)
    limits = read_fields(_table(data, "limits", _names(LIMITS), problems), "limits", LIMITS, problems)
    if problems:
        return None
    manipulator = Manipulator(**arm)
    problems.extend(check_geometry(tank, manipulator, obstacles, points))
    if problems:
        return None
    return Scenario(name=top["name"], description=top["description"], units=top["units"], manipulator=manipulator,
                    tank=Tank.from_dict(tank), obstacles=obstacles, targets=targets,
                    planner=PlannerSettings(**planner), limits=MotionLimits(**limits), source=file)
