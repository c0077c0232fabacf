"""The tank, its obstacles and the evaluation of a path against them (Sec. 4.1, Eq. 12): thin
wrappers over the C++ engine.

Lengths in the scenario's unit (cm in the paper). Clearances are measured on the link axis: a
link is clear when its axis stays farther than ``d/2 + safety_margin`` from every obstacle.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping, Sequence, Union

import numpy as np
from numpy.typing import ArrayLike

from snakeplan import _core
from snakeplan.geometry import Segments, as_segments
from snakeplan.manipulator import Manipulator

Obstacle = _core.Obstacle
CollisionWorld = _core.CollisionWorld
PathEvaluation = _core.PathEvaluation
PathEvaluator = _core.PathEvaluator
ArmLike = Union[Manipulator, _core.Manipulator]


def _arm(manipulator: ArmLike) -> _core.Manipulator:
    return manipulator.to_core() if isinstance(manipulator, Manipulator) else manipulator


@dataclass(frozen=True)
class Tank:
    """Axis-aligned tank box; the entrance hole (centre, diameter) lies on the floor
    ``z = min_corner[2]``. ``wall_clearance`` keeps link axes off the side walls and ceiling."""

    min_corner: tuple[float, float, float] = (-60.0, -40.0, 0.0)
    max_corner: tuple[float, float, float] = (60.0, 40.0, 30.0)
    entrance: tuple[float, float, float] = (0.0, 0.0, 0.0)
    entrance_diameter: float = 10.0
    wall_clearance: float = 0.0

    def __post_init__(self) -> None:
        self.to_core()  # validates, raising ValueError naming the bad field

    def to_core(self) -> _core.Tank:
        return _core.Tank(np.asarray(self.min_corner, float), np.asarray(self.max_corner, float),
                          np.asarray(self.entrance, float), float(self.entrance_diameter),
                          float(self.wall_clearance))


def paper_obstacles() -> list[Obstacle]:
    """The 42 spheres of Sec. 5 (6 rows of 7, radius 1 cm), ids 0..41."""
    return _core.paper_obstacles()


def obstacle_from_dict(data: Mapping[str, Any]) -> Obstacle:
    """An obstacle from its plan.json form (``id``, ``type``, ``center``, ``rotation``, ``radius``,
    ``half_extents``, ``length``, ``vertices``, ``triangles``)."""
    kind = data.get("type", "sphere")
    identifier = int(data["id"])
    center = np.asarray(data.get("center", (0.0, 0.0, 0.0)), float)
    rotation = np.asarray(data["rotation"], float) if data.get("rotation") is not None else np.eye(3)
    if kind == "sphere":
        return Obstacle.sphere(identifier, center, float(data["radius"]))
    if kind == "box":
        return Obstacle.box(identifier, center, np.asarray(data["half_extents"], float), rotation)
    if kind == "cylinder":
        return Obstacle.cylinder(identifier, center, float(data["radius"]), float(data["length"]), rotation)
    if kind == "capsule":
        return Obstacle.capsule(identifier, center, float(data["radius"]), float(data["length"]), rotation)
    if kind == "mesh":
        triangles = [tuple(int(v) for v in t) for t in data["triangles"]]
        return Obstacle.mesh(identifier, np.asarray(data["vertices"], float), triangles, center, rotation)
    raise ValueError(f"obstacle {identifier}: type must be sphere, box, cylinder, capsule or mesh (got {kind!r})")


def obstacle_to_dict(obstacle: Obstacle) -> dict[str, Any]:
    """The plan.json form of an obstacle."""
    return {
        "id": obstacle.id,
        "type": obstacle.type,
        "center": obstacle.center.tolist(),
        "rotation": obstacle.rotation.tolist(),
        "radius": obstacle.radius,
        "half_extents": obstacle.half_extents.tolist(),
        "length": obstacle.length,
        "vertices": obstacle.vertices.tolist(),
        "triangles": [list(t) for t in obstacle.triangles],
    }


def build_world(tank: Union[Tank, _core.Tank], obstacles: Sequence[Union[Obstacle, Mapping[str, Any]]],
                manipulator: ArmLike, safety_margin: float = 1.0) -> CollisionWorld:
    """Tank + obstacles with envelopes inflated by the link radius d/2 and ``safety_margin``."""
    core_tank = tank.to_core() if isinstance(tank, Tank) else tank
    shapes = [o if isinstance(o, Obstacle) else obstacle_from_dict(o) for o in obstacles]
    return CollisionWorld(core_tank, shapes, 0.5 * _arm(manipulator).diameter, float(safety_margin))


def make_evaluator(manipulator: ArmLike, world: CollisionWorld, portions_per_segment: int = 60,
                   substeps: int = 1, sampling: str = "uniform_t", max_spacing: float = 0.0) -> PathEvaluator:
    """A reusable evaluator (one per thread); ``evaluator.evaluate(segments)``."""
    return PathEvaluator(_arm(manipulator), world, _core.GuideOptions(portions_per_segment, sampling, max_spacing), substeps)


def evaluate_path(segments: Segments, manipulator: ArmLike, world: CollisionWorld,
                  portions_per_segment: int = 60, substeps: int = 1, sampling: str = "uniform_t",
                  max_spacing: float = 0.0) -> PathEvaluation:
    """Runs the follow-the-leader motion along the path and measures J (the largest bending
    angle, rad) and every constraint. ``substeps > 1`` re-checks intermediate tip positions."""
    return _core.evaluate_path(as_segments(segments), _arm(manipulator), world,
                               _core.GuideOptions(portions_per_segment, sampling, max_spacing), substeps)


def link_clearance(world: CollisionWorld, a: ArrayLike, b: ArrayLike, index: int) -> float:
    """Signed clearance of the link axis a-b from obstacle ``index``'s envelope."""
    return world.link_clearance(np.asarray(a, float), np.asarray(b, float), int(index))
