"""The values of a plan.json that ``verify``, ``export`` and the report read, each checked before use.

``plan_io.check_plan`` checks the structure (sections, keys, shapes); this checks every number
the verifier relies on: finite, in range, integers where indices are meant. A plan that fails is
not a well-formed plan and is refused (``PlanValueError``, exit 2 on the command line) rather
than checked: a NaN margin, a NaN obstacle centre or a negative diameter would otherwise turn a
check into a silent pass.
"""
from __future__ import annotations

import math
from typing import Any, Callable, Mapping

import numpy as np

from snakeplan import _core
from snakeplan.engine_defaults import MAX_MAGNITUDE
from snakeplan.limits import BEND_SIGNS, MODULES, MotionLimits, angle_names
from snakeplan.obstacle import KINDS, ArrayObstacle
from snakeplan.sizes import MAX_DENSE_SUBSTEPS, MAX_LINKS


class PlanValueError(ValueError):
    """Raised with ``not a well-formed plan: FIELD: PROBLEM``."""


def _fail(field: str, problem: str) -> None:
    raise PlanValueError(f"not a well-formed plan: {field}: {problem}")


def _number(value: Any, field: str, test: Callable[[float], bool], wanted: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        _fail(field, f"must be a number {wanted}, got {value!r}")
    number = float(value)
    if not (math.isfinite(number) and test(number)):
        _fail(field, f"must be a finite number {wanted}, got {value!r}")
    if abs(number) > MAX_MAGNITUDE:
        _fail(field, f"must be at most {MAX_MAGNITUDE:g} in size (beyond that geometry overflows), got {value!r}")
    return number


def _integer(value: Any, field: str, low: int, high: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
        _fail(field, f"must be an integer in [{low}, {high}], got {value!r}")
    return value


def _array(value: Any, field: str, shape_tail: tuple[int, ...] = (3,)) -> np.ndarray:
    try:
        array = np.asarray(value, dtype=float)
    except (TypeError, ValueError, OverflowError):
        _fail(field, "must be an array of numbers")
    if shape_tail and (array.ndim < len(shape_tail) or array.shape[-len(shape_tail):] != shape_tail):
        _fail(field, f"must end in shape {shape_tail}, got {array.shape}")
    if not np.isfinite(array).all():
        _fail(field, "contains NaN or infinite values")
    if array.size and np.abs(array).max() > MAX_MAGNITUDE:
        _fail(field, f"contains values larger than {MAX_MAGNITUDE:g} (beyond that geometry overflows)")
    return array


def positive(x: float) -> bool:
    return x > 0


def non_negative(x: float) -> bool:
    return x >= 0


def check_plan_values(plan: Mapping[str, Any]) -> None:
    """Raises PlanValueError naming the first field that is not finite or not in range (or
    missing, or of the wrong kind)."""
    try:
        _check_values(plan)
    except KeyError as error:
        _fail(str(error.args[0]) if error.args else "?", "missing")
    except (TypeError, IndexError, AttributeError, OverflowError) as error:
        _fail("plan", f"a section or field has the wrong kind ({type(error).__name__}: {error})")


def _check_values(plan: Mapping[str, Any]) -> None:
    arm = plan["manipulator"]
    _integer(arm["num_links"], "manipulator.num_links", 1, MAX_LINKS)
    _number(arm["link_length"], "manipulator.link_length", positive, "> 0")
    _number(arm["diameter"], "manipulator.diameter", positive, "> 0")
    _number(arm["theta_max_deg"], "manipulator.theta_max_deg", lambda x: 0 < x <= 180, "in (0, 180]")
    _number(arm["feed_limit"], "manipulator.feed_limit", non_negative, ">= 0")
    _number(plan["safety_margin"], "safety_margin", non_negative, ">= 0")

    tank = plan["tank"]
    low, high = _array(tank["min"], "tank.min"), _array(tank["max"], "tank.max")
    if low.shape != (3,) or high.shape != (3,) or not (low < high).all():
        _fail("tank.min", f"must be three numbers below tank.max, got {tank['min']!r} and {tank['max']!r}")
    if _array(tank["entrance"], "tank.entrance").shape != (3,):
        _fail("tank.entrance", "must be three numbers")
    _number(tank["entrance_diameter"], "tank.entrance_diameter", positive, "> 0")
    _number(tank["wall_clearance"], "tank.wall_clearance", non_negative, ">= 0")

    path = plan["path"]
    points = _array(path["points"], "path.points")
    _integer(path["entrance_index"], "path.entrance_index", 0, len(points) - 1)
    for k, stop in enumerate(path["stops"]):
        _integer(stop, f"path.stops[{k}]", 0, len(points) - 1)

    motion = plan["motion"]
    _number(motion["period"], "motion.period", positive, "> 0")
    for key in ("joints", "theta_deg", "phi_relative_deg", "phi_azimuth_deg", "base_s", "base_speed"):
        _array(motion[key], f"motion.{key}", ())

    _array(plan["targets"], "targets")
    for k, segment in enumerate(plan["segments"]):
        _array(segment, f"segments[{k}]")
    dense = plan.get("metrics", {}).get("dense_substeps")
    if dense is not None:
        _integer(dense, "metrics.dense_substeps", 1, MAX_DENSE_SUBSTEPS)
    for k, obstacle in enumerate(plan["obstacles"]):
        plan_obstacle(obstacle, k)
    _check_blockers(plan.get("metrics", {}))
    _check_motion_options(arm, plan.get("limits"), "manipulator", "limits")
    if plan.get("timing") is not None:
        _check_timing(plan["timing"])
    if plan.get("target_details"):
        _check_target_details(plan["target_details"], len(plan["targets"]))
    for section in ("manipulator", "tank", "obstacles"):  # also the fields no check reads
        _all_finite(plan[section], section)


def _check_motion_options(options: Mapping[str, Any], limits: Any, where: str, limits_field: str) -> None:
    """The module model, bend sign and actuator limits (plans older than them have none)."""
    if options.get("module", MODULES[0]) not in MODULES:
        _fail(f"{where}.module", f"must be one of {', '.join(MODULES)}, got {options.get('module')!r}")
    if options.get("bend_sign", BEND_SIGNS[0]) not in BEND_SIGNS:
        _fail(f"{where}.bend_sign", f"must be one of {', '.join(BEND_SIGNS)}, got {options.get('bend_sign')!r}")
    if limits is not None and not isinstance(limits, dict):
        _fail(limits_field, "must be a table of limits")
    try:
        MotionLimits.from_dict(limits)
    except (ValueError, TypeError) as error:
        _fail(limits_field, str(error))


def _check_timing(timing: Any) -> None:
    """The ``timing`` table that verify's command checks read."""
    if not isinstance(timing, dict):
        _fail("timing", "must be a table or null")
    _check_motion_options(timing, timing.get("limits"), "timing", "timing.limits")
    if "module" not in timing or "bend_sign" not in timing or "limits" not in timing:
        _fail("timing", "needs module, bend_sign and limits")
    _number(timing["total_time_s"], "timing.total_time_s", non_negative, ">= 0")
    angles = angle_names(timing["module"])
    steps = len(steps_of := _array(timing["time_s"], "timing.time_s", ()))
    if steps_of.ndim != 1 or steps < 1:
        _fail("timing.time_s", "must be a list of step times")
    for key in ("arc", "speed"):
        if _array(timing[key], f"timing.{key}", ()).shape != (steps,):
            _fail(f"timing.{key}", f"must have one value per step ({steps})")
    for name in angles:
        if _array(timing[f"{name}_deg"], f"timing.{name}_deg", ()).shape[:1] != (steps,):
            _fail(f"timing.{name}_deg", f"must have one row per step ({steps})")


def _check_target_details(details: Any, count: int) -> None:
    """Inspection targets: one entry per target; approach a non-zero direction, tolerance in
    [0, 90] degrees, stand-off >= 0."""
    if not isinstance(details, list) or len(details) != count:
        _fail("target_details", f"must be a list with one entry per target ({count})")
    for k, detail in enumerate(details):
        where = f"target_details[{k}]"
        if not isinstance(detail, dict):
            _fail(where, "must be a table")
        if _array(detail.get("at"), f"{where}.at").shape != (3,):
            _fail(f"{where}.at", "must be three numbers")
        if detail.get("approach") is not None:
            approach = _array(detail["approach"], f"{where}.approach")
            if approach.shape != (3,) or not np.linalg.norm(approach) > 0:
                _fail(f"{where}.approach", "must be a non-zero direction of three numbers")
        if detail.get("approach_tolerance_deg") is not None:
            _number(detail["approach_tolerance_deg"], f"{where}.approach_tolerance_deg", lambda x: 0 <= x <= 90, "in [0, 90]")
        if detail.get("standoff") is not None:
            _number(detail["standoff"], f"{where}.standoff", non_negative, ">= 0")


BLOCKER_KINDS = tuple(_core.BLOCKER_KINDS)  # the engine's ("bend_limit", "obstacle", "tank", "entrance", "feed", "approach")
RELAXED_SETTINGS = ("theta_max_deg", "feed_limit", "num_links")


def _check_blockers(metrics: Mapping[str, Any]) -> None:
    """metrics.blockers (what blocks an infeasible plan) and metrics.relaxation (the relaxation
    search), both optional."""
    for k, b in enumerate(metrics.get("blockers") or []):
        where = f"metrics.blockers[{k}]"
        if b["kind"] not in BLOCKER_KINDS:
            _fail(f"{where}.kind", f"must be one of {', '.join(BLOCKER_KINDS)}, got {b['kind']!r}")
        for key in ("joint", "link", "obstacle_id", "target", "pose"):
            _integer(b[key], f"{where}.{key}", -1, 2**31 - 1)
        _number(b["excess"], f"{where}.excess", non_negative, ">= 0")
        _number(b["value"], f"{where}.value", lambda x: True, "finite")
    search = metrics.get("relaxation")
    if search is None:
        return
    _number(search["time_s"], "metrics.relaxation.time_s", non_negative, ">= 0")
    entries = ([("metrics.relaxation.found", search["found"])] if search["found"] is not None else []) + \
        [(f"metrics.relaxation.tried[{k}]", t) for k, t in enumerate(search["tried"])]
    for where, entry in entries:
        if entry["setting"] not in RELAXED_SETTINGS:
            _fail(f"{where}.setting", f"must be one of {', '.join(RELAXED_SETTINGS)}, got {entry['setting']!r}")
        _number(entry["value"], f"{where}.value", positive, "> 0")


def _all_finite(node: Any, field: str) -> None:
    if isinstance(node, dict):
        for key, value in node.items():
            _all_finite(value, f"{field}.{key}")
    elif isinstance(node, list):
        if node and all(isinstance(v, (int, float)) for v in node):
            if not np.isfinite(np.asarray(node, dtype=float)).all():
                _fail(field, "contains NaN or infinite values")
        else:
            for k, value in enumerate(node):
                _all_finite(value, f"{field}[{k}]")
    elif isinstance(node, float) and not math.isfinite(node):
        _fail(field, f"must be finite, got {node!r}")


def plan_obstacle(raw: Any, index: int) -> ArrayObstacle:
    """plan.json's ``obstacles[index]``: the one reader of a plan's obstacles (verify, export and
    the report all come here through ``view_plan``). Refuses with ``PlanValueError`` naming the
    field: a table with an integer ``id`` in [0, 2**31 - 1] and a known ``type`` (no default, no
    case folding: the writer writes both), finite bounded arrays, an orthonormal rotation (to 1e-6:
    the numpy checks need no more, so a hand-rounded or mirrored frame is still checked), sizes >= 0
    (the engine's rule: a radius-0 sphere or a flat box is an obstacle the Python API plans with, so
    ``> 0`` would refuse a plan the planner wrote) and a mesh of at least one triangle indexing
    its vertices. The engine is not asked: the verifier stays independent of it."""
    where = f"obstacles[{index}]"
    if not isinstance(raw, Mapping):
        _fail(where, f"must be a table, got {type(raw).__name__}")
    if "id" not in raw:
        _fail(f"{where}.id", "missing")
    _integer(raw["id"], f"{where}.id", 0, 2**31 - 1)  # the scenario's id range
    kind = raw.get("type")
    if kind not in KINDS:
        _fail(f"{where}.type", f"must be one of {', '.join(KINDS)}, got {kind!r}")
    if _array(raw.get("center"), f"{where}.center").shape != (3,):
        _fail(f"{where}.center", "must be three numbers")
    if raw.get("rotation") is not None:
        rotation = _array(raw["rotation"], f"{where}.rotation", (3, 3))
        if rotation.shape != (3, 3) or not np.allclose(rotation.T @ rotation, np.eye(3), atol=1e-6):
            _fail(f"{where}.rotation", "must be a 3 x 3 rotation matrix")
    for key in {"sphere": ("radius",), "cylinder": ("radius", "length"), "capsule": ("radius", "length")}.get(kind, ()):
        _number(raw.get(key), f"{where}.{key}", non_negative, ">= 0")
    if kind == "box":
        half = _array(raw.get("half_extents"), f"{where}.half_extents")
        if half.shape != (3,) or not (half >= 0).all():
            _fail(f"{where}.half_extents", "must be three numbers >= 0")
    if kind == "mesh":
        vertices = _array(raw.get("vertices"), f"{where}.vertices")
        try:
            triangles = np.asarray(raw.get("triangles"), dtype=np.int64)
        except (TypeError, ValueError, OverflowError):  # 1e308, NaN or 2**70 as an index: no index at all
            _fail(f"{where}.triangles", "must be an array of vertex indices")
        if (vertices.ndim != 2 or triangles.ndim != 2 or triangles.shape[1:] != (3,) or len(triangles) == 0
                or triangles.min() < 0 or triangles.max() >= len(vertices)):
            _fail(f"{where}.triangles", f"must be (k >= 1, 3) indices into the {len(vertices)} vertices")
    return ArrayObstacle.from_dict(raw, check=False)
