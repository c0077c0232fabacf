"""Issue 13 cases 8, 9 and 12: a plan.json the verifier could be fooled by, or that asks for
more than fits, is refused (exit 2, the field or option named, no traceback), never passed."""
import copy
import json
import warnings

import numpy as np
import pytest
from click.testing import CliRunner

from frontend_helpers import hand_plan
from snakeplan import cli
from snakeplan._core import SnakeplanError
from snakeplan.plan_io import dumps_plan
from snakeplan.plan_values import PlanValueError
from snakeplan.sizes import SizeError
from snakeplan.verify import verify_plan

NAN = float("nan")


@pytest.fixture(scope="module")
def good_plan():
    plan = json.loads(dumps_plan(hand_plan("paper-5.1")))
    plan["obstacles"] = [o for o in plan["obstacles"] if o["id"] != 17]
    assert verify_plan(plan).passed
    return plan


def _set(path, value):
    def edit(plan):
        *parents, last = path
        node = plan
        for key in parents:
            node = node[key]
        node[last] = value
    return edit


# (what is changed, the field the refusal must name)
HOSTILE = [
    (_set(["safety_margin"], NAN), "safety_margin"),
    (_set(["safety_margin"], -100.0), "safety_margin"),
    (_set(["manipulator", "diameter"], -100.0), "manipulator.diameter"),
    (_set(["manipulator", "diameter"], NAN), "manipulator.diameter"),
    (_set(["manipulator", "theta_max_deg"], 1e9), "manipulator.theta_max_deg"),
    (_set(["manipulator", "theta_max_deg"], NAN), "manipulator.theta_max_deg"),
    (_set(["manipulator", "link_length"], None), "manipulator.link_length"),
    (_set(["manipulator", "feed_limit"], -1.0), "manipulator.feed_limit"),
    (_set(["manipulator", "num_links"], True), "manipulator.num_links"),
    (_set(["obstacles", 3, "center"], [NAN, 0.0, 0.0]), "obstacles[3].center"),
    (_set(["obstacles", 3, "radius"], -1.0), "obstacles[3].radius"),
    (_set(["obstacles", 3, "type"], "blob"), "obstacles[3].type"),
    (_set(["targets", 0], [NAN, 30.0, 0.0]), "targets"),
    (_set(["tank", "min"], [NAN, -40.0, 0.0]), "tank.min"),
    (_set(["tank", "max"], [-100.0, 40.0, 30.0]), "tank.min"),
    (_set(["tank", "entrance_diameter"], 0.0), "tank.entrance_diameter"),
    (_set(["tank", "wall_clearance"], float("inf")), "tank.wall_clearance"),
    (_set(["path", "entrance_index"], 10 ** 9), "path.entrance_index"),
    (_set(["path", "entrance_index"], -1), "path.entrance_index"),
    (_set(["motion", "period"], None), "motion.period"),
    (_set(["motion", "period"], float("inf")), "motion.period"),
    (_set(["motion", "base_s", 4], NAN), "motion.base_s"),
    (_set(["metrics", "dense_substeps"], 10 ** 9), "metrics.dense_substeps"),
]


@pytest.mark.parametrize("edit, field", HOSTILE)
def test_api_refuses_a_plan_that_is_not_well_formed(good_plan, edit, field):
    plan = copy.deepcopy(good_plan)
    edit(plan)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # refused before any arithmetic on the bad value
        with pytest.raises(PlanValueError, match=f"not a well-formed plan: {field.replace('[', '.').replace(']', '.')}"):
            verify_plan(plan)


def _repeat_step_time(plan):
    plan["timing"]["time_s"][5] = plan["timing"]["time_s"][4]


def _mesh_triangle(index):
    def edit(plan):
        plan["obstacles"][2] = {"id": plan["obstacles"][2]["id"], "type": "mesh", "center": [0.0, 0.0, 0.0],
                                "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, index]]}
    return edit


# Well-formed but extreme plans that once gave RuntimeWarnings (overflow, 0/0) to API callers:
# (edit, "fails" = verify must report a failed check, None = either outcome; export must not warn)
EXTREME = [
    (_set(["timing", "limits", "roll_rate_deg"], 1e308), None),       # limit x dt overflows: bounds nothing
    (_set(["timing", "limits", "feed_speed"], 1e308), "fails"),       # ... and the re-timing differs
    (_set(["timing", "limits", "bend_accel_deg"], 1e-320), "fails"),  # |accel| / subnormal overflows
    (_repeat_step_time, "fails"),                                     # dt = 0 between two steps
    (_set(["path", "points", 9, 1], 1e9), "fails"),                   # a far point: zero-length directions
    (lambda plan: plan["motion"]["joints"][3].__setitem__(2, list(plan["motion"]["joints"][3][1])), "fails"),
]


@pytest.mark.parametrize("edit, expected", EXTREME)
def test_api_extreme_values_verify_and_export_without_warnings(good_plan, edit, expected):
    from snakeplan.export import trajectory

    plan = copy.deepcopy(good_plan)
    edit(plan)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        report = verify_plan(plan)
        if expected == "fails":
            assert not report.passed, [c.name for c in report.checks]
        try:
            trajectory(plan, 0.05)
        except (ValueError, SnakeplanError):
            pass  # a refusal (the engine's "timing stalls" included) is fine; a warning or any other exception is not


@pytest.mark.parametrize("index", [1e308, -1e308, 2 ** 70, float("nan")])
def test_api_a_mesh_index_too_large_for_an_integer_is_refused_by_verify_and_export(good_plan, index):
    from snakeplan.export import trajectory

    plan = copy.deepcopy(good_plan)
    _mesh_triangle(index)(plan)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(PlanValueError, match=r"obstacles\.2\.triangles|obstacles\[2\]\.triangles"):
            verify_plan(plan)
        with pytest.raises(ValueError, match="triangles"):
            trajectory(plan, 0.05)


@pytest.mark.parametrize("edit, field", HOSTILE)
def test_cli_verify_and_export_exit_2_naming_the_field(good_plan, edit, field, tmp_path):
    plan = copy.deepcopy(good_plan)
    edit(plan)
    path = tmp_path / "plan.json"
    path.write_text(json.dumps(plan).replace("NaN", "NaN"))
    for command in (["verify", str(path)], ["export", str(path), "--out", str(tmp_path / "t.csv")]):
        result = CliRunner().invoke(cli.main, command)
        assert result.exit_code == 2, (command, result.output)
        assert field in result.output and "Traceback" not in result.output
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plan.json"]


def _obstacle_edit(index, **fields):
    def edit(plan):
        plan["obstacles"][index] = {**plan["obstacles"][index], **fields}
    return edit


def _drop(index, key):
    def edit(plan):
        del plan["obstacles"][index][key]
    return edit


# One reader (plan_values.plan_obstacle) for verify, export and the report: each refuses these
# naming the field (the good plan's first obstacles are spheres).
BAD_OBSTACLES = [
    (_obstacle_edit(3, type="Sphere"), "obstacles[3].type"),       # no case folding: the writer writes lower case
    (_drop(3, "type"), "obstacles[3].type"),                       # no default type
    (_drop(3, "id"), "obstacles[3].id"),
    (_obstacle_edit(3, id=-1), "obstacles[3].id"),                 # -1 means 'none' in results
    (_obstacle_edit(3, radius=float("nan")), "obstacles[3].radius"),
    (_obstacle_edit(3, center=[0.0, 1.0]), "obstacles[3].center"),
    (_obstacle_edit(3, rotation=[[2.0, 0, 0], [0, 1, 0], [0, 0, 1]]), "obstacles[3].rotation"),
    (lambda plan: plan["obstacles"].__setitem__(1, "sphere"), "obstacles[1]"),
    (_mesh_triangle(3), "obstacles[2].triangles"),                 # an index past the three vertices
    (_obstacle_edit(2, type="mesh", vertices=[[0, 0, 0], [1, 0, 0], [0, 1, 0]], triangles=[]), "obstacles[2].triangles"),
]


@pytest.mark.parametrize("edit, field", BAD_OBSTACLES)
def test_api_verify_export_and_report_refuse_a_bad_obstacle_naming_the_field(good_plan, edit, field, tmp_path):
    from snakeplan.export import trajectory
    from snakeplan.report import build_report

    plan = copy.deepcopy(good_plan)
    edit(plan)
    pattern = "not a well-formed plan: " + field.replace("[", r"\[").replace("]", r"\]")
    for call in (lambda: verify_plan(plan), lambda: trajectory(plan, 0.05), lambda: build_report(plan, tmp_path / "r")):
        with pytest.raises(PlanValueError, match=pattern):
            call()
    assert not (tmp_path / "r").exists()  # refused before anything is written


def test_the_lenient_sizes_the_engine_accepts_are_read_by_all_three(good_plan):
    """Sizes >= 0, not > 0: the engine plans with a radius-0 sphere or a flat box, so the readers
    must not refuse a plan holding one."""
    from snakeplan.export import trajectory
    from snakeplan.obstacle import Obstacle
    from snakeplan.plan_view import view_plan

    plan = copy.deepcopy(good_plan)
    point, flat = Obstacle.sphere(90, (50.0, 30.0, 25.0), 0.0), Obstacle.box(91, (50.0, -30.0, 25.0), (1.0, 0.0, 1.0))
    point.to_core(), flat.to_core()  # the engine takes both
    plan["obstacles"] += [point.to_dict(), flat.to_dict()]
    assert verify_plan(plan).passed
    assert [o.id for o in view_plan(plan).obstacles][-2:] == [90, 91]
    assert len(trajectory(plan, 0.05).time) > 0


@pytest.mark.parametrize("edit, field", BAD_OBSTACLES[:3] + BAD_OBSTACLES[8:9])
def test_cli_verify_report_and_export_exit_2_naming_the_obstacle_field(good_plan, edit, field, tmp_path):
    plan = copy.deepcopy(good_plan)
    edit(plan)
    path = tmp_path / "plan.json"
    path.write_text(json.dumps(plan))
    for command in (["verify", str(path)], ["report", str(path), "--out", str(tmp_path / "r"), "-q"],
                    ["export", str(path), "--out", str(tmp_path / "t.csv")]):
        result = CliRunner().invoke(cli.main, command)
        assert result.exit_code == 2, (command, result.output)
        assert field in result.output and "Traceback" not in result.output, (command, result.output)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plan.json"]


@pytest.mark.parametrize("substeps", [10 ** 6, 10 ** 12])
def test_a_dense_replay_that_cannot_fit_is_refused_before_allocating(good_plan, tmp_path, substeps):
    with pytest.raises(SizeError, match="substeps"):
        verify_plan(good_plan, substeps)
    path = tmp_path / "plan.json"
    path.write_text(json.dumps(good_plan))
    result = CliRunner().invoke(cli.main, ["verify", str(path), "--substeps", str(substeps)])
    assert result.exit_code == 2 and "substeps" in result.output and "Traceback" not in result.output


@pytest.mark.parametrize("substeps", [0, -3, 2.5, True, "10"])
def test_api_substeps_must_be_a_positive_integer(good_plan, substeps):
    with pytest.raises(ValueError, match="substeps"):
        verify_plan(good_plan, substeps)


def _empty_motion(plan):
    plan = copy.deepcopy(plan)
    for key in ("joints", "theta_deg", "phi_relative_deg", "phi_azimuth_deg", "base_s", "base_speed"):
        plan["motion"][key] = []
    plan["path"]["stops"] = []
    plan["metrics"]["reason"] = "the arm cannot reach the first target"
    return plan


def test_an_empty_motion_is_a_failed_check_with_the_planners_reason(good_plan):
    report = verify_plan(_empty_motion(good_plan))
    assert not report.passed and "cannot reach the first target" in report.failed[0].detail


def test_cli_an_empty_motion_fails_verify_with_the_planners_reason(good_plan, tmp_path):
    path = tmp_path / "plan.json"
    path.write_text(json.dumps(_empty_motion(good_plan)))
    result = CliRunner().invoke(cli.main, ["verify", str(path)])
    assert result.exit_code == 1 and "cannot reach the first target" in result.output, result.output
    assert "Traceback" not in result.output and result.exception is None or isinstance(result.exception, SystemExit)


@pytest.mark.parametrize("period", ["1e-6", "1e-300"])
def test_an_export_period_that_cannot_fit_is_refused_naming_the_option(good_plan, tmp_path, period):
    from snakeplan.export import trajectory

    with pytest.raises(SizeError, match="period"):
        trajectory(good_plan, float(period))
    path = tmp_path / "plan.json"
    path.write_text(json.dumps(good_plan))
    result = CliRunner().invoke(cli.main, ["export", str(path), "--period", period, "--out", str(tmp_path / "t.csv")])
    assert result.exit_code == 2 and "--period" in result.output and "Traceback" not in result.output
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plan.json"]
