"""The core from Python: closed forms, brute force and round trips, independent of the engine."""
import math

import numpy as np
import pytest

import snakeplan
from conftest import random_tank_curve

ARCH = np.array([[0, 0, 0], [0, 0, 25], [20, 15, 35], [45, 28, 25], [50, 30, 0]], float)


def test_order_one_is_the_line_and_order_two_the_parabola():
    t = np.linspace(0, 1, 11)
    a, b, c = np.array([1.0, 2, 3]), np.array([-4.0, 0, 9]), np.array([5.0, 5, -5])
    np.testing.assert_allclose(snakeplan.bezier_points([a, b], t), np.outer(1 - t, a) + np.outer(t, b), atol=1e-13)
    parabola = np.outer((1 - t) ** 2, a) + np.outer(2 * t * (1 - t), b) + np.outer(t**2, c)
    np.testing.assert_allclose(snakeplan.bezier_points([a, b, c], t), parabola, atol=1e-12)


def test_derivative_matches_central_differences():
    t = np.array([0.1, 0.4, 0.8])
    h = 1e-6
    fd = (snakeplan.bezier_points(ARCH, t + h) - snakeplan.bezier_points(ARCH, t - h)) / (2 * h)
    np.testing.assert_allclose(snakeplan.bezier_derivatives(ARCH, t), fd, rtol=1e-6, atol=1e-6)


def _arc_position(dense: np.ndarray, cumulative: np.ndarray, p: np.ndarray) -> float:
    """Arc position of p on a dense polyline: nearest vertex, then projection on its segment."""
    i = min(int(np.argmin(np.linalg.norm(dense - p, axis=1))), len(dense) - 2)
    step = dense[i + 1] - dense[i]
    return cumulative[i] + np.dot(p - dense[i], step) / np.linalg.norm(step)


def test_arc_length_sampling_is_equally_spaced():
    dense = snakeplan.bezier_points(ARCH, np.linspace(0, 1, 400001))
    cumulative = np.concatenate([[0], np.cumsum(np.linalg.norm(np.diff(dense, axis=0), axis=1))])
    samples = snakeplan.sample_curve(ARCH, 60, "arc_length")
    spacing = np.diff([_arc_position(dense, cumulative, p) for p in samples])
    np.testing.assert_allclose(spacing, cumulative[-1] / 60, atol=1e-6)


def test_motion_shapes_and_invariants(rng):
    arm = snakeplan.Manipulator(num_links=12, link_length=9.0)
    for _ in range(20):
        path = snakeplan.build_guide_path(random_tank_curve(rng), arm, portions_per_segment=60)
        motion = snakeplan.compute_motion(path, arm, period=0.1)
        assert motion.joints.shape == (61, 13, 3)
        assert motion.theta_rad.shape == (61, 12) and motion.phi_relative.shape == (61, 12)
        assert motion.base_s.shape == (61,)
        lengths = np.linalg.norm(np.diff(motion.joints, axis=1), axis=2)
        np.testing.assert_allclose(lengths, 9.0, atol=1e-9)
        np.testing.assert_allclose(motion.joints[:, -1], path.points[path.stops], atol=1e-12)
        assert motion.base_s[0] == pytest.approx(0.0, abs=1e-12)
        np.testing.assert_allclose(motion.base_speed[1:], np.diff(motion.base_s) / 0.1, atol=1e-9)


def test_round_trip_joint_commands_forward_kinematics(rng):
    arm = snakeplan.Manipulator(num_links=14, link_length=7.0)
    for _ in range(20):
        path = snakeplan.build_guide_path(random_tank_curve(rng), arm)
        motion = snakeplan.compute_motion(path, arm)
        base_rest = np.array([0.0, 0.0, -arm.arm_length])
        for k in range(0, motion.num_steps, 5):
            if motion.base_s[k] > arm.arm_length:
                continue
            joints = snakeplan.forward_kinematics(motion.base_s[k], motion.theta_rad[k], motion.phi_relative[k], 7.0, base_rest)
            np.testing.assert_allclose(joints, motion.joints[k], atol=1e-9)


def test_circular_arc_gives_constant_chord_angle():
    radius, l, n = 25.0, 6.0, 6
    lead = np.column_stack([np.full(40, radius), np.zeros(40), np.linspace(-50, 0, 40, endpoint=False)])
    a = np.linspace(0, math.pi, 20001)
    arc = np.column_stack([radius * np.cos(a), np.zeros_like(a), radius * np.sin(a)])
    path = snakeplan.guide_path_from_polyline(np.vstack([lead, arc]))
    joints = snakeplan.place_arm(path, path.arc[-1], snakeplan.Manipulator(num_links=n, link_length=l))
    theta, _, _ = snakeplan.joint_angles(joints)
    np.testing.assert_allclose(theta[1:], 2 * math.asin(l / (2 * radius)), atol=1e-6)


@pytest.mark.parametrize(
    "kwargs, field",
    [
        (dict(num_links=0), "num_links"),
        (dict(link_length=-1.0), "link_length"),
        (dict(link_length=float("nan")), "link_length"),
        (dict(diameter=0.0), "diameter"),
        (dict(theta_max_deg=0.0), "theta_max"),
        (dict(theta_max_deg=180.0), "theta_max"),
        (dict(num_links=2.5), "num_links"),
    ],
)
def test_bad_manipulator_raises_value_error_naming_the_field(kwargs, field):
    with pytest.raises(ValueError, match=field):
        snakeplan.Manipulator(**kwargs)


def test_bad_paths_raise_value_error():
    arm = snakeplan.Manipulator()
    with pytest.raises(ValueError, match="at least 2 control points"):
        snakeplan.build_guide_path(np.zeros((1, 3)), arm)
    with pytest.raises(ValueError, match="not finite"):
        snakeplan.build_guide_path(np.array([[0, 0, 0], [np.nan, 0, 1.0]]), arm)
    with pytest.raises(ValueError, match="zero length"):
        snakeplan.build_guide_path(np.zeros((5, 3)), arm)
    with pytest.raises(ValueError, match="shorter than the arm"):
        snakeplan.compute_motion(snakeplan.guide_path_from_polyline([[0, 0, 0], [0, 0, 5]]), arm)
    with pytest.raises(ValueError, match="shape"):
        snakeplan.sample_curve(np.zeros((4, 2)))


def test_segments_given_as_nested_lists_or_ragged_chains():
    arm = snakeplan.Manipulator()
    one = [[0, 0, 0], [0, 0, 3], [10, 6, 35], [48, 29, 25], [50, 30, 0]]
    np.testing.assert_allclose(snakeplan.build_guide_path(one, arm).points,
                               snakeplan.build_guide_path(np.array(one, float), arm).points)
    first = [[0, 0, 0], [0, 0, 10], [20, 15, 15]]  # order 2, then order 3 from its end
    second = [[20, 15, 15], [30, 20, 20], [45, 30, 10], [50, 40, 0]]
    path = snakeplan.build_guide_path([first, second], arm, portions_per_segment=10)
    assert path.num_steps == 21
    np.testing.assert_allclose(path.points[path.stops[10]], [20, 15, 15], atol=1e-12)
    with pytest.raises(ValueError, match="shape"):
        snakeplan.build_guide_path([[0, 0], [1, 1]], arm)
