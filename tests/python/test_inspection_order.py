"""Order search for many targets, checked against brute force over every grouping and order."""
from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from snakeplan.inspection_order import (OrderProblem, best_split, checked_order, exact_order, heuristic_order,
                                        insertion_cost, terminal_targets)


def arrangements(items):
    """Every way to split ``items`` into non-empty ordered lists (a set of insertions)."""
    if not items:
        yield []
        return
    first, rest = items[0], items[1:]
    for groups in arrangements(rest):
        yield [[first]] + groups  # a new insertion
        for g in range(len(groups)):
            for pos in range(len(groups[g]) + 1):
                yield groups[:g] + [groups[g][:pos] + [first] + groups[g][pos:]] + groups[g + 1:]


def brute_cost(entrance, tips, terminal, feed_limit, groups) -> float:
    total = 0.0
    for group in groups:
        if any(terminal[k] for k in group[:-1]):
            return math.inf
        points = [np.asarray(entrance)] + [np.asarray(tips[k]) for k in group]
        length = sum(float(np.linalg.norm(b - a)) for a, b in zip(points, points[1:]))
        if length > feed_limit:
            return math.inf
        total += length
    return total


def random_problem(seed: int, k: int, feed_limit: float, terminal_share: float = 0.3) -> OrderProblem:
    rng = np.random.default_rng(seed)
    tips = [tuple(float(v) for v in rng.uniform([-60, -40, 0], [60, 40, 30])) for _ in range(k)]
    terminal = tuple(bool(rng.random() < terminal_share) for _ in range(k))
    return OrderProblem((0.0, 0.0, 0.0), tuple(tips), terminal, feed_limit)


def test_arrangements_enumerates_every_grouping_once():
    # Lah numbers: sum_k L(4, k) = 24 + 36 + 12 + 1 = 73 ways for 4 targets.
    found = [tuple(tuple(g) for g in sorted(a)) for a in arrangements([0, 1, 2, 3])]
    assert len(found) == 73 == len(set(found))


@pytest.mark.parametrize("seed,feed_limit", [(1, 1e9), (2, 150.0), (3, 110.0), (4, 90.0)])
def test_exact_order_on_six_targets_equals_brute_force_over_all_groupings(seed, feed_limit):
    p = random_problem(seed, 6, feed_limit)
    brute = min(brute_cost(p.entrance, p.tips, p.terminal, p.feed_limit, a) for a in arrangements(list(range(6))))
    result = exact_order(p)
    assert result.exact and result.candidates == 720
    assert result.cost == pytest.approx(brute, rel=1e-12)
    assert sorted(k for g in result.groups for k in g) == list(range(6))
    assert brute_cost(p.entrance, p.tips, p.terminal, p.feed_limit, result.groups) == pytest.approx(result.cost)


def test_best_split_equals_every_cut_position():
    p = random_problem(7, 7, 120.0)
    order = (3, 1, 4, 0, 6, 5, 2)
    brute = math.inf
    for cuts in itertools.product([False, True], repeat=6):
        groups, current = [], [order[0]]
        for target, cut in zip(order[1:], cuts):
            if cut:
                groups.append(current)
                current = []
            current.append(target)
        groups.append(current)
        brute = min(brute, brute_cost(p.entrance, p.tips, p.terminal, p.feed_limit, groups))
    cost, groups = best_split(p, order)
    assert cost == pytest.approx(brute)
    assert tuple(k for g in groups for k in g) == order


def test_heuristic_matches_the_exact_search_on_small_sets_and_never_beats_it():
    matches = 0
    for seed in range(8):
        p = random_problem(seed, 6, 130.0)
        exact, heuristic = exact_order(p), heuristic_order(p, time_budget_s=5.0)
        assert heuristic.cost >= exact.cost - 1e-9
        assert sorted(k for g in heuristic.groups for k in g) == list(range(6))
        matches += heuristic.cost <= exact.cost + 1e-9
    assert matches >= 6  # 2-opt + or-opt on the optimal split finds the optimum almost always


def test_terminal_target_ends_its_insertion_and_the_feed_limit_splits():
    # Two floor targets approached straight down must each end an insertion.
    tips = ((40.0, 30.0, 0.0), (-40.0, 30.0, 0.0), (0.0, 30.0, 20.0))
    terminal = terminal_targets(tips, [(0, 0, -1), (0, 0, -1), (1, 0, 0)], (-60, -40, 0), (60, 40, 30), 18.0)
    assert terminal == (True, True, False)
    p = OrderProblem((0.0, 0.0, 0.0), tips, terminal, 1e9)
    result = exact_order(p)
    assert len(result.groups) == 2
    assert all(g[-1] in (0, 1) for g in result.groups)
    assert insertion_cost(p, (0, 2)) == math.inf and math.isfinite(insertion_cost(p, (2, 0)))
    # A feed limit below every two-target polyline forces one insertion per target.
    short = OrderProblem((0.0, 0.0, 0.0), ((50.0, 0.0, 0.0), (-50.0, 0.0, 0.0)), (False, False), 60.0)
    assert sorted(exact_order(short).groups) == [(0,), (1,)]


def test_checked_order_replans_around_rejected_insertions_and_reports_unreachable():
    p = OrderProblem((0.0, 0.0, 0.0), ((10.0, 0.0, 5.0), (20.0, 0.0, 5.0), (30.0, 0.0, 5.0), (-30.0, 0.0, 5.0)),
                     (False,) * 4, 1e9)
    asked = []

    def check(group):  # the "planner": 0 and 1 never in one insertion; 3 unreachable
        asked.append(group)
        return not ({0, 1} <= set(group)) and 3 not in group

    out = checked_order(p, check)
    assert out.complete
    assert out.unreachable == (3,)
    assert sorted(k for g in out.groups for k in g) == [0, 1, 2]
    assert all(not ({0, 1} <= set(g)) for g in out.groups)
    assert len(asked) == len(set(asked))  # no insertion asked twice
    assert all(check(g) for g in out.groups)
    assert (3,) in out.failed


def test_a_rejected_prefix_rules_out_its_extensions_without_asking_again():
    p = OrderProblem((0.0, 0.0, 0.0), ((10.0, 0.0, 5.0), (20.0, 0.0, 5.0), (30.0, 0.0, 5.0)), (False,) * 3, 1e9)
    blocked = p.with_forbidden([(0, 1)])
    assert blocked.blocked((0, 1, 2)) and blocked.blocked((0, 1)) and not blocked.blocked((1, 0, 2))
    assert insertion_cost(blocked, (0, 1, 2)) == math.inf and math.isfinite(insertion_cost(blocked, (1, 2)))
    cost, groups = best_split(blocked, (0, 1, 2))
    assert groups == ((0,), (1, 2)) and cost == pytest.approx(insertion_cost(p, (0,)) + insertion_cost(p, (1, 2)))
    asked = []

    def check(group):  # 0 then 1 in one insertion fails, so must 0, 1, 2
        asked.append(group)
        return group[:2] != (0, 1)

    first = checked_order(p, check, fixed_order=(0, 1, 2))
    assert first.groups == ((0,), (1, 2)) and asked == [(0, 1, 2), (0,), (1, 2)]
    # the verdicts are reused: a second search asks only about insertions not seen yet
    asked.clear()
    second = checked_order(p, check, known=first.verdicts)
    assert not set(asked) & set(first.verdicts)
    assert all(not (len(g) >= 2 and g[:2] == (0, 1)) for g in asked)
    assert sorted(k for g in second.groups for k in g) == [0, 1, 2]


def test_merging_keeps_a_feasible_grouping_and_only_accepts_faster_merges():
    from snakeplan.inspection_order import merge_insertions

    p = OrderProblem((0.0, 0.0, 0.0), ((10.0, 0.0, 5.0), (20.0, 0.0, 5.0), (-30.0, 0.0, 5.0)), (False,) * 3, 1e9)
    asked = []

    def check(group):  # 2 cannot share an insertion
        asked.append(group)
        return 2 not in group or len(group) == 1

    merged = merge_insertions(p, ((0,), (1,), (2,)), check, lambda g: insertion_cost(p, g), lambda: 1.0)
    assert sorted(merged) == [(0, 1), (2,)]  # 0 then 1 saves the most; every merge with 2 is rejected
    assert asked[0] == (0, 1) and len(asked) == len(set(asked))
    assert all(check(g) for g in merged)
    # a merge that is feasible but slower than the two it replaces is not kept
    slow = merge_insertions(p, ((0,), (1,)), lambda g: True, lambda g: 10.0 * len(g) ** 2, lambda: 1.0)
    assert sorted(slow) == [(0,), (1,)]
    # no budget left: the grouping is returned as it is
    assert merge_insertions(p, ((0,), (1,)), check, lambda g: insertion_cost(p, g), lambda: 0.0) == ((0,), (1,))
