"""The [obstacles] section of a scenario file: the safety margin and the lists of spheres,
boxes, cylinders, capsules and meshes (mesh files relative to the scenario file)."""
from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping, Optional, Sequence

import numpy as np

from snakeplan.input_files import InputFileError
from snakeplan.mesh_files import read_mesh
from snakeplan.obstacle import Obstacle, Obstacles
from snakeplan.scenario.fields import OBSTACLE_COUNT, SAFETY_MARGIN, Field, Problems, fmt, kind, non_negative, positive, read_field

OBSTACLE_KINDS = {"spheres": "sphere", "boxes": "box", "cylinders": "cylinder", "capsules": "capsule", "meshes": "mesh"}
SHAPE_KEYS = {
    "sphere": ("id", "center", "radius"),
    "box": ("id", "center", "half_extents", "rotation_deg"),
    "cylinder": ("id", "center", "radius", "length", "axis", "rotation_deg"),
    "capsule": ("id", "center", "radius", "length", "axis", "rotation_deg"),
    "mesh": ("id", "file", "scale", "center", "rotation_deg"),
}
_ORIGIN = (0.0, 0.0, 0.0)
ID = Field("id", "integer", -1, low=0, high=2**31 - 1, required="an integer id")
CENTER = Field("center", "vector", _ORIGIN, required="")
MESH_CENTER = Field("center", "vector", _ORIGIN)
RADIUS = Field("radius", "number", 1.0, check=positive, required="")
LENGTH = {"cylinder": Field("length", "number", 1.0, check=positive, required=""),
          "capsule": Field("length", "number", 1.0, check=non_negative, required="")}
HALF_EXTENTS = Field("half_extents", "vector", _ORIGIN, required="")
AXIS = Field("axis", "vector", (0.0, 0.0, 1.0))
ROTATION_DEG = Field("rotation_deg", "vector", _ORIGIN)
FILE = Field("file", "text", "")
SCALE = Field("scale", "number", 1.0, check=positive)


def group_of(kind_name: str) -> str:
    return {v: k for k, v in OBSTACLE_KINDS.items()}[kind_name]


def unknown_keys(data: Mapping[str, Any], prefix: str, known: Sequence[str], problems: Problems) -> None:
    for key in data:
        if key not in known:
            problems.append((f"{prefix}.{key}" if prefix else key, f"unknown key (expected one of: {', '.join(known)})"))


def read_obstacles(section: Mapping[str, Any], problems: Problems, base_dir: Optional[Path]) -> Obstacles:
    margin = read_field(section, "obstacles", SAFETY_MARGIN, problems)
    expected = read_field(section, "obstacles", OBSTACLE_COUNT, problems)
    listed = sum(len(v) for g, v in section.items() if g in OBSTACLE_KINDS and isinstance(v, list))
    if expected is not None and listed != expected:
        problems.append(("obstacles.count", f"the file defines {listed} obstacles, not {expected} "
                                            "(cut short or edited? fix the file or the count)"))
    items: list[Obstacle] = []
    first_use: dict[int, str] = {}
    for group, shape in OBSTACLE_KINDS.items():
        entries = section.get(group, [])
        prefix = f"obstacles.{group}"
        if not isinstance(entries, list) or not all(isinstance(e, dict) for e in entries):
            problems.append((prefix, f"must be a list of tables ({{ id = 1, ... }}), got {kind(entries)}"))
            continue
        for index, entry in enumerate(entries):
            name = f"{prefix}[{index}]"
            unknown_keys(entry, name, SHAPE_KEYS[shape], problems)
            obstacle = _obstacle(entry, shape, name, problems, base_dir)
            if obstacle is None:
                continue
            if obstacle.id in first_use:
                problems.append((f"{name}.id", f"duplicate id {obstacle.id} (already used by {first_use[obstacle.id]})"))
            else:
                first_use[obstacle.id] = name
            items.append(obstacle)
    return Obstacles(safety_margin=margin, items=tuple(items))


def _obstacle(entry: Mapping[str, Any], shape: str, name: str, problems: Problems,
              base_dir: Optional[Path]) -> Optional[Obstacle]:
    before = len(problems)
    fields: dict[str, Any] = {"id": read_field(entry, name, ID, problems),
                              "center": read_field(entry, name, MESH_CENTER if shape == "mesh" else CENTER, problems),
                              "rotation": _rotation(entry, name, problems)}
    if shape in ("sphere", "cylinder", "capsule"):
        fields["radius"] = read_field(entry, name, RADIUS, problems)
    if shape in LENGTH:
        fields["length"] = read_field(entry, name, LENGTH[shape], problems)
    if shape == "box":
        fields["half_extents"] = read_field(entry, name, HALF_EXTENTS, problems)
        for axis, value in enumerate(fields["half_extents"]):
            if value <= 0 and "half_extents" in entry:
                problems.append((f"{name}.half_extents[{axis}]", f"must be > 0, got {fmt(value)}"))
    if shape == "mesh":
        fields["vertices"], fields["triangles"], fields["source"] = _mesh(entry, name, problems, base_dir)
    if len(problems) > before:
        return None
    try:
        return Obstacle(type=shape, **fields)
    except ValueError as error:
        problems.append((name, str(error)))
        return None


def _rotation(entry: Mapping[str, Any], name: str, problems: Problems) -> np.ndarray:
    if "axis" in entry and "rotation_deg" in entry:
        problems.append((f"{name}.axis", "give either axis or rotation_deg, not both"))
        return np.eye(3)
    if "axis" in entry:
        axis = np.asarray(read_field(entry, name, AXIS, problems), dtype=float)
        scale = float(np.abs(axis).max())  # scaled first: [1e-320, 0, 0] is the x direction, not zero
        if scale == 0:
            shown = ", ".join(repr(float(v)) for v in axis)  # every digit: a tiny component is not shown as 0
            problems.append((f"{name}.axis", f"must be a non-zero direction, got [{shown}]"))
            return np.eye(3)
        direction = axis / scale
        return rotation_to_axis(direction / np.linalg.norm(direction))
    return rotation_from_euler_deg(read_field(entry, name, ROTATION_DEG, problems))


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


def _mesh(entry: Mapping[str, Any], name: str, problems: Problems, base_dir: Optional[Path]):
    file = read_field(entry, name, FILE, problems)
    scale = read_field(entry, name, SCALE, problems)
    problem = None
    path = Path(file) if Path(file).is_absolute() or base_dir is None else base_dir / file
    if not file:
        problem = "missing (required): path of an .stl or .obj file, relative to the scenario file"
    elif base_dir is None and not Path(file).is_absolute():
        problem = f"'{file}' is relative but this scenario has no directory (load it from a file)"
    else:
        try:
            vertices, triangles = read_mesh(path)
            return vertices * scale, triangles, file
        except InputFileError as error:  # missing, a directory, a FIFO or device, too large
            problem = f"no such file: {path}" if str(error) == "no such file" else f"the mesh file {path} {error}"
        except (ValueError, OSError) as error:
            problem = f"cannot read mesh {path}: {error}"
    problems.append((f"{name}.file", problem))
    return None, None, file
