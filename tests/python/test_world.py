"""World and path evaluation from Python: validation messages, the paper's obstacles, evaluation
results, and parity with the independent numpy reference in benchmarks/_shared/reference_numpy.py."""
from __future__ import annotations

import math
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import snakeplan as sp
from snakeplan import _core

from _shared import reference_numpy as ref  # benchmarks/_shared, on pytest's pythonpath

ARM = sp.Manipulator()
VERTICAL = np.array([(0, 0, 0), (0, 0, 10), (0, 0, 20)], float)
PAPER_PATH = np.array([(0, 0, 0), (3, 5, 20), (25, 15, 30), (42, 26, 26), (50, 30, 0)], float)


def paper_world() -> sp.CollisionWorld:
    return sp.build_world(sp.Tank(), sp.paper_obstacles(), ARM, safety_margin=1.0)


def random_curve(rng: np.random.Generator) -> np.ndarray:
    low, high = [-60, -40, 0], [60, 40, 30]
    return np.array([[0, 0, 0], rng.uniform([-8, -8, 5], [8, 8, 30]), rng.uniform(low, high), rng.uniform(low, high),
                     rng.uniform(low, high)])


def test_tank_errors_name_the_field():
    with pytest.raises(ValueError, match=r"tank.max_corner.x"):
        sp.Tank(max_corner=(-70.0, 40.0, 30.0))
    with pytest.raises(ValueError, match=r"tank.entrance .* floor"):
        sp.Tank(entrance=(0.0, 0.0, 3.0))
    with pytest.raises(ValueError, match=r"wall_clearance"):
        sp.Tank(wall_clearance=-1.0)


def test_obstacle_errors_name_the_obstacle_and_field():
    with pytest.raises(ValueError, match=r"obstacle 4 \(sphere\): radius must be >= 0"):
        sp.Obstacle.sphere(4, np.zeros(3), -1.0)
    with pytest.raises(ValueError, match=r"half_extents.z"):
        sp.Obstacle.box(2, np.zeros(3), np.array([1.0, 1.0, -1.0]))
    with pytest.raises(ValueError, match=r"center is not finite"):
        sp.Obstacle.sphere(1, np.array([0.0, math.nan, 0.0]), 1.0)
    with pytest.raises(ValueError, match=r"id 3 is used twice"):
        sp.build_world(sp.Tank(), [sp.Obstacle.sphere(3, np.array([0, 0, 5.0]), 1), sp.Obstacle.sphere(3, np.array([9, 0, 5.0]), 1)], ARM)
    with pytest.raises(ValueError, match=r"type must be"):
        sp.Obstacle.from_dict({"id": 1, "type": "torus", "center": [0, 0, 0]})


def test_paper_obstacles_are_the_42_spheres_of_section_5():
    obstacles = sp.paper_obstacles()
    assert len(obstacles) == 42
    centers = np.array([o.center for o in obstacles])
    assert {tuple(c) for c in centers[:, [0, 2]]} == {(30, 10), (-30, 10), (0, 10), (50, 20), (-50, 20), (0, 20)}
    assert sorted(set(centers[:, 1])) == [-30, -20, -10, 0, 10, 20, 30]
    assert all(o.radius == 1.0 and o.type == "sphere" for o in obstacles)
    assert [o.id for o in obstacles] == list(range(42))


def test_obstacle_dict_round_trip_keeps_clearances():
    shapes = [sp.Obstacle.sphere(0, np.array([5.0, 0, 10]), 1.0),
              sp.Obstacle.box(1, np.array([-5.0, 5, 10]), np.array([1.0, 2, 3])),
              sp.Obstacle.cylinder(2, np.array([0.0, -8, 12]), 1.5, 4.0),
              sp.Obstacle.capsule(3, np.array([10.0, 10, 15]), 0.5, 6.0),
              sp.Obstacle.mesh(4, np.array([[0, 0, 0], [4, 0, 0], [0, 4, 0]], float), [(0, 1, 2)], np.array([20.0, 0, 5]))]
    world = sp.build_world(sp.Tank(), shapes, ARM)
    again = sp.build_world(sp.Tank(), [sp.Obstacle.from_dict(o.to_dict()) for o in shapes], ARM)
    rng = np.random.default_rng(3)
    for _ in range(50):
        a = rng.uniform([-15, -15, 0], [25, 15, 25])
        b = a + 9.0 * rng.normal(size=3) / np.linalg.norm(rng.normal(size=3))
        for k in range(len(shapes)):
            assert world.link_clearance(a, b, k) == again.link_clearance(a, b, k)


def test_vertical_path_in_empty_tank_is_feasible_with_zero_bend():
    world = sp.build_world(sp.Tank(), [], ARM)
    result = sp.evaluate_path(VERTICAL, ARM, world)
    assert result.feasible and result.violation == 0.0
    assert result.max_theta == 0.0
    assert result.num_poses == 61
    assert result.min_clearance == math.inf and result.clearance_obstacle_id == -1


def test_path_through_a_sphere_reports_where():
    world = sp.build_world(sp.Tank(), [sp.Obstacle.sphere(9, np.array([2.5, 0, 15.2]), 1.0)], ARM, 1.0)
    result = sp.evaluate_path(VERTICAL, ARM, world)
    assert not result.feasible
    assert result.min_clearance == pytest.approx(-1.5, abs=1e-12)
    assert (result.clearance_step, result.clearance_link, result.clearance_obstacle_id) == (46, 11, 9)
    assert result.violation == pytest.approx(1.5, abs=1e-12)
    assert result.to_dict()["clearance_obstacle_id"] == 9


def test_dense_substeps_catch_what_the_stops_miss():
    corner = [np.array([(0, 0, 0), (0, 0, 20)], float), np.array([(0, 0, 20), (40, 0, 20)], float)]
    point = np.array([0, 0, 20.0]) + 6.2 * np.array([1, 0, -1]) / math.sqrt(2)
    world = sp.build_world(sp.Tank(), [sp.Obstacle.sphere(5, point, 0.0)], ARM, safety_margin=0.0)
    coarse = sp.evaluate_path(corner, ARM, world, portions_per_segment=1)
    dense = sp.evaluate_path(corner, ARM, world, portions_per_segment=1, substeps=50)
    assert coarse.min_clearance > 0 > dense.min_clearance
    assert dense.num_poses == 101


def test_bad_path_input_raises_with_the_field():
    world = sp.build_world(sp.Tank(), [], ARM)
    with pytest.raises(ValueError, match=r"control point 1 is not finite"):
        sp.evaluate_path(np.array([(0, 0, 0), (0, math.nan, 5)]), ARM, world)
    with pytest.raises(ValueError, match=r"substeps"):
        sp.make_evaluator(ARM, world, substeps=0)


def test_matches_the_numpy_reference_on_random_paths():
    rng = np.random.default_rng(11)
    extra = rng.uniform([-60, -40, 0], [60, 40, 30], size=(60, 3))
    radii = rng.uniform(0.3, 2.0, size=60)
    obstacles = sp.paper_obstacles() + [sp.Obstacle.sphere(100 + k, c, r) for k, (c, r) in enumerate(zip(extra, radii))]
    paper = ref.paper_scene()
    scene = ref.Scene(np.vstack([paper.centers, extra]), np.concatenate([paper.radii, radii]),
                      np.concatenate([paper.ids, 100 + np.arange(60)]))
    world = sp.build_world(sp.Tank(), obstacles, ARM, 1.0)
    evaluator = sp.make_evaluator(ARM, world)
    feasible_seen = infeasible_seen = 0
    for trial in range(30):
        curve = PAPER_PATH if trial == 0 else random_curve(rng)
        mine = evaluator.evaluate(curve).to_dict()
        theirs = ref.evaluate([curve], scene)
        for key in ("max_theta", "min_clearance", "workspace_violation", "entrance_violation", "max_base_s",
                    "feed_excess", "violation"):
            assert mine[key] == pytest.approx(theirs[key], abs=1e-9), (key, curve.tolist())
        for key in ("feasible", "clearance_obstacle_id", "num_poses"):
            assert mine[key] == theirs[key], (key, curve.tolist())
        feasible_seen += mine["feasible"]
        infeasible_seen += not mine["feasible"]
    assert feasible_seen >= 1 and infeasible_seen >= 10


def test_pruned_evaluation_equals_brute_force():
    rng = np.random.default_rng(5)
    centers = rng.uniform([-60, -40, 0], [60, 40, 30], size=(400, 3))
    world = sp.build_world(sp.Tank(), [sp.Obstacle.sphere(k, c, 0.8) for k, c in enumerate(centers)], ARM, 1.0)
    evaluator = sp.make_evaluator(ARM, world)
    for _ in range(10):
        curve = random_curve(rng)
        pruned, brute = evaluator.evaluate(curve), evaluator.evaluate_brute_force(curve)
        assert pruned.min_clearance == brute.min_clearance, curve.tolist()
        assert pruned.clearance_obstacle_id == brute.clearance_obstacle_id
        assert pruned.clearance_checks < brute.clearance_checks


def test_threads_share_one_world():
    world = paper_world()
    rng = np.random.default_rng(2)
    curves = [random_curve(rng) for _ in range(24)]
    serial = [sp.evaluate_path(c, ARM, world).violation for c in curves]
    with ThreadPoolExecutor(max_workers=2) as pool:
        parallel = list(pool.map(lambda c: sp.evaluate_path(c, ARM, world).violation, curves))
    assert parallel == serial
    shared = sp.make_evaluator(ARM, world)  # one evaluator, serialised internally
    with ThreadPoolExecutor(max_workers=2) as pool:
        assert list(pool.map(lambda c: shared.evaluate(c).violation, curves)) == serial


def test_paper_benchmark_path_is_feasible():
    result = sp.evaluate_path(PAPER_PATH, ARM, paper_world())
    assert result.feasible, result
    assert math.degrees(result.max_theta) < 30.0
    assert 0.0 < result.min_clearance < 1.0


def test_engine_errors_carry_the_status_name_and_code_from_the_engines_table():
    with pytest.raises(sp.SnakeplanError) as caught:
        sp.Obstacle.sphere(4, np.zeros(3), -1.0)
    assert (caught.value.status, caught.value.code) == ("invalid obstacle", -110)  # status.hpp
    assert _core.STATUS_CODES[caught.value.status] == caught.value.code  # the table read the other way
    assert _core.STATUS_CODES["ok"] == 0 and len(set(_core.STATUS_CODES.values())) == len(_core.STATUS_CODES)
    made = [sp.Obstacle.sphere(0, np.zeros(3), 1.0), sp.Obstacle.box(1, np.zeros(3), np.ones(3)),
            sp.Obstacle.cylinder(2, np.zeros(3), 1.0, 2.0), sp.Obstacle.capsule(3, np.zeros(3), 1.0, 2.0)]
    assert [o.to_core().type for o in made] == list(_core.OBSTACLE_TYPES[:4])
    assert _core.OBSTACLE_TYPES[4] == "mesh"
