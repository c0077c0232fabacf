"""A Scenario as a plain JSON-able dict (what a task carries to a worker), back again, and the
single-target plan a task runs through ``snakeplan.plan``."""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import asdict, replace
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from snakeplan.coverage.tasks import Design
    from snakeplan.scenario import Scenario


def scenario_to_dict(scenario: "Scenario") -> dict[str, Any]:
    """The scenario's fields as lists, numbers and strings (obstacles in the plan.json form)."""
    tank = scenario.tank
    return {
        "name": scenario.name, "description": scenario.description, "units": scenario.units,
        "source": scenario.source,
        "manipulator": asdict(scenario.manipulator),
        "tank": {"min": list(tank.min), "max": list(tank.max), "entrance": list(tank.entrance),
                 "entrance_diameter": tank.entrance_diameter, "wall_clearance": tank.wall_clearance},
        "safety_margin": scenario.obstacles.safety_margin,
        "obstacles": [{**item.as_dict(), "source": item.source} for item in scenario.obstacles.items],
        "targets": [list(point) for point in scenario.targets.points],
        "planner": asdict(scenario.planner),
    }


def _triple(values: Sequence[float]) -> tuple[float, float, float]:
    return tuple(float(v) for v in values)  # type: ignore[return-value]


def scenario_from_dict(data: Mapping[str, Any]) -> "Scenario":
    from snakeplan.scenario import (ManipulatorSpec, ObstacleSpec, ObstaclesSpec, PlannerSettings, Scenario,
                                    TankSpec, TargetsSpec)

    tank = data["tank"]
    obstacles = tuple(
        ObstacleSpec(id=int(o["id"]), type=str(o["type"]), center=_triple(o["center"]),
                     rotation=tuple(_triple(row) for row in o["rotation"]), radius=float(o["radius"]),
                     half_extents=_triple(o["half_extents"]), length=float(o["length"]),
                     vertices=None if o.get("vertices") is None else np.asarray(o["vertices"], dtype=float),
                     triangles=None if o.get("triangles") is None else np.asarray(o["triangles"], dtype=np.int64),
                     source=str(o.get("source", "")))
        for o in data["obstacles"])
    return Scenario(
        name=str(data["name"]), description=str(data.get("description", "")), units=str(data.get("units", "cm")),
        manipulator=ManipulatorSpec(**data["manipulator"]),
        tank=TankSpec(min=_triple(tank["min"]), max=_triple(tank["max"]), entrance=_triple(tank["entrance"]),
                      entrance_diameter=float(tank["entrance_diameter"]),
                      wall_clearance=float(tank["wall_clearance"])),
        obstacles=ObstaclesSpec(safety_margin=float(data["safety_margin"]), items=obstacles),
        targets=TargetsSpec(tuple(_triple(p) for p in data["targets"])),
        planner=PlannerSettings(**data["planner"]),
        source=str(data.get("source", "<memory>")))


def single_target_scenario(data: Mapping[str, Any], target: Sequence[float], design: "Design | None",
                           seed: int) -> "Scenario":
    """The scenario with ``target`` as its only target, the design's arm, ``seed`` and one thread."""
    from snakeplan.scenario import TargetsSpec

    overrides: dict[str, Any] = {"seed": int(seed), "threads": 1}
    if design is not None:
        overrides.update(design.as_dict())
    scenario = scenario_from_dict(data).with_overrides(**overrides)
    return replace(scenario, targets=TargetsSpec((_triple(target),)))


def plan_metrics(data: Mapping[str, Any], target: Sequence[float], design: "Design | None", seed: int,
                 verify: bool = False) -> dict[str, Any]:
    """Plans to one target with ``snakeplan.plan`` (one thread) and returns its metrics with
    ``feasible`` and ``reason``. With ``verify``, a feasible plan is re-checked by
    ``snakeplan.verify`` (numpy, independent of the optimiser and the C++ engine) and counts as
    feasible only if it passes (``verified`` True / False; None when not checked)."""
    from snakeplan.planning import plan

    result = plan(single_target_scenario(data, target, design, seed))
    metrics = {**result.metrics, "feasible": bool(result.feasible), "reason": result.reason, "verified": None}
    if verify and result.feasible:
        from snakeplan.verify import verify_plan

        report = verify_plan(result.to_dict())
        metrics["verified"] = bool(report.passed)
        if not report.passed:
            failed = "; ".join(f"{check.name}: {check.detail}" for check in report.checks if not check.passed)
            metrics.update(feasible=False, reason=f"independent verification failed: {failed}")
    return metrics
