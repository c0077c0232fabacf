"""Exact distance from many points to a polyline, with a spatial index instead of all pairs.

A piece's midpoint lies on the polyline, so the distance to the nearest midpoint is an upper
bound U of a point's distance; a piece closer than U has its midpoint within U + (its half
length). The few pieces much longer than the rest (the rail below the floor) are measured
against every point directly; the midpoints of the others go into a k-d tree, and only the
pieces whose midpoints are within U + (the longest half length) are measured exactly (the k
nearest come in one vectorised query; a ball query only for points with more candidates). For
points on or near the polyline (a well-formed plan) that is O(1) pieces per point, so the cost is
O(points log pieces); far points cost more but stay exact. Many long pieces of very different
lengths fall back to groups of similar length, longest first.
"""
from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from snakeplan.shapes import point_segment_distance

_MAX_GROUPS = 3
_PAIRS_PER_BATCH = 1 << 20
_NEAREST = 32
_FEW_LONG = 8


def distance_to_polyline(query: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Distance (Q,) from each of ``query`` (Q, 3) to the polyline through ``points`` (K >= 2, 3).
    Rows of ``query`` with a non-finite coordinate get NaN; ``points`` must be finite."""
    query = np.asarray(query, dtype=float).reshape(-1, 3)
    points = np.asarray(points, dtype=float).reshape(-1, 3)
    result = np.full(len(query), np.nan)
    finite = np.isfinite(query).all(axis=1)
    if len(points) < 2 or not finite.any():
        return result
    q = query[finite]
    a, b = points[:-1], points[1:]
    half = 0.5 * np.linalg.norm(b - a, axis=1)
    useful = np.flatnonzero(half > 0)
    if len(useful) == 0:  # every piece has length 0: the polyline is its vertices
        result[finite] = cKDTree(points).query(q)[0]
        return result
    # A few pieces much longer than the rest (the rail below the floor) are measured against every
    # point directly; the rest form groups of similar length (usually one).
    is_long = half > 16.0 * float(np.median(half[useful]))
    long = np.flatnonzero(is_long)
    if len(long) <= _FEW_LONG:
        best = brute_force_distance_to_polyline_pieces(q, a[long], b[long])
        groups = _length_groups(np.where(is_long, 0.0, half))
    else:
        best = cKDTree(points).query(q)[0]
        groups = _length_groups(half)
    for members in groups:
        tree = cKDTree(0.5 * (a[members] + b[members]))
        k = min(len(members), _NEAREST)
        near, index = tree.query(q, k=k)
        near, index = near.reshape(len(q), k), index.reshape(len(q), k)
        best = np.minimum(best, near[:, 0])  # a midpoint lies on the polyline: an upper bound
        radius = best + half[members].max()
        # (a distance that overflows to inf comes back with the index len(members): skip it)
        rows, cols = np.nonzero((near <= radius[:, None]) & (index < len(members)))
        _take_min(best, rows, members[index[rows, cols]], q, a, b)
        # Rows whose k nearest midpoints are all within reach may have more: ask the tree.
        more = np.flatnonzero((near[:, -1] <= radius) & np.isfinite(radius)) if k < len(members) else np.empty(0, dtype=np.int64)
        if len(more) == 0:
            continue
        counts = tree.query_ball_point(q[more], radius[more], return_length=True)
        for batch in _batches(counts):
            rows = more[batch]
            found = tree.query_ball_point(q[rows], radius[rows])
            sizes = np.fromiter((len(f) for f in found), dtype=np.int64, count=len(found))
            if sizes.sum():
                segment = members[np.concatenate([np.asarray(f, dtype=np.int64) for f in found])]
                _take_min(best, np.repeat(rows, sizes), segment, q, a, b)
    result[finite] = best
    return result


def _take_min(best: np.ndarray, owner: np.ndarray, segment: np.ndarray, q: np.ndarray, a: np.ndarray,
              b: np.ndarray) -> None:
    if len(owner):
        np.minimum.at(best, owner, point_segment_distance(q[owner], a[segment], b[segment]))


def _length_groups(half: np.ndarray) -> list[np.ndarray]:
    """Indices of the non-degenerate segments, grouped so a group's lengths are close (zero-length
    segments are vertices, already counted)."""
    useful = np.flatnonzero(half > 0)
    if len(useful) == 0:
        return []
    level = np.floor(np.log2(half[useful])).astype(np.int64)
    low, high = int(level.min()), int(level.max())
    width = max(1, -(-(high - low + 1) // _MAX_GROUPS))
    group = (level - low) // width
    # Longest pieces first: a point on a long piece (the rail) gets its exact, small distance
    # there, which keeps the search radius small in the groups of short pieces after it.
    return [useful[group == g] for g in np.unique(group)[::-1]]


def _batches(counts: np.ndarray) -> list[np.ndarray]:
    """Query rows split so each batch has at most about _PAIRS_PER_BATCH candidate pairs."""
    order = np.arange(len(counts))
    if counts.sum() <= _PAIRS_PER_BATCH:
        return [order]
    cut = np.cumsum(counts) // _PAIRS_PER_BATCH
    return [order[cut == c] for c in np.unique(cut)]


def brute_force_distance_to_polyline_pieces(query: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance (Q,) from each query point to the nearest of the pieces a-b (+inf if none)."""
    best = np.full(len(query), np.inf)
    for start in range(0, len(a), 16):
        distance = point_segment_distance(query[:, None, :], a[None, start:start + 16], b[None, start:start + 16])
        best = np.minimum(best, distance.min(axis=1))
    return best
