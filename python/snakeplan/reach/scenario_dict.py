"""The single-target scenario a task (carrying its scenario as ``Scenario.to_dict()``, JSON-able)
runs through ``snakeplan.plan`` on a worker."""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from snakeplan.manipulator import Manipulator
    from snakeplan.scenario import Scenario


def single_target_scenario(data: Mapping[str, Any], target: Sequence[float], design: "Manipulator | None",
                           seed: int, approach: Sequence[float] | None = None) -> "Scenario":
    """The scenario with ``target`` as its only target (arriving along ``approach`` within the
    default 5 deg, if given), the design's arm, ``seed`` and one thread."""
    from snakeplan.scenario import Scenario  # not at import: a worker loads the scenario package only to plan

    overrides: dict[str, Any] = {"seed": int(seed), "threads": 1}
    if design is not None:
        from snakeplan.reach.design import design_fields

        overrides.update(design_fields(design))
    scenario = Scenario.from_dict(data).with_overrides(**overrides)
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
                 verify: bool = False, approach: Sequence[float] | None = None,
                 warm_start: Sequence[Any] = (), max_attempts: int | None = None,
                 max_iterations: int | None = None) -> dict[str, Any]:
    """Plans to one target with ``snakeplan.plan`` (one thread) and returns its metrics with
    ``feasible`` and ``reason``. With ``verify``, a feasible plan is re-checked by
    ``snakeplan.verify`` (numpy, independent of the optimiser and the C++ engine) and counts as
    feasible only if it passes (``verified`` True / False; None when not checked): every check of
    the path and its poses (``path_checks``). ``warm_start``: control points of paths the swarm
    starts from (``snakeplan.plan``); when they are all single segments, no via points are chosen
    (their route needs none). ``max_attempts`` / ``max_iterations`` cap the swarm runs and their
    iterations; the plan's own control points are returned as ``segments``."""
    from snakeplan.planning import plan

    scenario = single_target_scenario(data, target, design, seed, approach)
    limits: dict[str, Any] = {}
    if max_attempts is not None:
        limits["max_attempts"] = min(int(max_attempts), scenario.planner.max_attempts)
    if max_iterations is not None:
        from snakeplan import _core

        limits["iterations"] = min(int(max_iterations), scenario.planner.iterations or _core.PlannerOptions().max_iterations)
    if warm_start and all(len(segments) == 1 for segments in warm_start):
        limits["max_via_points"] = 0
    if limits:
        scenario = scenario.with_overrides(**limits)
    result = plan(scenario, warm_start=list(warm_start) or None)
    metrics = {**result.metrics, "feasible": bool(result.feasible), "reason": result.reason, "verified": None,
               "segments": result.segments.tolist()}
    if verify and result.feasible:
        failed = path_checks(result)
        metrics["verified"] = not failed
        if failed:
            metrics.update(feasible=False, reason=f"independent verification failed: {failed}")
    return metrics


def path_checks(result: Any) -> str:
    """What ``snakeplan.verify`` finds wrong with a PlanResult's path ("" if nothing): every check
    of the stored motion and of its dense replay (limits, clearance, workspace, entrance, feed,
    targets reached), without the timed-command checks (the commands' rates and accelerations
    along a timing that a coverage does not output)."""
    from snakeplan.plan_view import Plan
    from snakeplan.verify import verify_plan

    report = verify_plan(Plan.from_result(result, timed=False))
    return "; ".join(f"{check.name}: {check.detail}" for check in report.checks if not check.passed)
