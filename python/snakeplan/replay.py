"""Follow-the-leader replay in numpy, written independently of the C++ engine: the arm placed
on a guide polyline at any tip arc position, and the joint commands derived from the joint
positions. ``verify`` re-checks plans with it and ``export`` resamples trajectories in time.

Conventions match the engine: joints base first (n + 1), theta_0 between the rail and link 1,
roll angles measured from the rail frame (x = world x made orthogonal to the rail).
"""
from __future__ import annotations

import math

import numpy as np


def cumulative_arc(points: np.ndarray) -> np.ndarray:
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])


def point_at_arc(points: np.ndarray, arc: np.ndarray, s: float) -> tuple[int, float, np.ndarray]:
    """(segment j, fraction f, point) of arc position s (clamped); points[j] -> points[j+1]."""
    s = min(max(s, 0.0), arc[-1])
    j = int(np.searchsorted(arc, s, side="right")) - 1
    j = min(max(j, 0), len(points) - 2)
    length = arc[j + 1] - arc[j]
    f = (s - arc[j]) / length if length > 0 else 1.0
    f = min(max(f, 0.0), 1.0)
    return j, f, points[j] + f * (points[j + 1] - points[j])


def place_arm(points: np.ndarray, arc: np.ndarray, tip_arc: float, num_links: int, link_length: float) -> tuple[np.ndarray, float]:
    """Joints (n + 1, 3) with the tip at ``tip_arc``, each joint the first point behind the next
    one along the polyline at one link length; also the base's arc position.
    Raises ValueError if the polyline behind the tip is too short."""
    j, limit, tip = point_at_arc(points, arc, tip_arc)
    joints = np.empty((num_links + 1, 3))
    joints[num_links] = tip
    current = tip
    base_arc = 0.0
    for i in range(num_links - 1, -1, -1):
        while True:
            if j < 0:
                raise ValueError("the polyline behind the tip is shorter than the arm")
            a, w = points[j], points[j + 1] - points[j]
            ww = float(w @ w)
            root = None
            if ww > 0:
                d = a - current
                half_b, c = float(w @ d), float(d @ d) - link_length ** 2
                disc = half_b * half_b - ww * c
                if disc >= 0:
                    # Largest f <= limit with |a + f w - current| = l: the point furthest along
                    # this piece that is still behind `current`.
                    candidates = [(-half_b - math.sqrt(disc)) / ww, (-half_b + math.sqrt(disc)) / ww]
                    valid = [f for f in candidates if -1e-12 <= f <= limit + 1e-12]
                    if valid:
                        root = min(max(max(valid), 0.0), limit)
            if root is not None:
                current = a + root * w
                joints[i] = current
                limit = root
                base_arc = arc[j] + root * (arc[j + 1] - arc[j])
                break
            j -= 1
            limit = 1.0
    return joints, base_arc


def rail_frame(rail_direction: np.ndarray) -> np.ndarray:
    z = np.asarray(rail_direction, dtype=float)
    z = z / np.linalg.norm(z)
    x = np.array([1.0, 0.0, 0.0]) - z[0] * z
    if np.linalg.norm(x) < 1e-6:
        x = np.array([0.0, 1.0, 0.0]) - z[1] * z
    x /= np.linalg.norm(x)
    return np.stack([x, np.cross(z, x), z], axis=1)


def joint_angles(joints: np.ndarray, rail_direction=(0.0, 0.0, 1.0)) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(theta, phi_relative, phi_azimuth), each (P, n) in radians, for joints (P, n + 1, 3)."""
    joints = np.asarray(joints, dtype=float)
    poses, n = joints.shape[0], joints.shape[1] - 1
    directions = np.diff(joints, axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):  # a zero-length link has no direction: NaN
        directions /= np.linalg.norm(directions, axis=-1, keepdims=True)  # angles, which fail every check
    frame = np.broadcast_to(rail_frame(np.asarray(rail_direction, float)), (poses, 3, 3)).copy()
    theta = np.empty((poses, n))
    roll = np.empty((poses, n))
    for i in range(n):
        u = directions[:, i]
        local = np.einsum("pji,pj->pi", frame, u)  # frame^T u
        lateral = np.hypot(local[:, 0], local[:, 1])
        bend = np.arctan2(lateral, local[:, 2])
        roll[:, i] = np.where(lateral > 1e-14, np.arctan2(local[:, 1], local[:, 0]), 0.0)
        theta[:, i] = bend
        frame = frame @ axis_rotation(2, roll[:, i]) @ axis_rotation(1, bend)
    azimuth = np.arctan2(directions[..., 1], directions[..., 0])
    return theta, roll, azimuth


def bend_angles(joints: np.ndarray, rail_direction=(0.0, 0.0, 1.0)) -> np.ndarray:
    """theta (P, n) in radians for joints (P, n + 1, 3) as ``joint_angles`` gives it, without
    the roll frames: joint i bends link i + 1 away from link i's direction (the rail's for i =
    0), and the angle between two unit vectors u, v is atan2(|u x v|, u . v)."""
    joints = np.asarray(joints, dtype=float)
    directions = np.diff(joints, axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):  # a zero-length link has no direction: NaN
        directions /= np.linalg.norm(directions, axis=-1, keepdims=True)
    rail = np.asarray(rail_direction, dtype=float)
    before = np.concatenate([np.broadcast_to(rail / np.linalg.norm(rail), (len(joints), 1, 3)), directions[:, :-1]], axis=1)
    cross = np.cross(before, directions)
    return np.arctan2(np.sqrt(np.einsum("pni,pni->pn", cross, cross)), np.einsum("pni,pni->pn", before, directions))


def axis_rotation(axis: int, angle: np.ndarray) -> np.ndarray:
    """(..., 3, 3) rotations about the x (0), y (1) or z (2) axis."""
    c, s = np.cos(angle), np.sin(angle)
    r = np.zeros(np.shape(angle) + (3, 3))
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    r[..., axis, axis] = 1.0
    r[..., i, i], r[..., j, j], r[..., i, j], r[..., j, i] = c, c, -s, s
    return r


def tip_arcs(arc: np.ndarray, stops: np.ndarray, substeps: int) -> np.ndarray:
    """Tip arc positions at every stop and ``substeps - 1`` evenly spaced positions between
    consecutive stops ((T - 1) * substeps + 1 values)."""
    at_stops = arc[np.asarray(stops, dtype=int)]
    if len(at_stops) == 1 or substeps <= 1:
        return at_stops
    fractions = np.arange(substeps) / substeps
    inner = at_stops[:-1, None] + fractions[None, :] * np.diff(at_stops)[:, None]
    return np.concatenate([inner.reshape(-1), at_stops[-1:]])


def replay(points: np.ndarray, tips: np.ndarray, num_links: int, link_length: float) -> tuple[np.ndarray, np.ndarray]:
    """Joints (P, n + 1, 3) and base arc positions (P,) for tip arc positions ``tips`` (P,):
    ``place_arm`` for every pose at once (the same steps, vectorised over the poses), so the
    cost is O(P x n) numpy element operations. Raises ValueError as ``place_arm`` does."""
    points = np.asarray(points, dtype=float)
    arc = cumulative_arc(points)
    tips = np.clip(np.asarray(tips, dtype=float).reshape(-1), 0.0, arc[-1])
    poses = len(tips)
    j = np.clip(np.searchsorted(arc, tips, side="right") - 1, 0, len(points) - 2)
    length = arc[j + 1] - arc[j]
    limit = np.clip(np.where(length > 0, (tips - arc[j]) / np.where(length > 0, length, 1.0), 1.0), 0.0, 1.0)
    current = points[j] + limit[:, None] * (points[j + 1] - points[j])
    joints = np.empty((poses, num_links + 1, 3))
    joints[:, num_links] = current
    bases = np.zeros(poses)
    square = float(link_length) ** 2
    current_arc = tips.copy()
    pieces = points[1:] - points[:-1]  # piece k runs from points[k] along pieces[k]
    piece_squares = np.einsum("ki,ki->k", pieces, pieces)
    for i in range(num_links - 1, -1, -1):
        # The joint is at chord distance l behind `current`, so at arc distance >= l: pieces
        # wholly within arc l of it hold no root and are skipped (one piece of slack for rounding).
        jump = np.searchsorted(arc, current_arc - link_length, side="right")
        skip = jump < j
        j[skip], limit[skip] = jump[skip], 1.0
        open_ = np.arange(poses)
        while len(open_):
            if (j[open_] < 0).any():
                raise ValueError("the polyline behind the tip is shorter than the arm")
            js = j[open_]
            a, w, ww = points[js], pieces[js], piece_squares[js]
            d = a - current[open_]
            half_b = np.einsum("pi,pi->p", w, d)
            disc = half_b * half_b - ww * (np.einsum("pi,pi->p", d, d) - square)
            usable = (ww > 0) & (disc >= 0)
            root_disc = np.sqrt(np.where(usable, disc, 0.0))
            safe = np.where(usable, ww, 1.0)
            lim = limit[open_]
            low, high = (-half_b - root_disc) / safe, (-half_b + root_disc) / safe
            low_ok = usable & (low >= -1e-12) & (low <= lim + 1e-12)
            high_ok = usable & (high >= -1e-12) & (high <= lim + 1e-12)
            found = low_ok | high_ok
            root = np.clip(np.where(high_ok, high, low), 0.0, lim)
            hit = open_[found]
            r = root[found]
            current[hit] = a[found] + r[:, None] * w[found]
            joints[hit, i] = current[hit]
            limit[hit] = r
            bases[hit] = arc[js[found]] + r * (arc[js[found] + 1] - arc[js[found]])
            current_arc[hit] = bases[hit]
            miss = open_[~found]
            j[miss] -= 1
            limit[miss] = 1.0
            open_ = miss
    return joints, bases
