"""The brute-force distance from points to a polyline: the reference that
``snakeplan.polyline_distance.distance_to_polyline`` (a k-d tree of the pieces) is tested and
benchmarked against (moved here from the package: only the tests and bench_verify use it)."""
from __future__ import annotations

import numpy as np

from snakeplan.shapes import point_segment_distance


def brute_force_distance_to_polyline(query: np.ndarray, points: np.ndarray) -> np.ndarray:
    """The same distance by comparing every point with every segment (O(Q x K)): the reference
    the indexed version is tested and benchmarked against."""
    query = np.asarray(query, dtype=float).reshape(-1, 3)
    points = np.asarray(points, dtype=float).reshape(-1, 3)
    best = np.full(len(query), np.inf)
    for start in range(0, len(points) - 1, 256):
        b = points[start + 1:start + 257]
        a = points[start:start + len(b)]
        best = np.minimum(best, point_segment_distance(query[:, None, :], a[None], b[None]).min(axis=1))
    return best
