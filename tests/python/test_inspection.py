"""Inspection targets end to end: approach directions and stand-offs planned by the C++ planner
and re-checked by ``verify``; infeasible approaches named; several insertions when needed."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from snakeplan import _core
from snakeplan.inspection import plan_inspection, plan_insertion
from snakeplan.inspection_targets import make_target
from snakeplan.plan_io import read_plan
from snakeplan.planning import scenario_map
from snakeplan.scenario import ObstacleSpec, ObstaclesSpec, load_scenario
from snakeplan.verify import verify_plan


@pytest.fixture(scope="module")
def paper():
    return load_scenario("paper-5.1").with_overrides(threads=2)


def target(*args, **kwargs):
    t, errors = make_target(*args, **kwargs)
    assert not errors, errors
    return t


def verified(result, tmp_path, name="plan.json"):
    path = result.save(tmp_path / name)
    report = verify_plan(read_plan(path))
    assert report.passed, [c for c in report.failed]
    return report


@pytest.mark.parametrize("name", ["paper-5.1", "paper-5.2", "paper-5.3"])
def test_paper_maps_are_unchanged_without_approaches(name):
    s = load_scenario(name)
    plain = scenario_map(s)
    targets = [_core.ChainTarget(np.asarray(p, dtype=float)) for p in s.targets.points]
    tank = _core.Tank(min_corner=np.asarray(s.tank.min), max_corner=np.asarray(s.tank.max),
                      entrance=np.asarray(s.tank.entrance), entrance_diameter=s.tank.entrance_diameter,
                      wall_clearance=s.tank.wall_clearance)
    core = _core.target_chain_map(targets, tank, s.planner.bezier_order, s.planner.tangent_entry)
    np.testing.assert_array_equal(core.A, plain.A)
    np.testing.assert_array_equal(core.b, plain.b)
    np.testing.assert_array_equal(core.lower, plain.lower)
    np.testing.assert_array_equal(core.upper, plain.upper)
    assert core.approaches == []


def test_floor_target_approached_straight_down_plans_under_26_deg_and_verifies(paper, tmp_path):
    down = target((40, 30, 0), (0, 0, -1), 5.0)
    result = plan_insertion(paper.with_overrides(theta_max_deg=30.0), [down])
    assert result.feasible, result.reason
    assert result.max_theta_deg < 26.0
    report = verified(result, tmp_path)
    names = [c.name for c in report.checks]
    assert "approach directions" in names and "stand-off" in names
    plan = read_plan(tmp_path / "plan.json")
    assert plan["target_details"][0]["approach"] == [0.0, 0.0, -1.0]
    # The tip link at the target (the last step) points down within the tolerance.
    joints = np.asarray(plan["motion"]["joints"])
    link = joints[-1, -1] - joints[-1, -2]
    assert np.degrees(np.arccos(-link[2] / np.linalg.norm(link))) <= 5.0


def test_wall_target_approached_along_its_normal_with_a_standoff_verifies(paper, tmp_path):
    # The wall x = 60: its inward normal is -x; the tip travels against it, into the wall, and
    # stops 4 before it.
    wall = target((60, 0, 15), (1, 0, 0), 5.0, standoff=4.0)
    result = plan_insertion(paper, [wall])
    assert result.feasible, result.reason
    assert np.allclose(result.joints[-1, -1], (56, 0, 15))
    verified(result, tmp_path)


def test_standoff_check_fails_when_the_tip_stops_elsewhere(paper, tmp_path):
    result = plan_insertion(paper, [target((40, 30, 0), (0, 0, -1), 5.0, standoff=2.0)])
    path = result.save(tmp_path / "plan.json")
    plan = read_plan(path)
    plan["target_details"][0]["standoff"] = 3.0  # claims another stand-off than the motion has
    failed = [c.name for c in verify_plan(plan).failed]
    assert failed == ["stand-off"]


def test_approach_into_an_obstacle_is_infeasible_and_names_it(paper):
    lid = ObstacleSpec(id=99, type="box", center=(40.0, 30.0, 12.0), half_extents=(8.0, 8.0, 3.0))
    s = replace(paper, obstacles=ObstaclesSpec(paper.obstacles.safety_margin, paper.obstacles.items + (lid,)))
    result = plan_insertion(s, [target((40, 30, 0), (0, 0, -1), 5.0)])
    assert not result.feasible
    assert "approach to target 0" in result.reason and "obstacle 99" in result.reason


def test_two_floor_targets_approached_downwards_need_two_insertions_that_both_verify(paper, tmp_path):
    targets = [target((40, 30, 0), (0, 0, -1), 5.0), target((-40, 30, 0), (0, 0, -1), 5.0)]
    given = plan_inspection(paper, targets, order="given")
    assert not given.feasible  # one C1 insertion cannot leave a floor target downwards
    best = plan_inspection(paper, targets, order="best")
    assert best.feasible and best.complete and best.exact
    assert sorted(best.groups) == [(0,), (1,)]
    assert best.reached == 2 and best.unreachable == ()
    for i, insertion in enumerate(best.insertions):
        verified(insertion, tmp_path, f"plan-{i}.json")
    summary = best.summary()
    assert [g["targets"] for g in summary["insertions"]] == [list(g) for g in best.groups]
    assert summary["total_feed"] == pytest.approx(2 * sum(p.metrics["max_base_s"] for p in best.insertions))


def _entry(entry: str):
    """The scenario reader's verdict on one ``targets.points`` entry (the second): (targets, problems)."""
    from snakeplan.scenario import ScenarioError, parse_scenario

    try:
        return parse_scenario(f'name = "e"\n[targets]\npoints = [[10, 20, 5], {entry}]\n').targets, []
    except ScenarioError as error:
        return None, error.errors


def test_entries_are_validated_naming_the_field():
    targets, problems = _entry("{ at = [1, 2, 3], approach = [0, 0, -2], standoff = 1.5 }")
    assert not problems and targets.details[0].approach is None
    t = targets.details[1]
    assert t.approach == (0.0, 0.0, -1.0) and t.tip == (1.0, 2.0, 4.5) and t.approach_tolerance_deg == 5.0
    cases = {
        "targets.points[1].approach": "{ at = [1, 2, 3], approach = [0, 0, 0] }",
        "targets.points[1].approach_tolerance_deg": "{ at = [1, 2, 3], approach = [0, 0, 1], approach_tolerance_deg = 95 }",
        "targets.points[1].standoff": "{ at = [1, 2, 3], standoff = 2.0 }",
        "targets.points[1].tolerance": "{ at = [1, 2, 3], tolerance = 2.0 }",
        "targets.points[1].at": "{ approach = [0, 0, 1] }",
    }
    for field, entry in cases.items():
        targets, problems = _entry(entry)
        assert targets is None and any(name == field for name, _ in problems), (field, problems)
    _, problems = _entry("{ at = [1, 2, 3], approach = [nan, 0, 1] }")
    assert problems[0][0].startswith("targets.points[1].approach") and "finite" in problems[0][1]
    _, problems = _entry("{ at = [1, 2, 3], approach = [0, 0, 1], approach_tolerance_deg = -1 }")
    assert problems and "[0, 90]" in problems[0][1]


def test_outputs_one_directory_per_insertion_with_retraction(paper, tmp_path):
    from frontend_helpers import read_trajectory
    from snakeplan.inspection_output import write_inspection

    targets = [target((40, 30, 0), (0, 0, -1), 5.0), target((-40, 30, 0), (0, 0, -1), 5.0)]
    best = plan_inspection(paper, targets, order="best")
    files = write_inspection(best, tmp_path)
    assert (tmp_path / "inspection.json").exists() and (tmp_path / "inspection.png").exists()
    for i, insertion in enumerate(best.insertions, start=1):
        traj = read_trajectory(tmp_path / f"insertion-{i}" / "trajectory.csv")
        rows = (len(traj.s) + 1) // 2  # the timed insertion, then its mirror image in time
        assert len(traj.s) == 2 * rows - 1
        assert traj.s[rows - 1] == pytest.approx(insertion.base_s[-1], abs=1e-6)  # reaches the last pose
        np.testing.assert_allclose(traj.s[rows - 1:], traj.s[:rows][::-1], atol=1e-12)  # out the way it came
        np.testing.assert_allclose(traj.theta_deg[-1], traj.theta_deg[0], atol=1e-12)
        np.testing.assert_allclose(np.diff(traj.time), np.diff(traj.time)[::-1], atol=1e-6)  # same speeds back
        assert traj.s[-1] == pytest.approx(0.0, abs=1e-12)
    assert len(files) == 2 * len(best.insertions) + 3
    assert (tmp_path / "report.html").exists()


def test_scenario_entries_order_and_validation_through_the_field_table(tmp_path):
    from snakeplan.scenario import ScenarioError

    good = tmp_path / "good.toml"
    good.write_text('name = "g"\n[targets]\npoints = [[20.0, 15.0, 15.0], '
                    '{ at = [40.0, 30.0, 0.0], approach = [0.0, 0.0, -2.0], standoff = 1.0 }]\norder = "best"\n')
    s = load_scenario(good)
    assert s.targets.order == "best" and s.targets.has_approaches
    assert s.targets.tips() == ((20.0, 15.0, 15.0), (40.0, 30.0, 1.0))
    assert s.targets.details[1].approach == (0.0, 0.0, -1.0) and s.targets.details[1].approach_tolerance_deg == 5.0
    assert load_scenario("paper-5.2").targets.to_dict() == [[20.0, 15.0, 15.0], [50.0, 40.0, 0.0]]  # unchanged form
    bad = tmp_path / "bad.toml"
    bad.write_text('name = "b"\n[targets]\norder = "fast"\npoints = ['
                   '{ at = [40.0, 30.0, 0.0], approach = [0.0, 0.0, 0.0] }, '
                   '{ at = [4.0, 3.0, 0.0], approach = [0.0, nan, 1.0], approach_tolerance_deg = 95 }]\n')
    with pytest.raises(ScenarioError) as error:
        load_scenario(bad)
    fields = [name for name, _ in error.value.errors]
    assert fields == ["targets.order", "targets.points[0].approach", "targets.points[1].approach[1]",
                      "targets.points[1].approach_tolerance_deg"]
    assert "zero-length" in error.value.errors[1][1] and "[0, 90]" in error.value.errors[3][1]


def test_plan_of_a_scenario_with_an_approach_carries_the_details(tmp_path):
    from snakeplan.planning import plan

    path = tmp_path / "floor.toml"
    path.write_text('name = "f"\n[targets]\npoints = [{ at = [40.0, 30.0, 0.0], approach = [0.0, 0.0, -1.0] }]\n'
                    '[planner]\nthreads = 2\n')
    result = plan(path)
    assert result.feasible, result.reason
    verified(result, tmp_path)
    assert result.to_dict()["target_details"][0]["approach"] == [0.0, 0.0, -1.0]


def test_cli_plans_best_order_into_one_directory_per_insertion(tmp_path):
    from click.testing import CliRunner

    from snakeplan.cli import main

    path = tmp_path / "two.toml"
    path.write_text('name = "two"\n[targets]\norder = "best"\npoints = ['
                    '{ at = [-40.0, 30.0, 0.0], approach = [0.0, 0.0, -1.0] }, '
                    '{ at = [40.0, 30.0, 0.0], approach = [0.0, 0.0, -1.0] }]\n[planner]\nthreads = 2\n')
    out = tmp_path / "out"
    result = CliRunner().invoke(main, ["plan", str(path), "--out", str(out)])
    assert result.exit_code == 0, result.output
    assert "insertion 2" in result.output and "verify passed" in result.output
    assert (out / "insertion-1" / "plan.json").exists() and (out / "insertion-2" / "trajectory.csv").exists()
    assert (out / "inspection.json").exists() and (out / "inspection.png").exists()
    assert (out / "report.html").exists()
    assert "motion time" in result.output and "(timed, in and out)" in result.output


def test_coverage_with_normal_approach_plans_into_each_surface(tmp_path):
    from snakeplan.reach.api import coverage
    from snakeplan.reach.grid import SURFACE_APPROACH

    result = coverage("paper-5.1", spacing=40.0, surface=["floor", "wall_xmax"], workers=1, approach="normal",
                      stop="first-feasible")
    approaches = result.grid.target_approaches()
    assert set(approaches) == {SURFACE_APPROACH["floor"], SURFACE_APPROACH["wall_xmax"]}
    assert result.metadata["approach"] == "normal"
    assert len(result.table) == len(approaches) > 0
