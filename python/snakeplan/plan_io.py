"""plan.json: everything needed to re-check and replay a plan without the scenario file.

Writes are atomic (a temporary file in the same directory, then ``os.replace``), so a reader
never sees half a file and an interrupted run leaves the previous file intact.
"""
from __future__ import annotations

import json
import math
import os
import tempfile
from pathlib import Path
from typing import Any, Union

import numpy as np

from snakeplan.output_dirs import check_replaceable_file
from snakeplan.input_files import InputFileError, load_json, read_input_text

FORMAT = "snakeplan.plan"
VERSION = 1

PathLike = Union[str, Path]


class PlanFileError(ValueError):
    """A plan.json that cannot be read; the message names the file, the field and the problem."""


def atomic_write_bytes(path: PathLike, data: bytes) -> Path:
    path = Path(path)
    check_replaceable_file(path)
    descriptor, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(descriptor, "wb") as handle:
            handle.write(data)
            handle.flush()
            os.fsync(handle.fileno())
        os.chmod(temporary, 0o644)
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise
    return path


def atomic_write_text(path: PathLike, text: str) -> Path:
    return atomic_write_bytes(path, text.encode("utf-8"))


def _plain(value: Any) -> Any:
    """JSON-ready copy: numpy arrays to lists, non-finite floats to None."""
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return _plain(value.tolist())
    if isinstance(value, (np.bool_, bool)):
        return bool(value)
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, (float, np.floating)):
        value = float(value)
        return value if math.isfinite(value) else None
    return value


def dumps_plan(plan: dict[str, Any]) -> str:
    return json.dumps(_plain(plan), allow_nan=False, separators=(",", ":")) + "\n"


def write_plan(plan: dict[str, Any], path: PathLike) -> Path:
    return atomic_write_text(path, dumps_plan(plan))


def read_plan(path: PathLike) -> dict[str, Any]:
    """Reads and checks the structure of a plan.json (values are checked by ``verify``)."""
    name = str(path)
    try:
        plan = load_json(read_input_text(path))
    except InputFileError as error:
        raise PlanFileError(f"{name}: {error}") from None
    except json.JSONDecodeError as error:
        raise PlanFileError(f"{name}: not valid JSON (truncated?): {error}") from None
    try:
        check_plan(plan, name)
    except (TypeError, KeyError, IndexError, AttributeError) as error:  # a structure check met a wrong type
        raise PlanFileError(f"{name}: not a plan: a section or array has the wrong type ({type(error).__name__}: {error})") from None
    return plan


_REQUIRED = {
    "manipulator": ("num_links", "link_length", "diameter", "theta_max_deg", "feed_limit"),
    "tank": ("min", "max", "entrance", "entrance_diameter", "wall_clearance"),
    "path": ("points", "stops", "entrance_index"),
    "motion": ("period", "joints", "theta_deg", "phi_relative_deg", "phi_azimuth_deg", "base_s", "base_speed"),
    "metrics": ("feasible", "max_theta_deg", "min_clearance"),
}


def check_plan(plan: Any, name: str = "plan.json") -> None:
    """Raises PlanFileError unless ``plan`` has the plan.json structure and consistent shapes."""
    def fail(field: str, problem: str) -> None:
        raise PlanFileError(f"{name}: {field}: {problem}")

    if not isinstance(plan, dict):
        raise PlanFileError(f"{name}: not a plan (expected a JSON object)")
    if plan.get("format") != FORMAT:
        fail("format", f"expected '{FORMAT}', got {plan.get('format')!r}")
    if plan.get("version") != VERSION:
        fail("version", f"this snakeplan reads version {VERSION}, got {plan.get('version')!r}")
    for section, keys in _REQUIRED.items():
        if not isinstance(plan.get(section), dict):
            fail(section, "missing")
        for key in keys:
            if key not in plan[section]:
                fail(f"{section}.{key}", "missing")
    for key in ("safety_margin", "obstacles", "targets", "segments"):
        if key not in plan:
            fail(key, "missing")
    arm = plan["manipulator"]
    n = arm["num_links"]
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        fail("manipulator.num_links", f"must be an integer >= 1, got {n!r}")
    try:
        joints = np.asarray(plan["motion"]["joints"], dtype=float)
        theta = np.asarray(plan["motion"]["theta_deg"], dtype=float)
        points = np.asarray(plan["path"]["points"], dtype=float)
        segments = [np.asarray(s, dtype=float) for s in plan["segments"]]
        targets = np.asarray(plan["targets"], dtype=float)
    except (TypeError, ValueError):
        fail("motion", "arrays are ragged or not numeric")
    if joints.ndim != 3 or joints.shape[1:] != (n + 1, 3):
        fail("motion.joints", f"must have shape (T, {n + 1}, 3), got {joints.shape}")
    steps = joints.shape[0]
    for key in ("theta_deg", "phi_relative_deg", "phi_azimuth_deg"):
        shape = np.shape(plan["motion"][key])
        if shape != (steps, n):
            fail(f"motion.{key}", f"must have shape ({steps}, {n}), got {shape}")
    for key in ("base_s", "base_speed"):
        if np.shape(plan["motion"][key]) != (steps,):
            fail(f"motion.{key}", f"must have shape ({steps},), got {np.shape(plan['motion'][key])}")
    if points.ndim != 2 or points.shape[1] != 3 or len(points) < 2:
        fail("path.points", f"must have shape (k >= 2, 3), got {points.shape}")
    if not isinstance(plan["path"]["stops"], list):
        fail("path.stops", "must be a list of indices")
    if len(plan["path"]["stops"]) != steps:
        fail("path.stops", f"must have one index per step ({steps}), got {len(plan['path']['stops'])}")
    stops = plan["path"]["stops"]
    if any(not isinstance(s, int) or not 0 <= s < len(points) for s in stops):
        fail("path.stops", f"must be indices into path.points (0..{len(points) - 1})")
    if targets.ndim != 2 or targets.shape[1] != 3 or len(targets) == 0:
        fail("targets", f"must have shape (K >= 1, 3), got {targets.shape}")
    if len(segments) != len(targets) or any(s.ndim != 2 or s.shape[1] != 3 or len(s) < 2 for s in segments):
        fail("segments", "must hold one (m + 1, 3) control-point array per target")
    if not isinstance(plan["obstacles"], list):
        fail("obstacles", "must be a list")
    for k, obstacle in enumerate(plan["obstacles"]):
        for key in ("id", "type", "center"):
            if not isinstance(obstacle, dict) or key not in obstacle:
                fail(f"obstacles[{k}].{key}", "missing")
    for array, field in ((joints, "motion.joints"), (theta, "motion.theta_deg"), (points, "path.points")):
        if not np.all(np.isfinite(array)):
            fail(field, "contains NaN or infinite values")
