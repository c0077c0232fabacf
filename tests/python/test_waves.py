"""Wave scheduling of a coverage: neighbours (against brute force), anchors, moved paths, and a
schedule that depends only on the results (never on the order they come back in)."""
from __future__ import annotations

import numpy as np
import pytest

from snakeplan.reach.design import Design
from snakeplan.reach.tasks import PlanTask
from snakeplan.reach.waves import (WaveOptions, anchor_mask, moved_segments, neighbour_lists, plan_in_waves)


def line_grid(count: int, spacing: float = 2.0) -> np.ndarray:
    return np.array([[spacing * k, 0.0, 0.0] for k in range(count)])


def test_neighbours_are_the_brute_force_ones_nearest_first():
    rng = np.random.default_rng(3)
    points = rng.uniform(0, 10, (60, 3))
    lists = neighbour_lists(points, 2.0, 1.5)
    for k, near in enumerate(lists):
        distance = np.linalg.norm(points - points[k], axis=1)
        expected = {j for j in range(len(points)) if j != k and distance[j] <= 3.0}
        assert set(near.tolist()) == expected
        assert np.all(np.diff(distance[near]) >= -1e-12)


def test_anchors_are_one_cell_in_stride_squared_per_surface():
    u, v = np.meshgrid(np.arange(8) * 2.0 + 1.0, np.arange(4) * 2.0 + 1.0, indexing="ij")
    uv = np.column_stack([u.ravel(), v.ravel()])
    surface = np.array(["floor"] * len(uv))
    anchors = anchor_mask(surface, uv, 2.0, 4)
    assert anchors.sum() == 2 and set(map(tuple, uv[anchors])) == {(5.0, 5.0), (13.0, 5.0)}


def test_a_moved_path_keeps_its_start_and_ends_on_the_new_target():
    segments = [[[0, 0, 0], [0, 0, 10], [10, 0, 20], [20, 0, 10], [30, 0, 0]]]
    moved = np.array(moved_segments(segments, (30, 0, 0), (32, 1, 0)))
    assert moved[0, 0].tolist() == [0, 0, 0] and moved[0, -1].tolist() == [32, 1, 0]
    np.testing.assert_allclose(moved[0, 2], [11, 0.5, 20])


def fake_tasks(count: int) -> list[PlanTask]:
    return [PlanTask(k, {}, (2.0 * k, 0.0, 0.0), Design(12, 9.0, 30.0), k, f"key{k}") for k in range(count)]


def fake_run(reachable: set, log: list):
    """A planner: target k is reached iff k is in ``reachable``; the rows come back reversed (as a
    scheduler might return them) and the schedule is logged."""
    def run(tasks, label):
        log.append([(t.index, len(t.warm_start), t.wave) for t in tasks])
        rows = [{"key": t.key, "index": t.index, "feasible": t.index in reachable, "status": "feasible",
                 "segments": [[[0, 0, 0], list(t.target)]] if t.index in reachable else None,
                 "warm_seeds": len(t.warm_start), "wave": t.wave} for t in reversed(tasks)]
        return sorted(rows, key=lambda r: [t.index for t in tasks].index(r["index"]))
    return run


def test_waves_grow_from_the_anchors_and_certified_targets_never_run():
    tasks = fake_tasks(10)
    points = line_grid(10)
    neighbours = neighbour_lists(points, 2.0)
    anchors = np.zeros(10, dtype=bool)
    anchors[4] = True
    certified = [""] * 10
    certified[9] = "feed: too far"
    log: list = []
    rows = plan_in_waves(tasks, fake_run({2, 3, 4, 5, 6, 8}, log), certified=certified, neighbours=neighbours,
                         anchors=anchors)
    assert [r["index"] for r in rows] == list(range(10))
    assert rows[9]["status"] == "certified" and rows[9]["reason"] == "unreachable (certified: feed: too far)"
    assert log[0] == [(4, 0, 0)]
    assert log[1] == [(3, 1, 1), (5, 1, 1)]
    assert log[2] == [(2, 1, 2), (6, 1, 2)]
    assert log[3] == [(1, 1, 3), (7, 1, 3)]  # tried from their reached neighbours, not reached
    assert log[4] == [(0, 0, 4), (8, 0, 4)]  # touch no reached cell: the rest, cold (capped)
    assert log[5] == [(7, 2, 5)]  # missed, and now seeded from 6 and 8 (8 reached in the rest wave): again
    assert len(log) == 6 and all(i != 9 for wave in log for i, _, _ in wave)
    cold_retry: list = []
    plan_in_waves(tasks, fake_run({2, 3, 4, 5, 6, 8}, cold_retry), certified=certified, neighbours=neighbours,
                  anchors=anchors, options=WaveOptions(rest_attempts=None, second_chances=0, retry_cold=True))
    assert cold_retry[5] == [(1, 0, 5), (7, 0, 5)]  # missed by a seeded run: again, as cold (the rest already was)
    capped: list = []
    plan_in_waves(tasks, fake_run({2, 3, 4, 5, 6, 8}, capped), certified=certified, neighbours=neighbours,
                  anchors=anchors, options=WaveOptions(rest_attempts=2, second_chances=0, retry_cold=True))
    assert capped[5] == [(0, 0, 5), (1, 0, 5), (7, 0, 5)]  # a capped rest run that missed is retried too
    # the moved seed of target 3 ends on target 3
    again: list = []
    plan_in_waves(tasks, fake_run({4}, again), certified=[""] * 10, neighbours=neighbours, anchors=anchors,
                  options=WaveOptions(max_seeds=1))
    assert again[1] == [(3, 1, 1), (5, 1, 1)]


def test_cold_plans_everything_in_one_wave_and_a_prior_seeds_wave_zero():
    tasks = fake_tasks(6)
    neighbours = neighbour_lists(line_grid(6), 2.0)
    log: list = []
    plan_in_waves(tasks, fake_run(set(range(6)), log), certified=[""] * 6, neighbours=neighbours,
                  anchors=np.zeros(6, dtype=bool), options=WaveOptions(warm=False))
    assert log == [[(k, 0, 0) for k in range(6)]]
    log = []
    prior = {1: [[[0, 0, 0], [2, 0, 0]]]}
    plan_in_waves(tasks, fake_run(set(range(6)), log), certified=[""] * 6, neighbours=neighbours,
                  anchors=np.zeros(6, dtype=bool), prior=prior)
    assert log[0] == [(1, 1, 0)] and log[1] == [(0, 1, 1), (2, 1, 1)]


def test_a_missed_target_runs_again_once_when_new_neighbours_are_solved_and_its_cpu_adds_up():
    tasks = fake_tasks(6)
    neighbours = neighbour_lists(line_grid(6), 2.0)  # only the adjacent targets
    anchors = np.zeros(6, dtype=bool)
    anchors[4] = True
    log: list = []

    def run(wave_tasks, label):  # 1, 3, 4, 5 always reached; 2 only seeded from both sides; 0 never
        log.append([(t.index, len(t.warm_start), t.wave) for t in wave_tasks])
        rows = []
        for t in wave_tasks:
            ok = t.index in (1, 3, 4, 5) or (t.index == 2 and len(t.warm_start) == 2)
            rows.append({"key": t.key, "index": t.index, "feasible": ok, "status": "feasible" if ok else "infeasible",
                         "segments": [[[0, 0, 0], list(t.target)]] if ok else None, "cpu_s": 1.0, "time_s": 2.0})
        return rows

    rows = plan_in_waves(tasks, run, certified=[""] * 6, neighbours=neighbours, anchors=anchors)
    assert log[:3] == [[(4, 0, 0)], [(3, 1, 1), (5, 1, 1)], [(2, 1, 2)]]  # 2 misses from 3 alone
    assert log[3] == [(0, 0, 3), (1, 0, 3)]  # the rest, cold: 1 reached
    assert log[4] == [(0, 1, 4), (2, 2, 4)]  # seeded otherwise now: 0 from 1, 2 from 1 and 3
    assert len(log) == 5  # a second chance at most (0 is not tried a third time)
    assert rows[2]["feasible"] and rows[2]["cpu_s"] == 2.0 and rows[2]["time_s"] == 4.0
    assert not rows[0]["feasible"] and rows[0]["cpu_s"] == 2.0
    log.clear()
    plan_in_waves(tasks, run, certified=[""] * 6, neighbours=neighbours, anchors=anchors,
                  options=WaveOptions(second_chances=0))
    assert len(log) == 4


def test_a_task_s_limits_cap_its_evaluations_and_enter_its_key():
    """max_attempts x max_iterations bound a run's evaluations (swarm size per iteration, the
    initial swarm included); the key changes with the limits, so a resumed run never mixes them."""
    from snakeplan.reach.api import prepare_scenario, task_scenario
    from snakeplan.reach.scenario_dict import plan_metrics

    plain = task_scenario(prepare_scenario("paper-5.1", swarm_size=10, iterations=50))
    target = (5.0, -15.0, 0.0)  # on the floor next to the entrance: not found within these budgets
    capped = plan_metrics(plain, target, None, seed=3, max_attempts=1, max_iterations=4)
    assert not capped["feasible"] and 0 < capped["evaluations"] <= 10 * (4 + 1)
    wider = plan_metrics(plain, target, None, seed=3, max_attempts=2, max_iterations=4)
    assert capped["evaluations"] < wider["evaluations"] <= 2 * 10 * (4 + 1)
    task = fake_tasks(1)[0]
    keys = {task.key, task.warm([], 1, 1).key, task.warm([], 1, 1, 4).key, task.warm([], 1, None, 4).key}
    assert len(keys) == 4 and task.warm([], 2).key == task.key


@pytest.mark.parametrize("field, value", [("warm_attempts", 0), ("warm_attempts", -1), ("warm_iterations", 0),
                                          ("rest_attempts", 1.5), ("anchor_stride", 0), ("max_seeds", -1),
                                          ("second_chances", True), ("radius", 0.0), ("radius", float("nan")),
                                          ("retry_cold", "yes")])
def test_wave_options_refuse_a_bad_field_by_name(field, value):
    with pytest.raises(ValueError, match=rf"wave_options\.{field} must be"):
        WaveOptions(**{field: value})


def test_coverage_and_sweep_refuse_wave_options_of_another_type():
    from snakeplan.reach.api import coverage
    from snakeplan.reach.design_sweep import sweep
    for call in (lambda: coverage("paper-5.1", spacing=20, wave_options="x"),
                 lambda: sweep("paper-5.1", links=[12], link_lengths=[9.0], theta_max_deg=[30.0], spacing=20,
                               wave_options={"warm": True})):
        with pytest.raises(TypeError, match="wave_options must be a WaveOptions"):
            call()
