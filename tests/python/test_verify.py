"""verify: an independent re-check of plan.json catches tampering and broken limits."""
import copy

import numpy as np
import pytest

from frontend_helpers import hand_plan, scenario_without_sphere_17
from snakeplan import replay, shapes
from snakeplan.plan_io import dumps_plan
from snakeplan.verify import verify_plan
import json


@pytest.fixture(scope="module")
def good_plan(tmp_path_factory):
    path = scenario_without_sphere_17(tmp_path_factory.mktemp("scenario"))
    return json.loads(dumps_plan(hand_plan(path)))


def _failed(plan):
    return {c.name for c in verify_plan(plan).failed}


def test_a_good_plan_passes_every_check(good_plan):
    report = verify_plan(good_plan)
    assert report.passed, report.failed
    steps = len(good_plan["path"]["stops"])
    assert report.num_poses == (steps - 1) * 10 + 1
    assert 25 < report.max_theta_deg < 30
    assert report.min_clearance > 0


def test_the_sphere_above_the_hole_is_found_by_the_brute_force_clearance():
    report = verify_plan(json.loads(dumps_plan(hand_plan("paper-5.1"))))
    assert {c.name for c in report.failed} == {"clearance"}
    assert "obstacle id 17" in next(c.detail for c in report.failed)
    assert report.min_clearance < -2.5


def test_moving_a_joint_is_caught(good_plan):
    plan = copy.deepcopy(good_plan)
    plan["motion"]["joints"][30][6][0] += 0.3
    failed = _failed(plan)
    assert {"link lengths", "joints on the path", "follow-the-leader placement"} <= failed


def test_raising_a_stored_theta_is_caught(good_plan):
    plan = copy.deepcopy(good_plan)
    plan["motion"]["theta_deg"][20][4] += 2.0
    assert _failed(plan) == {"theta matches the joints"}


def test_a_tighter_theta_max_fails_the_limit(good_plan):
    plan = copy.deepcopy(good_plan)
    plan["manipulator"]["theta_max_deg"] = 25.0
    report = verify_plan(plan)
    assert {c.name for c in report.failed} == {"theta <= theta_max"}


def test_a_link_inside_an_obstacle_is_caught_for_every_shape(good_plan):
    """Each shape is put beside link 9 at step 40, its surface 0.1 inside the envelope
    (d/2 + margin = 3 from the link axis); 0.1 outside it must pass."""
    joints = np.asarray(good_plan["motion"]["joints"])
    middle = 0.5 * (joints[40, 9] + joints[40, 10])
    u = (joints[40, 10] - joints[40, 9]) / 9.0
    e = np.cross(u, [0.0, 0.0, 1.0] if abs(u[2]) < 0.9 else [1.0, 0.0, 0.0])
    e /= np.linalg.norm(e)
    frame = np.stack([e, u, np.cross(e, u)], axis=1).tolist()  # local x along e (away from the link)
    along = np.stack([np.cross(u, e), e, u], axis=1).tolist()   # local z along the link
    cube = {"vertices": [[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)],
            "triangles": [[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                          [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]]}
    for gap, should_fail in ((-0.1, True), (0.1, False)):
        offset = 3.0 + gap
        shapes_at_link = [
            {"id": 901, "type": "sphere", "center": (middle + (offset + 0.5) * e).tolist(), "radius": 0.5},
            {"id": 902, "type": "box", "center": (middle + (offset + 1) * e).tolist(), "half_extents": [1, 1, 1], "rotation": frame},
            {"id": 903, "type": "cylinder", "center": (middle + (offset + 0.5) * e).tolist(), "radius": 0.5, "length": 4, "rotation": along},
            {"id": 904, "type": "capsule", "center": (middle + (offset + 0.5) * e).tolist(), "radius": 0.5, "length": 4, "rotation": along},
            dict(cube, id=905, type="mesh", center=(middle + (offset + 1) * e).tolist(), rotation=frame),
        ]
        if not should_fail:  # all five at once, each 0.1 outside the envelope
            plan = copy.deepcopy(good_plan)
            plan["obstacles"].extend(shapes_at_link)
            report = verify_plan(plan)
            assert report.passed, report.failed
            assert 0 < report.min_clearance <= 0.1
            continue
        for obstacle in shapes_at_link:
            plan = copy.deepcopy(good_plan)
            plan["obstacles"].append(obstacle)
            report = verify_plan(plan)
            assert {c.name for c in report.failed} == {"clearance"}, obstacle["type"]
            assert f"obstacle id {obstacle['id']}" in report.failed[0].detail
            assert -0.1 - 9.0 / 400 <= report.min_clearance <= -0.1 + 1e-9, obstacle["type"]


def test_workspace_entrance_feed_and_targets(good_plan):
    plan = copy.deepcopy(good_plan)
    plan["tank"]["max"][2] = 22.0
    assert _failed(plan) == {"workspace"}
    plan = copy.deepcopy(good_plan)
    plan["tank"]["entrance"] = [4.0, 0.0, 0.0]  # the rail now crosses the floor 4 from the hole centre (allowed: 3)
    assert "entrance crossing" in _failed(plan)
    plan = copy.deepcopy(good_plan)
    plan["manipulator"]["feed_limit"] = 60.0
    assert _failed(plan) == {"feed limit"}
    plan = copy.deepcopy(good_plan)
    plan["targets"][0] = [50.0, 29.0, 0.0]
    assert {"targets reached", "segments chained"} <= _failed(plan)


def test_cylinder_bound_never_overestimates_and_is_tight():
    rng = np.random.default_rng(5)
    obstacles = [
        {"id": 1, "type": "box", "center": [0, 0, 0], "half_extents": [2, 1, 3],
         "rotation": np.linalg.qr(rng.normal(size=(3, 3)))[0].tolist()},
        {"id": 2, "type": "cylinder", "center": [0, 0, 0], "radius": 1.5, "length": 4, "rotation": np.eye(3).tolist()},
        {"id": 3, "type": "mesh", "center": [0, 0, 0], "rotation": np.eye(3).tolist(),
         "vertices": [[-2, -2, -2], [2, -2, -2], [0, 2, -2], [0, 0, 2]], "triangles": [[0, 2, 1], [0, 1, 3], [1, 2, 3], [2, 0, 3]]},
    ]
    a = rng.uniform(-6, 6, size=(100, 1, 3))
    b = a + rng.normal(size=(100, 1, 3)) * 3
    t = np.linspace(0, 1, 2001)
    from snakeplan.verify import _sampled_distance
    for obstacle in obstacles[1:2]:  # cylinders: sampled bound
        bound = _sampled_distance(a, b, obstacle, envelope=3.0, link_length=9.0)
        dense = shapes.signed_distance((a + t[None, :, None] * (b - a)).reshape(-1, 3), obstacle).reshape(100, -1).min(axis=1)
        assert np.all(bound[:, 0] <= dense + 1e-12), obstacle["type"]
        refined = bound[:, 0] < 3.0  # links that may reach into the envelope are bounded finely
        assert refined.any()
        length = np.linalg.norm(b - a, axis=-1)[:, 0]
        assert np.all(dense[refined] - bound[refined, 0] <= length[refined] / 400 + 1e-9), obstacle["type"]


def test_box_and_mesh_segment_distance_is_exact():
    """Against dense sampling of the segment (an upper bound converging from above)."""
    rng = np.random.default_rng(6)
    rotation = np.linalg.qr(rng.normal(size=(3, 3)))[0]
    rotation *= np.sign(np.linalg.det(rotation))
    obstacles = [
        {"id": 1, "type": "box", "center": [1, -1, 2], "half_extents": [2, 1, 3], "rotation": rotation.tolist()},
        {"id": 3, "type": "mesh", "center": [0, 1, 0], "rotation": rotation.tolist(),
         "vertices": [[-2, -2, -2], [2, -2, -2], [0, 2, -2], [0, 0, 2]], "triangles": [[0, 2, 1], [0, 1, 3], [1, 2, 3], [2, 0, 3]]},
    ]
    a = rng.uniform(-4, 4, size=(150, 3))
    b = a + rng.normal(size=(150, 3)) * 3
    t = np.linspace(0, 1, 1001)
    for obstacle in obstacles:
        exact = shapes.segment_signed_distance(a, b, obstacle)
        sampled = shapes.signed_distance((a[:, None] + t[None, :, None] * (b - a)[:, None]).reshape(-1, 3), obstacle)
        sampled = sampled.reshape(150, -1)
        outside = sampled.min(axis=1) > 0
        # Apart: the exact distance is at most the sampled one, and within half a spacing of it.
        spacing = np.linalg.norm(b - a, axis=1) / 1000
        assert np.all(exact[outside] <= sampled[outside].min(axis=1) + 1e-9), obstacle["type"]
        assert np.all(sampled[outside].min(axis=1) - exact[outside] <= 0.5 * spacing[outside] + 1e-9), obstacle["type"]
        # Touching or inside: never reported clear.
        assert np.all(exact[~outside] <= 1e-9), obstacle["type"]
        assert (~outside).sum() > 5 and outside.sum() > 5


def test_replay_matches_the_engine_placement(good_plan):
    points = np.asarray(good_plan["path"]["points"])
    arc = replay.cumulative_arc(points)
    joints, _ = replay.replay(points, arc[good_plan["path"]["stops"]], 12, 9.0)
    np.testing.assert_allclose(joints, np.asarray(good_plan["motion"]["joints"]), atol=1e-9)
    theta, roll, azimuth = replay.joint_angles(joints)
    np.testing.assert_allclose(np.degrees(roll), good_plan["motion"]["phi_relative_deg"], atol=1e-7)
    np.testing.assert_allclose(np.degrees(azimuth), good_plan["motion"]["phi_azimuth_deg"], atol=1e-7)
