"""Certificates of unreachability, against brute force: random chains that obey the bend limit
and the feed limit never end at a certified point, and the planner never reaches one."""
from __future__ import annotations

import math

import numpy as np
import pytest

from snakeplan.reach.certificates import CURVATURE, FEED, certificate_kind, certify_unreachable


def small_arm(n: int = 4, l: float = 9.0, theta: float = 30.0, feed: float = 0.0) -> dict:
    return {"manipulator": {"num_links": n, "link_length": l, "theta_max_deg": theta, "feed_limit": feed,
                            "diameter": 4.0},
            "tank": {"entrance": [0.0, 0.0, 0.0], "min": [-60.0, -40.0, 0.0], "entrance_diameter": 10.0}}


HOLE = 5.0 - 2.0  # joints below the floor stay this close to the rail axis


def random_chain_tips(n: int, l: float, theta_deg: float, feed: float, count: int, seed: int) -> np.ndarray:
    """Tips of random chains that keep the constraints the certificates use: base on the rail at
    t <= feed - n l, the first few links straight up the rail, then each link turned by an angle
    in [0, theta_max] (half of the chains exactly theta_max, to sample the boundary) about a
    random axis perpendicular to the previous link; chains with a joint below the floor farther
    than HOLE from the axis are dropped."""
    rng = np.random.default_rng(seed)
    length = n * l
    feed = feed if feed > 0 else length
    t = (feed - length) - rng.uniform(0.0, length, count) * (rng.random(count) < 0.7)
    straight = rng.integers(0, n + 1, count)
    position = np.zeros((count, 3))
    position[:, 2] = t
    direction = np.tile([0.0, 0.0, 1.0], (count, 1))
    extreme = rng.random(count) < 0.5
    valid = np.ones(count, dtype=bool)
    for k in range(n):
        angle = np.radians(theta_deg) * np.where(extreme, 1.0, rng.random(count)) * (k >= straight)
        axis = np.cross(direction, rng.normal(size=(count, 3)))
        axis /= np.linalg.norm(axis, axis=1, keepdims=True)
        direction = direction * np.cos(angle)[:, None] + np.cross(axis, direction) * np.sin(angle)[:, None]
        direction /= np.linalg.norm(direction, axis=1, keepdims=True)
        position += l * direction
        valid &= ~((position[:, 2] < 0.0) & (np.hypot(position[:, 0], position[:, 1]) > HOLE))
    return position[valid]


@pytest.mark.parametrize("n,l,theta,feed", [(4, 9.0, 30.0, 0.0), (6, 5.0, 45.0, 0.0), (3, 10.0, 60.0, 20.0),
                                            (5, 7.0, 20.0, 40.0)])
def test_no_random_chain_ends_at_a_certified_point(n, l, theta, feed):
    tips = random_chain_tips(n, l, theta, feed, 60_000, seed=n)
    assert len(tips) > 10_000
    reasons = certify_unreachable(small_arm(n, l, theta, feed), tips)
    assert not any(reasons), [r for r in reasons if r][:3]


def test_planar_extreme_chains_are_not_certified():
    """Chains bent exactly theta_max in one plane trace the boundary of the reachable set."""
    n, l, theta = 4, 9.0, 30.0
    for bends in range(n + 1):
        direction, position = np.array([0.0, 0.0, 1.0]), np.zeros(3)
        for k in range(n):
            angle = math.radians(theta) * (k < bends) * (k + 1)
            direction = np.array([math.sin(angle), 0.0, math.cos(angle)])
            position = position + l * direction
        assert certify_unreachable(small_arm(n, l, theta), position[None, :]) == [""]


def test_certificates_rule_out_what_they_say():
    arm = small_arm(4, 9.0, 30.0)
    far = certify_unreachable(arm, np.array([[0.0, 0.0, 36.5], [40.0, 0.0, 0.0]]))
    assert [certificate_kind(r) for r in far] == [FEED, FEED]
    # 36 long, but bending 30 deg per joint it cannot reach 30 sideways at the entrance's height
    bent = certify_unreachable(arm, np.array([[30.0, 0.0, 0.0]]))
    assert certificate_kind(bent[0]) == CURVATURE
    near = certify_unreachable(arm, np.array([[0.0, 0.0, 30.0], [10.0, 0.0, 30.0]]))
    assert near == ["", ""]


def test_the_planner_never_reaches_a_certified_target():
    """Paper 5.1 with a short arm (6 x 9 cm): every certified floor cell of a coarse grid is
    planned (cold, two attempts) and none is reached; some uncertified cells are."""
    from snakeplan.reach.api import task_scenario
    from snakeplan.reach.grid import target_grid
    from snakeplan.reach.scenario_dict import plan_metrics
    from snakeplan.scenario import load_scenario

    plain = task_scenario(load_scenario("paper-5.1").with_overrides(num_links=6, iterations=40, swarm_size=20,
                                                                      max_attempts=2))
    targets = target_grid(plain, 20.0, "floor").targets
    reasons = certify_unreachable(plain, targets)
    certified = [k for k, r in enumerate(reasons) if r]
    assert 3 <= len(certified) < len(targets)
    for k in certified:
        metrics = plan_metrics(plain, targets[k], None, seed=k)
        assert not metrics["feasible"], (targets[k], reasons[k])
    free = [k for k, r in enumerate(reasons) if not r]
    reached = [plan_metrics(plain, targets[k], None, seed=k)["feasible"] for k in free[:4]]
    assert len(free) >= 1 and (any(reached) or len(free) < 4)
