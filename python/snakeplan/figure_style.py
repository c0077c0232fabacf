"""Colours and sizes shared by every figure (constants only)."""
from __future__ import annotations

DPI = 100
PATH_COLOR = "tab:green"
INITIAL_PATH_COLOR = "0.45"
ARM_COLOR = "#1a237e"  # deep indigo: never the obstacles' red
# the arm at its critical instants: none of them is the obstacles' red
CRITICAL_COLORS = {"max-theta": "#5e35b1", "min-clearance": "#ef6c00", "target": "#00838f"}
TARGET_ARM_COLORS = ("#00838f", "#0277bd", "#6d4c41", "#37474f")  # target 1, 2, ... (cycled)
OBSTACLE_COLOR = "firebrick"
ENVELOPE_COLOR = "0.35"
ENVELOPE_ALPHA = 0.13
TARGET_COLOR = "magenta"
HOLE_COLOR = "tab:blue"
TANK_COLOR = "0.2"
LIMIT_COLOR = "crimson"
JOINT_CMAP = "viridis"
CLOSEST_COLOR = "#ef6c00"  # the same orange as the arm at the smallest clearance

# the same colours as hex, for the interactive (plotly) view
PATH_COLOR_HEX = "#2ca02c"
INITIAL_PATH_COLOR_HEX = "#737373"
ARM_COLOR_HEX = ARM_COLOR
OBSTACLE_COLOR_HEX = "#b22222"
ENVELOPE_COLOR_HEX = "#595959"
TARGET_COLOR_HEX = "#ff00ff"
HOLE_COLOR_HEX = "#1f77b4"
TANK_COLOR_HEX = "#333333"
