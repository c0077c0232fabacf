"""The tank, its obstacles and the evaluation of a path against them (Sec. 4.1, Eq. 12): thin
wrappers over the C++ engine.

Lengths in the scenario's unit (cm in the paper). Clearances are measured on the link axis: a
link is clear when its axis stays farther than ``d/2 + safety_margin`` from every obstacle.
"""
from __future__ import annotations

from typing import Sequence, Union

from snakeplan import _core
from snakeplan.geometry import Segments, as_segments
from snakeplan.manipulator import Manipulator
from snakeplan.obstacle import ObstacleLike, core_obstacle
from snakeplan.engine_defaults import MAX_SPACING, PORTIONS_PER_SEGMENT, SAFETY_MARGIN, SAMPLING
from snakeplan.tank import Tank

CollisionWorld = _core.CollisionWorld
PathEvaluation = _core.PathEvaluation
PathEvaluator = _core.PathEvaluator
ArmLike = Union[Manipulator, _core.Manipulator]


def _arm(manipulator: ArmLike) -> _core.Manipulator:
    return manipulator.to_core() if isinstance(manipulator, Manipulator) else manipulator


def paper_obstacles() -> list[_core.Obstacle]:
    """The 42 spheres of Sec. 5 (6 rows of 7, radius 1 cm), ids 0..41."""
    return _core.paper_obstacles()


def build_world(tank: Union[Tank, _core.Tank], obstacles: Sequence[ObstacleLike],
                manipulator: ArmLike, safety_margin: float = SAFETY_MARGIN) -> CollisionWorld:
    """Tank + obstacles with envelopes inflated by the link radius d/2 and ``safety_margin``."""
    core_tank = tank.to_core() if isinstance(tank, Tank) else tank
    shapes = [core_obstacle(o) for o in obstacles]
    return CollisionWorld(core_tank, shapes, 0.5 * _arm(manipulator).diameter, float(safety_margin))


def make_evaluator(manipulator: ArmLike, world: CollisionWorld, portions_per_segment: int = PORTIONS_PER_SEGMENT,
                   substeps: int = 1, sampling: str = SAMPLING, max_spacing: float = MAX_SPACING) -> PathEvaluator:
    """A reusable evaluator (one per thread); ``evaluator.evaluate(segments)``."""
    return PathEvaluator(_arm(manipulator), world, _core.GuideOptions(portions_per_segment, sampling, max_spacing), substeps)


def evaluate_path(segments: Segments, manipulator: ArmLike, world: CollisionWorld,
                  portions_per_segment: int = PORTIONS_PER_SEGMENT, substeps: int = 1, sampling: str = SAMPLING,
                  max_spacing: float = MAX_SPACING) -> PathEvaluation:
    """Runs the follow-the-leader motion along the path and measures J (the largest bending
    angle, rad) and every constraint. ``substeps > 1`` re-checks intermediate tip positions."""
    return _core.evaluate_path(as_segments(segments), _arm(manipulator), world,
                               _core.GuideOptions(portions_per_segment, sampling, max_spacing), substeps)
