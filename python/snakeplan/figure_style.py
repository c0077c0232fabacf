"""Colours and sizes shared by every figure (constants only)."""
from __future__ import annotations

DPI = 100
PATH_COLOR = "tab:green"
INITIAL_PATH_COLOR = "0.45"
ARM_COLOR = "tab:red"
ARM_INSTANT_CMAP = "plasma"
OBSTACLE_COLOR = "firebrick"
ENVELOPE_COLOR = "0.35"
ENVELOPE_ALPHA = 0.13
TARGET_COLOR = "magenta"
HOLE_COLOR = "tab:blue"
TANK_COLOR = "0.2"
LIMIT_COLOR = "crimson"
JOINT_CMAP = "viridis"
CLOSEST_COLOR = "darkorange"
