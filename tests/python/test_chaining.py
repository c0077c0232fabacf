"""Multitarget C1 chaining (paper Sec. 5.2): the affine map points = A x + b."""
import numpy as np
import pytest

import snakeplan
from snakeplan.chaining import chain_map

TANK_MIN, TANK_MAX = np.array([-60.0, -40.0, 0.0]), np.array([60.0, 40.0, 30.0])


def _random_targets(rng, count):
    return [rng.uniform(TANK_MIN, TANK_MAX) for _ in range(count)]


def test_paper_two_segment_map_has_five_free_points():
    chain = chain_map((0, 0, 0), [(20, 15, 15), (50, 40, 0)], order=4)
    assert chain.dimension == 3 * 5
    assert chain.A.shape == (2 * 5 * 3, 15) and chain.b.shape == (30,)
    assert chain.lower.shape == chain.upper.shape == (15,)
    np.testing.assert_array_equal(chain.lower.reshape(5, 3), np.tile(TANK_MIN, (5, 1)))
    np.testing.assert_array_equal(chain.upper.reshape(5, 3), np.tile(TANK_MAX, (5, 1)))


@pytest.mark.parametrize("count,order", [(1, 4), (2, 4), (3, 5), (5, 3), (4, 2)])
def test_dimension_counts_free_points(count, order):
    chain = chain_map((0, 0, 0), _random_targets(np.random.default_rng(count), count), order=order)
    free = (order - 1) + (count - 1) * (order - 2)
    assert chain.dimension == 3 * free
    assert chain.lower.shape == (3 * free,)


@pytest.mark.parametrize("count,order,tangent", [(1, 4, False), (2, 4, False), (3, 4, True), (6, 5, False), (3, 3, True)])
def test_tip_passes_through_every_target_and_junctions_are_c1(count, order, tangent):
    rng = np.random.default_rng(7 + count)
    entrance = np.zeros(3)
    targets = _random_targets(rng, count)
    chain = chain_map(entrance, targets, order=order, box_min=TANK_MIN, box_max=TANK_MAX, tangent_entry=tangent)
    for _ in range(20):
        segments = chain.segments(rng.uniform(chain.lower, chain.upper))
        assert segments.shape == (count, order + 1, 3)
        # Evaluated with the engine's de Casteljau, independent of how the map was built.
        np.testing.assert_allclose(snakeplan.bezier_points(segments[0], [0.0])[0], entrance, atol=1e-12)
        for k, target in enumerate(targets):
            np.testing.assert_allclose(snakeplan.bezier_points(segments[k], [1.0])[0], target, atol=1e-9)
            if k + 1 < count:
                np.testing.assert_allclose(snakeplan.bezier_points(segments[k + 1], [0.0])[0], target, atol=1e-9)
                out = snakeplan.bezier_derivatives(segments[k], [1.0])[0]
                into = snakeplan.bezier_derivatives(segments[k + 1], [0.0])[0]
                np.testing.assert_allclose(out, into, atol=1e-9 * max(1.0, np.linalg.norm(out)))
                # Eq. 18: the junction is the midpoint of its neighbours.
                np.testing.assert_allclose(segments[k, -1], 0.5 * (segments[k, -2] + segments[k + 1, 1]), atol=1e-9)


def test_tangent_entry_puts_p1_straight_above_the_entrance():
    chain = chain_map((3, -2, 0), [(50, 30, 0)], order=4, tangent_entry=True)
    assert chain.dimension == 1 + 3 * 2
    assert chain.lower[0] == 0.0 and chain.upper[0] == 30.0
    rng = np.random.default_rng(1)
    for _ in range(10):
        x = rng.uniform(chain.lower, chain.upper)
        p1 = chain.segments(x)[0, 1]
        np.testing.assert_allclose(p1, [3.0, -2.0, x[0]])
        direction = snakeplan.bezier_derivatives(chain.segments(x)[0], [0.0])[0]
        np.testing.assert_allclose(direction[:2], [0.0, 0.0], atol=1e-12)
        assert direction[2] >= 0


def test_decision_vector_round_trips():
    chain = chain_map((0, 0, 0), _random_targets(np.random.default_rng(3), 3), order=4)
    x = np.random.default_rng(4).uniform(chain.lower, chain.upper)
    np.testing.assert_allclose(chain.decision_vector(chain.segments(x)), x, atol=1e-9)


def test_every_column_moves_some_free_point_only():
    """Fixed points (entrance, targets) do not depend on x; each variable moves something."""
    chain = chain_map((0, 0, 0), [(20, 15, 15), (50, 40, 0)], order=4)
    rows = chain.A.reshape(2, 5, 3, -1)
    for k, i in ((0, 0), (0, 4), (1, 0), (1, 4)):
        assert not rows[k, i].any()
    assert np.all(np.abs(chain.A).sum(axis=0) > 0)


def test_rejects_bad_input():
    with pytest.raises(ValueError, match="target"):
        chain_map((0, 0, 0), [], order=4)
    with pytest.raises(ValueError, match="order"):
        chain_map((0, 0, 0), [(1, 2, 3)], order=1)
