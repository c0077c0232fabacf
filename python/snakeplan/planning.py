"""``snakeplan.plan``: plan a scenario with the C++ particle-swarm planner.

The scenario's targets become a C1 Bezier chain expressed as an affine map (``chaining``); the
swarm runs entirely in C++ (the GIL is released), calling ``progress`` between iterations from
the calling thread. The result carries numpy arrays and converts to the plan.json dict.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any, Callable, Mapping, Optional, Sequence, Union

import numpy as np

from snakeplan import _core, timing
from snakeplan.chaining import ChainMap
from snakeplan.engine_defaults import RAIL
from snakeplan.limits import MotionLimits
from snakeplan.plan_io import FORMAT, VERSION, write_plan
from snakeplan.relaxation import find_relaxation
from snakeplan.scenario import Scenario, load_scenario


@dataclass(frozen=True)
class Progress:
    """What the progress callback sees after the initial swarm and after each iteration."""

    iteration: int
    iterations: int            # the budget
    evaluations: int
    best_objective_deg: float  # best J so far (largest bending angle of the best path)
    violation: float           # its total constraint violation (0 = feasible at the stops)
    feasible: bool             # a feasible global best has been found
    elapsed_s: float


ProgressCallback = Callable[[Progress], Optional[bool]]


@dataclass(frozen=True)
class PlanResult:
    """A plan: the best path found, its motion and metrics. Angles in degrees."""

    scenario: Scenario
    feasible: bool
    reason: str
    segments: np.ndarray                 # (S, m + 1, 3) control points
    path_points: np.ndarray              # (P, 3) guide polyline: rail start, entrance, samples
    stops: np.ndarray                    # (T,) index of the tip's guide point per step
    entrance_index: int
    period: float
    joints: np.ndarray                   # (T, n + 1, 3) base first
    theta_deg: np.ndarray                # (T, n)
    phi_relative_deg: np.ndarray         # (T, n)
    phi_azimuth_deg: np.ndarray          # (T, n)
    base_s: np.ndarray                   # (T,)
    base_speed: np.ndarray               # (T,)
    metrics: dict[str, Any]
    optimizer: dict[str, Any]
    history_objective_deg: np.ndarray
    history_violation: np.ndarray
    initial_segments: Optional[np.ndarray] = None
    initial_theta_deg: Optional[np.ndarray] = None
    decision: Optional[np.ndarray] = None
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def max_theta_deg(self) -> float:
        return float(self.metrics["max_theta_deg"])

    def __repr__(self) -> str:  # the arrays stay out: the full repr ran to 70 kB
        steps, links = np.shape(self.theta_deg) if np.ndim(self.theta_deg) == 2 else (0, 0)
        theta = self.metrics.get("max_theta_deg")
        return (f"PlanResult(scenario={self.scenario.name!r}, feasible={self.feasible}, "
                f"max_theta_deg={'None' if theta is None else format(float(theta), '.4g')}, steps={steps}, links={links}, "
                f"segments={len(self.segments)}, reason={self.reason!r})")

    def to_dict(self) -> dict[str, Any]:
        """The plan.json dict (see the README's table of fields)."""
        s = self.scenario
        arm = s.manipulator
        plan = {
            "format": FORMAT,
            "version": VERSION,
            "snakeplan_version": _core.__version__,
            "scenario": {"name": s.name, "description": s.description, "source": s.source, "units": s.units,
                         "planner": s.planner.to_dict()},
            "manipulator": dict(arm.to_dict(), feed_limit=arm.effective_feed_limit),
            "limits": s.limits.to_dict(),
            "tank": s.tank.to_dict(),
            "safety_margin": s.obstacles.safety_margin,
            "obstacles": [o.to_dict() for o in s.obstacles.items],
            "targets": [list(t) for t in s.targets.tips()],
            "segments": self.segments,
            "initial_segments": self.initial_segments,
            "path": {"points": self.path_points, "stops": [int(k) for k in self.stops],
                     "entrance_index": int(self.entrance_index)},
            "motion": {"period": self.period, "joints": self.joints, "theta_deg": self.theta_deg,
                       "phi_relative_deg": self.phi_relative_deg, "phi_azimuth_deg": self.phi_azimuth_deg,
                       "base_s": self.base_s, "base_speed": self.base_speed},
            "initial_motion": None if self.initial_theta_deg is None else {"theta_deg": self.initial_theta_deg},
            "metrics": dict(self.metrics, feasible=bool(self.feasible), reason=self.reason),
            "optimizer": self.optimizer,
            "history": {"best_objective_deg": self.history_objective_deg, "violation": self.history_violation},
        }
        if "target_details" in self.extra:  # inspection targets (approach, tolerance, stand-off)
            plan["target_details"] = self.extra["target_details"]
        plan["timing"], added = self.timing_fields
        plan["metrics"].update(added)
        return plan

    @cached_property
    def timing_fields(self) -> tuple[Optional[dict[str, Any]], dict[str, Any]]:
        """(plan.json's ``timing`` table or None, what it adds to ``metrics``), computed once."""
        return _timing(len(self.joints) > 0, self.reason, self.timed_motion, self.metrics, self.scenario.limits)

    def timed_motion(self, substeps: int = timing.TIMING_SUBSTEPS) -> "_core.TimedMotion":
        """The engine's commands and timing of this result under the scenario's arm and limits,
        straight from the result's arrays (no ``Plan`` to build, obstacles and all)."""
        arm = self.scenario.manipulator
        points = np.asarray(self.path_points, dtype=float)
        rest = points[self.entrance_index] - arm.num_links * arm.link_length * RAIL
        return timing.engine_timing(points, self.stops, self.entrance_index, self.joints, self.base_s, rest,
                                    arm.link_length, arm.module, arm.bend_sign, self.scenario.limits, substeps)

    def save(self, path: Union[str, Path]) -> Path:
        """Writes plan.json atomically."""
        return write_plan(self.to_dict(), path)


def _timing(has_motion: bool, reason: Optional[str], timed_motion: Callable[[], "_core.TimedMotion"],
            metrics: Mapping[str, Any], limits: MotionLimits) -> tuple[Optional[dict[str, Any]], dict[str, Any]]:
    """plan.json's ``timing`` table of a plan (time of every step, continuous commands) and what
    it adds to ``metrics`` (total motion time, active limits, the instants of the dense maxima on
    the timed clock); (None, the reason in ``timing_error``) if there is no motion (the planner
    could not evaluate the scenario) or it cannot be timed."""
    if not has_motion:
        return _no_motion(reason or "")
    try:
        timed = timed_motion()
    except ValueError as problem:
        return _untimed(str(problem))
    return timed_fields(timed, metrics, limits)


def _untimed(why: str) -> tuple[None, dict[str, Any]]:
    return None, {"motion_time_s": None, "active_limits": {}, "timing_error": why}


def timed_fields(timed: "_core.TimedMotion", metrics: Mapping[str, Any],
                 limits: MotionLimits) -> tuple[dict[str, Any], dict[str, Any]]:
    """``PlanResult.timing_fields`` of an already timed motion."""
    added = timing.timing_metrics(timed)
    substeps = max(1, int(metrics.get("dense_substeps") or 1))
    for key in ("max_theta", "clearance"):
        pose = metrics.get(f"{key}_pose")
        if isinstance(pose, int) and not isinstance(pose, bool) and pose >= 0:
            added[f"{key}_time_s"] = timing.time_at_step(timed.time, pose / substeps)
    return timing.timing_dict(timed, limits), added


def _no_motion(reason: str) -> tuple[None, dict[str, Any]]:
    return _untimed(f"there is no motion to time ({reason or 'no path'})")


def scenario_chain_spec(s: Scenario) -> "_core.ChainSpec":
    """The scenario's plain chain (no approach directions); free points bounded by the tank box
    (shrunk by the wall clearance at the sides and ceiling)."""
    low, high = s.tank.to_core().interior()
    return _core.ChainSpec(np.asarray(s.tank.entrance, dtype=float), np.asarray(s.targets.points, dtype=float).reshape(-1, 3),
                           s.planner.bezier_order, low, high, s.planner.tangent_entry)


def scenario_map(s: Scenario) -> ChainMap:
    """The scenario's chain as an affine map (``scenario_chain_spec``)."""
    return ChainMap(_core.chain_map(scenario_chain_spec(s)))


def scenario_core_map(s: Scenario) -> "_core.AffineMap":
    """The C++ map: the plain chain, or with approach directions (``target_chain_map``; the
    approach length is at least one link)."""
    if not s.targets.has_approaches:
        return scenario_map(s).to_core()
    return _core.target_chain_map([t.to_core() for t in s.targets.inspection()], s.tank.to_core(), s.planner.bezier_order,
                                  s.planner.tangent_entry, RAIL, s.manipulator.link_length)


def core_problem(s: Scenario) -> "_core.PlanProblem":
    """The C++ PlanProblem of a scenario."""
    return _core.PlanProblem(manipulator=s.manipulator.to_core(), tank=s.tank.to_core(), obstacles=s.obstacles.to_core(),
                             safety_margin=s.obstacles.safety_margin, map=scenario_core_map(s),
                             guide=_core.GuideOptions(portions_per_segment=s.planner.portions_per_segment,
                                                      sampling=s.planner.sampling))


def problem_world(problem: "_core.PlanProblem") -> "_core.CollisionWorld":
    """The collision world of a problem: its tank and obstacles, envelopes d/2 + safety margin."""
    return _core.CollisionWorld(problem.tank, list(problem.obstacles), 0.5 * problem.manipulator.diameter,
                                problem.safety_margin)


def with_via_points(s: Scenario, problem: "_core.PlanProblem") -> tuple["_core.PlanProblem", list[int]]:
    """The problem with the free via points its route needs (``choose_via_points`` in the engine,
    at most ``planner.max_via_points`` per target), and the count added per target. Plain chains
    with the arches initializer only (the route search seeds only those); otherwise unchanged."""
    p = s.planner
    none = [0] * len(s.targets.points)
    if s.targets.has_approaches or p.max_via_points <= 0 or p.initializer != "arches":
        return problem, none
    arm, world = problem.manipulator, problem_world(problem)
    choice = _core.choose_via_points(arm, world, scenario_chain_spec(s), p.max_via_points)
    if choice.total_added == 0:
        return problem, none
    return _core.PlanProblem(manipulator=arm, tank=problem.tank, obstacles=problem.obstacles,
                             safety_margin=problem.safety_margin, map=_core.chain_map(choice.spec),
                             guide=problem.guide), list(choice.added)


def core_options(s: Scenario) -> "_core.PlannerOptions":
    p = s.planner
    options = _core.PlannerOptions()
    if p.swarm_size is not None:
        options.swarm_size = p.swarm_size
    if p.iterations is not None:
        options.max_iterations = p.iterations
    options.stop = p.stop
    options.seed = p.seed
    options.threads = p.threads
    options.dense_substeps = p.dense_substeps
    options.initializer = p.initializer
    options.search_margin = float(p.search_margin)
    options.max_attempts = p.max_attempts
    options.objective = p.objective
    options.time_limit_s = float(p.time_limit_s)
    options.period = s.manipulator.sample_period
    return options


def plan(scenario: Union[Scenario, str, Path], *, seed: Optional[int] = None, threads: Optional[int] = None,
         stop: Optional[str] = None, progress: Optional[ProgressCallback] = None,
         warm_start: Optional[Sequence[Any]] = None, **overrides: Any) -> PlanResult:
    """Plans ``scenario`` (a Scenario, a built-in name such as ``"paper-5.1"`` or a TOML path).

    ``seed``, ``threads`` (0 = all cores) and ``stop`` (``"converged"`` or
    ``"first-feasible"``) override the scenario's planner settings, as do other keyword
    arguments naming planner settings (``swarm_size=...``, ``iterations=...``) or manipulator
    fields (``theta_max_deg=...``, ``num_links=...``). ``progress(Progress)`` is called between
    iterations; returning False stops the search (the best so far is returned).

    ``warm_start``: control points (S, m + 1, 3) of paths to start from (e.g. a neighbouring
    target's solution moved to this target); each is fitted to the scenario's chain map and
    placed first in the initial swarm, instead of the global route search's seeds.

    An unreachable target is a result (``feasible`` False, ``reason``), not an error; bad input
    raises ``ScenarioError`` / ``ValueError``.
    """
    s = load_scenario(scenario)
    for name, value in (("seed", seed), ("threads", threads), ("stop", stop)):
        if value is not None:
            overrides[name] = value
    if overrides:
        s = s.with_overrides(**overrides)
    problem, via_points = with_via_points(s, core_problem(s))
    options = core_options(s)
    if warm_start:  # the given paths replace the global route search's seeds
        options.initial_guesses = [np.asarray(problem.map.fit(np.asarray(segments, dtype=float))).tolist()
                                   for segments in warm_start]
        options.route_seeds = 0
    budget = options.max_iterations

    callback = None
    if progress is not None:
        def callback(p) -> bool:
            keep_going = progress(Progress(iteration=p.iteration, iterations=budget, evaluations=p.evaluations,
                                           best_objective_deg=math.degrees(p.best_objective), violation=p.best_violation,
                                           feasible=p.found_feasible, elapsed_s=p.elapsed_s))
            return keep_going is not False

    result = _core.plan(problem, options, callback)
    planned = _result(s, options, result, via_points, list(problem.map.target_segments))
    if not planned.feasible and s.planner.relax_time_s > 0 and planned.metrics["blockers"] and not _stopped(result):
        search = find_relaxation(s, planned.metrics["blockers"], planned.max_theta_deg, result.evaluation.max_base_s,
                                 planned.segments, _plan_once, _feasible_segments, s.planner.relax_time_s)
        planned.metrics["relaxation"] = search.to_dict()
    return planned


def _stopped(result) -> bool:
    """The caller (or Ctrl-C) stopped the search: no relaxation search then."""
    return result.stop_reason == "requested" and not result.time_limited


def _plan_once(s: Scenario, time_limit_s: float) -> tuple[bool, float, float, np.ndarray]:
    """A plan to the first feasible path within time_limit_s (for the relaxation search)."""
    options = core_options(s)
    options.stop = "first-feasible"
    options.time_limit_s = min(options.time_limit_s, time_limit_s) if options.time_limit_s > 0 else time_limit_s
    r = _core.plan(with_via_points(s, core_problem(s))[0], options, None)
    return bool(r.feasible), math.degrees(r.evaluation.max_theta), r.evaluation.max_base_s, np.asarray(r.chain)


def _feasible_segments(s: Scenario, segments: np.ndarray) -> bool:
    """Whether the control points pass the dense evaluation in scenario s."""
    problem = core_problem(s)
    return bool(_core.evaluate_path(segments, problem.manipulator, problem_world(problem), problem.guide,
                                    s.planner.dense_substeps).feasible)


def plan_from_segments(scenario: Union[Scenario, str, Path], segments, **overrides: Any) -> PlanResult:
    """A plan for given control points (S, m + 1, 3), without optimising: the motion and the
    dense evaluation of that path, as ``plan`` returns them (to check or replay a path from
    elsewhere, e.g. another optimiser or an edited plan)."""
    s = load_scenario(scenario)
    if overrides:
        s = s.with_overrides(**overrides)
    segments = np.asarray(segments, dtype=float)
    if segments.ndim != 3 or segments.shape[0] != len(s.targets.points) or segments.shape[2] != 3:
        raise ValueError(f"segments must have shape ({len(s.targets.points)}, m + 1, 3), got {segments.shape}")
    problem = core_problem(s)
    arm, world = problem.manipulator, problem_world(problem)
    path = _core.build_guide_path(segments, arm, problem.guide)
    motion = _core.compute_motion(path, arm, s.manipulator.sample_period)
    e = _core.evaluate_path(segments, arm, world, problem.guide, s.planner.dense_substeps)
    reason = e.reason(arm, s.planner.dense_substeps)
    metrics = _metrics(s, e)
    metrics["blockers"] = [b.to_dict() for b in e.blockers(arm)]
    metrics["relaxation"] = None
    metrics.update(evaluations=1, dense_evaluations=1, total_time_s=0.0,
                   time_to_first_feasible_s=0.0 if e.feasible else None, stop_reason="given path")
    return PlanResult(
        scenario=s, feasible=bool(e.feasible), reason=reason, segments=segments, **_motion_fields(path, motion),
        metrics=metrics, optimizer={"stop": "given path", "seed": None, "threads": 1},
        history_objective_deg=np.array([math.degrees(e.max_theta)]), history_violation=np.array([e.violation]))


def _motion_fields(path, motion) -> dict[str, Any]:
    """PlanResult's guide path and motion fields (angles in degrees)."""
    return dict(path_points=path.points, stops=np.asarray(path.stops), entrance_index=path.entrance_index,
                period=motion.period, joints=motion.joints, theta_deg=np.degrees(motion.theta_rad),
                phi_relative_deg=np.degrees(motion.phi_relative), phi_azimuth_deg=np.degrees(motion.phi_azimuth),
                base_s=motion.base_s, base_speed=motion.base_speed)


def _metrics(s: Scenario, e) -> dict[str, Any]:
    substeps = s.planner.dense_substeps  # the dense evaluation numbers its poses step * substeps
    period = s.manipulator.sample_period

    def at_time(pose: int):
        return None if pose < 0 else pose / substeps * period

    return {
        "max_theta_deg": math.degrees(e.max_theta),
        "max_theta_pose": e.max_theta_step, "max_theta_time_s": at_time(e.max_theta_step),
        "max_theta_joint": e.max_theta_joint,
        "min_clearance": e.min_clearance,
        "clearance_pose": e.clearance_step, "clearance_time_s": at_time(e.clearance_step),
        "clearance_link": e.clearance_link, "clearance_obstacle_id": e.clearance_obstacle_id,
        "workspace_violation": e.workspace_violation, "entrance_violation": e.entrance_violation,
        "feed_excess": e.feed_excess, "max_base_s": e.max_base_s, "violation": e.violation,
        "dense_substeps": substeps,
    }


def _result(s: Scenario, options, r, via_points: Optional[list[int]] = None,
            target_segments: Optional[list[int]] = None) -> PlanResult:
    metrics = _metrics(s, r.evaluation)
    metrics.update({
        "blockers": [b.to_dict() for b in r.blockers], "relaxation": None,
        "evaluations": r.evaluations, "dense_evaluations": r.dense_evaluations,
        "evaluations_to_first_feasible": r.evaluations_to_first_feasible,
        "iterations": r.iterations, "restarts": r.restarts,
        "time_to_first_feasible_s": r.time_to_first_feasible_s if r.time_to_first_feasible_s >= 0 else None,
        "total_time_s": r.total_time_s,
        "stop_reason": r.stop_reason,
    })
    optimizer = {"swarm_size": options.swarm_size, "iterations": options.max_iterations, "seed": int(r.seed),
                 "threads": int(r.threads), "stop": s.planner.stop, "initializer": options.initializer,
                 "search_margin": options.search_margin, "max_attempts": options.max_attempts, "objective": s.planner.objective,
                 "time_limit_s": options.time_limit_s, "attempts": r.attempts, "route_seeds": r.route_seeds,
                 "time_limited": bool(r.time_limited),
                 "variant": options.pso.variant, "inertia": options.pso.inertia, "c1": options.pso.c1, "c2": options.pso.c2,
                 "iterations_run": r.iterations, "restarts": r.restarts, "stop_reason": r.stop_reason,
                 "bezier_order": s.planner.bezier_order,
                 "portions_per_segment": s.planner.portions_per_segment, "sampling": s.planner.sampling,
                 "tangent_entry": s.planner.tangent_entry, "decision": list(map(float, r.decision)),
                 "max_via_points": s.planner.max_via_points,
                 "via_points": list(via_points) if via_points else [0] * len(s.targets.points),
                 "target_segments": list(target_segments) if target_segments else list(range(len(s.targets.points)))}
    initial_theta = np.degrees(r.initial_motion.theta_rad) if r.initial_motion.num_steps else None
    initial_segments = np.asarray(r.initial_chain) if len(r.initial_chain) else None
    return PlanResult(
        scenario=s, feasible=bool(r.feasible), reason=r.reason, segments=np.asarray(r.chain),
        **_motion_fields(r.path, r.motion), metrics=metrics, optimizer=optimizer,
        history_objective_deg=np.degrees(np.asarray(r.history_objective)), history_violation=np.asarray(r.history_violation),
        initial_segments=initial_segments, initial_theta_deg=initial_theta, decision=np.asarray(r.decision),
        extra={"target_details": [t.to_dict() for t in s.targets.inspection()]} if s.targets.has_approaches else {})
