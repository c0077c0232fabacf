"""Distances from points and segments to obstacle shapes, in numpy, independent of the C++
engine (used by scenario validation and by ``verify``).

An obstacle is the typed ``snakeplan.obstacle.Obstacle`` (``type``, ``center``, ``rotation``
local -> world, ``radius``, ``half_extents``, ``length`` along the local z axis, local mesh
``vertices`` and ``triangles``); the public functions also take its plan.json dict or engine
object (read by ``as_obstacle``). Signed distances are negative inside the shape.
"""
from __future__ import annotations

import numpy as np

from snakeplan.obstacle import Obstacle, ObstacleLike, as_obstacle


def rotation_of(obstacle: ObstacleLike) -> np.ndarray:
    return np.asarray(as_obstacle(obstacle).rotation, dtype=float)


def _local(points: np.ndarray, obstacle: Obstacle) -> np.ndarray:
    return (np.asarray(points, dtype=float) - np.asarray(obstacle.center, dtype=float)) @ rotation_of(obstacle)


def _box_distance(local: np.ndarray, half_extents) -> np.ndarray:
    q = np.abs(local) - np.asarray(half_extents, dtype=float)
    return np.linalg.norm(np.maximum(q, 0.0), axis=-1) + np.minimum(q.max(axis=-1), 0.0)


def point_segment_distance(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance from points (..., 3) to segments a-b (broadcast, ..., 3)."""
    w = b - a
    ww = np.einsum("...i,...i->...", w, w)
    t = np.einsum("...i,...i->...", points - a, w) / np.where(ww > 0, ww, 1.0)
    t = np.clip(np.where(ww > 0, t, 0.0), 0.0, 1.0)
    return np.linalg.norm(points - (a + t[..., None] * w), axis=-1)


def segment_segment_distance(p0: np.ndarray, p1: np.ndarray, q0: np.ndarray, q1: np.ndarray) -> np.ndarray:
    """Closest distance between segments p0-p1 and q0-q1 (broadcast over leading axes).

    The minimum of a convex function over the parameter square: the interior stationary
    point (if inside) and the four edges, each edge a clamped point-segment distance."""
    d1, d2, r = p1 - p0, q1 - q0, p0 - q0
    a = np.einsum("...i,...i->...", d1, d1)
    e = np.einsum("...i,...i->...", d2, d2)
    b = np.einsum("...i,...i->...", d1, d2)
    c = np.einsum("...i,...i->...", d1, r)
    f = np.einsum("...i,...i->...", d2, r)
    denom = a * e - b * b
    safe = np.where(denom > 1e-12 * np.maximum(a * e, 1e-300), denom, 1.0)
    s = (b * f - c * e) / safe
    t = (a * f - b * c) / safe
    interior = (denom > 1e-12 * np.maximum(a * e, 1e-300)) & (s >= 0) & (s <= 1) & (t >= 0) & (t <= 1)
    inner = np.linalg.norm(p0 + s[..., None] * d1 - q0 - t[..., None] * d2, axis=-1)
    edges = np.minimum.reduce([
        point_segment_distance(p0, q0, q1), point_segment_distance(p1, q0, q1),
        point_segment_distance(q0, p0, p1), point_segment_distance(q1, p0, p1),
    ])
    return np.where(interior, np.minimum(inner, edges), edges)


def signed_distance(points: np.ndarray, obstacle: ObstacleLike) -> np.ndarray:
    """Signed distance (k,) from points (k, 3) to the obstacle's surface."""
    obstacle = as_obstacle(obstacle)
    kind = obstacle.type
    if kind == "sphere":
        return np.linalg.norm(np.asarray(points, float) - np.asarray(obstacle.center, float), axis=-1) - obstacle.radius
    local = _local(points, obstacle)
    if kind == "box":
        return _box_distance(local, obstacle.half_extents)
    if kind == "cylinder":
        q = np.stack([np.hypot(local[:, 0], local[:, 1]) - obstacle.radius,
                      np.abs(local[:, 2]) - 0.5 * obstacle.length], axis=-1)
        return np.linalg.norm(np.maximum(q, 0.0), axis=-1) + np.minimum(q.max(axis=-1), 0.0)
    if kind == "capsule":
        half = np.array([0.0, 0.0, 0.5 * obstacle.length])
        return point_segment_distance(local, -half, half) - obstacle.radius
    if kind == "mesh":
        vertices = np.asarray(obstacle.vertices, dtype=float)
        triangles = vertices[np.asarray(obstacle.triangles, dtype=np.int64)]
        unsigned = point_triangles_distance(local, triangles)
        inside = np.abs(winding_number(local, triangles)) > 0.5
        return np.where(inside, -unsigned, unsigned)
    raise ValueError(f"unknown obstacle type '{kind}'")


def bounding_radius(obstacle: ObstacleLike) -> float:
    """Radius of a sphere about ``center`` that contains the obstacle."""
    obstacle = as_obstacle(obstacle)
    kind = obstacle.type
    if kind == "sphere":
        return float(obstacle.radius)
    if kind == "box":
        return float(np.linalg.norm(obstacle.half_extents))
    if kind == "cylinder":
        return float(np.hypot(obstacle.radius, 0.5 * obstacle.length))
    if kind == "capsule":
        return float(obstacle.radius + 0.5 * obstacle.length)
    return float(np.linalg.norm(np.asarray(obstacle.vertices, dtype=float), axis=1).max())


def point_triangles_distance(points: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Smallest distance (k,) from each point (k, 3) to a set of triangles (F, 3, 3)."""
    best = np.full(len(points), np.inf)
    for start in range(0, len(triangles), 256):
        tri = triangles[start:start + 256]
        closest = _closest_on_triangles(points[:, None, :], tri[None, :, 0], tri[None, :, 1], tri[None, :, 2])
        best = np.minimum(best, np.linalg.norm(points[:, None, :] - closest, axis=-1).min(axis=1))
    return best


def _closest_on_triangles(p, a, b, c):
    """Closest points on triangles abc to p (Ericson, Real-Time Collision Detection 5.1.5),
    vectorised with the Voronoi regions resolved from the last to the first."""
    ab, ac, ap = b - a, c - a, p - a
    d1, d2 = _dot(ab, ap), _dot(ac, ap)
    bp = p - b
    d3, d4 = _dot(ab, bp), _dot(ac, bp)
    cp = p - c
    d5, d6 = _dot(ab, cp), _dot(ac, cp)
    va = d3 * d6 - d5 * d4
    vb = d5 * d2 - d1 * d6
    vc = d1 * d4 - d3 * d2
    total = va + vb + vc
    denom = np.where(np.abs(total) > 1e-300, total, 1.0)
    v, w = vb / denom, vc / denom
    result = a + v[..., None] * ab + w[..., None] * ac  # interior
    with np.errstate(divide="ignore", invalid="ignore"):
        t_bc = (d4 - d3) / ((d4 - d3) + (d5 - d6))
        t_ac = d2 / (d2 - d6)
        t_ab = d1 / (d1 - d3)
    regions = [
        ((va <= 0) & (d4 - d3 >= 0) & (d5 - d6 >= 0), b + t_bc[..., None] * (c - b)),
        ((vb <= 0) & (d2 >= 0) & (d6 <= 0), a + t_ac[..., None] * ac),
        ((d6 >= 0) & (d5 <= d6), np.broadcast_to(c, result.shape)),
        ((vc <= 0) & (d1 >= 0) & (d3 <= 0), a + t_ab[..., None] * ab),
        ((d3 >= 0) & (d4 <= d3), np.broadcast_to(b, result.shape)),
        ((d1 <= 0) & (d2 <= 0), np.broadcast_to(a, result.shape)),
    ]
    for mask, point in regions:
        result = np.where(mask[..., None], point, result)
    return result


def _dot(u, v):
    return np.einsum("...i,...i->...", u, v)


def segment_triangles_distance(a: np.ndarray, b: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Exact smallest distance (L,) from segments a-b (L, 3) to triangles (F, 3, 3): zero if a
    segment pierces a triangle, else the least of its ends to the triangle and its distance to
    the triangle's three edges."""
    best = np.full(len(a), np.inf)
    for start in range(0, len(triangles), 128):
        tri = triangles[start:start + 128]
        p0, p1, p2 = tri[None, :, 0], tri[None, :, 1], tri[None, :, 2]
        sa, sb = a[:, None, :], b[:, None, :]
        ends = np.minimum(np.linalg.norm(sa - _closest_on_triangles(sa, p0, p1, p2), axis=-1),
                          np.linalg.norm(sb - _closest_on_triangles(sb, p0, p1, p2), axis=-1))
        edges = np.minimum.reduce([segment_segment_distance(sa, sb, p0, p1), segment_segment_distance(sa, sb, p1, p2),
                                   segment_segment_distance(sa, sb, p2, p0)])
        distance = np.minimum(ends, edges)
        distance = np.where(_segment_pierces(sa, sb, p0, p1, p2), 0.0, distance)
        best = np.minimum(best, distance.min(axis=1))
    return best


def _segment_pierces(a, b, p0, p1, p2):
    """Moller-Trumbore on the segment a-b (t in [0, 1])."""
    direction = b - a
    e1, e2 = p1 - p0, p2 - p0
    h = np.cross(direction, e2)
    det = _dot(e1, h)
    ok = np.abs(det) > 1e-14
    inv = 1.0 / np.where(ok, det, 1.0)
    s = a - p0
    u = _dot(s, h) * inv
    q = np.cross(s, e1)
    v = _dot(direction, q) * inv
    t = _dot(e2, q) * inv
    return ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t >= 0) & (t <= 1)


def box_triangles(half_extents) -> tuple[np.ndarray, np.ndarray]:
    """The 8 corners and 12 triangles of a box centred on the origin."""
    h = np.asarray(half_extents, dtype=float)
    vertices = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=float) * h
    triangles = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                          [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])
    return vertices, triangles


def segment_signed_distance(a: np.ndarray, b: np.ndarray, obstacle: ObstacleLike) -> np.ndarray:
    """Exact distance (L,) from segments a-b (L, 3) to a box or a closed mesh, negative when the
    segment lies inside (then minus its distance to the surface)."""
    obstacle = as_obstacle(obstacle)
    local_a, local_b = _local(a, obstacle), _local(b, obstacle)
    if obstacle.type == "box":
        vertices, triangles = box_triangles(obstacle.half_extents)
        inside = _box_distance(local_a, obstacle.half_extents) < 0
    else:
        vertices = np.asarray(obstacle.vertices, dtype=float)
        triangles = np.asarray(obstacle.triangles, dtype=np.int64)
        inside = np.abs(winding_number(local_a, vertices[triangles])) > 0.5
    distance = segment_triangles_distance(local_a, local_b, vertices[triangles])
    return np.where(inside, -distance, distance)


def winding_number(points: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Generalised winding number (k,) of a closed triangle mesh about each point: about 1
    inside, 0 outside (van Oosterom-Strackee solid angles)."""
    total = np.zeros(len(points))
    for start in range(0, len(triangles), 256):
        tri = triangles[start:start + 256]
        a = tri[None, :, 0] - points[:, None, :]
        b = tri[None, :, 1] - points[:, None, :]
        c = tri[None, :, 2] - points[:, None, :]
        la, lb, lc = (np.linalg.norm(x, axis=-1) for x in (a, b, c))
        numerator = _dot(a, np.cross(b, c))
        denominator = la * lb * lc + _dot(a, b) * lc + _dot(b, c) * la + _dot(c, a) * lb
        total += 2.0 * np.arctan2(numerator, denominator).sum(axis=1)
    return total / (4.0 * np.pi)
