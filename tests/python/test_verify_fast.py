"""The indexed polyline distance, the vectorised replay and the pruned clearance used by verify
equal their brute-force / one-pose-at-a-time references on random cases."""
import numpy as np
import pytest

from snakeplan import replay, shapes
from _shared.polyline_reference import brute_force_distance_to_polyline
from snakeplan.polyline_distance import distance_to_polyline
from snakeplan.verify import _clearance


@pytest.mark.parametrize("case", range(40))
def test_indexed_distance_equals_brute_force(case):
    rng = np.random.default_rng(case)
    count = int(rng.integers(2, 400))
    steps = rng.normal(size=(count, 3)) * rng.choice([1e-3, 0.1, 1.0, 30.0], size=(count, 1))
    steps[rng.random(count) < 0.05] = 0.0  # repeated points (zero-length pieces)
    points = np.cumsum(steps, axis=0)
    pick = rng.integers(0, count - 1, 200)
    on_path = points[pick] + rng.random((200, 1)) * (points[pick + 1] - points[pick])
    scale = float(np.ptp(points)) + 1.0
    query = np.concatenate([on_path[:100] + rng.normal(size=(100, 3)) * 1e-3,
                            rng.uniform(points.min(0) - scale, points.max(0) + scale, size=(300, 3))])
    np.testing.assert_allclose(distance_to_polyline(query, points), brute_force_distance_to_polyline(query, points),
                               rtol=0, atol=1e-12 * scale)


def test_non_finite_queries_give_nan_not_a_pass():
    points = np.array([[0.0, 0, 0], [1, 0, 0]])
    out = distance_to_polyline(np.array([[np.nan, 0, 0], [0.5, 0, 0], [0, np.inf, 0]]), points)
    assert np.isnan(out[0]) and out[1] == 0 and np.isnan(out[2])


@pytest.mark.parametrize("case", range(10))
def test_vectorised_replay_equals_placing_each_pose(case, rng):
    from conftest import random_tank_curve
    from snakeplan.geometry import bezier_points

    rng = np.random.default_rng(case)
    points = np.concatenate([[[0, 0, -120.0]], bezier_points(random_tank_curve(rng), np.linspace(0, 1, 80 + 20 * case))])
    arc = replay.cumulative_arc(points)
    tips = np.sort(rng.uniform(110.0, arc[-1], 60))
    joints, bases = replay.replay(points, tips, 12, 9.0)
    for k, s in enumerate(tips):
        one, base = replay.place_arm(points, arc, float(s), 12, 9.0)
        np.testing.assert_allclose(joints[k], one, atol=1e-9)
        assert bases[k] == pytest.approx(base, abs=1e-9)


def test_replay_raises_when_the_path_behind_the_tip_is_too_short():
    points = np.array([[0.0, 0, 0], [0, 0, 10]])
    with pytest.raises(ValueError, match="shorter than the arm"):
        replay.replay(points, np.array([10.0]), 3, 9.0)


@pytest.mark.parametrize("case", range(8))
def test_pruned_clearance_equals_all_pairs(case):
    rng = np.random.default_rng(100 + case)
    joints = np.cumsum(rng.normal(size=(50, 7, 3)) * 3, axis=1) + rng.uniform(-20, 20, size=(50, 1, 3))
    obstacles = [{"id": k, "type": "sphere", "center": rng.uniform(-25, 25, 3).tolist(), "radius": float(rng.uniform(0.5, 4))}
                 for k in range(5)]
    obstacles.append({"id": 9, "type": "capsule", "center": rng.uniform(-25, 25, 3).tolist(), "radius": 1.5,
                      "length": 8.0, "rotation": np.eye(3).tolist()})
    best, where = _clearance(joints, obstacles, 2.0, 3.0)
    a, b = joints[:, :-1], joints[:, 1:]
    every = []
    for o in obstacles:
        c = np.asarray(o["center"])
        if o["type"] == "sphere":
            every.append(shapes.point_segment_distance(c, a, b) - o["radius"])
        else:
            axis = np.array([0, 0, 4.0])
            every.append(shapes.segment_segment_distance(a, b, c - axis, c + axis) - o["radius"])
    every = np.stack(every) - 2.0
    assert best == pytest.approx(float(every.min()), abs=1e-12)
    k, pose, link = np.unravel_index(int(np.argmin(every)), every.shape)
    assert where == (int(pose), int(link), obstacles[k]["id"])


def _per_pair_distance(a, b, center, radius):
    """The closed form for one link and one sphere, in plain Python floats."""
    w = [b[i] - a[i] for i in range(3)]
    ww = sum(x * x for x in w)
    t = 0.0 if ww == 0 else min(1.0, max(0.0, sum((center[i] - a[i]) * w[i] for i in range(3)) / ww))
    return sum((center[i] - a[i] - t * w[i]) ** 2 for i in range(3)) ** 0.5 - radius


@pytest.mark.parametrize("case", range(6))
def test_vectorised_sphere_distances_equal_the_per_pair_closed_form(case, monkeypatch):
    from scipy.spatial import cKDTree

    from snakeplan import sphere_distance

    rng = np.random.default_rng(300 + case)
    a = rng.uniform(-20, 20, size=(9, 7, 3))
    b = a + rng.normal(size=(9, 7, 3)) * rng.choice([0.0, 0.5, 4.0], size=(9, 7, 1))  # some of length 0
    centers = rng.uniform(-25, 25, size=(int(rng.integers(1, 60)), 3))
    radii = rng.uniform(0.1, 6.0, len(centers))
    every = np.array([[_per_pair_distance(p, q, c, r) for c, r in zip(centers, radii)]
                      for p, q in zip(a.reshape(-1, 3).tolist(), b.reshape(-1, 3).tolist())])
    if case % 2:  # small chunks: the chunked loop covers every link once
        monkeypatch.setattr(sphere_distance, "_PAIRS", 7)
    best, which = sphere_distance.sphere_distances(a, b, centers, radii)
    np.testing.assert_allclose(best.reshape(-1), every.min(axis=1), rtol=0, atol=1e-9)
    np.testing.assert_array_equal(which.reshape(-1), every.argmin(axis=1))
    # a sampled link is never closer than the closed form, and the samples come within their spacing
    t = np.linspace(0, 1, 2001)
    samples = a.reshape(-1, 1, 3) + t[None, :, None] * (b - a).reshape(-1, 1, 3)
    sampled = (np.linalg.norm(samples[:, :, None] - centers[None, None], axis=-1) - radii).min(axis=1).min(axis=1)
    assert (sampled >= best.reshape(-1) - 1e-9).all()
    assert (sampled <= best.reshape(-1) + np.linalg.norm(b - a, axis=-1).reshape(-1) / 2000 + 1e-9).all()
    # the pruned pairs: the overall minimum and where it is, with the cdist and the k-d tree paths
    for tree in (None, cKDTree((0.5 * (a + b)).reshape(-1, 3))):
        near, where = sphere_distance.nearest_sphere_pairs(a, b, centers, radii, tree)
        link = int(np.argmin(near))
        assert near.reshape(-1)[link] == pytest.approx(float(every.min()), abs=1e-9)
        assert (link, int(where.reshape(-1)[link])) == np.unravel_index(int(np.argmin(every)), every.shape)
        measured = np.isfinite(near.reshape(-1))
        np.testing.assert_allclose(near.reshape(-1)[measured], every.min(axis=1)[measured], rtol=0, atol=1e-9)


def test_a_link_through_a_sphere_reads_negative_and_no_spheres_read_inf():
    from snakeplan import sphere_distance

    a, b = np.array([[[-5.0, 0, 0]]]), np.array([[[5.0, 0, 0]]])
    best, which = sphere_distance.sphere_distances(a, b, np.array([[0.0, 1, 0]]), np.array([3.0]))
    assert best[0, 0] == pytest.approx(-2.0) and which[0, 0] == 0
    best, which = sphere_distance.nearest_sphere_pairs(a, b, np.zeros((0, 3)), np.zeros(0))
    assert best[0, 0] == np.inf and which[0, 0] == -1


@pytest.mark.parametrize("case", range(4))
def test_bend_angles_equal_the_frame_angles(case):
    rng = np.random.default_rng(500 + case)
    scale = [1.0, 0.2, 1e-3, 3.0][case]
    joints = np.cumsum(np.array([0.0, 0, 1]) + rng.normal(size=(40, 13, 3)) * scale, axis=1)
    np.testing.assert_allclose(replay.bend_angles(joints), replay.joint_angles(joints)[0], rtol=0, atol=1e-12)
