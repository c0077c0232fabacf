"""Malformed input end to end, table-driven: the Python API, scenario files and the CLI. Every
case must give a clear message naming the field, never a traceback, a crash, a hang or a
partial output file. (The C++ API's table is tests/cpp/test_bad_input_api.cpp.)"""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path
from typing import Callable

import numpy as np
import pytest
from click.testing import CliRunner

import snakeplan
from snakeplan.cli import main as cli_main
from snakeplan.scenario import ScenarioError, load_scenario

NAN, INF = float("nan"), float("inf")
ARCH = np.array([[0, 0, 0], [0, 0, 20], [25, 15, 25], [50, 30, 0]], float)

# --- Python API --------------------------------------------------------------------------------

API_CASES: list[tuple[str, Callable[[], object], str]] = [
    ("NaN link length", lambda: snakeplan.Manipulator(link_length=NAN), "link_length"),
    ("zero link length", lambda: snakeplan.Manipulator(link_length=0.0), "link_length"),
    ("negative diameter", lambda: snakeplan.Manipulator(diameter=-4.0), "diameter"),
    ("zero links", lambda: snakeplan.Manipulator(num_links=0), "num_links"),
    ("fractional links", lambda: snakeplan.Manipulator(num_links=2.5), "num_links"),
    ("theta_max 0", lambda: snakeplan.Manipulator(theta_max_deg=0.0), "theta_max"),
    ("theta_max 180", lambda: snakeplan.Manipulator(theta_max_deg=180.0), "theta_max"),
    ("Bezier order 0", lambda: snakeplan.build_guide_path(ARCH[:1], snakeplan.Manipulator()), "control points"),
    ("infinite control point", lambda: snakeplan.build_guide_path(np.array([[0, 0, 0], [0, INF, 5.0]]), snakeplan.Manipulator()),
     "control point 1"),
    ("coincident control points", lambda: snakeplan.build_guide_path(np.ones((4, 3)), snakeplan.Manipulator()), "zero length"),
    ("wrongly shaped control points", lambda: snakeplan.build_guide_path(np.zeros((4, 2)), snakeplan.Manipulator()), "(k, 3)"),
    ("zero portions", lambda: snakeplan.build_guide_path(ARCH, snakeplan.Manipulator(), portions_per_segment=0), "portions"),
    ("unknown sampling", lambda: snakeplan.build_guide_path(ARCH, snakeplan.Manipulator(), sampling="random"), "sampling"),
    ("motion period 0", lambda: snakeplan.compute_motion(snakeplan.build_guide_path(ARCH, snakeplan.Manipulator()),
                                                         snakeplan.Manipulator(), period=0.0), "period"),
    ("tracker period -1", lambda: snakeplan.Tracker(ARCH, snakeplan.Manipulator(), period=-1.0), "period"),
    ("plan with swarm size 0", lambda: snakeplan.plan("paper-5.1", swarm_size=0), "swarm_size"),
    ("plan with iterations < 0", lambda: snakeplan.plan("paper-5.1", iterations=-1), "iterations"),
    ("plan with threads < 0", lambda: snakeplan.plan("paper-5.1", threads=-1), "threads"),
    ("plan with an unknown setting", lambda: snakeplan.plan("paper-5.1", swarm=10), "swarm"),
    ("plan of a missing scenario", lambda: snakeplan.plan("/nonexistent/tank.toml"), "no such file"),
]


@pytest.mark.parametrize("run, field", [c[1:] for c in API_CASES], ids=[c[0] for c in API_CASES])
def test_python_api_rejects_bad_input_naming_the_field(run, field):
    with pytest.raises(ValueError) as error:
        run()
    assert field in str(error.value)


# --- scenario files ------------------------------------------------------------------------------

BASE = """\
name = "bad-input"
[manipulator]
num_links = 12
link_length = 9.0
diameter = 4.0
theta_max_deg = 30.0
[tank]
min = [-60.0, -40.0, 0.0]
max = [60.0, 40.0, 30.0]
entrance = [0.0, 0.0, 0.0]
entrance_diameter = 10.0
[targets]
points = [[50.0, 30.0, 0.0]]
[planner]
swarm_size = 6
iterations = 3
portions_per_segment = 20
dense_substeps = 2
threads = 1
[obstacles]
safety_margin = 1.0
spheres = [{ id = 0, center = [30.0, 0.0, 10.0], radius = 1.0 }]
"""


def edit(old: str, new: str) -> Callable[[str], str]:
    def apply(text: str) -> str:
        assert old in text, old
        return text.replace(old, new)
    return apply


NOT_A_MESH = "not a mesh"
SCENARIO_CASES: list[tuple[str, Callable[[str], str], str]] = [
    ("empty file", lambda t: "", "empty"),
    ("truncated file", lambda t: t[: t.index("points = [[50.0") + 18], "not valid TOML"),
    ("NaN target coordinate", edit("[[50.0, 30.0, 0.0]]", "[[nan, 30.0, 0.0]]"), "targets.points[0][0]"),
    ("infinite tank corner", edit("max = [60.0,", "max = [inf,"), "tank.max[0]"),
    ("zero links", edit("num_links = 12", "num_links = 0"), "manipulator.num_links"),
    ("negative link length", edit("link_length = 9.0", "link_length = -9.0"), "manipulator.link_length"),
    ("zero diameter", edit("diameter = 4.0", "diameter = 0.0"), "manipulator.diameter"),
    ("theta_max 0", edit("theta_max_deg = 30.0", "theta_max_deg = 0.0"), "manipulator.theta_max_deg"),
    ("theta_max 180", edit("theta_max_deg = 30.0", "theta_max_deg = 180.0"), "manipulator.theta_max_deg"),
    ("wrong type", edit("link_length = 9.0", 'link_length = "nine"'), "manipulator.link_length"),
    ("vector of the wrong size", edit("entrance = [0.0, 0.0, 0.0]", "entrance = [0.0, 0.0]"), "tank.entrance"),
    ("unknown key", edit("diameter = 4.0", "diameter = 4.0\ncolour = 'red'"), "manipulator.colour"),
    ("unknown section", lambda t: t + "[optimiser]\nspeed = 3\n", "optimiser"),
    ("Bezier order 0", edit("swarm_size = 6", "swarm_size = 6\nbezier_order = 0"), "planner.bezier_order"),
    ("zero portions", edit("portions_per_segment = 20", "portions_per_segment = 0"), "planner.portions_per_segment"),
    ("swarm size 0", edit("swarm_size = 6", "swarm_size = 0"), "planner.swarm_size"),
    ("iterations < 0", edit("iterations = 3", "iterations = -5"), "planner.iterations"),
    ("threads < 0", edit("threads = 1", "threads = -1"), "planner.threads"),
    ("missing targets", edit("[targets]\npoints = [[50.0, 30.0, 0.0]]\n", ""), "targets"),
    ("target outside the tank", edit("[[50.0, 30.0, 0.0]]", "[[90.0, 30.0, 0.0]]"), "targets.points[0]"),
    ("target below the floor", edit("[[50.0, 30.0, 0.0]]", "[[50.0, 30.0, -4.0]]"), "targets.points[0]"),
    ("target at the entrance", edit("[[50.0, 30.0, 0.0]]", "[[0.0, 0.0, 0.0]]"), "targets.points[0]"),
    ("inverted tank", edit("max = [60.0, 40.0, 30.0]", "max = [60.0, -50.0, 30.0]"), "tank.max[1]"),
    ("entrance off the floor", edit("entrance = [0.0, 0.0, 0.0]", "entrance = [0.0, 0.0, 5.0]"), "tank.entrance"),
    ("arm thicker than the hole", edit("diameter = 4.0", "diameter = 12.0"), "tank.entrance_diameter"),
    ("negative sphere radius", edit("radius = 1.0 }", "radius = -1.0 }"), "obstacles.spheres[0].radius"),
    ("obstacle blocking the entrance", edit("center = [30.0, 0.0, 10.0]", "center = [0.0, 0.0, 2.0]"), "overlaps the entrance"),
    ("duplicate obstacle id", edit("radius = 1.0 }]", "radius = 1.0 }, { id = 0, center = [-30.0, 0.0, 10.0], radius = 1.0 }]"),
     "duplicate id 0"),
    ("missing mesh file", lambda t: t + 'meshes = [{ id = 5, file = "nowhere.stl" }]\n', "no such file"),
    ("file that is not a mesh", lambda t: t + 'meshes = [{ id = 5, file = "notamesh.stl" }]\n', "not an STL file"),
    ("negative safety margin", edit("safety_margin = 1.0", "safety_margin = -1.0"), "obstacles.safety_margin"),
]


def write_case(tmp_path: Path, transform: Callable[[str], str]) -> Path:
    (tmp_path / "notamesh.stl").write_text(NOT_A_MESH)
    path = tmp_path / "scenario.toml"
    path.write_text(transform(BASE))
    return path


def test_the_base_scenario_is_valid(tmp_path):
    assert load_scenario(write_case(tmp_path, lambda t: t)).manipulator.num_links == 12


@pytest.mark.parametrize("transform, field", [c[1:] for c in SCENARIO_CASES], ids=[c[0] for c in SCENARIO_CASES])
def test_scenario_files_report_the_field(tmp_path, transform, field):
    path = write_case(tmp_path, transform)
    with pytest.raises(ScenarioError) as error:
        load_scenario(path)
    message = str(error.value)
    assert field in message
    assert message.startswith(str(path))  # names the file


def test_table_has_at_least_25_cases():
    assert len(API_CASES) + len(SCENARIO_CASES) >= 25


# --- CLI -------------------------------------------------------------------------------------------

def leftovers(parent: Path) -> list[str]:
    return sorted(p.name for p in parent.iterdir() if p.name.startswith(".out.") or p.name == "out")


@pytest.mark.parametrize("transform, field", [c[1:] for c in SCENARIO_CASES], ids=[c[0] for c in SCENARIO_CASES])
def test_cli_reports_bad_scenarios_without_writing(tmp_path, transform, field):
    path = write_case(tmp_path, transform)
    result = CliRunner().invoke(cli_main, ["plan", str(path), "--out", str(tmp_path / "out"), "--no-report", "-q"])
    assert result.exit_code == 2, result.output
    assert field in result.output
    assert "Traceback" not in result.output
    assert leftovers(tmp_path) == []


CLI_OPTION_CASES = [
    (["--swarm-size", "0"], "--swarm-size"),
    (["--iterations", "-1"], "--iterations"),
    (["--threads", "-1"], "--threads"),
    (["--seed", "abc"], "--seed"),
    (["--stop", "never"], "--stop"),
]


@pytest.mark.parametrize("options, field", CLI_OPTION_CASES, ids=[c[0][0] + "=" + c[0][1] for c in CLI_OPTION_CASES])
def test_cli_rejects_bad_options_without_writing(tmp_path, options, field):
    result = CliRunner().invoke(cli_main, ["plan", "paper-5.1", "--out", str(tmp_path / "out"), *options])
    assert result.exit_code == 2
    assert field in result.output
    assert leftovers(tmp_path) == []


def run_cli(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    """The real command in a fresh process: a crash or hang cannot hide behind the test runner."""
    return subprocess.run([sys.executable, "-c", "from snakeplan.cli import main; main()", *args], cwd=cwd,
                          capture_output=True, text=True, timeout=300)


def test_cli_process_exits_2_with_one_line_per_problem(tmp_path):
    path = write_case(tmp_path, edit("num_links = 12", "num_links = 0"))
    (tmp_path / "scenario.toml").write_text(path.read_text().replace("diameter = 4.0", "diameter = -1.0"))
    done = run_cli("plan", str(path), "--out", str(tmp_path / "out"), cwd=tmp_path)
    assert done.returncode == 2
    assert "manipulator.num_links" in done.stderr and "manipulator.diameter" in done.stderr
    assert "Traceback" not in done.stderr
    assert leftovers(tmp_path) == []


def test_cli_out_that_is_a_file_is_bad_input(tmp_path):
    (tmp_path / "out").write_text("keep me")
    done = run_cli("plan", "paper-5.1", "--out", str(tmp_path / "out"), cwd=tmp_path)
    assert done.returncode == 2 and "--out" in done.stderr
    assert (tmp_path / "out").read_text() == "keep me"


def test_cli_unreachable_target_is_a_result_not_an_error(tmp_path):
    path = write_case(tmp_path, edit("num_links = 12", "num_links = 4"))  # 36 cm of arm for a 60+ cm path
    done = run_cli("plan", str(path), "--out", str(tmp_path / "out"), "--no-report", "-q", cwd=tmp_path)
    assert done.returncode == 1, done.stderr
    assert "Traceback" not in done.stderr
    plan = json.loads((tmp_path / "out" / "plan.json").read_text())
    assert plan["metrics"]["feasible"] is False
    assert "feed limit" in plan["metrics"]["reason"]
    assert (tmp_path / "out" / "trajectory.csv").stat().st_size > 0
    assert [p.name for p in tmp_path.iterdir() if p.name.endswith(".partial")] == []
