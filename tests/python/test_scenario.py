"""Scenario files: built-ins, round trips, and one clear error per kind of bad input."""
import math
import struct

import numpy as np
import pytest

from snakeplan.scenario import ScenarioError, builtin_names, builtin_text, load_scenario, parse_scenario

PAPER_ROWS = ((30, 10), (-30, 10), (0, 10), (50, 20), (-50, 20), (0, 20))


def test_builtins_are_the_papers_cases():
    assert builtin_names() == ["paper-5.1", "paper-5.2", "paper-5.3"]
    expected = {
        "paper-5.1": ([(50, 30, 0)], 30.0),
        "paper-5.2": ([(20, 15, 15), (50, 40, 0)], 30.0),
        "paper-5.3": ([(0, 0, 15), (-40, 30, 0)], 60.0),
    }
    centers = [(x, y, z) for x, z in PAPER_ROWS for y in range(-30, 31, 10)]
    for name, (targets, theta_max) in expected.items():
        s = load_scenario(name)
        assert s.name == name
        assert [tuple(t) for t in s.targets.points] == targets
        assert s.manipulator.theta_max_deg == theta_max
        assert (s.manipulator.num_links, s.manipulator.link_length, s.manipulator.diameter) == (12, 9.0, 4.0)
        assert s.tank.min == (-60, -40, 0) and s.tank.max == (60, 40, 30) and s.tank.entrance_diameter == 10
        assert s.obstacles.safety_margin == 1.0
        assert [o.center for o in s.obstacles.items] == centers
        assert [o.id for o in s.obstacles.items] == list(range(42))
        assert all(o.type == "sphere" and o.radius == 1.0 for o in s.obstacles.items)


def test_builtin_text_parses_to_the_same_scenario_from_a_file(tmp_path):
    path = tmp_path / "copy.toml"
    path.write_text(builtin_text("paper-5.2"))
    from_file, builtin = load_scenario(path), load_scenario("paper-5.2")
    assert from_file.targets == builtin.targets and from_file.obstacles == builtin.obstacles
    assert from_file.manipulator == builtin.manipulator and from_file.planner == builtin.planner


def _error(tmp_path, text, name="bad.toml"):
    path = tmp_path / name
    path.write_text(text)
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    return str(info.value), info.value


BASE = builtin_text("paper-5.1")


@pytest.mark.parametrize("edit,field,problem", [
    (("num_links = 12", "num_links = 12\nnum_linkz = 3"), "manipulator.num_linkz", "unknown key"),
    (("[planner]", "[planer]"), "planer", "unknown key"),
    (("link_length = 9.0", 'link_length = "nine"'), "manipulator.link_length", "must be a number, got string 'nine'"),
    (("num_links = 12", "num_links = 12.5"), "manipulator.num_links", "must be an integer"),
    (("diameter = 4.0", "diameter = nan"), "manipulator.diameter", "must be finite, got nan"),
    (("link_length = 9.0", "link_length = -9.0"), "manipulator.link_length", "must be > 0, got -9"),
    (("wall_clearance = 0.0", "wall_clearance = -1.0"), "tank.wall_clearance", "cannot be negative"),
    (("theta_max_deg = 30.0", "theta_max_deg = 200.0"), "manipulator.theta_max_deg", "must be in (0, 180) degrees, got 200"),
    (("theta_max_deg = 30.0", "theta_max_deg = 0.0"), "manipulator.theta_max_deg", "must be in (0, 180) degrees, got 0"),
    (("points = [[50, 30, 0]]", "points = [[70, 30, 0]]"), "targets.points[0]", "is outside the tank"),
    (("points = [[50, 30, 0]]", "points = [[50, 30, 0, 1]]"), "targets.points[0]", "must be a list of 3 numbers"),
    (("points = [[50, 30, 0]]", "points = []"), "targets.points", "must be a non-empty list"),
    (("center = [0, 0, 10]", "center = [0, 0, 3]"), "obstacles.spheres[17]", "overlaps the entrance"),
    (("{ id = 1,", "{ id = 0,"), "obstacles.spheres[1].id", "duplicate id 0"),
    (("{ id = 1, center = [30, -20, 10], radius = 1.0 }", "{ id = 1, center = [30, -20, 10], radius = -1.0 }"),
     "obstacles.spheres[1].radius", "must be > 0"),
    (('stop = "converged"', 'stop = "never"'), "planner.stop", "must be one of 'converged', 'first-feasible'"),
    (("bezier_order = 4", "bezier_order = 1"), "planner.bezier_order", "must be in [2, 24], got 1"),
    (("tangent_entry = false", "tangent_entry = 1"), "planner.tangent_entry", "must be true or false"),
    (('initializer = "arches"', 'initializer = "clever"'), "planner.initializer", "must be one of 'arches', 'uniform'"),
    (("search_margin = 0.0", "search_margin = -0.5"), "planner.search_margin", "cannot be negative"),
    (("entrance = [0.0, 0.0, 0.0]", "entrance = [0.0, 0.0, 5.0]"), "tank.entrance[2]", "must be on the floor"),
    (("max = [60.0, 40.0, 30.0]", "max = [60.0, 40.0, -30.0]"), "tank.max[2]", "must be greater than tank.min[2]"),
    (("entrance_diameter = 10.0", "entrance_diameter = 3.0"), "tank.entrance_diameter", "must be larger than manipulator.diameter"),
])
def test_each_bad_field_names_file_field_and_problem(tmp_path, edit, field, problem):
    old, new = edit
    assert old in BASE
    message, error = _error(tmp_path, BASE.replace(old, new, 1))
    assert f"bad.toml: {field}: " in message
    assert problem in message
    assert any(name == field for name, _ in error.errors)


def test_all_problems_are_reported_at_once(tmp_path):
    text = BASE.replace("link_length = 9.0", "link_length = -1.0").replace("theta_max_deg = 30.0", "theta_max_deg = 190.0")
    message, error = _error(tmp_path, text)
    assert {name for name, _ in error.errors} == {"manipulator.link_length", "manipulator.theta_max_deg"}


def test_empty_truncated_and_missing_files(tmp_path):
    message, _ = _error(tmp_path, "", "empty.toml")
    assert "empty.toml: the file is empty" in message
    message, _ = _error(tmp_path, "# just a comment\n\n", "comment.toml")
    assert "comment.toml: the file is empty" in message
    truncated = BASE[: BASE.index("radius = 1.0 }", 3000)]  # cut inside the sphere list
    message, _ = _error(tmp_path, truncated, "cut.toml")
    assert "cut.toml: not valid TOML" in message and "line" in message or "end of document" in message
    message, _ = _error(tmp_path, '[manipulator]\nnum_links = 12\n', "notargets.toml")
    assert "notargets.toml: targets: missing (required)" in message
    with pytest.raises(ScenarioError, match="no such file or built-in scenario"):
        load_scenario(tmp_path / "absent.toml")
    (tmp_path / "binary.toml").write_bytes(b"\xff\xfe\x00junk")
    with pytest.raises(ScenarioError, match="binary.toml: is not UTF-8"):
        load_scenario(tmp_path / "binary.toml")


def _minimal(obstacles: str) -> str:
    return f"""
name = "shapes"
[targets]
points = [[40, 20, 0]]
[obstacles]
safety_margin = 0.5
{obstacles}
"""


def _write_cube_stl(path, size=2.0, binary=True):
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], float) * size
    faces = [(0, 2, 1), (0, 3, 2), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4), (1, 2, 6), (1, 6, 5), (2, 3, 7), (2, 7, 6), (3, 0, 4), (3, 4, 7)]
    if binary:
        data = bytearray(80) + struct.pack("<I", len(faces))
        for f in faces:
            data += struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *v[i]) for i in f) + b"\0\0"
        path.write_bytes(bytes(data))
    else:
        lines = ["solid cube"]
        for f in faces:
            lines += ["facet normal 0 0 0", "outer loop"] + [f"vertex {v[i][0]} {v[i][1]} {v[i][2]}" for i in f] + ["endloop", "endfacet"]
        path.write_text("\n".join(lines + ["endsolid cube"]))


def test_every_obstacle_type_loads_with_meshes_relative_to_the_file(tmp_path):
    (tmp_path / "parts").mkdir()
    _write_cube_stl(tmp_path / "parts" / "cube.stl")
    _write_cube_stl(tmp_path / "parts" / "cube_ascii.stl", binary=False)
    (tmp_path / "parts" / "tet.obj").write_text("v 0 0 0\nv 4 0 0\nv 0 4 0\nv 0 0 4\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2/1 3/1 4/1\n")
    text = _minimal("""
spheres = [{ id = 1, center = [20, 0, 10], radius = 1 }]
boxes = [{ id = 2, center = [-20, 10, 5], half_extents = [2, 3, 4], rotation_deg = [0, 0, 90] }]
cylinders = [{ id = 3, center = [-30, -20, 10], radius = 2, length = 10, axis = [0, 1, 0] }]
capsules = [{ id = 4, center = [30, -20, 10], radius = 1.5, length = 8 }]
meshes = [{ id = 5, file = "parts/cube.stl", center = [-40, 20, 0], scale = 2.0 },
          { id = 6, file = "parts/cube_ascii.stl", center = [-40, -30, 0] },
          { id = 7, file = "parts/tet.obj", center = [40, -30, 0] }]
""")
    (tmp_path / "s.toml").write_text(text)
    s = load_scenario(tmp_path / "s.toml")
    by_id = {o.id: o for o in s.obstacles.items}
    assert [by_id[i].type for i in range(1, 8)] == ["sphere", "box", "cylinder", "capsule", "mesh", "mesh", "mesh"]
    np.testing.assert_allclose(np.asarray(by_id[2].rotation) @ [1, 0, 0], [0, 1, 0], atol=1e-12)
    np.testing.assert_allclose(np.asarray(by_id[3].rotation)[:, 2], [0, 1, 0], atol=1e-12)
    assert by_id[5].vertices.shape == (8, 3) and by_id[5].triangles.shape == (12, 3)
    assert by_id[5].vertices.max() == pytest.approx(4.0)  # 2 cm cube scaled by 2
    assert by_id[6].vertices.shape == (8, 3)
    assert by_id[7].triangles.shape == (4, 3)
    assert s.obstacles.safety_margin == 0.5


def test_mesh_errors_name_the_field(tmp_path):
    (tmp_path / "s.toml").write_text(_minimal('meshes = [{ id = 5, file = "nowhere.stl" }]'))
    with pytest.raises(ScenarioError, match=r"s.toml: obstacles.meshes\[0\].file: no such file"):
        load_scenario(tmp_path / "s.toml")
    (tmp_path / "broken.stl").write_text("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n")
    (tmp_path / "s.toml").write_text(_minimal('meshes = [{ id = 5, file = "broken.stl" }]'))
    with pytest.raises(ScenarioError, match=r"obstacles.meshes\[0\].file: cannot read mesh .*truncated"):
        load_scenario(tmp_path / "s.toml")
    (tmp_path / "s.toml").write_text(_minimal('boxes = [{ id = 5, center = [10, 10, 5], half_extents = [1, 0, 1] }]'))
    with pytest.raises(ScenarioError, match=r"obstacles.boxes\[0\].half_extents\[1\]: must be > 0, got 0"):
        load_scenario(tmp_path / "s.toml")
    (tmp_path / "s.toml").write_text(_minimal('capsules = [{ id = 5, center = [10, 10, 5], radius = 1 }]'))
    with pytest.raises(ScenarioError, match=r"obstacles.capsules\[0\].length: missing"):
        load_scenario(tmp_path / "s.toml")


def test_a_box_over_the_entrance_is_rejected_but_one_beside_it_is_not(tmp_path):
    (tmp_path / "s.toml").write_text(_minimal('boxes = [{ id = 9, center = [0, 0, 2], half_extents = [20, 20, 1] }]'))
    with pytest.raises(ScenarioError, match=r"obstacles.boxes\[0\]: \(id 9\) overlaps the entrance"):
        load_scenario(tmp_path / "s.toml")
    # 5 (hole) + 2.5 (d/2 + margin) = 7.5 from the centre is the limit; 8 is clear.
    (tmp_path / "s.toml").write_text(_minimal('boxes = [{ id = 9, center = [9, 0, 1], half_extents = [1, 1, 1] }]'))
    assert load_scenario(tmp_path / "s.toml").obstacles.items[0].id == 9


def test_overrides_are_validated():
    s = load_scenario("paper-5.1")
    assert s.with_overrides(theta_max_deg=35.0, swarm_size=10).manipulator.theta_max_deg == 35.0
    with pytest.raises(ScenarioError, match="swarm_sise: unknown setting"):
        s.with_overrides(swarm_sise=10)
    with pytest.raises(ScenarioError, match=r"manipulator.theta_max_deg: must be a finite number, got inf"):
        s.with_overrides(theta_max_deg=math.inf)
    with pytest.raises(ScenarioError, match=r"manipulator.theta_max_deg: must be in \(0, 180\) degrees, got 180"):
        s.with_overrides(theta_max_deg=180.0)
    with pytest.raises(ScenarioError, match="planner.stop: must be one of"):
        s.with_overrides(stop="sometimes")


@pytest.mark.parametrize("obstacle", [
    'spheres = [{ id = 1, center = [4, 0, 1], radius = 1 }]',      # partly over the hole
    'spheres = [{ id = 1, center = [0, 0, 6], radius = 1 }]',      # right above it, clear of the start
    'boxes = [{ id = 1, center = [6, 0, 1], half_extents = [1, 5, 1] }]',  # beside it
])
def test_obstacles_beside_above_or_partly_over_the_hole_are_the_planners_to_judge(tmp_path, obstacle):
    (tmp_path / "s.toml").write_text(_minimal(obstacle))
    assert load_scenario(tmp_path / "s.toml").obstacles.items[0].id == 1


def test_only_an_envelope_over_the_start_pose_is_refused(tmp_path):
    # The envelope grows the sphere by d/2 + margin = 2.5: round (0, 0, 5) it reaches z = 0.5, clear of the tip.
    (tmp_path / "s.toml").write_text(_minimal('spheres = [{ id = 3, center = [0, 0, 5.0], radius = 2 }]'))
    assert load_scenario(tmp_path / "s.toml").obstacles.items[0].id == 3
    (tmp_path / "s.toml").write_text(_minimal('spheres = [{ id = 3, center = [0, 0, 3.5], radius = 2 }]'))
    with pytest.raises(ScenarioError, match=r"obstacles.spheres\[0\]: \(id 3\) overlaps the entrance: its envelope covers "
                                            r"the arm's start pose .* within 1.5 of it"):
        load_scenario(tmp_path / "s.toml")


def test_a_sphere_beside_the_hole_listed_first_plans_and_verifies(tmp_path):
    """Issue 12: the paper's case with a radius-2 sphere at (-7, 3, 1.5), 7.6 cm off the hole
    axis, was refused as "overlaps the entrance"; it blocks nothing."""
    from snakeplan.planning import plan
    from snakeplan.verify import verify_plan

    text = builtin_text("paper-5.1")
    assert "spheres = [\n" in text
    text = text.replace("spheres = [\n", "spheres = [\n  { id = 42, center = [-7, 3, 1.5], radius = 2.0 },\n", 1)
    (tmp_path / "s.toml").write_text(text)
    result = plan(tmp_path / "s.toml", seed=1, threads=1)
    assert result.feasible, result.reason
    assert verify_plan(result.to_dict()).passed
