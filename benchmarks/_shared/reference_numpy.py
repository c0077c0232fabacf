"""A straightforward vectorised numpy implementation of the path evaluation (Eq. 12) for sphere
obstacles: the reference for the benchmark and a second oracle for the tests. It shares no code
with the C++ engine: Bernstein sampling, follow-the-leader placement (Eq. 3-5) by solving the
link-length quadratic on every guide segment for every pose at once, bending angles (Eq. 6),
segment-sphere clearance (Eq. 9-11 as a distance), tank/entrance containment and the feed limit.

Conventions are the engine's: rail of n*l + l below the entrance along +z, the tip at the
entrance at step 0, base rise s = base arc - l, clearance = axis distance - r - d/2 - margin.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from math import comb
from typing import Sequence

import numpy as np

BOUNDARY_VIOLATION = 1e-12  # the engine's kBoundaryViolation


@dataclass(frozen=True)
class Scene:
    centers: np.ndarray  # (N, 3) sphere centres
    radii: np.ndarray  # (N,)
    ids: np.ndarray  # (N,)
    tank_min: np.ndarray = field(default_factory=lambda: np.array([-60.0, -40.0, 0.0]))
    tank_max: np.ndarray = field(default_factory=lambda: np.array([60.0, 40.0, 30.0]))
    entrance: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 0.0]))
    entrance_diameter: float = 10.0
    wall_clearance: float = 0.0
    safety_margin: float = 1.0


def paper_scene() -> Scene:
    rows = [(30, 10), (-30, 10), (0, 10), (50, 20), (-50, 20), (0, 20)]
    centers = np.array([(x, -30.0 + 10.0 * k, z) for x, z in rows for k in range(7)], float)
    return Scene(centers, np.ones(len(centers)), np.arange(len(centers)))


def bezier(control: np.ndarray, t: np.ndarray) -> np.ndarray:
    m = len(control) - 1
    basis = np.stack([comb(m, i) * t**i * (1 - t) ** (m - i) for i in range(m + 1)], axis=1)
    return basis @ control


def guide_path(segments: Sequence[np.ndarray], num_links: int, link_length: float, portions: int):
    entrance = np.asarray(segments[0][0], float)
    rail = num_links * link_length + link_length
    pieces = [np.array([entrance - rail * np.array([0, 0, 1.0]), entrance])]
    t = np.arange(1, portions + 1) / portions
    for seg in segments:
        seg = np.asarray(seg, float)
        samples = bezier(seg, t)
        samples[-1] = seg[-1]
        pieces.append(samples)
    points = np.concatenate(pieces)
    arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    stops = np.arange(1, len(points))
    return points, arc, stops


def place_all(points: np.ndarray, arc: np.ndarray, stops: np.ndarray, num_links: int, link_length: float):
    """Joints (P, n+1, 3) and their arc positions (P, n+1) with the tip at every stop."""
    a, w = points[:-1], np.diff(points, axis=0)
    ww = np.einsum("ij,ij->i", w, w)
    seg_index = np.arange(len(a))
    poses = len(stops)
    segment = stops - 1  # the tip sits at the end of segment stop - 1
    limit = np.ones(poses)
    nxt = points[stops]
    joints = np.empty((poses, num_links + 1, 3))
    arcs = np.empty((poses, num_links + 1))
    joints[:, -1], arcs[:, -1] = nxt, arc[stops]
    rows = np.arange(poses)
    for i in range(num_links - 1, -1, -1):
        d = a[None, :, :] - nxt[:, None, :]
        half_b = np.einsum("pmk,mk->pm", d, w)
        c = np.einsum("pmk,pmk->pm", d, d) - link_length**2
        disc = half_b**2 - ww[None, :] * c
        with np.errstate(invalid="ignore", divide="ignore"):
            root = (-half_b - np.sqrt(disc)) / ww[None, :]
        upper = np.where(seg_index[None, :] == segment[:, None], limit[:, None], 1.0)
        valid = (disc >= 0) & (ww[None, :] > 0) & (seg_index[None, :] <= segment[:, None]) \
            & (root >= -1e-12) & (root <= upper + 1e-12)
        chosen = np.where(valid, seg_index[None, :], -1).max(axis=1)
        if np.any(chosen < 0):
            raise ValueError("the path behind the tip is shorter than the arm")
        f = np.clip(root[rows, chosen], 0.0, upper[rows, chosen])
        nxt = a[chosen] + f[:, None] * w[chosen]
        joints[:, i] = nxt
        arcs[:, i] = arc[chosen] + f * (arc[chosen + 1] - arc[chosen])
        segment, limit = chosen, f
    return joints, arcs


def _outside_box(p: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    return np.linalg.norm(np.maximum(np.maximum(lo - p, p - hi), 0.0), axis=-1)


def _off_axis(p: np.ndarray, origin: np.ndarray) -> np.ndarray:
    return np.linalg.norm((p - origin)[..., :2], axis=-1)  # the rail is vertical


def containment(joints: np.ndarray, scene: Scene, link_radius: float):
    """(workspace excess, entrance excess), each (P, n), >= 0."""
    a, b = joints[:, :-1], joints[:, 1:]
    floor = scene.tank_min[2]
    c = scene.wall_clearance
    lo = np.array([scene.tank_min[0] + c, scene.tank_min[1] + c, floor])
    hi = scene.tank_max - c
    allowed = 0.5 * scene.entrance_diameter - link_radius
    a_below, b_below = a[..., 2] < floor, b[..., 2] < floor
    crossing_mask = a_below != b_below
    below = np.where(a_below[..., None], a, b)
    above = np.where(a_below[..., None], b, a)
    with np.errstate(invalid="ignore", divide="ignore"):
        t = (floor - below[..., 2]) / (above[..., 2] - below[..., 2])
    crossing = below + np.nan_to_num(t)[..., None] * (above - below)
    crossing[..., 2] = floor
    both_above = ~a_below & ~b_below
    workspace = np.where(both_above, np.maximum(_outside_box(a, lo, hi), _outside_box(b, lo, hi)),
                         np.where(crossing_mask, np.maximum(_outside_box(above, lo, hi), _outside_box(crossing, lo, hi)), 0.0))
    radial_both = np.maximum(_off_axis(a, scene.entrance), _off_axis(b, scene.entrance))
    radial_cross = np.maximum.reduce([np.linalg.norm(crossing - scene.entrance, axis=-1), _off_axis(below, scene.entrance),
                                      _off_axis(crossing, scene.entrance)])
    radial = np.where(both_above, -np.inf, np.where(crossing_mask, radial_cross, radial_both))
    entrance = np.maximum(radial - allowed, 0.0)
    return workspace, entrance


def sphere_clearance(joints: np.ndarray, scene: Scene, link_radius: float, chunk: int = 256):
    """Smallest clearance and its (pose, link, obstacle index), over all links and spheres."""
    a, d = joints[:, :-1], np.diff(joints, axis=1)
    dd = np.einsum("pik,pik->pi", d, d)
    best = (np.inf, -1, -1, -1)
    inflation = link_radius + scene.safety_margin
    for start in range(0, len(scene.centers), chunk):
        c = scene.centers[start:start + chunk]
        rel = c[None, None, :, :] - a[:, :, None, :]
        k = np.clip(np.einsum("pink,pik->pin", rel, d) / dd[..., None], 0.0, 1.0)
        gap = rel - k[..., None] * d[:, :, None, :]
        clearance = np.linalg.norm(gap, axis=-1) - scene.radii[start:start + chunk] - inflation
        flat = int(np.argmin(clearance))
        if clearance.flat[flat] < best[0]:
            p, i, o = np.unravel_index(flat, clearance.shape)
            best = (float(clearance.flat[flat]), int(p), int(i), start + int(o))
    return best


def evaluate(segments: Sequence[np.ndarray], scene: Scene, num_links: int = 12, link_length: float = 9.0,
             diameter: float = 4.0, theta_max: float = np.radians(30.0), feed_limit: float = 0.0,
             portions: int = 60) -> dict:
    link_radius = 0.5 * diameter
    points, arc, stops = guide_path(segments, num_links, link_length, portions)
    joints, arcs = place_all(points, arc, stops, num_links, link_length)
    u = np.diff(joints, axis=1)
    incoming = np.concatenate([np.broadcast_to([0.0, 0.0, 1.0], (len(u), 1, 3)), u[:, :-1]], axis=1)
    theta = np.arctan2(np.linalg.norm(np.cross(incoming, u), axis=-1), np.einsum("pik,pik->pi", incoming, u))
    step, joint = np.unravel_index(int(np.argmax(theta)), theta.shape)
    workspace, entrance = containment(joints, scene, link_radius)
    clearance, c_step, c_link, c_index = sphere_clearance(joints, scene, link_radius) if len(scene.centers) else (np.inf, -1, -1, -1)
    max_base_s = float(np.max(arcs[:, 0] - link_length))
    feed = max(0.0, max_base_s - (feed_limit if feed_limit > 0 else num_links * link_length))
    max_theta = float(theta[step, joint])
    result = {
        "max_theta": max_theta, "max_theta_step": int(step), "max_theta_joint": int(joint),
        "min_clearance": clearance, "clearance_step": c_step, "clearance_link": c_link,
        "clearance_obstacle_id": int(scene.ids[c_index]) if c_index >= 0 else -1,
        "workspace_violation": float(workspace.max()), "entrance_violation": float(entrance.max()),
        "max_base_s": max_base_s, "feed_excess": feed, "num_poses": len(stops),
    }
    feasible = (max_theta < theta_max and clearance > 0 and result["workspace_violation"] == 0
                and result["entrance_violation"] == 0 and feed == 0)
    violation = (link_length * max(0.0, max_theta - theta_max) + max(0.0, -clearance) + result["workspace_violation"]
                 + result["entrance_violation"] + feed)
    if not feasible and not violation > 0:
        violation = BOUNDARY_VIOLATION * link_length
    result["feasible"] = bool(feasible)
    result["violation"] = 0.0 if feasible else violation
    return result
