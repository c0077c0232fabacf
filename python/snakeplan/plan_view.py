"""``Plan``: the one typed, read-only form of a plan (a plan.json dict, or ``PlanResult.to_dict()``)
that verify, export, the report and the inspection figure read, with errors that name the
missing or malformed field. ``plan_io`` writes and reads plan.json; this reads its fields."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Mapping, Optional, Union

import numpy as np

from snakeplan.engine_defaults import BEND_SIGN, MODULE, RAIL
from snakeplan.obstacle import ArrayObstacle
from snakeplan.plan_values import plan_obstacle

_MISSING = object()


def _get(data: Mapping[str, Any], dotted: str, default: Any = _MISSING) -> Any:
    node: Any = data
    for key in dotted.split("."):
        if not isinstance(node, Mapping) or key not in node or node[key] is None:
            if default is _MISSING:
                raise ValueError(f"plan: missing field '{dotted}'")
            return default
        node = node[key]
    return node


def _array(value: Any, name: str, shape_tail: tuple[int, ...] = (), ndim: Optional[int] = None) -> np.ndarray:
    try:
        out = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"plan: field '{name}' is not numeric ({exc})") from None
    if ndim is not None and out.ndim != ndim:
        raise ValueError(f"plan: field '{name}' must have {ndim} dimensions, got shape {out.shape}")
    if shape_tail and out.shape[out.ndim - len(shape_tail):] != shape_tail:
        raise ValueError(f"plan: field '{name}' must end with shape {shape_tail}, got {out.shape}")
    return out


ObstacleView = ArrayObstacle  # the earlier name of a plan's obstacle


@dataclass(frozen=True)
class Plan:
    name: str
    unit: str
    num_links: int
    link_length: float
    diameter: float
    theta_max_deg: float
    feed_limit: float
    tank_min: np.ndarray
    tank_max: np.ndarray
    entrance: np.ndarray
    entrance_diameter: float
    wall_clearance: float
    safety_margin: float
    obstacles: list[ArrayObstacle]
    targets: np.ndarray  # (K, 3)
    segments: list[np.ndarray]
    initial_segments: Optional[list[np.ndarray]]
    path_points: np.ndarray  # (M, 3)
    stops: np.ndarray
    period: float
    joints: np.ndarray  # (T, n+1, 3), base first
    theta_deg: np.ndarray  # (T, n)
    phi_relative_deg: np.ndarray
    phi_azimuth_deg: np.ndarray
    base_s: np.ndarray  # (T,)
    base_speed: np.ndarray
    initial_theta_deg: Optional[np.ndarray]
    metrics: dict
    optimizer: dict
    best_objective_deg: np.ndarray
    violation: np.ndarray
    timing: Optional[dict] = None  # plan.json's timing table (continuous commands, step times), if any
    entrance_index: int = 0  # path.entrance_index: the path point at the entrance hole
    module: str = MODULE  # manipulator.module
    bend_sign: str = BEND_SIGN  # manipulator.bend_sign
    limits: Optional[dict] = None  # plan.json's limits (None: written before limits existed)
    target_details: Optional[list] = None  # inspection targets: approach, tolerance, stand-off
    # per target, (inspected point ``at``, unit approach direction) from plan.json's
    # target_details; None for a target without an approach (or a plan without details)
    approaches: tuple[Optional[tuple[np.ndarray, np.ndarray]], ...] = ()
    source: Mapping[str, Any] = field(default_factory=dict, compare=False, repr=False)  # the dict read

    @classmethod
    def from_result(cls, result: Any, timed: bool = True) -> "Plan":
        """The plan of a ``planning.PlanResult``, read from its fields (no plan dict): the same
        plan as ``view_plan(result.to_dict())``. ``timed=False`` leaves the timing table out."""
        s = result.scenario
        arm, tank = s.manipulator, s.tank
        timing, timing_metrics = result.timing_fields if timed else (None, {})
        details = result.extra.get("target_details")
        view = cls(
            name=s.name, unit=s.units, num_links=arm.num_links, link_length=arm.link_length, diameter=arm.diameter,
            theta_max_deg=arm.theta_max_deg, feed_limit=arm.effective_feed_limit,
            tank_min=np.asarray(tank.min_corner, float), tank_max=np.asarray(tank.max_corner, float),
            entrance=np.asarray(tank.entrance, float), entrance_diameter=tank.entrance_diameter,
            wall_clearance=tank.wall_clearance, safety_margin=s.obstacles.safety_margin,
            obstacles=[ArrayObstacle.of(o) for o in s.obstacles.items],
            targets=np.asarray(s.targets.tips(), float).reshape(-1, 3),
            segments=[np.asarray(seg, float) for seg in result.segments],
            initial_segments=None if result.initial_segments is None else [np.asarray(seg, float) for seg in result.initial_segments],
            path_points=np.asarray(result.path_points, float), stops=np.asarray(result.stops, dtype=int),
            period=float(result.period), joints=np.asarray(result.joints, float),
            theta_deg=np.asarray(result.theta_deg, float), phi_relative_deg=np.asarray(result.phi_relative_deg, float),
            phi_azimuth_deg=np.asarray(result.phi_azimuth_deg, float), base_s=np.asarray(result.base_s, float),
            base_speed=np.asarray(result.base_speed, float),
            initial_theta_deg=None if result.initial_theta_deg is None else np.asarray(result.initial_theta_deg, float),
            metrics=dict(result.metrics, feasible=bool(result.feasible), reason=result.reason, **timing_metrics),
            optimizer=dict(result.optimizer), best_objective_deg=np.asarray(result.history_objective_deg, float).ravel(),
            violation=np.asarray(result.history_violation, float).ravel(), timing=timing,
            entrance_index=int(result.entrance_index), module=arm.module, bend_sign=arm.bend_sign,
            limits=s.limits.to_dict(), target_details=list(details) if details else None,
            approaches=_approaches(details))
        _check_consistency(view)
        return view

    @property
    def base_rest(self) -> np.ndarray:
        """Where the base sits before the insertion: n l below the entrance, on the rail."""
        return self.path_points[self.entrance_index] - self.num_links * self.link_length * RAIL

    @property
    def reason(self) -> str:
        return str(self.metrics.get("reason") or "")

    @property
    def num_steps(self) -> int:
        return int(self.joints.shape[0])

    @property
    def timed(self) -> bool:
        """True when the plan carries the time-optimal timing of its steps (plan.json ``timing``)."""
        return self.timing is not None and len(self.timing.get("time_s") or ()) == self.num_steps

    @property
    def times(self) -> np.ndarray:
        """The time of every step: the timed clock (``timing.time_s``) when the plan has one, else
        the untimed ``step x motion.period`` of plans written before timing existed."""
        if self.timed:
            return np.asarray(self.timing["time_s"], dtype=float)
        return np.arange(self.num_steps) * self.period

    @property
    def motion_time_s(self) -> float:
        return float(self.times[-1]) if self.num_steps else 0.0

    def step_at(self, time_s: float) -> float:
        """The (fractional) step at ``time_s`` on the same clock as ``times``, linear between steps."""
        times = self.times
        if len(times) < 2:
            return 0.0
        return float(np.interp(time_s, times, np.arange(len(times), dtype=float)))

    def clock_text(self) -> str:
        """How the time axis was made, for titles."""
        return ("time-optimal timing under the limits" if self.timed
                else f"untimed: {self.period:g} s per step")

    @property
    def envelope_inflation(self) -> float:
        """What the envelope adds to an obstacle: the link radius plus the safety margin."""
        return self.diameter / 2.0 + self.safety_margin

    def worst_bend(self) -> tuple[int, int, float]:
        """(step, joint, degrees) of the largest bending angle; theta_i sits at joint i."""
        step, joint = np.unravel_index(int(np.argmax(self.theta_deg)), self.theta_deg.shape)
        return int(step), int(joint), float(self.theta_deg[step, joint])

    def closest_obstacle(self) -> Optional[ArrayObstacle]:
        """The obstacle where the plan's smallest clearance occurs, when the metrics name one."""
        wanted = self.metrics.get("clearance_obstacle_id")
        if wanted is None or isinstance(wanted, bool):
            return None
        return next((o for o in self.obstacles if o.id == int(wanted)), None)

    @property
    def feasible(self) -> bool:
        return bool(self.metrics.get("feasible", False))


def _segments(raw: Any, name: str) -> list[np.ndarray]:
    return [_array(seg, f"{name}[{k}]", (3,), 2) for k, seg in enumerate(raw)]


def view_plan(plan: Union[Plan, Mapping[str, Any]]) -> Plan:
    """The typed plan of a plan dict (a ``Plan`` is returned as it is). Checks shapes against each other (joints vs num_links, theta vs joints) so a figure
    never silently shows a truncated or misaligned series."""
    if isinstance(plan, Plan):
        return plan
    num_links = _get(plan, "manipulator.num_links")
    if isinstance(num_links, bool) or not isinstance(num_links, int) or num_links < 1:
        raise ValueError(f"plan: field 'manipulator.num_links' must be an integer >= 1, got {num_links!r}")
    link_length = float(_get(plan, "manipulator.link_length"))
    feed_limit = float(_get(plan, "manipulator.feed_limit", 0.0))
    joints = _array(_get(plan, "motion.joints"), "motion.joints")
    if joints.size == 0:  # no motion (a result that could not be evaluated): its metrics say why
        joints = joints.reshape(0, num_links + 1, 3)
    joints = _array(joints, "motion.joints", (num_links + 1, 3), 3)
    steps = joints.shape[0]

    def series(key: str, width: Optional[int]) -> np.ndarray:
        values = _array(_get(plan, key), key)
        if values.size == 0 and steps == 0:
            values = values.reshape((0,) if width is None else (0, width))
        expected = (steps,) if width is None else (steps, width)
        if values.shape != expected:
            raise ValueError(f"plan: field '{key}' must have shape {expected}, got {values.shape}")
        return values

    initial_theta = _get(plan, "initial_motion.theta_deg", None)
    if initial_theta is not None:
        initial_theta = _array(initial_theta, "initial_motion.theta_deg", (num_links,), 2)
    initial_segments = _get(plan, "initial_segments", None)
    targets = _array(_get(plan, "targets", np.zeros((0, 3))), "targets").reshape(-1, 3)
    view = Plan(
        name=str(_get(plan, "scenario.name", "unnamed")),
        unit=str(_get(plan, "scenario.units", None) or _get(plan, "scenario.unit", "cm")),
        num_links=num_links,
        link_length=link_length,
        diameter=float(_get(plan, "manipulator.diameter")),
        theta_max_deg=float(_get(plan, "manipulator.theta_max_deg")),
        feed_limit=feed_limit if feed_limit > 0 else num_links * link_length,
        tank_min=_array(_get(plan, "tank.min"), "tank.min", (3,), 1),
        tank_max=_array(_get(plan, "tank.max"), "tank.max", (3,), 1),
        entrance=_array(_get(plan, "tank.entrance", [0.0, 0.0, 0.0]), "tank.entrance", (3,), 1),
        entrance_diameter=float(_get(plan, "tank.entrance_diameter")),
        wall_clearance=float(_get(plan, "tank.wall_clearance", 0.0)),
        safety_margin=float(_get(plan, "safety_margin", 0.0)),
        obstacles=[plan_obstacle(raw, k) for k, raw in enumerate(_get(plan, "obstacles", []))],
        targets=targets,
        segments=_segments(_get(plan, "segments"), "segments"),
        initial_segments=None if initial_segments is None else _segments(initial_segments, "initial_segments"),
        path_points=_array(_get(plan, "path.points"), "path.points", (3,), 2),
        stops=np.asarray(_get(plan, "path.stops", []), dtype=int),
        period=float(_get(plan, "motion.period", 1.0)),
        joints=joints,
        theta_deg=series("motion.theta_deg", num_links),
        phi_relative_deg=series("motion.phi_relative_deg", num_links),
        phi_azimuth_deg=series("motion.phi_azimuth_deg", num_links),
        base_s=series("motion.base_s", None),
        base_speed=series("motion.base_speed", None),
        initial_theta_deg=initial_theta,
        metrics=dict(_get(plan, "metrics", {})),
        optimizer=dict(_get(plan, "optimizer", {})),
        best_objective_deg=_array(_get(plan, "history.best_objective_deg", []), "history.best_objective_deg").ravel(),
        violation=_array(_get(plan, "history.violation", []), "history.violation").ravel(),
        timing=dict(plan["timing"]) if isinstance(plan.get("timing"), Mapping) else None,
        entrance_index=int(_get(plan, "path.entrance_index", 0)),
        module=str(_get(plan, "manipulator.module", MODULE)),
        bend_sign=str(_get(plan, "manipulator.bend_sign", BEND_SIGN)),
        limits=dict(plan["limits"]) if isinstance(plan.get("limits"), Mapping) else None,
        target_details=list(plan["target_details"]) if plan.get("target_details") else None,
        source=plan,
        approaches=_approaches(_get(plan, "target_details", None)),
    )
    _check_consistency(view)
    return view


def _approaches(details: Any) -> tuple[Optional[tuple[np.ndarray, np.ndarray]], ...]:
    if not details:
        return ()
    out: list[Optional[tuple[np.ndarray, np.ndarray]]] = []
    for k, detail in enumerate(details):
        approach = detail.get("approach") if isinstance(detail, Mapping) else None
        if approach is None:
            out.append(None)
            continue
        at = _array(detail.get("at"), f"target_details[{k}].at", (3,), 1)
        direction = _array(approach, f"target_details[{k}].approach", (3,), 1)
        norm = float(np.linalg.norm(direction))
        if not np.isfinite(norm) or norm == 0.0:
            raise ValueError(f"plan: field 'target_details[{k}].approach' must be a finite non-zero vector")
        out.append((at, direction / norm))
    return tuple(out)


PlanView = Plan  # the earlier name


def _check_consistency(view: Plan) -> None:
    """What the shapes alone do not say: stops index the path, one segment per target, finite."""
    if len(view.path_points) < 2:
        raise ValueError(f"plan: field 'path.points' must have shape (k >= 2, 3), got {view.path_points.shape}")
    if len(view.stops) != view.num_steps or np.any((view.stops < 0) | (view.stops >= len(view.path_points))):
        raise ValueError(f"plan: field 'path.stops' must hold one index into path.points per step ({view.num_steps})")
    if not 0 <= view.entrance_index < len(view.path_points):
        raise ValueError(f"plan: field 'path.entrance_index' must index path.points, got {view.entrance_index}")
    ends = (view.optimizer or {}).get("target_segments")  # via points: more segments than targets
    expected = int(ends[-1]) + 1 if ends and len(ends) == len(view.targets) else len(view.targets)
    if len(view.targets) == 0 or len(view.segments) != expected:
        raise ValueError("plan: field 'segments' must hold one (m + 1, 3) control-point array per target "
                         "(per optimizer.target_segments entry with via points)")
    for name, array in (("motion.joints", view.joints), ("motion.theta_deg", view.theta_deg), ("path.points", view.path_points)):
        if not np.all(np.isfinite(array)):
            raise ValueError(f"plan: field '{name}' contains NaN or infinite values")
