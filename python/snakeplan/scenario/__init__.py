"""Scenarios: the model (``Scenario``), the field table, the TOML reader and the built-ins."""
from __future__ import annotations

from snakeplan.manipulator import ManipulatorSpec
from snakeplan.obstacle import ObstacleSpec, ObstaclesSpec
from snakeplan.planner_settings import INITIALIZERS, SAMPLINGS, STOP_RULES, PlannerSettings
from snakeplan.scenario.errors import ScenarioError
from snakeplan.scenario.files import BUILTIN_DIR, builtin_names, builtin_text, load_scenario
from snakeplan.scenario.model import Scenario
from snakeplan.scenario.obstacles_reader import OBSTACLE_KINDS, rotation_from_euler_deg, rotation_to_axis
from snakeplan.scenario.reader import parse_scenario
from snakeplan.tank import TankSpec
from snakeplan.targets import TargetsSpec

__all__ = ["BUILTIN_DIR", "INITIALIZERS", "ManipulatorSpec", "OBSTACLE_KINDS", "ObstacleSpec", "ObstaclesSpec",
           "PlannerSettings", "SAMPLINGS", "STOP_RULES", "Scenario", "ScenarioError", "TankSpec", "TargetsSpec",
           "builtin_names", "builtin_text", "load_scenario", "parse_scenario", "rotation_from_euler_deg",
           "rotation_to_axis"]
