"""A scenario: the arm, the tank, the obstacles, the targets and the planner settings."""
from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any, Mapping

from snakeplan.limits import MotionLimits
from snakeplan.manipulator import Manipulator
from snakeplan.obstacle import Obstacle, Obstacles
from snakeplan.planner_settings import PlannerSettings
from snakeplan.override_values import size_errors
from snakeplan.plain_values import plain
from snakeplan.scenario.errors import ScenarioError
from snakeplan.scenario.fields import read_overrides
from snakeplan.tank import Tank
from snakeplan.targets import Targets


@dataclass(frozen=True)
class Scenario:
    name: str
    description: str = ""
    units: str = "cm"
    manipulator: Manipulator = Manipulator()
    tank: Tank = Tank()
    obstacles: Obstacles = Obstacles()
    targets: Targets = Targets()
    planner: PlannerSettings = PlannerSettings()
    limits: MotionLimits = MotionLimits()
    source: str = "<memory>"

    def with_overrides(self, **overrides: Any) -> "Scenario":
        """A copy with planner settings (``swarm_size=...``) or manipulator fields
        (``theta_max_deg=...``, ``num_links=...``) replaced, checked by the scenario file's
        field table (so a value a file may not hold is rejected here too)."""
        problems: list[tuple[str, str]] = []
        sections = read_overrides({k: plain(v) for k, v in overrides.items()}, problems)
        if problems:
            raise ScenarioError(self.source, problems)
        planner = replace(self.planner, **sections["planner"])
        manipulator = replace(self.manipulator, **sections["manipulator"])
        too_big = size_errors(manipulator.num_links, len(self.targets.points), planner.portions_per_segment,
                              planner.dense_substeps)
        if too_big:
            raise ScenarioError(self.source, too_big)
        return replace(self, planner=planner, manipulator=manipulator)

    def with_targets(self, *points: Any) -> "Scenario":
        return replace(self, targets=Targets(tuple(points)))

    def to_dict(self) -> dict[str, Any]:
        """The scenario as lists, numbers and strings (obstacles in the plan.json form plus
        their ``source``)."""
        return {
            "name": self.name, "description": self.description, "units": self.units, "source": self.source,
            "manipulator": self.manipulator.to_dict(), "tank": self.tank.to_dict(),
            "safety_margin": self.obstacles.safety_margin,
            "obstacles": [{**item.to_dict(), "source": item.source} for item in self.obstacles.items],
            "targets": self.targets.to_dict(), "planner": self.planner.to_dict(), "limits": self.limits.to_dict(),
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> "Scenario":
        return cls(
            name=str(data["name"]), description=str(data.get("description", "")), units=str(data.get("units", "cm")),
            manipulator=Manipulator.from_dict(data["manipulator"]), tank=Tank.from_dict(data["tank"]),
            obstacles=Obstacles(float(data["safety_margin"]), tuple(Obstacle.from_dict(o) for o in data["obstacles"])),
            targets=Targets.from_dict(data["targets"]), planner=PlannerSettings.from_dict(data["planner"]),
            limits=MotionLimits.from_dict(data.get("limits")), source=str(data.get("source", "<memory>")))
