"""The real-time tracker from Python: it reproduces the planned motion at the stops, keeps the
arm on the path between them, and reports bad input and run-time errors clearly."""
import math

import numpy as np
import pytest

import snakeplan
from conftest import random_tank_curve


def distance_to_polyline(points: np.ndarray, p: np.ndarray) -> float:
    a, w = points[:-1], points[1:] - points[:-1]
    ww = np.einsum("ij,ij->i", w, w)
    f = np.clip(np.einsum("ij,ij->i", p - a, w) / np.where(ww > 0, ww, 1.0), 0.0, 1.0)
    return float(np.linalg.norm(a + f[:, None] * w - p, axis=1).min())


def test_tracker_at_the_stops_equals_compute_motion(rng):
    arm = snakeplan.Manipulator(num_links=10, link_length=6.0, theta_max_deg=60.0, feed_limit=1e6)
    for _ in range(5):
        curve = random_tank_curve(rng)
        path = snakeplan.build_guide_path(curve, arm, portions_per_segment=30)
        motion = snakeplan.compute_motion(path, arm, period=0.5)
        tracker = snakeplan.Tracker(curve, arm, period=0.5, portions_per_segment=30)
        assert tracker.num_steps == motion.num_steps
        for k in range(motion.num_steps):
            if k > 0:
                status = tracker.update(tracker.stop_travel(k) - tracker.travelled)
                assert status == ("finished" if k == motion.num_steps - 1 else "ok")
            np.testing.assert_allclose(tracker.joints, motion.joints[k], atol=1e-9, rtol=0)
            np.testing.assert_allclose(tracker.theta, motion.theta_rad[k], atol=1e-9, rtol=0)
            assert tracker.base_s == pytest.approx(motion.base_s[k], abs=1e-9)
            assert tracker.base_speed == pytest.approx(motion.base_speed[k], abs=1e-8)


def test_per_second_feed_keeps_the_arm_on_the_path(rng):
    arm = snakeplan.Manipulator(num_links=8, link_length=5.0, feed_limit=1e6)
    curve = random_tank_curve(rng)
    tracker = snakeplan.Tracker(curve, arm, period=0.01)
    path = snakeplan.build_guide_path(curve, arm)
    status, ticks = "ok", 0
    while status == "ok":
        status = tracker.update(42.0, unit="per_second")
        ticks += 1
        joints = tracker.joints
        assert np.allclose(np.linalg.norm(np.diff(joints, axis=0), axis=1), arm.link_length, atol=1e-9)
        assert max(distance_to_polyline(path.points, j) for j in joints) < 1e-9
    assert status == "finished"
    assert ticks == math.ceil(tracker.total_travel / 0.42 - 1e-9)
    np.testing.assert_allclose(tracker.joints[-1], curve[-1], atol=1e-9)


def test_bad_input_is_a_value_error_naming_the_problem():
    arm = snakeplan.Manipulator()
    curve = np.array([[0, 0, 0], [0, 0, 20], [30, 20, 10.0]])
    with pytest.raises(ValueError, match="period"):
        snakeplan.Tracker(curve, arm, period=0.0)
    with pytest.raises(ValueError, match="max_links"):
        snakeplan.Tracker(curve, arm, period=0.001, max_links=4)
    with pytest.raises(ValueError, match="max_path_points"):
        snakeplan.Tracker(curve, arm, period=0.001, max_path_points=10)
    tracker = snakeplan.Tracker(curve, arm, period=0.001)
    with pytest.raises(ValueError, match="non-finite"):
        tracker.update(float("nan"))
    with pytest.raises(ValueError, match="unit"):
        tracker.update(1.0, unit="per_fortnight")
    assert tracker.tick == 0 and tracker.travelled == 0.0  # nothing moved


def test_feed_limit_stops_the_base_and_holds_the_pose():
    arm = snakeplan.Manipulator(num_links=5, link_length=3.0, feed_limit=10.0)
    tracker = snakeplan.Tracker(np.array([[0, 0, 0], [0, 0, 30.0]]), arm, period=0.01)
    with pytest.raises(ValueError, match="feed limit exceeded"):
        for _ in range(1000):
            tracker.update(0.3)
    held = tracker.joints.copy()
    assert tracker.base_s <= 10.0 + 1e-9
    with pytest.raises(ValueError, match="feed limit exceeded"):
        tracker.update(0.3)
    np.testing.assert_array_equal(tracker.joints, held)
    assert tracker.update(-0.3) == "ok"
