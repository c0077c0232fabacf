"""Obstacles as lists of world-frame polygons, for drawing: the body itself and its envelope
(the body grown by the link radius plus the safety margin)."""
from __future__ import annotations

import numpy as np

from snakeplan.obstacle import ArrayObstacle

Polygons = list[np.ndarray]  # each (k, 3)


def _grid_quads(rings: np.ndarray) -> Polygons:
    """Quads between consecutive rings; ``rings`` is (rows, cols, 3), cols wrap around."""
    rows, cols = rings.shape[:2]
    quads = []
    for r in range(rows - 1):
        for c in range(cols):
            c2 = (c + 1) % cols
            quads.append(np.array([rings[r, c], rings[r, c2], rings[r + 1, c2], rings[r + 1, c]]))
    return quads


def _capsule_rings(radius: float, length: float, resolution: int) -> np.ndarray:
    """A sphere (length 0) or capsule along local z: latitude rings, hemispheres split apart."""
    half = max(resolution // 2, 2)
    lat = np.concatenate([np.linspace(-np.pi / 2, 0, half), np.linspace(0, np.pi / 2, half)])
    shift = np.concatenate([np.full(half, -length / 2), np.full(half, length / 2)])
    lon = np.linspace(0, 2 * np.pi, resolution, endpoint=False)
    x = radius * np.cos(lat)[:, None] * np.cos(lon)[None, :]
    y = radius * np.cos(lat)[:, None] * np.sin(lon)[None, :]
    z = np.broadcast_to(radius * np.sin(lat)[:, None] + shift[:, None], x.shape)
    return np.stack([x, y, z], axis=-1)


def _cylinder_polygons(radius: float, length: float, resolution: int) -> Polygons:
    lon = np.linspace(0, 2 * np.pi, resolution, endpoint=False)
    circle = np.stack([radius * np.cos(lon), radius * np.sin(lon), np.zeros_like(lon)], axis=1)
    bottom = circle + [0, 0, -length / 2]
    top = circle + [0, 0, length / 2]
    return _grid_quads(np.stack([bottom, top])) + [bottom, top]


def _box_polygons(half: np.ndarray) -> Polygons:
    corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * half
    faces = [(0, 1, 3, 2), (4, 5, 7, 6), (0, 1, 5, 4), (2, 3, 7, 6), (0, 2, 6, 4), (1, 3, 7, 5)]
    return [corners[list(face)] for face in faces]


def local_polygons(obstacle: ArrayObstacle, inflation: float, resolution: int) -> Polygons:
    """Polygons in the obstacle's own frame, grown by ``inflation`` (0 = the body itself).
    A grown box is drawn as the larger box (it contains the true rounded envelope); a mesh
    envelope is not drawn (returns [] when inflation > 0)."""
    kind = obstacle.type
    if kind == "sphere":
        return _grid_quads(_capsule_rings(obstacle.radius + inflation, 0.0, resolution))
    if kind == "capsule":
        return _grid_quads(_capsule_rings(obstacle.radius + inflation, obstacle.length, resolution))
    if kind == "cylinder":
        return _cylinder_polygons(obstacle.radius + inflation, obstacle.length + 2 * inflation, resolution)
    if kind == "box":
        return _box_polygons(np.asarray(obstacle.half_extents) + inflation)
    if inflation > 0:
        return []
    return [obstacle.vertices[list(tri)] for tri in obstacle.triangles]


def world_polygons(obstacle: ArrayObstacle, inflation: float = 0.0, resolution: int = 12) -> Polygons:
    rotation, center = obstacle.rotation, obstacle.center
    return [poly @ rotation.T + center for poly in local_polygons(obstacle, inflation, resolution)]
