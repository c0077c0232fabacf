"""Planning inspection tasks: targets with approach directions, visited in the given order by
one insertion, or grouped and ordered by the search (``order = "best"``) into as many
insertions as needed, each checked by the planner.

The search ranks groupings by a lower bound (the polyline entrance -> tips of each insertion:
a bound of its tip path, so of its feed and, over the feed speed limit, of its motion time;
see ``inspection_order``) and asks the planner only about the insertions of the best-ranked
one. With ``order = "best"`` the given order cut into insertions is always a candidate too, and
the candidates are compared by (targets reached, then total motion time): the time-optimal
timing of each planned insertion (``timing``, doubled for the time-mirrored retraction), or
the total feed when an insertion could not be timed (``objective`` says which).
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace
from typing import Any, Optional, Sequence

import numpy as np

from snakeplan import _core
from snakeplan.inspection_order import (CheckedOrder, Group, OrderProblem, checked_order, merge_insertions,
                                        terminal_targets)
from snakeplan.inspection_targets import InspectionTarget
from snakeplan.planning import PlanResult, _result, core_options, core_problem, problem_world
from snakeplan.scenario import Scenario
from snakeplan.targets import ORDERS, Targets



@dataclass(frozen=True)
class InspectionResult:
    """Insertions in the order they run; ``groups[i]`` are the target indices insertion i visits."""

    targets: tuple[InspectionTarget, ...]
    insertions: tuple[PlanResult, ...]
    groups: tuple[Group, ...]
    unreachable: tuple[int, ...]
    failed: tuple[Group, ...]
    order: str
    exact: bool
    complete: bool
    planning_time_s: float
    chosen: str = ""  # order "best": "given" or "search", the candidate that won
    planner_calls: int = 0  # insertions planned (each once) by both candidates

    @property
    def feasible(self) -> bool:
        return bool(self.insertions) and all(p.feasible for p in self.insertions) and not self.unreachable

    @property
    def reached(self) -> int:
        return sum(len(g) for g, p in zip(self.groups, self.insertions) if p.feasible)

    @property
    def total_feed(self) -> float:
        """Base travel in and out (retraction) over all insertions."""
        return 2.0 * sum(float(p.metrics["max_base_s"]) for p in self.insertions)

    @property
    def total_motion_time_s(self) -> Optional[float]:
        """Insertion and retraction time over all insertions (time-optimal timing, the way out
        the mirror image of the way in); None if an insertion could not be timed."""
        times = [motion_time_s(p) for p in self.insertions]
        return None if any(t is None for t in times) else 2.0 * float(sum(times))  # type: ignore[arg-type]

    @property
    def objective(self) -> str:
        """What ``cost`` measures: the timed motion time, or the feed where timing is missing."""
        return "motion_time_s" if self.total_motion_time_s is not None else "feed"

    def better_than(self, other: "InspectionResult") -> bool:
        """More targets reached; with as many, less motion time (less feed when either has an
        insertion without timing)."""
        if self.reached != other.reached:
            return self.reached > other.reached
        mine, theirs = self.total_motion_time_s, other.total_motion_time_s
        if mine is not None and theirs is not None:
            return mine < theirs - 1e-9
        return self.total_feed < other.total_feed - 1e-9

    def summary(self) -> dict[str, Any]:
        """The inspection.json dict."""
        return {"order": self.order, "exact": self.exact, "complete": self.complete,
                "targets": [t.to_dict() for t in self.targets],
                "insertions": [{"targets": list(g), "feasible": bool(p.feasible), "reason": p.reason,
                                "max_theta_deg": p.max_theta_deg, "feed": float(p.metrics["max_base_s"]),
                                "motion_time_s": motion_time_s(p)}
                               for g, p in zip(self.groups, self.insertions)],
                "unreachable": list(self.unreachable), "failed": [list(g) for g in self.failed],
                "reached": self.reached, "total_feed": self.total_feed,
                "total_motion_time_s": self.total_motion_time_s, "objective": self.objective,
                "chosen": self.chosen, "planner_calls": self.planner_calls, "planning_time_s": self.planning_time_s}


def insertion_scenario(s: Scenario, targets: Sequence[InspectionTarget]) -> Scenario:
    """The scenario of one insertion: its targets in order, visited as given."""
    return replace(s, targets=Targets(tuple(t.at for t in targets), tuple(targets), "given"))


def plan_insertion(s: Scenario, targets: Sequence[InspectionTarget]) -> PlanResult:
    """Plans one insertion through ``targets`` in order."""
    sub = insertion_scenario(s, targets)
    problem = core_problem(sub)
    options = core_options(sub)
    result = _result(sub, options, _core.plan(problem, options, None))
    result.extra["target_details"] = [t.to_dict() for t in targets]
    result.extra["approach_tangent_angles_deg"] = approach_angles_deg(result.segments, targets)
    result.extra["motion_time_s"] = result.timing_fields[1].get("motion_time_s") if result.feasible else None
    if not result.feasible:
        blocked = blocked_approaches(s, targets, problem)
        if blocked:
            result = replace(result, reason="; ".join(blocked) + "; " + result.reason)
    return result


def motion_time_s(result: PlanResult) -> Optional[float]:
    """The insertion's time-optimal motion time one way (None: not timed)."""
    value = result.extra.get("motion_time_s")
    return None if value is None else float(value)


def blocked_approaches(s: Scenario, targets: Sequence[InspectionTarget], problem) -> list[str]:
    """Targets whose approach line (one link length back from the tip point) runs into an
    obstacle's envelope (link radius + safety margin): the tip link cannot arrive along it."""
    world = problem_world(problem)
    found = []
    for k, target in enumerate(targets):
        if target.approach is None:
            continue
        tip = np.asarray(target.tip, dtype=float)
        back = tip - s.manipulator.link_length * np.asarray(target.approach, dtype=float)
        for index in range(world.num_obstacles):
            depth = -world.link_clearance(back, tip, index)
            if depth > 0.0:
                found.append(f"the approach to target {k} {list(target.at)} runs into obstacle "
                             f"{world.obstacles[index].id} (by {depth:.3g})")
    return found


def approach_angles_deg(segments: np.ndarray, targets: Sequence[InspectionTarget]) -> list[Optional[float]]:
    """Angle between the exact end tangent of each segment and its target's approach."""
    out: list[Optional[float]] = []
    for segment, target in zip(np.asarray(segments, dtype=float), targets):
        if target.approach is None:
            out.append(None)
            continue
        d = _core.end_direction(segment)
        out.append(math.degrees(math.acos(max(-1.0, min(1.0, float(np.dot(d, target.approach)))))))
    return out


def order_problem(s: Scenario, targets: Sequence[InspectionTarget]) -> OrderProblem:
    arm = s.manipulator
    low, high = s.tank.to_core().interior()
    turn_room = arm.link_length / (2.0 * math.sin(math.radians(arm.theta_max_deg) / 2.0))
    tips = tuple(t.tip for t in targets)
    terminal = terminal_targets(tips, [t.approach for t in targets], low, high, turn_room)
    return OrderProblem(tuple(float(v) for v in s.tank.entrance), tips, terminal,  # type: ignore[arg-type]
                        arm.effective_feed_limit)


def plan_scenario_inspection(s: Scenario, time_budget_s: float = 600.0) -> InspectionResult:
    """The scenario's targets in its ``[targets] order``."""
    return plan_inspection(s, s.targets.inspection(), s.targets.order, time_budget_s)


def plan_inspection(s: Scenario, targets: Sequence[InspectionTarget], order: str = "given",
                    time_budget_s: float = 600.0, exact_limit: int = 7, split_given: bool = False) -> InspectionResult:
    """Plans the targets: ``order="given"`` one insertion in the given order (as ``plan``; with
    ``split_given`` the given order cut into as many insertions as it needs, each checked);
    ``"best"`` the better (``better_than``) of that split and the searched grouping and order,
    all insertions planner-checked, leaving out (and naming) targets no insertion reaches.
    Insertions are planned once and shared by both; the search starts with the split's
    rejected insertions forbidden and spends what is left of ``time_budget_s``."""
    if order not in ORDERS:
        raise ValueError(f"order must be one of {', '.join(ORDERS)} (got {order!r})")
    targets = tuple(targets)
    start = time.monotonic()
    if order == "given" and not split_given:
        result = plan_insertion(s, targets)
        group = tuple(range(len(targets)))
        return InspectionResult(targets, (result,), (group,), () if result.feasible else group,
                                () if result.feasible else (group,), order, True, True, time.monotonic() - start)
    plans: dict[Group, PlanResult] = {}

    def check(group: Group) -> bool:
        if group not in plans:  # every insertion is planned once, whichever search asks
            plans[group] = plan_insertion(s, [targets[k] for k in group])
        return plans[group].feasible

    problem = order_problem(s, targets)
    given = checked_order(problem, check, exact_limit, time_budget_s, fixed_order=range(len(targets)))
    best = _inspection_result(targets, plans, given, order, "given", start)
    if order == "best":  # the given order's split is always a candidate: the search never does worse
        left = max(time_budget_s - (time.monotonic() - start), 0.0)
        # beyond the exact search, half of what is left; the rest improves the winner by merging
        searched = checked_order(problem, check, exact_limit, left if len(targets) <= exact_limit else 0.5 * left,
                                 known=given.verdicts)
        found = _inspection_result(targets, plans, searched, order, "search", start)
        best = replace(found if found.better_than(best) else best, exact=searched.exact,
                       complete=given.complete and searched.complete)
        rejected = problem.with_forbidden(g for g, p in plans.items() if not p.feasible)
        merged = merge_insertions(rejected, best.groups, check, lambda g: _cost(plans[g]),
                                  lambda: time_budget_s - (time.monotonic() - start))
        if set(merged) != set(best.groups):
            best = replace(best, groups=merged, insertions=tuple(plans[g] for g in merged),
                           failed=tuple(g for g, p in plans.items() if not p.feasible), chosen=best.chosen + "+merge")
    return replace(best, planning_time_s=time.monotonic() - start, planner_calls=len(plans))


def _cost(result: PlanResult) -> float:
    """An insertion's one-way motion time, or its feed when it has no timing."""
    time_s = motion_time_s(result)
    return time_s if time_s is not None else float(result.metrics["max_base_s"])


def _inspection_result(targets: tuple[InspectionTarget, ...], plans: dict[Group, PlanResult], found: CheckedOrder,
                       order: str, chosen: str, start: float) -> InspectionResult:
    return InspectionResult(targets, tuple(plans[g] for g in found.groups), found.groups, found.unreachable,
                            found.failed, order, found.exact, found.complete, time.monotonic() - start, chosen)
