"""order = "best" never does worse than the given order: the given order's split is always a
candidate, candidates compare by (targets reached, then timed motion time, or feed where an
insertion has no timing), and insertions are planned once."""
from __future__ import annotations

import importlib.util
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from snakeplan import inspection
from snakeplan.inspection import plan_inspection
from snakeplan.inspection_targets import make_target
from snakeplan.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def paper():
    return load_scenario("paper-5.1").with_overrides(threads=2)


def points(*ats):
    out = []
    for at in ats:
        t, errors = make_target(at)
        assert not errors
        out.append(t)
    return out


def fake_planner(monkeypatch, time_of):
    """Every insertion feasible; its feed the polyline length, its one-way time ``time_of``."""
    asked = []

    def plan(s, targets):
        asked.append(tuple(t.at for t in targets))
        tips = np.asarray([s.tank.entrance] + [t.tip for t in targets], dtype=float)
        feed = float(np.linalg.norm(np.diff(tips, axis=0), axis=1).sum())
        return SimpleNamespace(feasible=True, reason="", max_theta_deg=10.0, metrics={"max_base_s": feed},
                               extra={"motion_time_s": time_of(targets, feed)})

    monkeypatch.setattr(inspection, "plan_insertion", plan)
    return asked


# a zig-zag given order: the search finds a shorter one
ZIGZAG = ((30.0, 0.0, 10.0), (-30.0, 0.0, 10.0), (35.0, 0.0, 10.0))


def test_the_given_split_wins_when_the_searched_order_takes_longer(paper, monkeypatch):
    given_order = [ZIGZAG[0], ZIGZAG[1], ZIGZAG[2]]

    def time_of(targets, feed):  # insertions in the given order are fast, any other slow
        ats = [t.at for t in targets]
        return float(len(ats)) if ats == sorted(ats, key=given_order.index) else 1000.0

    asked = fake_planner(monkeypatch, time_of)
    r = plan_inspection(paper, points(*ZIGZAG), order="best")
    assert len(asked) == len(set(asked)) == r.planner_calls  # each insertion planned once
    given = plan_inspection(paper, points(*ZIGZAG), order="given", split_given=True)
    assert r.chosen == "given" and r.groups == given.groups
    assert r.total_motion_time_s == pytest.approx(given.total_motion_time_s) and r.objective == "motion_time_s"


def test_the_searched_order_wins_when_it_is_faster_and_timing_falls_back_to_feed(paper, monkeypatch):
    fake_planner(monkeypatch, lambda targets, feed: feed / 2.0)
    r = plan_inspection(paper, points(*ZIGZAG), order="best")
    given = plan_inspection(paper, points(*ZIGZAG), order="given", split_given=True)
    assert r.chosen == "search" and r.reached == given.reached == 3
    assert r.total_motion_time_s < given.total_motion_time_s
    assert r.summary()["objective"] == "motion_time_s" and r.summary()["chosen"] == "search"
    fake_planner(monkeypatch, lambda targets, feed: None)  # no timing: the feed is compared and said so
    untimed = plan_inspection(paper, points(*ZIGZAG), order="best")
    assert untimed.total_motion_time_s is None and untimed.objective == "feed"
    assert untimed.chosen == "search" and untimed.total_feed < given.total_feed


def benchmark_targets():
    spec = importlib.util.spec_from_file_location("bench_inspection", ROOT / "benchmarks" / "bench_inspection.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.random_targets


@pytest.mark.parametrize("k", [5, 10, 20])
def test_best_reaches_at_least_what_the_given_order_does_on_the_benchmark_sets(paper, k):
    """The benchmark's plain-point sets (where "best" used to run out of budget and reach 6 of
    20 against the given order's 15), with a short budget: enough for the given order's split
    (the planner is seeded, so it plans the same insertions) and a little search."""
    random_targets = benchmark_targets()
    s = paper.with_overrides(stop="first-feasible")
    targets = random_targets(k, np.random.default_rng(1000 + k), False)
    given = plan_inspection(s, targets, order="given", split_given=True, time_budget_s=600.0)
    assert given.complete
    best = plan_inspection(s, targets, order="best", time_budget_s=1.5 * given.planning_time_s + 10.0)
    assert best.reached >= given.reached
    assert all(p.feasible for p in best.insertions)
    reached = sorted(t for g in best.groups for t in g)
    if reached == sorted(t for g in given.groups for t in g):
        assert best.total_motion_time_s <= given.total_motion_time_s + 1e-6
