"""Random cluttered scenes feasible by construction (issue 12, benchmark): the witness really
is feasible (replayed through verify's independent numpy checks), the obstacles clear it, the
generator is deterministic, and every plan the planner calls feasible on a sample passes verify."""
from __future__ import annotations

import numpy as np
import pytest

import snakeplan
from snakeplan.scene_generator import KINDS, generate_scene
from snakeplan.verify import verify_plan

SAMPLE = (1, 2, 3, 4, 5, 6)


@pytest.fixture(scope="module")
def scenes():
    return [generate_scene(seed) for seed in SAMPLE]


def test_scenes_span_the_ranges(scenes):
    for g in scenes:
        s = g.scenario
        assert 10 <= s.manipulator.num_links <= 16 and 1 <= len(s.targets.points) <= 3
        assert len(s.obstacles.items) == len(g.kinds) >= 5
        assert [o.id for o in s.obstacles.items] == list(range(len(g.kinds)))
    assert {k for g in scenes for k in g.kinds} == set(KINDS)


def test_the_witness_passes_verify_and_clears_every_obstacle(scenes):
    for g in scenes:
        witness = snakeplan.plan_from_segments(g.scenario, g.witness)
        plan = witness.to_dict()
        report = verify_plan(plan, substeps=10)
        assert witness.feasible and report.passed, (g.seed, [c.detail for c in report.failed])
        # verify's own numpy replay (dense, independent of the engine) keeps the generator's buffer
        assert report.min_clearance >= 0.5 - 1e-6
        assert report.max_theta_deg < g.scenario.manipulator.theta_max_deg
        assert witness.max_theta_deg < g.scenario.manipulator.theta_max_deg


def test_same_seed_same_scene(scenes):
    again = generate_scene(SAMPLE[0])
    assert again.scenario.to_dict() == scenes[0].scenario.to_dict()
    assert np.array_equal(again.witness, scenes[0].witness)
    assert generate_scene(SAMPLE[0] + 100).scenario.to_dict() != scenes[0].scenario.to_dict()


def test_the_witness_is_not_given_to_the_planner(scenes):
    scenario = scenes[0].scenario.to_dict()
    assert "witness" not in str(scenario).lower()


def test_every_feasible_plan_on_a_sample_passes_verify(scenes):
    solved = 0
    for g in scenes:
        r = snakeplan.plan(g.scenario, seed=1, threads=1, stop="first-feasible", relax_time_s=0.0)
        if r.feasible:
            solved += 1
            report = verify_plan(r.to_dict(), substeps=10)
            assert report.passed, (g.seed, [c.detail for c in report.failed])
    assert solved >= len(scenes) - 1  # feasible by construction; the planner solves nearly all
