"""Random cluttered scenes that are feasible by construction (for benchmarks and tests).

A scene is built round a witness: first a C1 Bezier chain through 1-3 random targets whose
follow-the-leader motion the engine's dense evaluation finds inside the tank, through the
entrance, within the feed and below theta_max; then obstacles (random spheres and boxes, walls
with an opening where the witness crosses, obstacles round the entrance hole, and a pair of
spheres either side of a target) each kept only if the witness's arm clears its envelope by
``buffer`` (the engine's evaluation of the witness in a world of that obstacle alone, and at the
end with all of them). The witness is returned beside the scenario for checking; it is never
given to a planner. The same seed gives the same scene.

It is a package module, not a benchmark script, because the CI tests, the benchmark and users
who want to stress-test their own arm settings all need it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Optional

import numpy as np

from snakeplan import _core
from snakeplan.chaining import chain_map
from snakeplan.manipulator import Manipulator
from snakeplan.obstacle import Obstacle, Obstacles
from snakeplan.planner_settings import PlannerSettings
from snakeplan.scenario import Scenario
from snakeplan.tank import Tank
from snakeplan.targets import Targets

KINDS = ("sphere", "box", "wall", "near_hole", "waypoint_pair")


@dataclass(frozen=True)
class GeneratedScene:
    """A scenario, the witness chain (S, m + 1, 3) that proves it feasible and what was placed."""

    scenario: Scenario
    witness: np.ndarray
    witness_max_theta_deg: float
    witness_min_clearance: float
    kinds: tuple[str, ...]  # the kind of each obstacle, in order
    seed: int


@dataclass(frozen=True)
class GeneratorSettings:
    """Ranges of the random scenes (lengths in cm, the paper's tank and module)."""

    modules: tuple[int, int] = (10, 16)            # num_links, inclusive
    targets: tuple[int, int] = (1, 3)              # targets per scene, inclusive
    theta_max_deg: tuple[float, float] = (35.0, 60.0)
    obstacles: tuple[int, int] = (12, 36)          # obstacles tried per scene (placed: those that clear)
    buffer: float = 0.5                            # clearance the witness keeps beyond the safety margin
    safety_margin: float = 1.0
    witness_tries: int = 400
    bezier_order: int = 4


def _evaluate(segments: np.ndarray, arm: "_core.Manipulator", tank: "_core.Tank", obstacles: list, margin: float,
              guide: "_core.GuideOptions", substeps: int) -> "_core.PathEvaluation":
    world = _core.CollisionWorld(tank, obstacles, 0.5 * arm.diameter, margin)
    return _core.evaluate_path(segments, arm, world, guide, substeps)


def _random_targets(rng: np.random.Generator, tank: Tank, count: int, reach: float) -> list[np.ndarray]:
    low, high = np.asarray(tank.min_corner, dtype=float), np.asarray(tank.max_corner, dtype=float)
    entrance = np.asarray(tank.entrance, dtype=float)
    while True:
        points, length, previous = [], 0.0, entrance
        for _ in range(count):
            p = rng.uniform(low + [6.0, 6.0, 3.0], high - [6.0, 6.0, 3.0])
            points.append(p)
            length += float(np.linalg.norm(p - previous))
            previous = p
        if 20.0 < length < 0.7 * reach and np.linalg.norm(points[0] - entrance) > 12.0:
            return points


def _witness(rng: np.random.Generator, arm: Manipulator, tank: Tank, count: int, settings: GeneratorSettings,
             planner: PlannerSettings) -> Optional[tuple[np.ndarray, "_core.PathEvaluation", list[np.ndarray]]]:
    """A random feasible chain in the empty tank, or None after witness_tries."""
    core_arm, core_tank = arm.to_core(), tank.to_core()
    guide = _core.GuideOptions(portions_per_segment=planner.portions_per_segment, sampling=planner.sampling)
    low, high = core_tank.interior()
    m = settings.bezier_order
    for attempt in range(settings.witness_tries):
        if attempt % 40 == 0:
            targets = _random_targets(rng, tank, count, arm.arm_length)
            cmap = chain_map(tank.entrance, targets, m, low, high)
        spread = rng.uniform(2.0, 15.0)
        guess, start = [], np.asarray(tank.entrance, dtype=float)
        for k, end in enumerate(targets):
            t = np.linspace(0.0, 1.0, m + 1)[:, None]
            points = (1 - t) * start + t * end + rng.normal(0.0, spread, (m + 1, 3))
            points[0], points[-1] = start, end
            if k == 0:
                points[1] = start + [0.0, 0.0, rng.uniform(3.0, 15.0)]
            guess.append(points)
            start = end
        x = np.clip(cmap.decision_vector(np.asarray(guess)), cmap.lower, cmap.upper)
        segments = cmap.segments(x)
        e = _evaluate(segments, core_arm, core_tank, [], settings.safety_margin, guide, planner.dense_substeps)
        if e.feasible and math.degrees(e.max_theta) < arm.theta_max_deg - 1.0 and \
                e.max_base_s < 0.97 * arm.effective_feed_limit:
            return segments, e, targets
    return None


def _rotation_z(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _candidates(rng: np.random.Generator, kind: str, tank: Tank, witness_points: np.ndarray, targets: list[np.ndarray],
                clear: float, next_id: int) -> list[Obstacle]:
    """Obstacles of one kind (a wall or a pair is several), ids from next_id."""
    low, high = np.asarray(tank.min_corner, dtype=float), np.asarray(tank.max_corner, dtype=float)
    entrance = np.asarray(tank.entrance, dtype=float)
    if kind == "sphere":
        return [Obstacle.sphere(next_id, rng.uniform(low + 2, high - 2), rng.uniform(1.0, 6.0))]
    if kind == "box":
        return [Obstacle.box(next_id, rng.uniform(low + 3, high - 3), rng.uniform(1.0, 6.0, 3),
                             _rotation_z(rng.uniform(0, math.pi)))]
    if kind == "near_hole":
        angle, distance = rng.uniform(0, 2 * math.pi), rng.uniform(4.0, 16.0)
        center = entrance + [distance * math.cos(angle), distance * math.sin(angle), rng.uniform(1.0, 12.0)]
        if rng.random() < 0.5:
            return [Obstacle.sphere(next_id, center, rng.uniform(1.0, 4.0))]
        return [Obstacle.box(next_id, center, rng.uniform(1.0, 3.0, 3), _rotation_z(rng.uniform(0, math.pi)))]
    if kind == "waypoint_pair":
        k = int(rng.integers(len(targets)))
        target = targets[k]
        index = int(np.argmin(np.linalg.norm(witness_points - target, axis=1)))
        tangent = witness_points[min(index + 1, len(witness_points) - 1)] - witness_points[max(index - 1, 0)]
        tangent /= max(np.linalg.norm(tangent), 1e-9)
        side = np.cross(tangent, rng.normal(size=3))
        side /= max(np.linalg.norm(side), 1e-9)
        radius = rng.uniform(1.0, 4.0)
        gap = radius + clear + rng.uniform(0.5, 4.0)
        return [Obstacle.sphere(next_id, target + gap * side, radius), Obstacle.sphere(next_id + 1, target - gap * side, radius)]
    # a vertical wall across the tank where the witness crosses a plane x = c or y = c, with an opening
    inside = witness_points[witness_points[:, 2] > 2.0]
    crossing = inside[int(rng.integers(len(inside)))]
    axis = int(rng.integers(2))
    other = 1 - axis
    half_w, half_h = clear + rng.uniform(2.0, 8.0), clear + rng.uniform(2.0, 8.0)
    thickness = rng.uniform(0.5, 1.5)
    lo_o, hi_o = crossing[other] - half_w, crossing[other] + half_w
    lo_z, hi_z = max(crossing[2] - half_h, low[2]), min(crossing[2] + half_h, high[2])
    pieces = []  # (lo, hi) along (other, z)
    pieces.append(((low[other], low[2]), (lo_o, high[2])))
    pieces.append(((hi_o, low[2]), (high[other], high[2])))
    pieces.append(((lo_o, low[2]), (hi_o, lo_z)))
    pieces.append(((lo_o, hi_z), (hi_o, high[2])))
    walls = []
    for (a_lo, z_lo), (a_hi, z_hi) in pieces:
        if a_hi - a_lo < 0.5 or z_hi - z_lo < 0.5:
            continue
        center, half = np.zeros(3), np.zeros(3)
        center[axis], half[axis] = crossing[axis], thickness
        center[other], half[other] = 0.5 * (a_lo + a_hi), 0.5 * (a_hi - a_lo)
        center[2], half[2] = 0.5 * (z_lo + z_hi), 0.5 * (z_hi - z_lo)
        walls.append(Obstacle.box(next_id + len(walls), center, half))
    return walls


def generate_scene(seed: int, settings: GeneratorSettings = GeneratorSettings(),
                   planner: PlannerSettings = PlannerSettings(threads=1)) -> GeneratedScene:
    """One random scene, feasible by construction (see the module's notes)."""
    rng = np.random.default_rng([seed, 0x5CE4E])
    tank = Tank()
    while True:
        arm = Manipulator(num_links=int(rng.integers(settings.modules[0], settings.modules[1] + 1)),
                          theta_max_deg=round(float(rng.uniform(*settings.theta_max_deg)), 1))
        count = int(rng.integers(settings.targets[0], settings.targets[1] + 1))
        found = _witness(rng, arm, tank, count, settings, planner)
        if found is not None:
            break
    witness, _, targets = found
    core_arm, core_tank = arm.to_core(), tank.to_core()
    guide = _core.GuideOptions(portions_per_segment=planner.portions_per_segment, sampling=planner.sampling)
    points = np.asarray(_core.build_guide_path(witness, core_arm, guide).points)
    clear = 0.5 * arm.diameter + settings.safety_margin + settings.buffer
    placed: list[Obstacle] = []
    kinds: list[str] = []
    tries = int(rng.integers(settings.obstacles[0], settings.obstacles[1] + 1))
    for _ in range(tries):
        kind = KINDS[int(rng.integers(len(KINDS)))]
        for obstacle in _candidates(rng, kind, tank, points, targets, clear, len(placed)):
            obstacle = replace(obstacle, id=len(placed))
            e = _evaluate(witness, core_arm, core_tank, [obstacle.to_core()], settings.safety_margin, guide,
                          planner.dense_substeps)
            if e.feasible and e.min_clearance >= settings.buffer:
                placed.append(obstacle)
                kinds.append(kind)
    final = _evaluate(witness, core_arm, core_tank, [o.to_core() for o in placed], settings.safety_margin, guide,
                      planner.dense_substeps)
    assert final.feasible and final.min_clearance >= settings.buffer, "the witness must clear every obstacle"
    scenario = Scenario(name=f"generated-{seed}", description=f"random cluttered scene {seed} (scene_generator)",
                        manipulator=arm, tank=tank, obstacles=Obstacles(settings.safety_margin, tuple(placed)),
                        targets=Targets(tuple(tuple(float(v) for v in t) for t in targets)),
                        planner=replace(planner, bezier_order=settings.bezier_order), source="<scene_generator>")
    return GeneratedScene(scenario, witness, math.degrees(final.max_theta), float(final.min_clearance), tuple(kinds), seed)
