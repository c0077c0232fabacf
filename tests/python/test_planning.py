"""snakeplan.plan: the Python entry point on the built-in scenarios (small budgets)."""
import numpy as np
import pytest

import snakeplan
from frontend_helpers import PATH_51, scenario_without_sphere_17
from snakeplan.planning import plan_from_segments
from snakeplan.scenario import ScenarioError

SMALL = {"swarm_size": 24, "iterations": 40, "threads": 1}


def test_paper_51_is_planned_feasible_and_passes_the_independent_check():
    result = snakeplan.plan("paper-5.1", seed=3, **SMALL)
    assert result.feasible and result.reason == ""
    # The sphere above the hole alone forces about 23.6 deg at the joint crossing the hole.
    assert 23.0 < result.max_theta_deg < 30.0
    assert result.metrics["min_clearance"] > 0
    T = len(result.stops)
    assert T == 61 and result.joints.shape == (T, 13, 3) and result.theta_deg.shape == (T, 12)
    assert result.segments.shape == (1, 5, 3)
    np.testing.assert_allclose(result.segments[0, -1], (50, 30, 0))
    report = snakeplan.verify_plan(result.to_dict())
    assert report.passed, report.failed
    assert report.max_theta_deg == pytest.approx(result.max_theta_deg, abs=1e-6)


def test_two_targets_are_chained_c1_and_both_reached():
    result = snakeplan.plan("paper-5.2", seed=2, **SMALL)
    assert result.segments.shape == (2, 5, 3)
    s = result.segments
    np.testing.assert_allclose(s[0, -1], (20, 15, 15))
    np.testing.assert_allclose(s[1, -1], (50, 40, 0))
    np.testing.assert_allclose(s[0, -1] - s[0, -2], s[1, 1] - s[1, 0], atol=1e-9)
    assert len(result.stops) == 2 * 60 + 1
    checks = {c.name: c.passed for c in snakeplan.verify_plan(result.to_dict()).checks}
    assert checks["targets reached"] and checks["segments chained"]


def test_progress_is_reported_and_can_stop_the_search():
    seen = []

    def progress(p):
        seen.append(p)
        return p.iteration < 5

    result = snakeplan.plan("paper-5.1", seed=1, progress=progress, swarm_size=24, iterations=200, threads=1)
    assert [p.iteration for p in seen] == list(range(len(seen)))
    assert seen[-1].iteration == 5 and result.metrics["iterations"] == 5
    assert result.metrics["stop_reason"] == "requested"
    assert all(p.iterations == 200 for p in seen)
    assert np.all(np.diff([p.best_objective_deg if p.feasible else np.inf for p in seen if p.feasible]) <= 1e-12)


def test_bad_overrides_are_rejected_before_planning():
    with pytest.raises(ScenarioError, match="swarm: unknown setting"):
        snakeplan.plan("paper-5.1", swarm=3)
    with pytest.raises(ScenarioError, match="planner.stop: must be one of"):
        snakeplan.plan("paper-5.1", stop="whenever")


def test_plan_from_segments_agrees_with_the_independent_check(tmp_path):
    blocked = plan_from_segments("paper-5.1", np.asarray(PATH_51, float))
    assert not blocked.feasible and "obstacle 17" in blocked.reason
    assert blocked.metrics["clearance_obstacle_id"] == 17
    report = snakeplan.verify_plan(blocked.to_dict())
    assert [c.name for c in report.failed] == ["clearance"]
    assert report.min_clearance == pytest.approx(blocked.metrics["min_clearance"], abs=1e-6)
    open_hole = plan_from_segments(scenario_without_sphere_17(tmp_path), np.asarray(PATH_51, float))
    assert open_hole.feasible
    assert snakeplan.verify_plan(open_hole.to_dict()).passed


def test_search_margin_buys_clearance_at_the_price_of_bending():
    plain = snakeplan.plan("paper-5.1", seed=3, **SMALL)
    kept = snakeplan.plan("paper-5.1", seed=3, search_margin=0.5, **SMALL)
    assert plain.feasible and kept.feasible
    assert plain.metrics["min_clearance"] < 0.1 <= 0.49 < kept.metrics["min_clearance"]
    assert kept.max_theta_deg > plain.max_theta_deg
    assert kept.optimizer["search_margin"] == 0.5


@pytest.mark.parametrize("name,theta_max", [("paper-5.2", 30.0), ("paper-5.3", 60.0)])
def test_the_papers_multitarget_cases_are_feasible_as_built_in(name, theta_max):
    """The issue's done criterion, with the built-in settings (default budget), checked by the
    independent re-check rather than the optimiser's flag."""
    result = snakeplan.plan(name, threads=2)
    report = snakeplan.verify_plan(result.to_dict())
    assert report.passed, (result.reason, report.failed)
    assert report.max_theta_deg <= theta_max
    assert result.feasible


def test_max_clearance_buys_margin_and_reports_both_figures():
    """Issue 12: the default optimum grazes an envelope (paper-5.1); max-clearance trades
    bending for distance and stays within theta_max."""
    theta_first = snakeplan.plan("paper-5.1", seed=1, threads=1)
    margin_first = snakeplan.plan("paper-5.1", seed=1, threads=1, objective="max-clearance")
    assert theta_first.feasible and margin_first.feasible
    assert margin_first.metrics["min_clearance"] > theta_first.metrics["min_clearance"] + 0.5
    assert theta_first.max_theta_deg <= margin_first.max_theta_deg < 30.0
    assert margin_first.optimizer["objective"] == "max-clearance"
    assert snakeplan.verify_plan(margin_first.to_dict()).passed
