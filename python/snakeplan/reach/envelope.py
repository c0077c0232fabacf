"""Which points lie inside an obstacle's envelope: the solid grown by the link radius plus the
safety margin, so a tip placed there would collide. Distances come from ``snakeplan.shapes``."""
from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from snakeplan.obstacle import ObstacleLike, as_obstacle
from snakeplan.shapes import bounding_radius, signed_distance


def inside_envelopes(points: np.ndarray, obstacles: Sequence[ObstacleLike], inflation: float) -> np.ndarray:
    """Mask (k,) of the points (k, 3) strictly closer than ``inflation`` to some obstacle's solid."""
    points = np.asarray(points, dtype=float).reshape(-1, 3)
    inside = np.zeros(len(points), dtype=bool)
    for obstacle in map(as_obstacle, obstacles):
        reach = bounding_radius(obstacle) + inflation
        near = ~inside & (np.linalg.norm(points - np.asarray(obstacle.center, dtype=float), axis=1) < reach)
        if near.any():
            inside[near] = signed_distance(points[near], obstacle) < inflation
    return inside
