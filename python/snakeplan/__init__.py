"""snakeplan: path planning and joint commands for super-redundant snake-arm manipulators."""
from __future__ import annotations

from snakeplan._core import __version__
from snakeplan.geometry import (
    GuidePath,
    Motion,
    bezier_arc_length,
    bezier_derivatives,
    bezier_points,
    build_guide_path,
    compute_motion,
    forward_kinematics,
    guide_path_from_polyline,
    joint_angles,
    place_arm,
    sample_curve,
)
from snakeplan.manipulator import Manipulator

__all__ = [
    "__version__",
    "GuidePath",
    "Manipulator",
    "Motion",
    "bezier_arc_length",
    "bezier_derivatives",
    "bezier_points",
    "build_guide_path",
    "compute_motion",
    "forward_kinematics",
    "guide_path_from_polyline",
    "joint_angles",
    "place_arm",
    "sample_curve",
]
