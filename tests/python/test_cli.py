"""The snakeplan command end to end: exit codes (0 / 1 / 2), files written, clean messages for
bad input and no partial output on error."""
import json

import numpy as np
import tomllib

import pytest
from click.testing import CliRunner

from frontend_helpers import hand_plan
from snakeplan import cli
from snakeplan.plan_io import dumps_plan
from snakeplan.scenario import builtin_text, load_scenario

FAST = ["--swarm-size", "24", "--iterations", "40", "--seed", "3", "--threads", "1", "--quiet"]


@pytest.fixture
def runner():
    return CliRunner()


def _run(runner, *args):
    return runner.invoke(cli.main, [str(a) for a in args], catch_exceptions=False)


def _listing(directory):
    return sorted(p.name for p in directory.iterdir()) if directory.exists() else []


@pytest.mark.parametrize("command", [[], ["plan"], ["scenarios"], ["report"], ["verify"], ["export"]])
def test_help_on_every_command(runner, command):
    result = _run(runner, *command, "--help")
    assert result.exit_code == 0
    assert "Usage: " in result.output and "--help" in result.output


def test_scenarios_lists_and_shows_the_builtins(runner, tmp_path):
    result = _run(runner, "scenarios")
    assert result.exit_code == 0
    for name in ("paper-5.1", "paper-5.2", "paper-5.3"):
        assert name in result.output
    shown = _run(runner, "scenarios", "--show", "paper-5.3")
    assert shown.exit_code == 0 and shown.output == builtin_text("paper-5.3")
    copy = tmp_path / "mine.toml"
    copy.write_text(shown.output)
    assert load_scenario(copy).targets == load_scenario("paper-5.3").targets
    missing = runner.invoke(cli.main, ["scenarios", "--show", "paper-9"])
    assert missing.exit_code == 2
    assert "no built-in scenario 'paper-9'" in missing.output and "Traceback" not in missing.output


@pytest.mark.parametrize("edit,message", [
    (("theta_max_deg = 30.0", "theta_max_deg = 0.0"), "bad.toml: manipulator.theta_max_deg: must be in (0, 180) degrees, got 0"),
    (("points = [[50, 30, 0]]", "points = [[50, 30, -5]]"), "bad.toml: targets.points[0]: [50.0, 30.0, -5.0] is outside the tank"),
    (("num_links = 12", "num_links = 12\ncolour = 'red'"), "bad.toml: manipulator.colour: unknown key"),
    (("center = [0, 0, 10]", "center = [0, 0, 2]"), "bad.toml: obstacles.spheres[17]: (id 17) overlaps the entrance"),
])
def test_bad_scenario_exits_2_with_the_message_and_writes_nothing(runner, tmp_path, edit, message):
    bad = tmp_path / "bad.toml"
    bad.write_text(builtin_text("paper-5.1").replace(*edit, 1))
    out = tmp_path / "out"
    result = runner.invoke(cli.main, ["plan", str(bad), "--out", str(out)] + FAST)
    assert result.exit_code == 2
    assert message in result.output
    assert "Traceback" not in result.output
    assert not out.exists()
    assert _listing(tmp_path) == ["bad.toml"]


def test_truncated_or_missing_scenario_exits_2(runner, tmp_path):
    cut = tmp_path / "cut.toml"
    text = builtin_text("paper-5.1")
    cut.write_text(text[: text.index("radius = 1.0", 2500)])
    result = runner.invoke(cli.main, ["plan", str(cut), "--out", str(tmp_path / "out")])
    assert result.exit_code == 2 and "cut.toml: not valid TOML" in result.output
    result = runner.invoke(cli.main, ["plan", str(tmp_path / "nope.toml"), "--out", str(tmp_path / "out")])
    assert result.exit_code == 2 and "no such file or built-in scenario" in result.output
    result = runner.invoke(cli.main, ["plan", "paper-5.1", "--out", str(tmp_path / "out"), "--stop", "sometime"])
    assert result.exit_code == 2  # click's own usage error
    assert not (tmp_path / "out").exists()


def test_plan_end_to_end_writes_everything_and_verifies(runner, tmp_path):
    out = tmp_path / "run"
    result = runner.invoke(cli.main, ["plan", "paper-5.1", "--out", str(out)] + FAST)
    assert result.exit_code == 0, result.output  # the paper's Sec. 5.1 case is feasible even on this small budget
    plan = json.loads((out / "plan.json").read_text())
    assert plan["metrics"]["feasible"] is True and plan["metrics"]["verified"] is True
    assert plan["metrics"]["max_theta_deg"] < 30.0
    names = _listing(out)
    for expected in ("plan.json", "trajectory.csv", "report.html", "motion.gif", "scene.png", "bending_angles.png",
                     "rotation_angles.png", "base_motion.png", "convergence.png"):
        assert expected in names
    assert not [n for n in _listing(tmp_path) if n.endswith(".partial")]
    for text in ("feasible", "max theta vs theta_max", "min clearance", "evaluations", "time to first feasible", "total time"):
        assert text in result.output
    assert plan["optimizer"]["seed"] == 3 and plan["optimizer"]["swarm_size"] == 24
    header = (out / "trajectory.csv").read_text().splitlines()[0].split(",")
    assert header[:3] == ["time_s", "s_cm", "s_dot_cm_s"] and len(header) == 3 + 2 * 12 + 3
    verified = _run(runner, "verify", out / "plan.json")
    assert verified.exit_code == 0 and "all checks passed" in verified.output, verified.output


def test_infeasible_plan_exits_1_and_still_writes_the_best_attempt(runner, tmp_path):
    out = tmp_path / "run"
    result = runner.invoke(cli.main, ["plan", "paper-5.1", "--out", str(out), "--theta-max", "8", "--no-report"] + FAST)
    assert result.exit_code == 1, result.output
    plan = json.loads((out / "plan.json").read_text())
    assert plan["metrics"]["feasible"] is False and plan["metrics"]["reason"]
    assert plan["metrics"]["max_theta_deg"] > 8
    assert _listing(out) == ["plan.json", "trajectory.csv"]
    verified = _run(runner, "verify", out / "plan.json")
    assert verified.exit_code == 1 and "theta <= theta_max" in verified.output


def test_same_seed_same_plan_any_thread_count(runner, tmp_path):
    plans = []
    for threads in ("1", "2"):
        out = tmp_path / f"t{threads}"
        args = ["plan", "paper-5.1", "--out", str(out), "--no-report"] + FAST
        args[args.index("--threads") + 1] = threads
        runner.invoke(cli.main, args)
        plans.append(json.loads((out / "plan.json").read_text()))
    assert plans[0]["segments"] == plans[1]["segments"]
    assert plans[0]["motion"]["theta_deg"] == plans[1]["motion"]["theta_deg"]


def test_a_failing_report_leaves_no_partial_output(runner, tmp_path, monkeypatch):
    def broken(plan, out_dir):
        (out_dir / "scene.png").write_bytes(b"half")
        raise RuntimeError("figure failed")

    monkeypatch.setattr(cli, "_build_report", broken)
    out = tmp_path / "run"
    result = runner.invoke(cli.main, ["plan", "paper-5.1", "--out", str(out)] + FAST)
    # issue 13: a failing report never costs the plan; no half-written figure is left
    assert result.exit_code in (0, 1) and "the report was not written" in result.output
    assert _listing(out) == ["plan.json", "trajectory.csv"]
    assert _listing(tmp_path) == ["run"]


@pytest.fixture
def plan_file(tmp_path):
    path = tmp_path / "plan.json"
    path.write_text(dumps_plan(hand_plan("paper-5.1")))
    return path


def test_verify_exit_codes(runner, tmp_path, plan_file):
    result = _run(runner, "verify", plan_file)  # the hand path hits the sphere above the hole
    assert result.exit_code == 1
    assert "FAILED: clearance" in result.output and "obstacle id 17" in result.output
    plan = json.loads(plan_file.read_text())
    plan["obstacles"] = [o for o in plan["obstacles"] if o["id"] != 17]
    good = tmp_path / "good.json"
    good.write_text(json.dumps(plan))
    assert _run(runner, "verify", good).exit_code == 0
    plan["motion"]["theta_deg"][10][3] += 1.0
    good.write_text(json.dumps(plan))
    tampered = _run(runner, "verify", good)
    assert tampered.exit_code == 1 and "theta matches the joints" in tampered.output
    for content, message in (("{not json", "not valid JSON"), ('{"format": "other"}', "format: expected 'snakeplan.plan'")):
        bad = tmp_path / "bad.json"
        bad.write_text(content)
        result = runner.invoke(cli.main, ["verify", str(bad)])
        assert result.exit_code == 2 and message in result.output and "Traceback" not in result.output
    result = runner.invoke(cli.main, ["verify", str(tmp_path / "absent.json")])
    assert result.exit_code == 2 and "no such file" in result.output


def test_export_writes_csv_and_json(runner, tmp_path, plan_file):
    result = _run(runner, "export", plan_file, "--format", "csv")
    assert result.exit_code == 0
    lines = result.output.splitlines()
    assert lines[0].startswith("time_s,s_cm,s_dot_cm_s,theta_1_deg") and lines[0].endswith("tip_x_cm,tip_y_cm,tip_z_cm")
    rows = np.asarray([line.split(",") for line in lines[1:]], dtype=float)
    assert np.allclose(np.diff(rows[:-1, 0]), 0.01)  # the default period, 10 ms
    out = tmp_path / "traj.json"  # no --format: the suffix decides
    result = _run(runner, "export", plan_file, "--period", "0.5", "--out", out)
    assert result.exit_code == 0
    data = json.loads(out.read_text())
    assert data["period_s"] == 0.5 and len(data["columns"]) == 3 + 24 + 3
    assert np.allclose(np.diff(np.asarray(data["rows"])[:-1, 0]), 0.5)
    result = runner.invoke(cli.main, ["export", str(plan_file), "--out", str(tmp_path / "x.txt")])
    assert result.exit_code == 2 and "--format" in result.output
    for period in ("0", "-1", "nan"):
        result = runner.invoke(cli.main, ["export", str(plan_file), "--period", period, "--out", str(tmp_path / "x.csv")])
        assert result.exit_code == 2 and "--period" in result.output
        assert not (tmp_path / "x.csv").exists()


def test_report_command_rebuilds_the_figures(runner, tmp_path, plan_file):
    out = tmp_path / "figs"
    result = _run(runner, "report", plan_file, "--out", out)
    assert result.exit_code == 0, result.output
    assert "report.html" in _listing(out) and "bending_angles.png" in _listing(out)
    result = runner.invoke(cli.main, ["report", str(tmp_path / "absent.json"), "--out", str(tmp_path / "f2")])
    assert result.exit_code == 2 and not (tmp_path / "f2").exists()


def test_the_console_script_is_declared():
    with open(__file__.rsplit("/tests/", 1)[0] + "/pyproject.toml", "rb") as handle:
        project = tomllib.load(handle)
    assert project["project"]["scripts"]["snakeplan"] == "snakeplan.console:main"


def test_out_directory_handling(runner, tmp_path):
    nested = tmp_path / "a" / "b" / "run"
    result = runner.invoke(cli.main, ["plan", "paper-5.1", "--out", str(nested), "--no-report"] + FAST)
    assert result.exit_code == 0, result.output
    assert _listing(nested) == ["plan.json", "trajectory.csv"]
    assert _listing(tmp_path / "a" / "b") == ["run"]  # no staging directory left behind
    blocker = tmp_path / "file"
    blocker.write_text("x")
    result = runner.invoke(cli.main, ["plan", "paper-5.1", "--out", str(blocker)] + FAST)
    assert result.exit_code == 2 and "exists and is not a directory" in result.output
    assert blocker.read_text() == "x"
