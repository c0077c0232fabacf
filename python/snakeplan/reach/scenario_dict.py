"""A Scenario as a plain JSON-able dict (what a task carries to a worker), back again, and the
single-target plan a task runs through ``snakeplan.plan``."""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from snakeplan.manipulator import Manipulator
    from snakeplan.scenario import Scenario


def scenario_to_dict(scenario: "Scenario") -> dict[str, Any]:
    """The scenario's fields as lists, numbers and strings (obstacles in the plan.json form)."""
    return scenario.to_dict()


def scenario_from_dict(data: Mapping[str, Any]) -> "Scenario":
    from snakeplan.scenario import Scenario

    return Scenario.from_dict(data)


def single_target_scenario(data: Mapping[str, Any], target: Sequence[float], design: "Manipulator | None",
                           seed: int, approach: Sequence[float] | None = None) -> "Scenario":
    """The scenario with ``target`` as its only target (arriving along ``approach`` within the
    default 5 deg, if given), the design's arm, ``seed`` and one thread."""
    overrides: dict[str, Any] = {"seed": int(seed), "threads": 1}
    if design is not None:
        from snakeplan.reach.design import design_fields

        overrides.update(design_fields(design))
    scenario = scenario_from_dict(data).with_overrides(**overrides)
    if approach is None:
        return scenario.with_targets(target)
    from dataclasses import replace

    from snakeplan.inspection_targets import make_target
    from snakeplan.targets import Targets

    inspected, problems = make_target(target, approach)
    if inspected is None:
        raise ValueError("; ".join(f"{name}: {problem}" for name, problem in problems))
    return replace(scenario, targets=Targets((inspected.at,), (inspected,)))


def plan_metrics(data: Mapping[str, Any], target: Sequence[float], design: "Manipulator | None", seed: int,
                 verify: bool = False, approach: Sequence[float] | None = None) -> dict[str, Any]:
    """Plans to one target with ``snakeplan.plan`` (one thread) and returns its metrics with
    ``feasible`` and ``reason``. With ``verify``, a feasible plan is re-checked by
    ``snakeplan.verify`` (numpy, independent of the optimiser and the C++ engine) and counts as
    feasible only if it passes (``verified`` True / False; None when not checked)."""
    from snakeplan.planning import plan

    result = plan(single_target_scenario(data, target, design, seed, approach))
    metrics = {**result.metrics, "feasible": bool(result.feasible), "reason": result.reason, "verified": None}
    if verify and result.feasible:
        from snakeplan.pipeline import verified_plan

        _, report = verified_plan(result)
        metrics["verified"] = bool(report.passed)
        if not report.passed:
            failed = "; ".join(f"{check.name}: {check.detail}" for check in report.checks if not check.passed)
            metrics.update(feasible=False, reason=f"independent verification failed: {failed}")
    return metrics
