"""Visiting order and grouping of many targets into insertions (``[targets] order = "best"``).

An insertion starts at the entrance (the arm fed from the rail) and visits some targets in
order; every target is visited by exactly one insertion. The cost of an insertion is the length
of the polyline entrance -> tip points in order: a lower bound of the tip's path length, which
is the feed the base must supply (the motion in and, retracting, out again), so the total over
insertions is the total feed the search minimises. An insertion is admissible when

* that lower bound is within the feed limit (so no admissible plan is ever pruned),
* a *terminal* target (one whose approach runs into the tank's boundary, so a C1 path cannot go
  on from it) is only its last target, and
* the planner has not already found that very insertion (targets and order), or one of its
  prefixes, infeasible: the motion to a prefix's last target is the start of the longer
  insertion's motion, so a rejected prefix rules out every extension without a planner call.

Searches: ``exact_order`` tries every visiting order (for <= 7 targets) and splits each into
insertions optimally (dynamic programming over the cut points), so it is exact over all ways
to group and order the targets. ``heuristic_order`` builds a nearest-neighbour tour, improves
it by 2-opt and or-opt moves judged by the same optimal split, within a time budget
(route first, cluster second). Pure geometry: the planner checks come from ``inspection``.
"""
from __future__ import annotations

import itertools
import math
import time
from dataclasses import dataclass, field
from typing import Callable, Iterable, Mapping, Optional, Sequence

import numpy as np
from numpy.typing import ArrayLike

Group = tuple[int, ...]  # target indices of one insertion, in visiting order


@dataclass(frozen=True)
class OrderProblem:
    """Targets to group and order. ``tips`` (K, 3) are where the tip stops; ``terminal[k]``
    marks a target that must end its insertion; ``forbidden`` holds insertions the planner
    found infeasible."""

    entrance: tuple[float, float, float]
    tips: tuple[tuple[float, float, float], ...]
    terminal: tuple[bool, ...]
    feed_limit: float
    forbidden: frozenset[Group] = field(default_factory=frozenset)

    @property
    def size(self) -> int:
        return len(self.tips)

    def blocked(self, group: Sequence[int]) -> bool:
        """``group`` or one of its prefixes was rejected by the planner."""
        group = tuple(group)
        return bool(self.forbidden) and any(group[:j] in self.forbidden for j in range(1, len(group) + 1))

    def with_forbidden(self, groups: Iterable[Group]) -> "OrderProblem":
        return OrderProblem(self.entrance, self.tips, self.terminal, self.feed_limit,
                            self.forbidden | frozenset(tuple(g) for g in groups))


@dataclass(frozen=True)
class OrderResult:
    cost: float                  # total lower-bound feed over the insertions (inf: no admissible grouping)
    groups: tuple[Group, ...]    # the insertions, each in visiting order
    exact: bool                  # found by the exhaustive search
    candidates: int              # visiting orders judged


def terminal_targets(tips: ArrayLike, approaches: Sequence[Optional[ArrayLike]], box_min: ArrayLike,
                     box_max: ArrayLike, turn_room: float) -> tuple[bool, ...]:
    """Targets whose approach leaves less than ``turn_room`` ahead of the tip inside the box
    (the floor counts): a C1 path leaves an inner target along its approach, so it could not
    turn back in time. Targets without an approach are never terminal."""
    lo, hi = np.asarray(box_min, dtype=float), np.asarray(box_max, dtype=float)
    out = []
    for tip, approach in zip(np.asarray(tips, dtype=float), approaches):
        if approach is None or not np.any(approach):
            out.append(False)
            continue
        a = np.asarray(approach, dtype=float)
        a = a / np.linalg.norm(a)
        ahead = math.inf  # distance along a from the tip to the box boundary
        for axis in range(3):
            if a[axis] > 0:
                ahead = min(ahead, (hi[axis] - tip[axis]) / a[axis])
            elif a[axis] < 0:
                ahead = min(ahead, (lo[axis] - tip[axis]) / a[axis])
        out.append(bool(ahead < turn_room))
    return tuple(out)


def insertion_cost(problem: OrderProblem, group: Sequence[int]) -> float:
    """Polyline length entrance -> tips of ``group``; inf if the insertion is not admissible."""
    group = tuple(group)
    if not group or problem.blocked(group):
        return math.inf
    if any(problem.terminal[k] for k in group[:-1]):
        return math.inf
    points = np.asarray([problem.entrance] + [problem.tips[k] for k in group], dtype=float)
    length = float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum())
    return length if length <= problem.feed_limit else math.inf


def best_split(problem: OrderProblem, order: Sequence[int]) -> tuple[float, tuple[Group, ...]]:
    """The cheapest way to cut a visiting order into consecutive insertions (dynamic
    programming over the cut points, O(K^2) with prefix sums)."""
    order = tuple(order)
    k = len(order)
    if k == 0:
        return 0.0, ()
    tips = np.asarray(problem.tips, dtype=float)
    entrance = np.asarray(problem.entrance, dtype=float)
    from_entrance = [float(np.linalg.norm(tips[t] - entrance)) for t in order]
    prefix = [0.0]  # prefix[j]: polyline length order[0] -> ... -> order[j]
    for j in range(1, k):
        prefix.append(prefix[-1] + float(np.linalg.norm(tips[order[j]] - tips[order[j - 1]])))
    # order[i:j] is blocked (it or a prefix rejected) from j = first_blocked[i] on
    first_blocked = [k + 1] * k
    if problem.forbidden:
        for i in range(k):
            for j in range(i + 1, k + 1):
                if order[i:j] in problem.forbidden:
                    first_blocked[i] = j
                    break
    best = [0.0] + [math.inf] * k
    cut = [0] * (k + 1)
    for j in range(1, k + 1):           # best[j]: order[:j] covered
        for i in range(j - 1, -1, -1):  # last insertion is order[i:j]
            if any(problem.terminal[t] for t in order[i:j - 1]):
                break  # a longer insertion ending at j would still hold the terminal target inside
            length = from_entrance[i] + prefix[j - 1] - prefix[i]
            if length > problem.feed_limit:
                break  # longer insertions ending at j only grow
            if best[i] + length < best[j] and j < first_blocked[i]:
                best[j] = best[i] + length
                cut[j] = i
    if not math.isfinite(best[k]):
        return math.inf, ()
    groups = []
    j = k
    while j > 0:
        groups.append(order[cut[j]:j])
        j = cut[j]
    return best[k], tuple(reversed(groups))


def exact_order(problem: OrderProblem, targets: Optional[Sequence[int]] = None) -> OrderResult:
    """Every visiting order of ``targets`` (default all), each split optimally: the optimum over
    all groupings and orders. K! orders: meant for K <= 7."""
    targets = tuple(range(problem.size)) if targets is None else tuple(targets)
    best_cost, best_groups, count = math.inf, (), 0
    for order in itertools.permutations(targets):
        count += 1
        cost, groups = best_split(problem, order)
        if cost < best_cost - 1e-12:
            best_cost, best_groups = cost, groups
    return OrderResult(best_cost, best_groups, True, count)


def nearest_neighbour_order(problem: OrderProblem, targets: Sequence[int]) -> tuple[int, ...]:
    """A tour from the entrance, always to the nearest unvisited target."""
    tips = np.asarray(problem.tips, dtype=float)
    here = np.asarray(problem.entrance, dtype=float)
    left = list(targets)
    order = []
    while left:
        nearest = min(left, key=lambda t: (float(np.linalg.norm(tips[t] - here)), t))
        order.append(nearest)
        left.remove(nearest)
        here = tips[nearest]
    return tuple(order)


def heuristic_order(problem: OrderProblem, targets: Optional[Sequence[int]] = None, time_budget_s: float = 5.0,
                    start: Optional[Sequence[int]] = None) -> OrderResult:
    """Nearest-neighbour tour improved by 2-opt (reverse a stretch) and or-opt (move one
    target) moves, each judged by its optimal split, until no move helps or the budget ends."""
    targets = tuple(range(problem.size)) if targets is None else tuple(targets)
    order = tuple(start) if start is not None else nearest_neighbour_order(problem, targets)
    cost, groups = best_split(problem, order)
    deadline = time.monotonic() + time_budget_s
    count = 1
    improved = True
    while improved and time.monotonic() < deadline:
        improved = False
        for candidate in _neighbours(order):
            count += 1
            c, g = best_split(problem, candidate)
            if c < cost - 1e-9:
                order, cost, groups, improved = candidate, c, g, True
                break
            if count % 64 == 0 and time.monotonic() >= deadline:
                break
    return OrderResult(cost, groups, False, count)


def _neighbours(order: tuple[int, ...]) -> Iterable[tuple[int, ...]]:
    k = len(order)
    for i in range(k - 1):  # 2-opt: reverse order[i..j]
        for j in range(i + 1, k):
            yield order[:i] + tuple(reversed(order[i:j + 1])) + order[j + 1:]
    for i in range(k):      # or-opt: move order[i] to position j
        rest = order[:i] + order[i + 1:]
        for j in range(k):
            if j != i:
                yield rest[:j] + (order[i],) + rest[j:]


def search_order(problem: OrderProblem, targets: Optional[Sequence[int]] = None, exact_limit: int = 7,
                 time_budget_s: float = 5.0) -> OrderResult:
    """Exact search for up to ``exact_limit`` targets, the heuristic beyond."""
    targets = tuple(range(problem.size)) if targets is None else tuple(targets)
    if len(targets) <= exact_limit:
        return exact_order(problem, targets)
    return heuristic_order(problem, targets, time_budget_s)


@dataclass(frozen=True)
class CheckedOrder:
    """The grouping the planner accepted: ``groups`` all checked feasible; ``unreachable``
    targets no admissible insertion reached (not even alone); ``failed`` insertions the planner
    rejected on the way; ``complete`` False when the time budget ended the search first."""

    groups: tuple[Group, ...]
    unreachable: tuple[int, ...]
    failed: tuple[Group, ...]
    cost: float
    exact: bool
    complete: bool
    rounds: int
    verdicts: Mapping[Group, bool] = field(default_factory=dict)  # every insertion the planner judged


def checked_order(problem: OrderProblem, check: Callable[[Group], bool], exact_limit: int = 7,
                  time_budget_s: float = 300.0, search_budget_s: float = 5.0,
                  clock: Callable[[], float] = time.monotonic,
                  fixed_order: Optional[Sequence[int]] = None,
                  known: Optional[Mapping[Group, bool]] = None) -> CheckedOrder:
    """Searches a grouping, asks ``check`` (the planner) about each insertion it has not seen,
    forbids those that fail and searches again, until every insertion of the best grouping is
    feasible. A target that fails alone (or is too far even alone) is unreachable and left out.
    With ``fixed_order`` the visiting order is kept and only the cuts into insertions are
    searched (the "given" order split into as many insertions as it needs). ``known``: verdicts
    of an earlier search (planned insertions are reused, rejected ones forbidden from the start)."""
    start = clock()
    verdicts: dict[Group, bool] = dict(known or {})
    problem = problem.with_forbidden(g for g, ok in verdicts.items() if not ok)
    targets = list(range(problem.size))
    unreachable = [k for k in targets if not math.isfinite(insertion_cost(problem, (k,)))]
    rounds = 0
    result = OrderResult(0.0, (), True, 0)
    while True:
        reachable = [k for k in targets if k not in unreachable]
        if not reachable:
            result = OrderResult(0.0, (), True, 0)
            break
        rounds += 1
        if fixed_order is not None:
            kept = [k for k in fixed_order if k in reachable]
            cost, groups = best_split(problem, kept)
            result = OrderResult(cost, groups, True, 1)
        else:
            result = search_order(problem, reachable, exact_limit, search_budget_s)
        if not result.groups:  # cannot happen while singletons are admissible; be safe
            break
        fresh = [g for g in result.groups if g not in verdicts]
        if not fresh:
            break
        for group in fresh:
            if clock() - start > time_budget_s:
                return _checked(result, verdicts, unreachable, rounds, complete=False)
            verdicts[group] = bool(check(group))
            if not verdicts[group]:
                problem = problem.with_forbidden([group])
                if len(group) == 1:
                    unreachable.append(group[0])
        if all(verdicts[g] for g in result.groups):
            break
    return _checked(result, verdicts, unreachable, rounds, complete=True)


def _checked(result: OrderResult, verdicts: dict[Group, bool], unreachable: list[int], rounds: int,
             complete: bool) -> CheckedOrder:
    """Only insertions the planner accepted; the cost is unknown (nan) when cut short."""
    return CheckedOrder(groups=tuple(g for g in result.groups if verdicts.get(g, False)),
                        unreachable=tuple(sorted(unreachable)),
                        failed=tuple(g for g, ok in verdicts.items() if not ok),
                        verdicts=dict(verdicts),
                        cost=result.cost if complete else math.nan, exact=result.exact, complete=complete,
                        rounds=rounds)


def merge_insertions(problem: OrderProblem, groups: Sequence[Group], check: Callable[[Group], bool],
                     cost: Callable[[Group], float], time_left: Callable[[], float]) -> tuple[Group, ...]:
    """Improves a feasible grouping by merging two insertions into one (either one first), the
    merge saving the most lower-bound feed tried first; a merge the planner accepts and whose
    ``cost`` (motion time) is below the two it replaces is kept. Each step keeps the grouping
    feasible, so whatever the budget leaves is an improvement of ``groups``."""
    groups = list(groups)
    tried: set[Group] = set()
    while time_left() > 0.0:
        best: Optional[tuple[float, int, int, Group]] = None
        for i in range(len(groups)):
            for j in range(len(groups)):
                if i == j:
                    continue
                merged = groups[i] + groups[j]
                if merged in tried:
                    continue
                saving = insertion_cost(problem, groups[i]) + insertion_cost(problem, groups[j]) \
                    - insertion_cost(problem, merged)
                if math.isfinite(saving) and saving > 1e-9 and (best is None or saving > best[0]):
                    best = (saving, i, j, merged)
        if best is None:
            break
        _, i, j, merged = best
        tried.add(merged)
        if not check(merged):
            problem = problem.with_forbidden([merged])
            continue
        if cost(merged) < cost(groups[i]) + cost(groups[j]) - 1e-9:
            groups = [g for k, g in enumerate(groups) if k not in (i, j)] + [merged]
    return tuple(groups)
