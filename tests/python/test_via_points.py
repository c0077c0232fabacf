"""Issue 12: free via points (more C1 segments through the same targets) and paper-5.3 at its
default settings for several seeds, each plan checked by the independent verification."""
import numpy as np
import pytest

import snakeplan
from snakeplan import _core
from snakeplan.planning import core_problem, load_scenario, with_via_points

# Each seed here takes about 3-6 s (route search, then the swarm to its first feasible path):
# 6 seeds fit in about 60 s of CI. The README's table has seeds 1-20 at the full defaults.
SEEDS_53 = (1, 2, 3, 4, 5, 6)
FIRST_FEASIBLE = {"stop": "first-feasible", "time_limit_s": 0.0}  # the same run up to its first feasible path, no clock


def _bezier(points: np.ndarray, t: float) -> np.ndarray:
    """de Casteljau, independent of the engine."""
    p = np.array(points, dtype=float)
    while len(p) > 1:
        p = (1 - t) * p[:-1] + t * p[1:]
    return p[0]


@pytest.mark.parametrize("order", [3, 4, 5])
def test_via_points_pass_every_target_exactly_and_are_c1_at_every_junction(order):
    targets = np.array([[0, 0, 15], [-40, 30, 0]], float)
    spec = _core.ChainSpec(np.zeros(3), targets, order, np.array([-60, -40, 0.0]), np.array([60, 40, 30.0]),
                           False, np.array([0, 0, 1.0]), [1, 2])
    m = _core.chain_map(spec)
    assert m.num_segments == 5 and list(m.target_segments) == [1, 4]
    plain = _core.chain_map(_core.ChainSpec(np.zeros(3), targets, order))
    assert m.dimension == plain.dimension + 3 * (order - 2) * 3 + 3 * 3  # three more segments, three via points
    rng = np.random.default_rng(5)
    for _ in range(5):
        x = rng.uniform(m.lower, m.upper)
        segments = np.asarray(m.segments(x))
        np.testing.assert_array_equal(segments[0, 0], [0, 0, 0])
        for k, s in enumerate(m.target_segments):
            np.testing.assert_allclose(segments[s, -1], targets[k], atol=1e-12)
        h = 1e-4  # second-order one-sided differences: error O(h^2)
        for a, b in zip(segments[:-1], segments[1:]):
            np.testing.assert_allclose(_bezier(a, 1.0), _bezier(b, 0.0), atol=1e-12)
            out = (3 * _bezier(a, 1.0) - 4 * _bezier(a, 1.0 - h) + _bezier(a, 1.0 - 2 * h)) / (2 * h)
            into = (-3 * _bezier(b, 0.0) + 4 * _bezier(b, h) - _bezier(b, 2 * h)) / (2 * h)
            np.testing.assert_allclose(out, into, rtol=1e-5, atol=1e-5)


def test_via_points_are_added_only_where_one_segment_cannot_follow_the_route():
    for name, expected in (("paper-5.1", [0]), ("paper-5.2", [0, 0]), ("paper-5.3", [1, 1])):
        s = load_scenario(name)
        problem, added = with_via_points(s, core_problem(s))
        assert added == expected, name
        assert problem.map.num_segments == len(s.targets.points) + sum(expected)
    s = load_scenario("paper-5.3").with_overrides(max_via_points=0)
    assert with_via_points(s, core_problem(s))[1] == [0, 0]


@pytest.mark.parametrize("seed", SEEDS_53)
def test_paper_53_is_feasible_at_the_default_settings(seed):
    result = snakeplan.plan("paper-5.3", seed=seed, **FIRST_FEASIBLE)
    assert result.feasible, (seed, result.reason)
    plan = result.to_dict()
    assert plan["optimizer"]["via_points"] == [1, 1] and plan["optimizer"]["target_segments"] == [1, 3]
    assert len(plan["segments"]) == 4
    report = snakeplan.verify_plan(plan)
    assert report.passed, report.failed
    assert report.max_theta_deg <= 60.0


def test_paper_53_gives_the_same_plan_at_one_and_two_threads():
    one = snakeplan.plan("paper-5.3", seed=2, threads=1, **FIRST_FEASIBLE)
    two = snakeplan.plan("paper-5.3", seed=2, threads=2, **FIRST_FEASIBLE)
    assert one.feasible and two.feasible
    np.testing.assert_array_equal(one.segments, two.segments)
    np.testing.assert_array_equal(one.decision, two.decision)
