"""Re-checks a plan.json independently of the optimiser and of the C++ engine, in numpy.

The stored motion is checked for consistency (link lengths, joints on the guide polyline and
where follow-the-leader puts them, angles matching the positions, targets reached by the tip),
then the motion is replayed at a dense sampling (``substeps`` tip positions per portion) and
every pose is checked against the limits: theta <= theta_max, clearance of every link to every
obstacle by brute force (spheres, capsules, boxes and meshes exactly; cylinders by a
conservative sampled bound), the workspace, every link that crosses the floor plane inside the
entrance hole, and the feed limit. The timed commands (``timing``) are checked by
``command_checks``: FK back to the joints, roll continuity, rates and accelerations. Targets with
an approach direction (``target_details``) are checked for the tip's direction of travel on
arrival and the stand-off (``verify_approach``).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Mapping, Sequence, Union

import numpy as np

from snakeplan import command_checks, mesh_distance, replay, shapes, sphere_distance
from snakeplan.obstacle import Obstacle, ObstacleLike, as_obstacle
from snakeplan.plan_values import check_plan_values
from snakeplan.plan_view import Plan, view_plan
from snakeplan.polyline_distance import distance_to_polyline
from snakeplan.sizes import MAX_JOINT_POSITIONS, check_count
from snakeplan.verify_approach import approach_checks

RAIL = np.array([0.0, 0.0, 1.0])


@dataclass(frozen=True)
class Check:
    name: str
    passed: bool
    detail: str


@dataclass(frozen=True)
class VerifyReport:
    checks: tuple[Check, ...]
    substeps: int
    num_poses: int
    max_theta_deg: float
    min_clearance: float
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def passed(self) -> bool:
        return all(c.passed for c in self.checks)

    @property
    def failed(self) -> list[Check]:
        return [c for c in self.checks if not c.passed]


def verify_plan(plan: Union[Plan, Mapping[str, Any]], substeps: int | None = None) -> VerifyReport:
    """All checks of a plan (a ``Plan``, or a plan dict as read by ``plan_io.read_plan``). Raises
    ``PlanValueError`` (a ValueError naming the field) for a plan that is not well formed, and
    ``SizeError`` if ``substeps`` asks for a replay that cannot fit."""
    data = plan.source if isinstance(plan, Plan) else plan  # empty: a Plan.from_result (engine values)
    if data and len(data["motion"]["joints"]) == 0:  # a scenario the planner could not evaluate (no Plan to build)
        reason = data.get("metrics", {}).get("reason") or "the plan holds no motion"
        return VerifyReport((Check("motion", False, f"nothing to check: {reason}"),), substeps or 0, 0,
                            float("nan"), float("nan"))
    if substeps is not None and (isinstance(substeps, bool) or not isinstance(substeps, (int, np.integer))
                                 or substeps < 1):
        raise ValueError(f"substeps: must be an integer >= 1, got {substeps!r}")
    if data:
        check_plan_values(data)
    plan = view_plan(plan)
    n, l, d = plan.num_links, plan.link_length, plan.diameter
    theta_max, feed_limit = plan.theta_max_deg, plan.feed_limit
    points, stops, joints = plan.path_points, plan.stops, plan.joints
    tol = 1e-6 * l
    checks: list[Check] = []
    arc = replay.cumulative_arc(points)
    rest_base_arc = arc[plan.entrance_index] - n * l

    # --- the stored motion -------------------------------------------------------------
    lengths = np.linalg.norm(np.diff(joints, axis=1), axis=-1)
    error = float(np.abs(lengths - l).max())
    checks.append(Check("link lengths", error <= tol, f"largest |link - l| = {error:.3g} (tolerance {tol:.1g})"))

    off_path = distance_to_polyline(joints.reshape(-1, 3), points)
    worst = int(np.argmax(off_path))
    checks.append(Check("joints on the path", off_path[worst] <= tol,
                        f"largest distance of a joint from the guide polyline = {off_path[worst]:.3g} "
                        f"(step {worst // (n + 1)}, joint {worst % (n + 1)})"))

    # The dense replay (below) holds every stop's pose: tip_arcs puts the stops at every
    # substeps-th position, and replay places each pose on its own.
    substeps = int(substeps) if substeps else max(10, int(plan.metrics.get("dense_substeps") or 10))
    check_count("substeps", ((len(stops) - 1) * substeps + 1) * (n + 1), MAX_JOINT_POSITIONS,
                "joint positions in the dense replay")
    tips = replay.tip_arcs(arc, stops, substeps)
    try:
        dense, dense_bases = replay.replay(points, tips, n, l)
        dense_problem = None
    except ValueError as problem:
        dense, dense_bases, dense_problem = None, None, problem
    try:
        if dense is not None:
            every = substeps if len(stops) > 1 and substeps > 1 else 1
            placed, bases = dense[::every], dense_bases[::every]
        else:
            placed, bases = replay.replay(points, arc[stops], n, l)
        placement_error = float(np.linalg.norm(placed - joints, axis=-1).max())
        checks.append(Check("follow-the-leader placement", placement_error <= tol,
                            f"largest distance from the independent placement = {placement_error:.3g}"))
        base_s = bases - rest_base_arc
        s_error = float(np.abs(base_s - plan.base_s).max())
        checks.append(Check("base displacement", s_error <= tol, f"largest |s - replayed s| = {s_error:.3g}"))
    except ValueError as problem:
        checks.append(Check("follow-the-leader placement", False, str(problem)))

    theta, roll, azimuth = replay.joint_angles(joints, RAIL)
    theta_error = float(np.abs(np.degrees(theta) - plan.theta_deg).max())
    checks.append(Check("theta matches the joints", theta_error <= 1e-6,
                        f"largest |stored theta - theta from the joints| = {theta_error:.3g} deg"))

    checks.append(_targets_check(plan, joints, tol))
    checks.append(_segments_check(plan, tol))
    checks.extend(Check(*check) for check in command_checks.timed_command_checks(plan))
    checks.extend(Check(*check) for check in command_checks.fine_period_checks(plan))
    if plan.target_details:
        checks.extend(Check(*check) for check in approach_checks(plan, joints, tol))

    # --- the dense replay ----------------------------------------------------------------
    if dense is None:
        checks.append(Check("dense replay", False, str(dense_problem)))
        return VerifyReport(tuple(checks), substeps, 0, float("nan"), float("nan"))

    dense_theta = np.degrees(replay.bend_angles(dense, RAIL))
    worst = np.unravel_index(int(np.argmax(dense_theta)), dense_theta.shape)
    max_theta = float(dense_theta[worst])
    checks.append(Check("theta <= theta_max", max_theta <= theta_max,
                        f"max theta {max_theta:.3f} deg vs theta_max {theta_max:g} deg (pose {worst[0]}, joint {worst[1]}; "
                        f"{len(dense)} poses, {substeps} per portion)"))

    clearance, where = _clearance(dense, plan.obstacles, 0.5 * d + plan.safety_margin, l)
    checks.append(Check("clearance", clearance >= 0.0,
                        f"min clearance {clearance:.4f} (link {where[1]} at pose {where[0]}, obstacle id {where[2]})"
                        if where else "no obstacles"))

    workspace = _workspace_violation(dense, plan)
    checks.append(Check("workspace", workspace <= 1e-9, f"largest distance outside the tank = {workspace:.3g}"))

    entrance = _entrance_violation(dense, plan)
    checks.append(Check("entrance crossing", entrance <= 1e-9,
                        f"largest distance outside the hole (radius - d/2) where a link crosses the floor = {entrance:.3g}"))

    rise = float((dense_bases - rest_base_arc).max())
    checks.append(Check("feed limit", rise <= feed_limit + tol, f"largest base rise {rise:.3f} vs feed limit {feed_limit:g}"))

    return VerifyReport(tuple(checks), substeps, len(dense), max_theta, clearance)


def _targets_check(plan: Plan, joints: np.ndarray, tol: float) -> Check:
    tips = joints[:, -1]
    step = 0
    for k, target in enumerate(plan.targets):
        gaps = np.linalg.norm(tips[step:] - target, axis=1)
        if len(gaps) == 0 or gaps.min() > tol:
            closest = float(gaps.min()) if len(gaps) else float("nan")
            return Check("targets reached", False, f"target {k} {target.tolist()} not reached in order (closest tip {closest:.4g} away)")
        step += int(np.argmin(gaps))
    return Check("targets reached", True, f"the tip passes through all {len(plan.targets)} targets in order")


def _segments_check(plan: Plan, tol: float) -> Check:
    segments, start = plan.segments, plan.entrance
    targets = np.asarray(plan.targets, dtype=float).reshape(-1, 3)
    # With via points (optimizer.target_segments) a target is reached by several segments.
    ends = list((plan.optimizer or {}).get("target_segments") or range(len(segments)))
    for k, segment in enumerate(segments):
        if np.linalg.norm(segment[0] - start) > tol:
            return Check("segments chained", False, f"segment {k} does not start where segment {k - 1} ends")
        if k > 0:
            previous = segments[k - 1]
            out = (len(previous) - 1) * (previous[-1] - previous[-2])
            into = (len(segment) - 1) * (segment[1] - segment[0])
            if np.linalg.norm(out - into) > tol * max(1.0, np.linalg.norm(out)):
                return Check("segments chained", False, f"first derivatives differ at junction {k}: {out.tolist()} vs {into.tolist()}")
        start = segment[-1]
    for k, (end, target) in enumerate(zip(ends, targets)):
        if not 0 <= int(end) < len(segments) or np.linalg.norm(segments[int(end)][-1] - target) > tol:
            return Check("segments chained", False, f"segment {end} does not end at target {k}")
    via = len(segments) - len(targets)
    return Check("segments chained", True, f"{len(segments)} segment(s){f' ({via} via points)' if via else ''}, "
                 "continuous and C1 at the junctions, through every target")


def link_clearances(joints: np.ndarray, obstacles: Sequence[ObstacleLike], envelope: float, link_length: float,
                    pruned: bool = False):
    """Per pose and link (P, n): the smallest (distance from the link axis to an obstacle) -
    envelope over the obstacles, and the id of that obstacle (-1 without obstacles). Far from
    a non-spherical obstacle the distance is the (smaller) bounding-sphere one. The spheres are
    measured all at once (``sphere_distance``). With ``pruned`` only the links that may hold the
    spheres' overall minimum, or each other obstacle's minimum, are measured (the rest read +inf,
    or for a mesh some value above its minimum: ``mesh_distance``), so the overall minimum and
    where it is stay exact at a fraction of the cost."""
    a, b = joints[:, :-1], joints[:, 1:]
    best = np.full(a.shape[:2], np.inf)
    ids = np.full(a.shape[:2], -1)
    obstacles = [as_obstacle(obstacle) for obstacle in obstacles]
    # (the midpoints' k-d tree, for the capsules; the spheres need none when they are few)
    links = _LinkIndex.of(a, b) if pruned and any(obstacle.type == "capsule" for obstacle in obstacles) else None

    def measured(center, reach, inner, exact):
        return exact(a, b) if links is None else _pruned(a, b, links, center, reach, inner, exact)

    spheres = [obstacle for obstacle in obstacles if obstacle.type == "sphere"]
    if spheres:
        centers = np.array([obstacle.center for obstacle in spheres], dtype=float).reshape(-1, 3)
        radii = np.array([obstacle.radius for obstacle in spheres], dtype=float)
        if not pruned:
            distance, which = sphere_distance.sphere_distances(a, b, centers, radii)
        else:
            distance, which = sphere_distance.nearest_sphere_pairs(a, b, centers, radii, links.tree if links else None)
        sphere_ids = np.array([obstacle.id for obstacle in spheres])
        best = distance - envelope
        ids = np.where(which >= 0, sphere_ids[np.maximum(which, 0)], -1)
    for obstacle in (obstacle for obstacle in obstacles if obstacle.type != "sphere"):
        kind = obstacle.type
        center = np.asarray(obstacle.center, dtype=float)
        if kind == "capsule":
            rotation = shapes.rotation_of(obstacle)
            axis = rotation[:, 2] * 0.5 * obstacle.length
            distance = measured(center, obstacle.radius + 0.5 * obstacle.length, obstacle.radius,
                                lambda pa, pb: shapes.segment_segment_distance(pa, pb, center - axis, center + axis)
                                - obstacle.radius)
        elif kind == "mesh" and pruned:
            distance = mesh_distance.pruned_mesh_distance(a, b, obstacle)
        elif kind in ("box", "mesh"):
            distance = _near_only(a, b, obstacle, envelope, link_length,
                                  lambda pa, pb: shapes.segment_signed_distance(pa, pb, obstacle))
        else:
            distance = _sampled_distance(a, b, obstacle, envelope, link_length)
        distance = distance - envelope
        closer = distance < best
        best[closer], ids[closer] = distance[closer], obstacle.id
    return best, ids


def _clearance(joints: np.ndarray, obstacles: Sequence[ObstacleLike], envelope: float, link_length: float):
    """Smallest (distance from a link axis to an obstacle) - envelope over all poses, links and
    obstacles, and where: (pose, link, obstacle id)."""
    if not len(obstacles):
        return np.inf, None
    distance, ids = link_clearances(joints, obstacles, envelope, link_length, pruned=True)
    index = np.unravel_index(int(np.argmin(distance)), distance.shape)
    return float(distance[index]), (int(index[0]), int(index[1]), int(ids[index]))


def _pruned(a: np.ndarray, b: np.ndarray, links: "_LinkIndex", center: np.ndarray, reach: float, inner: float,
            exact) -> np.ndarray:
    """``exact`` (link-to-shape distance) for the links that may hold the minimum and +inf for
    the rest, so the minimum and where it is are exact. For a shape within ``reach`` of
    ``center`` with a point within ``inner`` of it, |midpoint - center| - half link - reach is a
    lower bound of every link's distance and |midpoint - center| - inner an upper bound: only
    the links whose midpoints are within (smallest upper bound + inner) + longest half link +
    reach of the centre can hold the minimum (a k-d tree of the midpoints finds them)."""
    nearest, _ = links.tree.query(center)
    candidates = links.tree.query_ball_point(center, nearest + links.longest_half + reach)
    distance = np.full(a.shape[:-1], np.inf)
    index = np.unravel_index(np.asarray(candidates, dtype=np.int64), distance.shape)
    distance[index] = exact(a[index], b[index])
    return distance


@dataclass(frozen=True)
class _LinkIndex:
    """A k-d tree of the link midpoints of every pose (flattened), built once per check."""

    tree: Any
    longest_half: float

    @staticmethod
    def of(a: np.ndarray, b: np.ndarray) -> "_LinkIndex":
        from scipy.spatial import cKDTree

        return _LinkIndex(cKDTree((0.5 * (a + b)).reshape(-1, 3)), 0.5 * float(np.linalg.norm(b - a, axis=-1).max()))


def _near_only(a: np.ndarray, b: np.ndarray, obstacle: Obstacle, envelope: float, link_length: float,
               exact) -> np.ndarray:
    """``exact`` for the links near the obstacle's bounding sphere; the (smaller) bounding
    sphere distance for the rest."""
    center = np.asarray(obstacle.center, dtype=float)
    distance = shapes.point_segment_distance(center, a, b) - shapes.bounding_radius(obstacle)
    near = distance < envelope + 0.1 * link_length
    if near.any():
        distance[near] = exact(a[near], b[near])
    return distance


def _sampled_distance(a: np.ndarray, b: np.ndarray, obstacle: ObstacleLike, envelope: float,
                      link_length: float) -> np.ndarray:
    """A lower bound of the link-to-shape distance: the distance is 1-Lipschitz along a link,
    so sampling at spacing h and subtracting h / 2 never overestimates it. Links far from the
    shape's bounding sphere keep that sphere's (smaller) distance; a coarse pass (h = l / 20)
    settles the rest except those that may collide or hold the minimum, which are refined
    (h = l / 400)."""
    obstacle = as_obstacle(obstacle)
    center = np.asarray(obstacle.center, dtype=float)
    distance = shapes.point_segment_distance(center, a, b) - shapes.bounding_radius(obstacle)
    near = np.argwhere(distance < envelope + 0.1 * link_length)
    if len(near) == 0:
        return distance
    coarse = _sampled_bound(a, b, near, obstacle, 20)
    refine = (coarse < envelope) | (coarse <= coarse.min() + 0.5 * link_length / 20)
    fine = coarse.copy()
    fine[refine] = _sampled_bound(a, b, near[refine], obstacle, 400)
    distance[tuple(near.T)] = fine
    return distance


def _sampled_bound(a: np.ndarray, b: np.ndarray, index: np.ndarray, obstacle: Obstacle, pieces: int) -> np.ndarray:
    if len(index) == 0:
        return np.empty(0)
    a_near, b_near = a[tuple(index.T)], b[tuple(index.T)]
    t = np.linspace(0.0, 1.0, pieces + 1)
    samples = a_near[:, None, :] + t[None, :, None] * (b_near - a_near)[:, None, :]
    sampled = shapes.signed_distance(samples.reshape(-1, 3), obstacle).reshape(len(a_near), len(t))
    spacing = np.linalg.norm(b_near - a_near, axis=1) / pieces
    return sampled.min(axis=1) - 0.5 * spacing


def _workspace_violation(joints: np.ndarray, plan: Plan) -> float:
    """Largest distance of a link point above the floor outside the tank box (shrunk by the
    wall clearance). The box is convex, so the joints above the floor and the floor crossings
    bound every link."""
    low, high = plan.tank_min + plan.wall_clearance, plan.tank_max - plan.wall_clearance
    floor = float(plan.tank_min[2])
    above = joints[joints[..., 2] >= floor]
    outside = np.maximum(np.maximum(low - above, above - high), 0.0)
    outside[:, 2] = np.maximum(above[:, 2] - high[2], 0.0)  # the floor itself is allowed
    return float(outside.max()) if len(above) else 0.0


def _entrance_violation(joints: np.ndarray, plan: Plan) -> float:
    """Every link with one end below the floor and the other at or above it must cross the
    floor plane within (hole radius - d/2) of the hole's centre, and stay that close to the
    rail axis below the floor."""
    floor, center = float(plan.tank_min[2]), plan.entrance
    allowed = 0.5 * plan.entrance_diameter - 0.5 * plan.diameter
    a, b = joints[:, :-1], joints[:, 1:]
    crossing = ((a[..., 2] < floor) & (b[..., 2] >= floor)) | ((b[..., 2] < floor) & (a[..., 2] >= floor))
    pa, pb = a[crossing], b[crossing]
    t = (floor - pa[:, 2]) / (pb[:, 2] - pa[:, 2])
    # Below the floor the arm runs on the rail (the vertical through the hole): the radial
    # distance is convex along a link, so the joints below the floor and the crossings bound it.
    below = joints[joints[..., 2] < floor]
    points = np.concatenate([pa + t[:, None] * (pb - pa), below])
    if len(points) == 0:
        return 0.0
    radial = np.hypot(points[:, 0] - center[0], points[:, 1] - center[1])
    return float(np.maximum(radial - allowed, 0.0).max())
