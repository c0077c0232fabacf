"""Distances from many links to many spheres at once, exact, in numpy and scipy (independent of
the C++ engine; ``verify`` uses it for the spheres of a scene).

The distance from a link a-b to a sphere (c, r) is |c - (a + t (b - a))| - r with t the
projection of c on the link clamped to [0, 1] (the closed form of ``shapes.point_segment_distance``).
``sphere_distances`` evaluates it for every link and sphere, in chunks of at most _PAIRS pairs.
``nearest_sphere_pairs`` measures only the pairs that may hold the smallest value: a link's
midpoint m lies on it, so |m - c| - r bounds that pair from above and |m - c| - (half length) - r
from below; with G the smallest upper bound over all pairs, only pairs with |m - c| <= G + r +
(longest half link) can reach G, and a k-d tree of the midpoints finds them.
"""
from __future__ import annotations

import numpy as np

_PAIRS = 1 << 14  # link-sphere pairs per chunk (each pair holds a few 3-vectors)


def _pair_distance(a: np.ndarray, b: np.ndarray, centers: np.ndarray, radii: np.ndarray) -> np.ndarray:
    """Distance (L, S) of links a-b (L, 3) to spheres (S, 3), (S,): the clamped projection."""
    w = b - a
    ww = np.einsum("li,li->l", w, w)
    offset = centers[None, :, :] - a[:, None, :]  # c - a
    t = np.einsum("lsi,li->ls", offset, w) / np.where(ww > 0, ww, 1.0)[:, None]
    t = np.clip(np.where(ww[:, None] > 0, t, 0.0), 0.0, 1.0)
    gap = offset - t[..., None] * w[:, None, :]
    return np.sqrt(np.einsum("lsi,lsi->ls", gap, gap)) - radii[None, :]


def sphere_distances(a: np.ndarray, b: np.ndarray, centers: np.ndarray, radii: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For links a-b (..., 3): the smallest distance to any sphere (..., ) and which sphere has it
    (..., index into ``centers``; the first on a tie). Every pair is measured."""
    shape = a.shape[:-1]
    a, b = a.reshape(-1, 3), b.reshape(-1, 3)
    centers, radii = np.asarray(centers, dtype=float).reshape(-1, 3), np.asarray(radii, dtype=float).reshape(-1)
    best, which = np.full(len(a), np.inf), np.full(len(a), -1, dtype=np.int64)
    if len(centers) == 0:
        return best.reshape(shape), which.reshape(shape)
    rows = max(1, _PAIRS // len(centers))
    for start in range(0, len(a), rows):
        stop = min(start + rows, len(a))
        distance = _pair_distance(a[start:stop], b[start:stop], centers, radii)
        which[start:stop] = np.argmin(distance, axis=1)
        best[start:stop] = distance[np.arange(stop - start), which[start:stop]]
    return best.reshape(shape), which.reshape(shape)


def nearest_sphere_pairs(a: np.ndarray, b: np.ndarray, centers: np.ndarray, radii: np.ndarray,
                         tree=None) -> tuple[np.ndarray, np.ndarray]:
    """As ``sphere_distances`` for the links that may hold the smallest distance over all links
    and spheres, +inf (and -1) for the others: the minimum and where it is are exact. ``tree``: a
    cKDTree of the link midpoints (flattened) to find the near pairs with (without one, and with
    few pairs, every midpoint-centre distance is computed instead)."""
    from scipy.spatial import cKDTree

    shape = a.shape[:-1]
    a, b = a.reshape(-1, 3), b.reshape(-1, 3)
    centers, radii = np.asarray(centers, dtype=float).reshape(-1, 3), np.asarray(radii, dtype=float).reshape(-1)
    best, which = np.full(len(a), np.inf), np.full(len(a), -1, dtype=np.int64)
    if len(centers) == 0 or len(a) == 0:
        return best.reshape(shape), which.reshape(shape)
    longest_half = 0.5 * float(np.sqrt(np.einsum("li,li->l", b - a, b - a)).max())
    if tree is None and len(a) * len(centers) <= _PAIRS * 16:  # few pairs: every midpoint distance
        from scipy.spatial.distance import cdist

        apart = cdist(0.5 * (a + b), centers)
        nearest = apart.min(axis=0)
        bound = float((nearest - radii).min())  # some link's midpoint is this close: an upper bound
        reach = (bound + radii + longest_half) * (1 + 1e-12) + 1e-12
        near = np.flatnonzero(nearest <= reach)  # the spheres with a link near enough
        links, column = np.nonzero(apart[:, near] <= reach[near][None, :])
        spheres = near[column]
    else:
        tree = tree if tree is not None else cKDTree(0.5 * (a + b))
        nearest, _ = tree.query(centers)
        bound = float((nearest - radii).min())
        reach = bound + radii + longest_half
        near = np.flatnonzero(nearest <= reach * (1 + 1e-12) + 1e-12)
        found = tree.query_ball_point(centers[near], reach[near] * (1 + 1e-12) + 1e-12)
        sizes = np.fromiter((len(f) for f in found), dtype=np.int64, count=len(found))
        if sizes.sum() == 0:
            return best.reshape(shape), which.reshape(shape)
        links = np.concatenate([np.asarray(f, dtype=np.int64) for f in found])
        spheres = np.repeat(near, sizes)
    w = b[links] - a[links]
    ww = np.einsum("pi,pi->p", w, w)
    offset = centers[spheres] - a[links]
    t = np.einsum("pi,pi->p", offset, w) / np.where(ww > 0, ww, 1.0)
    t = np.clip(np.where(ww > 0, t, 0.0), 0.0, 1.0)
    gap = offset - t[:, None] * w
    distance = np.sqrt(np.einsum("pi,pi->p", gap, gap)) - radii[spheres]
    order = np.lexsort((spheres, distance, links))  # per link: smallest distance first, then lowest sphere
    first = order[np.r_[True, links[order][1:] != links[order][:-1]]]
    best[links[first]], which[links[first]] = distance[first], spheres[first]
    return best.reshape(shape), which.reshape(shape)
