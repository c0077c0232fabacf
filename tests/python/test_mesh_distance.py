"""verify's pruned mesh distance (mesh_distance) against the brute force over every link and
triangle (shapes.segment_signed_distance): the same minimum, at the same link, on random links
around a tessellated plate with an opening (4 closed boxes) and inside them."""
from __future__ import annotations

import numpy as np
import pytest

from snakeplan import shapes
from snakeplan.mesh_distance import pruned_mesh_distance


def tessellated_box(lo, hi, k: int) -> dict:
    """A closed box mesh over [lo, hi], each face split into k x k quads (as benchmarks/rib_mesh.hpp)."""
    vertices, triangles = [], []
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    for axis in range(3):
        u, v = (axis + 1) % 3, (axis + 2) % 3
        for side in (0, 1):
            base = len(vertices)
            for i in range(k + 1):
                for j in range(k + 1):
                    p = np.zeros(3)
                    p[axis] = hi[axis] if side else lo[axis]
                    p[u] = lo[u] + (hi[u] - lo[u]) * i / k
                    p[v] = lo[v] + (hi[v] - lo[v]) * j / k
                    vertices.append(p)
            at = lambda i, j: base + i * (k + 1) + j  # noqa: E731
            for i in range(k):
                for j in range(k):
                    if side:
                        triangles += [[at(i, j), at(i + 1, j), at(i + 1, j + 1)], [at(i, j), at(i + 1, j + 1), at(i, j + 1)]]
                    else:
                        triangles += [[at(i, j), at(i + 1, j + 1), at(i + 1, j)], [at(i, j), at(i, j + 1), at(i + 1, j + 1)]]
    return {"type": "mesh", "id": 0, "center": [0.0, 0.0, 0.0], "vertices": np.array(vertices).tolist(),
            "triangles": triangles}


RIB = [((24, -40, 0), (26, 7, 30)), ((24, 23, 0), (26, 40, 30)), ((24, 7, 0), (26, 23, 12)), ((24, 7, 28), (26, 23, 30))]


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_minimum_and_where_match_brute_force(seed):
    rng = np.random.default_rng(seed)
    lo, hi = RIB[seed % 4]
    mesh = tessellated_box(lo, hi, 4)
    # Links through a region around the box (some inside it): (poses, links, 3).
    a = rng.uniform(np.array(lo) - 8, np.array(hi) + 8, size=(30, 6, 3))
    direction = rng.normal(size=a.shape)
    b = a + 9.0 * direction / np.linalg.norm(direction, axis=-1, keepdims=True)
    brute = shapes.segment_signed_distance(a.reshape(-1, 3), b.reshape(-1, 3), mesh).reshape(a.shape[:2])
    fast = pruned_mesh_distance(a, b, mesh)
    where = np.unravel_index(int(np.argmin(brute)), brute.shape)
    case = f"seed {seed}: brute min {brute[where]!r} at {where}, fast min {fast.min()!r} at " \
           f"{np.unravel_index(int(np.argmin(fast)), fast.shape)}; link {a[where].tolist()}-{b[where].tolist()}"
    assert fast.min() == brute[where], case
    assert np.unravel_index(int(np.argmin(fast)), fast.shape) == where, case
    # Every value is exact or above the minimum.
    measured = np.isfinite(fast) & (fast <= brute.min())
    assert np.all(fast[measured] == brute[measured]), case
    assert np.all(fast >= brute.min()), case


def test_far_links_are_not_measured():
    mesh = tessellated_box((24, -40, 0), (26, 7, 30), 6)
    a = np.array([[[0.0, 0.0, 10.0], [30.0, 0.0, 10.0], [60.0, 0.0, 10.0]]])
    b = a + np.array([9.0, 0.0, 0.0])
    fast = pruned_mesh_distance(a, b, mesh)
    brute = shapes.segment_signed_distance(a.reshape(-1, 3), b.reshape(-1, 3), mesh).reshape(1, 3)
    assert fast.min() == brute.min() == pytest.approx(4.0)
    assert np.isinf(fast[0, 2])  # 34 cm off: cannot hold the minimum


@pytest.mark.parametrize("seed", [4, 5])
def test_fine_mesh_and_near_ties_match_brute_force(seed):
    """Small triangles (one sample per vertex, circumspheres much smaller than the links) and
    links nearly parallel to a face at nearly the same distance: the candidate triangles found
    around each link's midpoint and kept by their circumspheres still give the exact minimum."""
    rng = np.random.default_rng(seed)
    lo, hi = np.array([24.0, 7.0, 0.0]), np.array([26.0, 23.0, 12.0])
    mesh = tessellated_box(lo, hi, 16)
    # Links 2-6 cm above the top face, nearly horizontal, plus some anywhere around the box.
    start = rng.uniform([20.0, 5.0, 14.0], [30.0, 25.0, 18.0], size=(20, 4, 3))
    direction = np.concatenate([rng.normal(size=(20, 4, 2)), rng.normal(scale=0.02, size=(20, 4, 1))], axis=-1)
    a = np.concatenate([start, rng.uniform(lo - 6, hi + 6, size=(20, 2, 3))], axis=1)
    direction = np.concatenate([direction, rng.normal(size=(20, 2, 3))], axis=1)
    b = a + 9.0 * direction / np.linalg.norm(direction, axis=-1, keepdims=True)
    brute = shapes.segment_signed_distance(a.reshape(-1, 3), b.reshape(-1, 3), mesh).reshape(a.shape[:2])
    fast = pruned_mesh_distance(a, b, mesh)
    where = np.unravel_index(int(np.argmin(brute)), brute.shape)
    case = f"seed {seed}: brute min {brute[where]!r} at {where}, fast min {fast.min()!r}"
    assert fast.min() == brute[where], case
    assert np.unravel_index(int(np.argmin(fast)), fast.shape) == where, case
    measured = np.isfinite(fast) & (fast <= brute.min())
    assert np.all(fast[measured] == brute[measured]), case
    assert np.all(fast >= brute.min()), case
