"""The smallest relaxation found that makes an infeasible scenario feasible.

When the planner ends infeasible, the best attempt's blockers (``_core.Blocker``: bend limit,
obstacle, tank, entrance, feed, approach) say what to try, cheapest first, within a wall-clock
budget (the feed first when the feed blocks, else the bend limit first):

1. a larger ``theta_max_deg``: when the bend limit is the only blocker, the best attempt itself
   with theta_max just above its largest angle (one evaluation); otherwise plans at larger
   limits, and the limit just above the angle of the first feasible plan, confirmed by
   evaluating that plan at it;
2. a longer ``feed_limit`` (when the feed limit is below the arm length): the best attempt's
   base rise, confirmed by evaluating it, else the base rise of a plan with the whole arm length;
3. one, two or three more modules (``num_links``): plans with the longer arm.

Every relaxation reported was confirmed feasible (``check`` or ``plan_once`` said so). The
planner calls come from the caller (planning.py), so this module knows only scenarios.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Any, Callable, Optional

import numpy as np

from snakeplan.scenario import Scenario

# plan_once(scenario, time_limit_s) -> (feasible, max_theta_deg, max_base_s, segments) of a plan.
PlanOnce = Callable[[Scenario, float], tuple[bool, float, float, np.ndarray]]
# check(scenario, segments) -> True when those control points are feasible in that scenario.
Check = Callable[[Scenario, np.ndarray], bool]
Checked = Callable[[str, Any], bool]  # (setting, value): the best attempt passes with it
Replanned = Callable[[str, Any], tuple[bool, float, float, np.ndarray]]  # (setting, value): plan_once with it

THETA_STEPS_DEG = (5.0, 10.0, 20.0, 40.0)  # larger limits tried when a replan is needed
THETA_CAP_DEG = 120.0                      # no theta_max beyond this is offered
EXTRA_MODULES = (1, 2, 3)
ROUND_DEG = 0.1  # theta relaxations are rounded up to this
ROUND_LENGTH = 0.1  # feed relaxations are rounded up to this


@dataclass(frozen=True)
class Relaxation:
    """One change of one setting that makes the scenario feasible (confirmed)."""

    setting: str       # the override name: "theta_max_deg", "feed_limit" or "num_links"
    current: float     # its value in the scenario (feed_limit: the effective limit)
    value: float       # the relaxed value
    how: str           # "best attempt" (the same path passes) or "replanned" (a new plan passes)

    def to_dict(self) -> dict[str, Any]:
        return {"setting": self.setting, "current": self.current, "value": self.value, "how": self.how}


@dataclass(frozen=True)
class RelaxationSearch:
    """What the search found (None: nothing within the budget) and what it cost."""

    relaxation: Optional[Relaxation]
    tried: tuple[tuple[str, float, bool], ...]  # (setting, value, feasible) in order
    time_s: float
    time_limited: bool

    def to_dict(self) -> dict[str, Any]:
        return {"found": None if self.relaxation is None else self.relaxation.to_dict(),
                "tried": [{"setting": s, "value": v, "feasible": f} for s, v, f in self.tried],
                "time_s": self.time_s, "time_limited": self.time_limited}


def _round_up(value: float, step: float) -> float:
    return round(math.ceil(value / step - 1e-9) * step, 6)


def find_relaxation(s: Scenario, blockers: list[dict[str, Any]], max_theta_deg: float, max_base_s: float,
                    segments: np.ndarray, plan_once: PlanOnce, check: Check, time_limit_s: float) -> RelaxationSearch:
    """The first confirmed relaxation of the best attempt (``segments``, its ``blockers`` as
    dicts, its largest angle and base rise), within ``time_limit_s`` seconds of planning."""
    start = time.perf_counter()
    tried: list[tuple[str, float, bool]] = []
    kinds = {b["kind"] for b in blockers}

    def left() -> float:
        return time_limit_s - (time.perf_counter() - start)

    def done(found: Optional[Relaxation], limited: bool = False) -> RelaxationSearch:
        return RelaxationSearch(found, tuple(tried), time.perf_counter() - start, limited)

    def checked(setting: str, value: Any) -> bool:
        ok = check(s.with_overrides(**{setting: value}), segments)
        tried.append((setting, float(value), ok))
        return ok

    def replanned(setting: str, value: Any) -> tuple[bool, float, float, np.ndarray]:
        outcome = plan_once(s.with_overrides(**{setting: value}), max(left(), 1e-3))
        tried.append((setting, float(value), outcome[0]))
        return outcome

    if not blockers or time_limit_s <= 0:
        return done(None)
    steps = (_feed, _modules, _theta) if "feed" in kinds else (_theta, _modules, _feed)
    for step in steps:
        found = step(s, kinds, max_theta_deg, max_base_s, checked, replanned, check, tried, left)
        if found is not None:
            return done(found)
        if left() <= 0:
            return done(None, True)
    return done(None, left() <= 0)


def _theta(s: Scenario, kinds: set[str], max_theta_deg: float, max_base_s: float, checked: Checked,
           replanned: Replanned, check: Check, tried: list, left: Callable[[], float]) -> Optional[Relaxation]:
    """A larger theta_max: the best attempt's own angle when only the bend limit blocks it, else
    the angle of the first feasible plan at larger limits."""
    current = s.manipulator.theta_max_deg
    theta = _round_up(max_theta_deg + 0.5 * ROUND_DEG, ROUND_DEG)
    if kinds == {"bend_limit"} and theta < THETA_CAP_DEG and checked("theta_max_deg", theta):
        return Relaxation("theta_max_deg", current, theta, "best attempt")
    if not kinds & {"bend_limit", "obstacle", "approach"}:
        return None
    for step in THETA_STEPS_DEG:
        trial = current + step
        if trial >= THETA_CAP_DEG or left() <= 0:
            return None
        feasible, found_theta, _, found_segments = replanned("theta_max_deg", trial)
        if feasible:
            theta = min(trial, _round_up(found_theta + 0.5 * ROUND_DEG, ROUND_DEG))
            if theta < trial and check(s.with_overrides(theta_max_deg=theta), found_segments):
                tried.append(("theta_max_deg", theta, True))
                return Relaxation("theta_max_deg", current, theta, "replanned")
            return Relaxation("theta_max_deg", current, trial, "replanned")
    return None


def _feed(s: Scenario, kinds: set[str], max_theta_deg: float, max_base_s: float, checked: Checked,
          replanned: Replanned, check: Check, tried: list, left: Callable[[], float]) -> Optional[Relaxation]:
    """A longer feed limit (up to the arm length) that the best attempt's base rise fits."""
    arm = s.manipulator
    feed = arm.effective_feed_limit
    if "feed" not in kinds or feed >= arm.arm_length:
        return None
    value = min(arm.arm_length, _round_up(max_base_s + 0.5 * ROUND_LENGTH, ROUND_LENGTH))
    if checked("feed_limit", value):
        return Relaxation("feed_limit", feed, value, "best attempt")
    if left() <= 0:
        return None
    feasible, _, found_base, found_segments = replanned("feed_limit", arm.arm_length)
    if not feasible:
        return None
    value = min(arm.arm_length, _round_up(found_base + 0.5 * ROUND_LENGTH, ROUND_LENGTH))
    if value < arm.arm_length and check(s.with_overrides(feed_limit=value), found_segments):
        tried.append(("feed_limit", value, True))
        return Relaxation("feed_limit", feed, value, "replanned")
    return Relaxation("feed_limit", feed, arm.arm_length, "replanned")


def _modules(s: Scenario, kinds: set[str], max_theta_deg: float, max_base_s: float, checked: Checked,
             replanned: Replanned, check: Check, tried: list, left: Callable[[], float]) -> Optional[Relaxation]:
    """One, two or three more modules (plans with the longer arm)."""
    if not kinds & {"feed", "tank", "obstacle", "bend_limit"}:
        return None
    n = s.manipulator.num_links
    for extra in EXTRA_MODULES:
        if left() <= 0:
            return None
        if replanned("num_links", n + extra)[0]:
            return Relaxation("num_links", n, n + extra, "replanned")
    return None

