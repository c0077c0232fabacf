"""snakeplan: path planning and joint commands for super-redundant snake-arm manipulators."""
from __future__ import annotations

import os

# libgomp reads this when _core loads it. Spinning idle workers steal the core their partner
# needs on a shared or loaded machine (measured 3-6x slower at 2 threads); a user's own setting wins.
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

from snakeplan._core import SnakeplanError, __version__  # noqa: E402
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
from snakeplan.reach import CoverageResult, Design, SweepResult, coverage, sweep
from snakeplan.manipulator import Manipulator
from snakeplan.obstacle import Obstacle
from snakeplan.tank import Tank
from snakeplan.planning import PlanResult, Progress, plan, plan_from_segments
from snakeplan.plan_io import read_plan, write_plan
from snakeplan.plan_view import Plan, view_plan
from snakeplan.scenario import Scenario, ScenarioError, builtin_names, load_scenario
from snakeplan.verify import verify_plan
from snakeplan.tracker import Tracker
from snakeplan.world import (
    CollisionWorld,
    PathEvaluation,
    PathEvaluator,
    build_world,
    evaluate_path,
    make_evaluator,
    paper_obstacles,
)

__all__ = [
    "__version__",
    "GuidePath",
    "Manipulator",
    "Motion",
    "Tracker",
    "CollisionWorld",
    "Obstacle",
    "PathEvaluation",
    "PathEvaluator",
    "Tank",
    "build_world",
    "evaluate_path",
    "make_evaluator",
    "paper_obstacles",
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
    "CoverageResult",
    "Design",
    "SweepResult",
    "coverage",
    "sweep",
    "Plan", "PlanResult", "Progress", "plan", "plan_from_segments", "read_plan", "view_plan", "write_plan",
    "Scenario", "ScenarioError", "builtin_names", "load_scenario", "verify_plan",
]
