"""Certificates of unreachability, against brute force: random chains that obey the bend limit
and the feed limit never end at a certified point, and the planner never reaches one."""
from __future__ import annotations

import math

import numpy as np
import pytest

from snakeplan.reach.certificates import CURVATURE, FEED, HEADROOM, OBSTACLE, WORKSPACE, certify_unreachable


def certificate_kind(reason: str) -> str:
    """The certificate's name (``feed``, ``curvature``, ...) or "" (not certified) from a reason of
    ``certify_unreachable``."""
    return reason.split(":", 1)[0] if reason else ""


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


# --- certificates that see the whole tank: headroom (ceiling and floor), workspace, obstacle ---

def low_tank(n: int, l: float, theta: float, ceiling: float, entrance: float = 5.0) -> dict:
    arm = small_arm(n, l, theta)
    arm["tank"].update(max=[60.0, 40.0, ceiling], entrance_diameter=entrance)
    return arm


def valid_last_poses(joints: np.ndarray, ceiling: float, hole: float) -> np.ndarray:
    """Mask of chains (c, n + 1, 3) whose joints obey the engine's containment: above the floor
    inside the box (z <= ceiling), below it within ``hole`` of the rail axis."""
    z = joints[..., 2]
    off_axis = np.hypot(joints[..., 0], joints[..., 1])
    ok = np.where(z >= 0.0, (z <= ceiling) & (np.abs(joints[..., 0]) <= 60) & (np.abs(joints[..., 1]) <= 40),
                  off_axis <= hole)
    return ok.all(axis=1)


def planar_chains(n: int, l: float, theta_deg: float, steps: int = 5, heights: int = 16) -> np.ndarray:
    """Every chain in the xz-plane with bends in {-1, ..., 1} x theta_max (``steps`` values) and
    its base at ``heights`` heights in [-n l, 0]: (c, n + 1, 3)."""
    import itertools

    bends = np.radians(theta_deg) * np.linspace(-1.0, 1.0, steps)
    sequences = np.array(list(itertools.product(bends, repeat=n)))  # (S, n)
    angles = np.cumsum(sequences, axis=1)  # from +z
    steps_xyz = l * np.stack([np.sin(angles), np.zeros_like(angles), np.cos(angles)], axis=-1)
    chains = []
    for t in np.linspace(-n * l, 0.0, heights):
        joints = np.concatenate([np.zeros((len(sequences), 1, 3)), np.cumsum(steps_xyz, axis=1)], axis=1)
        joints[..., 2] += t
        chains.append(joints)
    return np.concatenate(chains)


def biased_chains(n: int, l: float, theta_deg: float, count: int, seed: int) -> np.ndarray:
    """Random chains that turn towards a random horizontal heading (so they stay low), by a random
    amount up to theta_max (a third of them exactly theta_max), about a random tilt of the axis."""
    rng = np.random.default_rng(seed)
    theta = np.radians(theta_deg)
    direction = np.tile([0.0, 0.0, 1.0], (count, 1))
    heading = rng.normal(size=(count, 3)) * [1.0, 1.0, 0.0]
    joints = np.zeros((count, n + 1, 3))
    joints[:, 0, 2] = -rng.uniform(0.0, n * l, count) * (rng.random(count) < 0.8)
    straight = rng.integers(0, n, count)
    for k in range(n):
        wanted = heading + rng.normal(scale=0.6, size=(count, 3))
        axis = np.cross(direction, wanted)
        axis /= np.maximum(np.linalg.norm(axis, axis=1, keepdims=True), 1e-12)
        amount = theta * np.where(rng.random(count) < 0.33, 1.0, rng.random(count)) * (k >= straight)
        direction = direction * np.cos(amount)[:, None] + np.cross(axis, direction) * np.sin(amount)[:, None]
        direction /= np.linalg.norm(direction, axis=1, keepdims=True)
        joints[:, k + 1] = joints[:, k] + l * direction
    return joints


@pytest.mark.parametrize("n,l,theta,ceiling", [(4, 9.0, 30.0, 3.0), (6, 5.0, 30.0, 2.0), (5, 6.0, 25.0, 3.0)])
def test_no_chain_under_a_low_ceiling_ends_at_a_certified_point(n, l, theta, ceiling):
    """Brute force: planar chains on a grid of bends and random low chains, kept when every joint
    obeys the tank (a superset of the feasible last poses: links and the crossing points are not
    checked), never end at a point any certificate rules out; and the headroom certificate does
    rule out points here that the cones alone allow."""
    arm = low_tank(n, l, theta, ceiling)
    hole = 2.5 - 2.0
    chains = np.concatenate([planar_chains(n, l, theta), biased_chains(n, l, theta, 80_000, seed=n)])
    chains = chains[valid_last_poses(chains, ceiling, hole)]
    tips = chains[:, -1]
    assert len(tips) > 500 and (tips[:, 2] >= 0).sum() > 200
    reasons = certify_unreachable(arm, tips)
    assert not any(reasons), [(t, r) for t, r in zip(tips, reasons) if r][:3]
    xs = np.linspace(0.0, n * l, 60)
    kinds = [certificate_kind(r) for r in certify_unreachable(arm, np.column_stack([xs, 0 * xs, 0 * xs]))]
    assert HEADROOM in kinds
    assert all(k != HEADROOM for k in certify_unreachable(small_arm(n, l, theta), np.column_stack([xs, 0 * xs, 0 * xs])))


def test_headroom_bound_is_not_below_any_chain():
    """lateral_reach against brute force directly: the farthest valid planar chain tip at the floor
    (among the grid of bends) is within the bound from the first joint above the floor's
    predecessor."""
    from snakeplan.reach.headroom import Chain, lateral_reach

    n, l, theta, ceiling = 4, 9.0, 30.0, 12.0
    chains = planar_chains(n, l, theta, steps=7, heights=24)
    chains = chains[valid_last_poses(chains, ceiling, 0.0) & (chains[:, 1:, 2] >= 0).all(axis=1)]
    assert len(chains)
    chain = Chain(n, l, math.radians(theta), math.radians(theta), -l, 0.0, 0.0, ceiling)
    bound, _ = lateral_reach(chain, chains[:, -1, 2])
    assert np.all(np.abs(chains[:, -1, 0]) <= bound + 1e-9)


def test_tip_certificates_rule_out_the_walls_and_obstacles():
    arm = low_tank(4, 9.0, 30.0, 30.0, entrance=10.0)
    arm["tank"]["wall_clearance"] = 2.0
    arm["safety_margin"] = 1.0
    arm["obstacles"] = [{"type": "sphere", "center": [10.0, 0.0, 15.0], "radius": 2.0}]
    tips = np.array([[0.0, 0.0, 29.0],    # 1 below the ceiling, within the 2 clearance
                     [0.0, 0.0, 27.5],    # inside
                     [0.0, 3.5, -5.0],    # below the floor, off the hole's axis by more than 5 - 2
                     [0.0, 2.5, -5.0],    # below the floor in the hole
                     [10.0, 0.0, 19.5],   # 4.5 from the sphere's centre: inside 2 + 2 + 1
                     [10.0, 0.0, 20.5]])  # outside the envelope
    kinds = [certificate_kind(r) for r in certify_unreachable(arm, tips)]
    assert kinds == [WORKSPACE, "", WORKSPACE, "", OBSTACLE, ""]


def test_the_planner_never_reaches_a_headroom_certified_target():
    """A 3 cm high tank with a 5 cm entrance: the targets certified by headroom (and the ones
    inside an obstacle envelope) are planned cold and none is reached."""
    from snakeplan.reach.api import task_scenario
    from snakeplan.reach.scenario_dict import plan_metrics
    from snakeplan.scenario import load_scenario

    plain = task_scenario(load_scenario("paper-5.1").with_overrides(num_links=4, iterations=30, swarm_size=16,
                                                                      max_attempts=1))
    plain["tank"].update(max=[60.0, 40.0, 3.0], entrance_diameter=5.0)
    plain["obstacles"] = []
    targets = np.array([[12.0, 0.0, 0.0], [0.0, 20.0, 0.0], [-15.0, -10.0, 0.0], [20.0, 5.0, 0.0]])
    reasons = certify_unreachable(plain, targets)
    assert all(certificate_kind(r) == HEADROOM for r in reasons), reasons
    for k, target in enumerate(targets):
        assert not plan_metrics(plain, target, None, seed=k)["feasible"], target
