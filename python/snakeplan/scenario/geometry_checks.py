"""Cross-field checks of a scenario whose fields each passed the field table: the tank box and
its entrance, the targets inside the workspace, no obstacle that blocks the arm's start or closes the
entrance hole."""
from __future__ import annotations

from typing import Any, Mapping, Sequence

import numpy as np

from snakeplan import shapes
from snakeplan.manipulator import Manipulator
from snakeplan.obstacle import Obstacles
from snakeplan.scenario.fields import Problems, fmt
from snakeplan.scenario.obstacles_reader import group_of
from snakeplan.tank import Tank


def _vec(v: np.ndarray) -> str:
    return "[" + ", ".join(fmt(x) for x in v) + "]"


def check_tank(tank: Mapping[str, Any], arm: Manipulator) -> Problems:
    """``tank`` in the scenario form (``min``, ``max``, ``entrance``, ...)."""
    problems: Problems = []
    low, high = np.asarray(tank["min"]), np.asarray(tank["max"])
    for axis, letter in enumerate("xyz"):
        if not low[axis] < high[axis]:
            problems.append((f"tank.max[{axis}]", f"must be greater than tank.min[{axis}] ({letter}: {fmt(high[axis])} <= {fmt(low[axis])})"))
    if problems:
        return problems
    entrance, hole = np.asarray(tank["entrance"]), 0.5 * tank["entrance_diameter"]
    if abs(entrance[2] - low[2]) > 1e-9:
        problems.append(("tank.entrance[2]", f"the entrance must be on the floor z = {fmt(low[2])}, got {fmt(entrance[2])}"))
    if np.any(entrance[:2] - hole < low[:2] - 1e-9) or np.any(entrance[:2] + hole > high[:2] + 1e-9):
        problems.append(("tank.entrance", "the entrance hole does not fit inside the tank floor"))
    if tank["entrance_diameter"] <= arm.diameter:
        problems.append(("tank.entrance_diameter", f"must be larger than manipulator.diameter ({fmt(arm.diameter)}), got {fmt(tank['entrance_diameter'])}"))
    shrink = tank["wall_clearance"]
    if np.any((high - low)[:2] <= 2 * shrink) or high[2] - low[2] <= shrink:
        problems.append(("tank.wall_clearance", f"leaves no room inside the tank, got {fmt(shrink)}"))
    return problems


def check_targets(tank: Mapping[str, Any], points: Sequence[Sequence[float]]) -> Problems:
    problems: Problems = []
    try:  # the engine's interior: the box less the wall clearance, except at the floor (targets may lie on it)
        inner_low, inner_high = Tank.from_dict(tank).to_core().interior()
    except ValueError as error:
        return [("tank", str(error))]
    for k, target in enumerate(points):
        p = np.asarray(target)
        if np.any(p < inner_low - 1e-9) or np.any(p > inner_high + 1e-9):
            problems.append((f"targets.points[{k}]", f"{list(target)} is outside the tank [{_vec(inner_low)}, {_vec(inner_high)}]"
                             + (" (after the wall clearance)" if tank["wall_clearance"] else "")))
        if k > 0 and np.allclose(p, points[k - 1]):
            problems.append((f"targets.points[{k}]", f"repeats the previous target {list(target)}"))
    if points and np.allclose(points[0], tank["entrance"]):
        problems.append(("targets.points[0]", "is the entrance itself"))
    return problems


def check_entrance_clear(tank: Mapping[str, Any], arm: Manipulator, obstacles: Obstacles) -> Problems:
    """Refuses only obstacles that make every plan impossible: an envelope (obstacle grown by
    d/2 + safety margin) that covers the arm's start pose (tip at the entrance, body on the
    rail below it). The start pose holds the hole's centre, so an envelope that closes the hole
    completely covers it too. Anything else near the hole (beside it, above it, partly over
    it) is the planner's to judge; an infeasible result names the obstacle."""
    problems: Problems = []
    entrance, hole = np.asarray(tank["entrance"], dtype=float), 0.5 * tank["entrance_diameter"]
    envelope = 0.5 * arm.diameter + obstacles.safety_margin
    depth = np.linspace(0.0, arm.num_links * arm.link_length, max(2, int(np.ceil(4 * arm.num_links)) + 1))
    rail = entrance[None, :] - depth[:, None] * np.array([0.0, 0.0, 1.0])  # the body at the start
    counters: dict[str, int] = {}
    for obstacle in obstacles.items:
        index = counters[obstacle.type] = counters.get(obstacle.type, -1) + 1
        far = np.linalg.norm(np.asarray(obstacle.center) - entrance) - shapes.bounding_radius(obstacle) - hole
        if far > envelope and np.asarray(obstacle.center)[2] >= entrance[2]:
            continue
        where = f"obstacles.{group_of(obstacle.type)}[{index}]"
        start_gap = float(shapes.signed_distance(rail, obstacle).min())
        if start_gap < envelope:
            problems.append((where, f"(id {obstacle.id}) overlaps the entrance: its envelope covers the arm's start pose "
                                    f"(tip at the entrance, body on the rail): it comes within {fmt(round(start_gap, 4))} "
                                    f"of it, less than the arm radius plus the safety margin ({fmt(envelope)})"))
    return problems


def check_geometry(tank: Mapping[str, Any], arm: Manipulator, obstacles: Obstacles,
                   points: Sequence[Sequence[float]]) -> Problems:
    problems = check_tank(tank, arm)
    if problems:
        return problems
    return problems + check_targets(tank, points) + check_entrance_clear(tank, arm, obstacles)
