"""Bezier curves, guide path, follow-the-leader placement, joint commands and forward
kinematics: thin numpy wrappers over the C++ engine.

Shapes: control points ``(m+1, 3)``; a chain ``(S, m+1, 3)`` or a list of ``(m_k+1, 3)``;
joints ``(T, n+1, 3)`` base first; angles ``(T, n)`` in radians.
"""
from __future__ import annotations

from typing import Sequence, Union

import numpy as np
from numpy.typing import ArrayLike

from snakeplan import _core
from snakeplan.engine_defaults import MAX_SPACING, PORTIONS_PER_SEGMENT, SAMPLING
from snakeplan.manipulator import Manipulator

GuidePath = _core.GuidePath
Motion = _core.Motion
Segments = Union[ArrayLike, Sequence[ArrayLike]]


def _points(array: ArrayLike, name: str) -> np.ndarray:
    out = np.asarray(array, dtype=float)
    if out.ndim != 2 or out.shape[1] != 3:
        raise ValueError(f"{name} must have shape (k, 3), got {out.shape}")
    return out


def bezier_points(control_points: ArrayLike, t: ArrayLike) -> np.ndarray:
    """B(t) (Eq. 1-2) at parameters ``t`` (k,) -> (k, 3)."""
    return _core.bezier_points(_points(control_points, "control_points"), np.atleast_1d(np.asarray(t, float)))


def bezier_derivatives(control_points: ArrayLike, t: ArrayLike) -> np.ndarray:
    """B'(t) (Eq. 14) at parameters ``t`` (k,) -> (k, 3)."""
    return _core.bezier_derivatives(_points(control_points, "control_points"), np.atleast_1d(np.asarray(t, float)))


def bezier_arc_length(control_points: ArrayLike, t0: float = 0.0, t1: float = 1.0) -> float:
    return _core.bezier_arc_length(_points(control_points, "control_points"), t0, t1)


def sample_curve(control_points: ArrayLike, portions: int = PORTIONS_PER_SEGMENT, sampling: str = SAMPLING) -> np.ndarray:
    """``portions + 1`` points, uniform in t (the paper) or in arc length (``"arc_length"``)."""
    return _core.sample_curve(_points(control_points, "control_points"), portions, sampling)


def as_segments(segments: Segments):
    """One segment (m+1, 3), a chain (S, m+1, 3), or a list of segments of different orders."""
    try:
        array = np.asarray(segments, dtype=float)
    except ValueError:  # ragged: segments of different orders
        return [_points(s, f"segments[{k}]") for k, s in enumerate(segments)]
    if array.ndim in (2, 3) and array.shape[-1] == 3:
        return array
    raise ValueError(f"segments must have shape (k, 3) for one segment or (S, k, 3) for a chain, got {array.shape}")


def build_guide_path(segments: Segments, manipulator: Manipulator, portions_per_segment: int = PORTIONS_PER_SEGMENT,
                     sampling: str = SAMPLING, max_spacing: float = MAX_SPACING) -> GuidePath:
    """The rail below the entrance followed by the sampled chain; ``stops[k]`` is the tip's
    point index at step k."""
    guide = _core.GuideOptions(portions_per_segment, sampling, max_spacing)
    return _core.build_guide_path(as_segments(segments), manipulator.to_core(), guide)


def guide_path_from_polyline(points: ArrayLike) -> GuidePath:
    return _core.guide_path_from_polyline(_points(points, "points"))


def compute_motion(path: GuidePath, manipulator: Manipulator, period: float = 1.0) -> Motion:
    """Places the arm at every stop; joints (T, n+1, 3), theta/phi (T, n), base_s (T,)."""
    return _core.compute_motion(path, manipulator.to_core(), period)


def place_arm(path: GuidePath, tip_arc: float, manipulator: Manipulator) -> np.ndarray:
    """Joint positions (n+1, 3) with the tip at arc position ``tip_arc`` of the guide path."""
    return _core.place_arm(path, tip_arc, manipulator.num_links, manipulator.link_length)


def joint_angles(joints: ArrayLike, rail_direction: ArrayLike = (0.0, 0.0, 1.0)):
    """(theta, phi_relative, phi_azimuth), each (n,), radians, from joints (n+1, 3)."""
    return _core.joint_angles(_points(joints, "joints"), np.asarray(rail_direction, float))


def forward_kinematics(base_s: float, theta: ArrayLike, phi_relative: ArrayLike, link_length: float,
                       base_rest: ArrayLike, rail_direction: ArrayLike = (0.0, 0.0, 1.0)) -> np.ndarray:
    """Joint positions (n+1, 3) from base rise s, bends theta (n,) and relative rolls (n,)."""
    return _core.forward_kinematics(base_s, np.asarray(theta, float), np.asarray(phi_relative, float),
                                    link_length, np.asarray(base_rest, float), np.asarray(rail_direction, float))
