"""The smallest link-to-mesh distance over many links, exact, in numpy and scipy (independent of
the C++ engine; ``verify`` uses it for meshes).

The triangles are sampled so that every point of the surface is within a cover radius c of a
sample (a barycentric grid per triangle). For a point p whose nearest sample is at distance q,
the surface is at least q - c and at most q away. A link sampled at spacing s has every point
within s / 2 of a sample: its distance to the mesh is at least (least q over its samples) - c -
s / 2 and at most that q.
Only the links whose lower bound is at most the smallest exact value so far can hold the minimum:
they are measured best first (increasing lower bound), each exactly against the triangles whose
circumscribed sphere comes near enough to matter (a k-d tree of the centroids finds them), until
the next lower bound exceeds the best exact value. Links starting inside the mesh's box get the
winding-number inside test, and the inside ones are measured exactly against every triangle.
"""
from __future__ import annotations

import numpy as np

from snakeplan import shapes
from snakeplan.obstacle import ObstacleLike, as_obstacle

# Largest distance (cm) between two neighbouring samples of a triangle's surface.
_SAMPLE_SPACING = 1.5


def _surface_samples(triangles: np.ndarray, spacing: float) -> tuple[np.ndarray, np.ndarray, float]:
    """Points on the triangles (S, 3), the triangle each lies on (S,), and a cover radius: every
    point of triangle t is within it of a sample of t. Triangle t gets the barycentric grid
    (i / m, j / m) with m = ceil(longest edge / spacing): each point lies in a sub-triangle whose
    edges are at most longest / m, so within that of the sub-triangle's corners."""
    edges = np.linalg.norm(triangles - np.roll(triangles, 1, axis=1), axis=-1).max(axis=1)
    m = np.maximum(1, np.ceil(edges / spacing)).astype(np.int64)
    points, owners = [], []
    for level in np.unique(m):
        chosen = np.flatnonzero(m == level)
        i, j = np.meshgrid(np.arange(level + 1), np.arange(level + 1), indexing="ij")
        keep = i + j <= level
        u, v = i[keep] / level, j[keep] / level
        t = triangles[chosen]
        grid = t[:, None, 0] + u[None, :, None] * (t[:, None, 1] - t[:, None, 0]) + v[None, :, None] * (t[:, None, 2] - t[:, None, 0])
        points.append(grid.reshape(-1, 3))
        owners.append(np.repeat(chosen, len(u)))
    cover = float((edges / m).max()) * (1.0 + 1e-9) + 1e-12
    return np.concatenate(points), np.concatenate(owners), cover


def pruned_mesh_distance(a: np.ndarray, b: np.ndarray, obstacle: ObstacleLike) -> np.ndarray:
    """Signed distance (..., ) from links a-b (..., 3) to a mesh obstacle as
    ``shapes.segment_signed_distance`` measures it, for every link that may hold the smallest
    value; +inf or some value above that smallest value for the others. The minimum over the
    links, and which link has it, are therefore exact."""
    from scipy.spatial import cKDTree

    obstacle = as_obstacle(obstacle)
    shape = a.shape[:-1]
    la = shapes._local(a.reshape(-1, 3), obstacle)
    lb = shapes._local(b.reshape(-1, 3), obstacle)
    vertices = np.asarray(obstacle.vertices, dtype=float).reshape(-1, 3)
    triangles = vertices[np.asarray(obstacle.triangles, dtype=np.int64).reshape(-1, 3)]
    result = np.full(len(la), np.inf)
    if len(la) == 0 or len(triangles) == 0:
        return result.reshape(shape)
    samples_at, owner, cover = _surface_samples(triangles, _SAMPLE_SPACING)
    tree = cKDTree(samples_at)
    lengths = np.linalg.norm(lb - la, axis=-1)
    per_link = int(np.ceil(lengths.max() / cover)) + 1
    k = np.linspace(0.0, 1.0, per_link)
    points = la[:, None, :] + k[None, :, None] * (lb - la)[:, None, :]
    q, _ = tree.query(points.reshape(-1, 3))
    nearest = q.reshape(len(la), per_link).min(axis=1)
    half_step = lengths / (2.0 * (per_link - 1)) if per_link > 1 else np.zeros(len(la))
    lower = nearest - cover - half_step
    upper = nearest  # a sample is a point of the surface

    # Inside (the winding number at the link's start, as shapes has it): only a start in the
    # mesh's box can be.
    lo, hi = vertices.min(axis=0), vertices.max(axis=0)
    maybe_inside = np.all((la > lo) & (la < hi), axis=1)
    inside = np.zeros(len(la), dtype=bool)
    if maybe_inside.any():
        inside[maybe_inside] = np.abs(shapes.winding_number(la[maybe_inside], triangles)) > 0.5
    for index in np.flatnonzero(inside):  # collisions: exact against every triangle
        result[index] = -shapes.segment_triangles_distance(la[index:index + 1], lb[index:index + 1], triangles)[0]

    outside = ~inside
    if outside.any():
        # Best first: in increasing lower bound, each link measured exactly against the triangles
        # that can be within `best` of it, until the next lower bound exceeds the best exact value.
        # A triangle within best of a link point is within best + its circumradius of its centroid
        # so within best + radius + |ab| / 2 of the link's midpoint: a ball query of the centroids
        # finds them all; those whose circumsphere is not nearer the link than best are dropped.
        centroids = triangles.mean(axis=1)
        radii = np.linalg.norm(triangles - centroids[:, None, :], axis=-1).max(axis=1) * (1.0 + 1e-9) + 1e-12
        by_centroid = cKDTree(centroids)
        widest = float(radii.max())
        middles = 0.5 * (la + lb)
        best = float(upper[outside].min())
        order = np.flatnonzero(outside)
        order = order[np.argsort(lower[order], kind="stable")]
        for index in order:
            if lower[index] > best:
                break
            near = np.asarray(by_centroid.query_ball_point(middles[index], best + widest + 0.5 * lengths[index] + 1e-9,
                                                           return_sorted=False), dtype=np.int64)
            if not len(near):
                continue
            spheres = shapes.point_segment_distance(centroids[near], la[index], lb[index]) - radii[near]
            near = np.sort(near[spheres <= best + 1e-9])
            if len(near):
                result[index] = shapes.segment_triangles_distance(la[index:index + 1], lb[index:index + 1],
                                                                  triangles[near])[0]
                best = min(best, float(result[index]))
    return result.reshape(shape)
