"""snakeplan: path planning and joint commands for super-redundant snake-arm manipulators.

The names below load on first use (PEP 562), so ``import snakeplan`` is instant: the
``snakeplan`` command (snakeplan.console) installs its signal handling before numpy and the
engine load, and a Ctrl-C during start-up ends with exit 130 and one line, not a traceback.
"""

import os

TYPE_CHECKING = False  # typing.TYPE_CHECKING without importing typing (start-up time)

# libgomp reads this when _core loads it. Spinning idle workers steal the core their partner
# needs on a shared or loaded machine (measured 3-6x slower at 2 threads); a user's own setting wins.
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

_HOMES = {
    "SnakeplanError": "snakeplan._core",
    "__version__": "snakeplan._core",
    "GuidePath": "snakeplan.geometry",
    "Motion": "snakeplan.geometry",
    "bezier_arc_length": "snakeplan.geometry",
    "bezier_derivatives": "snakeplan.geometry",
    "bezier_points": "snakeplan.geometry",
    "build_guide_path": "snakeplan.geometry",
    "compute_motion": "snakeplan.geometry",
    "forward_kinematics": "snakeplan.geometry",
    "guide_path_from_polyline": "snakeplan.geometry",
    "joint_angles": "snakeplan.geometry",
    "place_arm": "snakeplan.geometry",
    "sample_curve": "snakeplan.geometry",
    "CoverageResult": "snakeplan.reach",
    "Design": "snakeplan.reach",
    "SweepResult": "snakeplan.reach",
    "coverage": "snakeplan.reach",
    "sweep": "snakeplan.reach",
    "Manipulator": "snakeplan.manipulator",
    "Obstacle": "snakeplan.obstacle",
    "Tank": "snakeplan.tank",
    "PlanResult": "snakeplan.planning",
    "Progress": "snakeplan.planning",
    "plan": "snakeplan.planning",
    "plan_from_segments": "snakeplan.planning",
    "read_plan": "snakeplan.plan_io",
    "write_plan": "snakeplan.plan_io",
    "Plan": "snakeplan.plan_view",
    "view_plan": "snakeplan.plan_view",
    "Scenario": "snakeplan.scenario",
    "ScenarioError": "snakeplan.scenario",
    "builtin_names": "snakeplan.scenario",
    "load_scenario": "snakeplan.scenario",
    "verify_plan": "snakeplan.verify",
    "Tracker": "snakeplan.tracker",
    "CollisionWorld": "snakeplan.world",
    "PathEvaluation": "snakeplan.world",
    "PathEvaluator": "snakeplan.world",
    "build_world": "snakeplan.world",
    "evaluate_path": "snakeplan.world",
    "make_evaluator": "snakeplan.world",
    "paper_obstacles": "snakeplan.world",
}

if TYPE_CHECKING:
    from snakeplan._core import SnakeplanError  # noqa: F401
    from snakeplan._core import __version__  # noqa: F401
    from snakeplan.geometry import GuidePath  # noqa: F401
    from snakeplan.geometry import Motion  # noqa: F401
    from snakeplan.geometry import bezier_arc_length  # noqa: F401
    from snakeplan.geometry import bezier_derivatives  # noqa: F401
    from snakeplan.geometry import bezier_points  # noqa: F401
    from snakeplan.geometry import build_guide_path  # noqa: F401
    from snakeplan.geometry import compute_motion  # noqa: F401
    from snakeplan.geometry import forward_kinematics  # noqa: F401
    from snakeplan.geometry import guide_path_from_polyline  # noqa: F401
    from snakeplan.geometry import joint_angles  # noqa: F401
    from snakeplan.geometry import place_arm  # noqa: F401
    from snakeplan.geometry import sample_curve  # noqa: F401
    from snakeplan.reach import CoverageResult  # noqa: F401
    from snakeplan.reach import Design  # noqa: F401
    from snakeplan.reach import SweepResult  # noqa: F401
    from snakeplan.reach import coverage  # noqa: F401
    from snakeplan.reach import sweep  # noqa: F401
    from snakeplan.manipulator import Manipulator  # noqa: F401
    from snakeplan.obstacle import Obstacle  # noqa: F401
    from snakeplan.tank import Tank  # noqa: F401
    from snakeplan.planning import PlanResult  # noqa: F401
    from snakeplan.planning import Progress  # noqa: F401
    from snakeplan.planning import plan  # noqa: F401
    from snakeplan.planning import plan_from_segments  # noqa: F401
    from snakeplan.plan_io import read_plan  # noqa: F401
    from snakeplan.plan_io import write_plan  # noqa: F401
    from snakeplan.plan_view import Plan  # noqa: F401
    from snakeplan.plan_view import view_plan  # noqa: F401
    from snakeplan.scenario import Scenario  # noqa: F401
    from snakeplan.scenario import ScenarioError  # noqa: F401
    from snakeplan.scenario import builtin_names  # noqa: F401
    from snakeplan.scenario import load_scenario  # noqa: F401
    from snakeplan.verify import verify_plan  # noqa: F401
    from snakeplan.tracker import Tracker  # noqa: F401
    from snakeplan.world import CollisionWorld  # noqa: F401
    from snakeplan.world import PathEvaluation  # noqa: F401
    from snakeplan.world import PathEvaluator  # noqa: F401
    from snakeplan.world import build_world  # noqa: F401
    from snakeplan.world import evaluate_path  # noqa: F401
    from snakeplan.world import make_evaluator  # noqa: F401
    from snakeplan.world import paper_obstacles  # noqa: F401


def __getattr__(name: str) -> object:
    from importlib import import_module

    home = _HOMES.get(name)
    if home is None and name.startswith("__"):
        raise AttributeError(f"module 'snakeplan' has no attribute {name!r}")
    if home is None:  # a submodule used as an attribute (``snakeplan.reach``), as before the names were lazy
        try:
            return import_module(f"snakeplan.{name}")
        except ModuleNotFoundError as error:
            if error.name != f"snakeplan.{name}":
                raise
            raise AttributeError(f"module 'snakeplan' has no attribute {name!r}") from None
    value = getattr(import_module(home), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_HOMES))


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
