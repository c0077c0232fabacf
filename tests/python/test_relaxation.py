"""Infeasible results that help (issue 12 item 4): the blockers of the best attempt as fields,
and a bounded search for the smallest relaxation that makes the scenario feasible, confirmed by
planning with it."""
from __future__ import annotations

import copy

import pytest

import snakeplan
from snakeplan.plan_values import PlanValueError, check_plan_values


@pytest.fixture(scope="module")
def tight_theta():
    # paper-5.1 needs about 23.6 deg (asin(4/10) at the sphere above the hole); 20 deg cannot work
    return snakeplan.plan("paper-5.1", theta_max_deg=20.0, threads=1, seed=1, max_attempts=2)


def test_blockers_name_the_bend_limit_and_the_relaxation_plans(tight_theta):
    r = tight_theta
    assert not r.feasible
    blockers = r.metrics["blockers"]
    assert blockers and blockers[0]["kind"] == "bend_limit"
    assert 0 <= blockers[0]["joint"] <= 12 and blockers[0]["pose"] >= 0
    assert blockers[0]["excess"] == pytest.approx(r.metrics["max_theta_deg"] * 3.141592653589793 / 180 - 20 * 3.141592653589793 / 180)
    found = r.metrics["relaxation"]["found"]
    assert found["setting"] == "theta_max_deg" and found["current"] == 20.0
    assert 23.5 < found["value"] <= 26.0  # the bound asin(0.4) = 23.58 deg, plus what the search found
    again = snakeplan.plan("paper-5.1", theta_max_deg=found["value"], threads=1, seed=1)
    assert again.feasible and again.max_theta_deg < found["value"]


def test_relaxation_is_in_plan_json_and_checked(tight_theta):
    plan = copy.deepcopy(tight_theta.to_dict())
    check_plan_values(plan)
    plan["metrics"]["blockers"][0]["kind"] = "gravity"
    with pytest.raises(PlanValueError, match=r"metrics.blockers\[0\].kind"):
        check_plan_values(plan)
    plan = copy.deepcopy(tight_theta.to_dict())
    plan["metrics"]["relaxation"]["found"]["setting"] = "colour"
    with pytest.raises(PlanValueError, match="metrics.relaxation.found.setting"):
        check_plan_values(plan)


def test_a_target_beyond_the_arm_reports_more_modules_that_work():
    # 6 x 9 cm cannot reach (50, 30, 0), 58 cm from the hole, along any path that leaves it
    r = snakeplan.plan("paper-5.1", num_links=6, threads=1, seed=1, time_limit_s=1.0, relax_time_s=20.0)
    assert not r.feasible
    assert "feed" in {b["kind"] for b in r.metrics["blockers"]}
    found = r.metrics["relaxation"]["found"]
    assert found["setting"] == "num_links" and found["how"] == "replanned" and 6 < found["value"] <= 9
    assert snakeplan.plan("paper-5.1", num_links=int(found["value"]), threads=1, seed=1, stop="first-feasible").feasible


def test_a_short_feed_reports_a_longer_feed_that_works():
    r = snakeplan.plan("paper-5.1", feed_limit=55.0, threads=1, seed=1, time_limit_s=1.0)
    assert not r.feasible
    feed = [b for b in r.metrics["blockers"] if b["kind"] == "feed"]
    assert feed and feed[0]["value"] > 55.0 and feed[0]["excess"] == pytest.approx(feed[0]["value"] - 55.0)
    found = r.metrics["relaxation"]["found"]
    assert found["setting"] == "feed_limit" and 55.0 < found["value"] <= 108.0
    assert snakeplan.plan("paper-5.1", feed_limit=found["value"], threads=1, seed=1, stop="first-feasible").feasible


def test_the_search_keeps_to_its_time_and_can_be_off():
    r = snakeplan.plan("paper-5.1", feed_limit=20.0, theta_max_deg=10.0, threads=1, seed=1, time_limit_s=0.5,
                       relax_time_s=1.0)
    search = r.metrics["relaxation"]
    assert not r.feasible and search["time_s"] < 1.0 + 0.6  # a replan stops at its own limit (checked between iterations)
    off = snakeplan.plan("paper-5.1", theta_max_deg=20.0, threads=1, seed=1, max_attempts=1, relax_time_s=0.0)
    assert not off.feasible and off.metrics["relaxation"] is None and off.metrics["blockers"]


def test_a_feasible_plan_has_no_blockers():
    r = snakeplan.plan("paper-5.1", threads=1, seed=1, stop="first-feasible")
    assert r.feasible and r.metrics["blockers"] == [] and r.metrics["relaxation"] is None


def test_the_cli_names_the_blocker_and_the_relaxation(tmp_path):
    from click.testing import CliRunner

    from snakeplan.cli import main

    out = CliRunner().invoke(main, ["plan", "paper-5.1", "--out", str(tmp_path / "o"), "--theta-max", "20",
                                    "--seed", "1", "--threads", "1", "--no-report", "--quiet"])
    text = " ".join(out.output.split())
    assert "blocked by" in text and "bend_limit" in text
    assert "would be feasible" in text and "theta_max_deg" in text
