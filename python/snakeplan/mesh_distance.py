"""The smallest link-to-mesh distance over many links, exact, in numpy and scipy (independent of
the C++ engine; ``verify`` uses it for meshes).

Each triangle lies within its circumradius r of its centroid, so for a point p whose nearest
centroid is at distance q, every triangle is at least q - R away (R the largest r) and one is at
most q + R away. A link sampled at spacing s has every point within s / 2 of a sample: its
distance to the mesh is at least (least q over its samples) - R - s / 2 and at most (that q) + R.
Only the links whose lower bound is at most the smallest upper bound (over all links) can hold the
minimum; they are measured exactly against the triangles whose centroids lie near enough to
matter (a k-d tree of centroids finds them). Links starting inside the mesh's box get the
winding-number inside test, and the inside ones are measured exactly against every triangle.
"""
from __future__ import annotations

from typing import Any, Mapping

import numpy as np

from snakeplan import shapes

# Links measured exactly per batch (all pairs with the union of their near triangles).
_BATCH = 32


def pruned_mesh_distance(a: np.ndarray, b: np.ndarray, obstacle: Mapping[str, Any]) -> np.ndarray:
    """Signed distance (..., ) from links a-b (..., 3) to a mesh obstacle as
    ``shapes.segment_signed_distance`` measures it, for every link that may hold the smallest
    value; +inf or some value above that smallest value for the others. The minimum over the
    links, and which link has it, are therefore exact."""
    from scipy.spatial import cKDTree

    shape = a.shape[:-1]
    la = shapes._local(a.reshape(-1, 3), obstacle)
    lb = shapes._local(b.reshape(-1, 3), obstacle)
    vertices = np.asarray(obstacle["vertices"], dtype=float)
    triangles = vertices[np.asarray(obstacle["triangles"], dtype=np.int64)]
    result = np.full(len(la), np.inf)
    if len(la) == 0 or len(triangles) == 0:
        return result.reshape(shape)
    centroids = triangles.mean(axis=1)
    big_r = float(np.linalg.norm(triangles - centroids[:, None, :], axis=-1).max())
    tree = cKDTree(centroids)
    lengths = np.linalg.norm(lb - la, axis=-1)
    spacing = max(big_r, 1e-9 * (1.0 + float(lengths.max())))
    samples = int(np.ceil(lengths.max() / spacing)) + 1
    k = np.linspace(0.0, 1.0, samples)
    points = la[:, None, :] + k[None, :, None] * (lb - la)[:, None, :]
    q, _ = tree.query(points.reshape(-1, 3))
    nearest = q.reshape(len(la), samples).min(axis=1)
    half_step = lengths / (2.0 * (samples - 1)) if samples > 1 else np.zeros(len(la))
    lower = nearest - big_r - half_step
    upper = nearest + big_r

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
        threshold = float(upper[outside].min())
        candidates = np.flatnonzero(outside & (lower <= threshold))
        middles = 0.5 * (la + lb)
        # A triangle within `threshold` of a link has its centroid within threshold + R of a
        # link point, so within threshold + R + |ab| / 2 of the link's midpoint.
        for start in range(0, len(candidates), _BATCH):
            batch = candidates[start:start + _BATCH]
            near = tree.query_ball_point(middles[batch], threshold + big_r + 0.5 * lengths[batch] + 1e-9)
            union = np.unique(np.concatenate([np.asarray(n, dtype=np.int64) for n in near]))
            if len(union):
                result[batch] = shapes.segment_triangles_distance(la[batch], lb[batch], triangles[union])
    return result.reshape(shape)
