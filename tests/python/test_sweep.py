"""Design sweeps: range parsing, the smallest-design rule on hand-made tables, a tiny real sweep."""
from __future__ import annotations

import json

import numpy as np
import pytest
from click.testing import CliRunner

from snakeplan.reach.ranges import parse_range
from snakeplan.reach.design_sweep import DESIGN_COLUMNS, design_grid, design_table, smallest_design, sweep
from snakeplan.reach.design import Design

FAST = {"swarm_size": 24, "iterations": 80, "stop": "first-feasible"}


def test_ranges_are_inclusive_with_an_optional_step():
    assert parse_range("12:16", int, "--links") == [12, 13, 14, 15, 16]
    assert parse_range("5:9:1", float, "--length") == [5.0, 6.0, 7.0, 8.0, 9.0]
    assert parse_range("30:60:5", float, "--theta-max") == [30.0, 35.0, 40.0, 45.0, 50.0, 55.0, 60.0]
    assert parse_range("0.1:0.3:0.1", float, "x") == [0.1, 0.2, 0.3]  # no float drift drops the end
    assert parse_range("5:9:3", float, "x") == [5.0, 8.0]
    assert parse_range("14", int, "x") == [14]
    assert parse_range("16,12:13", int, "x") == [12, 13, 16]


@pytest.mark.parametrize("text, problem", [("16:12", "ends before it starts"), ("1:5:0", "step"),
                                           ("1:5:-1", "step"), ("a:b", "integers"), ("", "not start:stop"),
                                           ("1:2:3:4", "not start:stop"), ("1:", "not start:stop")])
def test_bad_ranges_are_errors_naming_the_option(text, problem):
    with pytest.raises(ValueError, match=f"--links: .*{problem}"):
        parse_range(text, int, "--links")


def hand_table(rows) -> np.ndarray:
    """Design rows (links, length, theta, all_reached)."""
    table = np.zeros(len(rows), dtype=np.dtype(DESIGN_COLUMNS))
    for i, (n, length, theta, ok) in enumerate(rows):
        table[i]["num_links"], table[i]["link_length"], table[i]["theta_max_deg"] = n, length, theta
        table[i]["arm_length"], table[i]["all_reached"] = n * length, ok
        table[i]["share"] = 1.0 if ok else 0.5
    return table


def test_smallest_design_prefers_fewest_modules_then_shortest_arm_then_smallest_theta():
    table = hand_table([
        (14, 5.0, 30.0, True),   # shortest arm (70) but more modules
        (13, 9.0, 60.0, True),   # 117
        (13, 8.0, 60.0, True),   # 104: shortest arm among 13 modules
        (13, 8.0, 45.0, True),   # same arm, smaller theta: the answer
        (13, 8.0, 40.0, False),  # smaller still, but misses a target
        (12, 9.0, 30.0, False),  # fewest modules, but misses a target
    ])
    assert smallest_design(table) == Design(13, 8.0, 45.0)
    assert smallest_design(table[::-1].copy()) == Design(13, 8.0, 45.0)  # order does not matter
    assert smallest_design(hand_table([(12, 9.0, 30.0, False), (16, 9.0, 60.0, False)])) is None
    assert smallest_design(hand_table([(16, 5.0, 60.0, True), (12, 9.0, 60.0, True)])) == Design(12, 9.0, 60.0)


def test_design_table_counts_each_designs_plans():
    designs = [Design(12, 9.0, 30.0), Design(12, 9.0, 40.0)]
    tasks = np.zeros(6, dtype=[("index", "i8"), ("feasible", "?"), ("status", "U10"), ("max_theta_deg", "f8"),
                               ("time_s", "f8")])
    tasks["index"] = np.arange(6)
    tasks["feasible"] = [True, False, True, True, True, True]
    tasks["status"] = ["feasible", "error", "feasible", "feasible", "feasible", "feasible"]
    tasks["max_theta_deg"] = [20, np.nan, 28, 30, 35, 33]
    tasks["time_s"] = 1.0
    table = design_table(designs, tasks, targets_per_design=3)
    assert table["targets"].tolist() == [3, 3] and table["reached"].tolist() == [2, 3]
    assert table["errors"].tolist() == [1, 0] and table["all_reached"].tolist() == [False, True]
    np.testing.assert_allclose(table["share"], [2 / 3, 1.0])
    np.testing.assert_allclose(table["median_max_theta_deg"], [24.0, 33.0])
    assert smallest_design(table) == Design(12, 9.0, 40.0)


def test_design_grid_is_the_product_in_order():
    grid = design_grid([12, 13], [5.0, 9.0], [30.0])
    assert grid == [Design(12, 5.0, 30.0), Design(12, 9.0, 30.0), Design(13, 5.0, 30.0), Design(13, 9.0, 30.0)]


def test_bad_design_is_an_error_naming_the_field():
    with pytest.raises(ValueError, match="theta_max_deg"):
        sweep("paper-5.1", links=[12], link_lengths=[9.0], theta_max_deg=[200.0], workers=1)
    with pytest.raises(ValueError, match="no design"):
        sweep("paper-5.1", links=[], link_lengths=[9.0], theta_max_deg=[30.0], workers=1)


def test_tiny_real_sweep_finds_the_smallest_design(tmp_path):
    """paper-5.1's target: a 6 x 9 cm arm is too short to get there (54 cm of arm for a path of
    more than 58 cm), theta_max 15 deg is below the 23.6 deg the sphere over the hole forces,
    and the paper's 12 x 9 cm arm at 30 deg reaches it."""
    from snakeplan.planning import plan
    from snakeplan.reach.tasks import target_seed

    result = sweep("paper-5.1", links=[6, 12], link_lengths=[9.0], theta_max_deg=[15.0, 30.0], workers=2,
                   out=tmp_path, **FAST)
    rows = {(int(r["num_links"]), float(r["theta_max_deg"])): r for r in result.designs}
    assert [bool(rows[k]["all_reached"]) for k in [(6, 15.0), (6, 30.0), (12, 15.0), (12, 30.0)]] == \
        [False, False, False, True]
    assert result.smallest == Design(12, 9.0, 30.0)
    # the sweep's plan for that design is the plan snakeplan.plan makes with the derived seed
    seed = target_seed(1, (50.0, 30.0, 0.0))
    single = plan("paper-5.1", seed=seed, threads=1, **FAST)
    row = result.tasks[(result.tasks["num_links"] == 12) & (result.tasks["theta_max_deg"] == 30.0)][0]
    assert row["seed"] == seed and bool(row["feasible"]) == single.feasible
    assert row["max_theta_deg"] == pytest.approx(single.max_theta_deg, abs=0)
    assert row["evaluations"] == single.metrics["evaluations"]
    document = json.loads((tmp_path / "sweep.json").read_text())
    assert document["smallest_design"] == {"num_links": 12, "link_length": 9.0, "theta_max_deg": 30.0}
    assert len(document["designs"]) == 4
    assert (tmp_path / "sweep_map.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert len((tmp_path / "sweep.csv").read_text().splitlines()) == 1 + 4
    assert len((tmp_path / "sweep_plans.csv").read_text().splitlines()) == 1 + 4


def test_sweep_cli_prints_the_table_and_the_smallest_design(tmp_path):
    from snakeplan.cli import main

    args = ["sweep", "paper-5.1", "--links", "12", "--length", "9", "--theta-max", "15:30:15", "--workers", "1",
            "--swarm-size", "24", "--iterations", "80", "--stop", "first-feasible", "--no-progress", "--out", str(tmp_path)]
    result = CliRunner().invoke(main, args)
    assert result.exit_code == 0, result.output
    assert "smallest design reaching every target: 12 modules x 9 (arm 108), theta_max 30 deg" in result.output
    bad = CliRunner().invoke(main, ["sweep", "paper-5.1", "--links", "16:12", "--out", str(tmp_path / "x")])
    assert bad.exit_code == 2 and "--links" in bad.output


def test_a_sweep_over_a_grid_plans_what_coverage_plans_for_each_design():
    """Cold (no warm starts across designs): each design's plans are its coverage's."""
    from snakeplan.reach.api import coverage

    kwargs = dict(spacing=40.0, surface="floor", seed=5, workers=2, warm=False, **FAST)
    result = sweep("paper-5.1", links=[12], link_lengths=[9.0], theta_max_deg=[30.0, 45.0], **kwargs)
    assert len(result.targets) == 6 and len(result.tasks) == 12
    for theta in (30.0, 45.0):
        alone = coverage("paper-5.1", design=Design(12, 9.0, theta), **kwargs).table
        mine = result.tasks[result.tasks["theta_max_deg"] == theta]
        np.testing.assert_array_equal(mine[["x", "y", "z"]].tolist(), alone[["x", "y", "z"]].tolist())
        for column in ("seed", "status", "feasible", "max_theta_deg", "min_clearance", "evaluations", "reason"):
            np.testing.assert_array_equal(mine[column], alone[column], err_msg=column)
    assert result.designs["reached"].tolist() == [int(result.tasks["feasible"][:6].sum()),
                                                   int(result.tasks["feasible"][6:].sum())]


def test_a_warm_sweep_starts_each_design_from_the_nearest_one():
    from snakeplan.reach.waves import WaveOptions

    kwargs = dict(spacing=40.0, surface="floor", seed=5, workers=2, **FAST)
    warm = sweep("paper-5.1", links=[12], link_lengths=[9.0], theta_max_deg=[30.0, 35.0], **kwargs,
                 wave_options=WaveOptions(retry_cold=True))
    first, second = warm.tasks[:6], warm.tasks[6:]
    reached_first = first["feasible"]
    assert reached_first.any()
    # wave 0 of the second design: every target the first reached, seeded with its path there
    # (a target that seeded run misses is planned again cold in the final wave)
    seeded = second["warm_seeds"][reached_first] >= 1
    assert ((second["wave"][reached_first] == 0) & seeded | (~seeded & (second["wave"][reached_first] > 0))).all()
    assert seeded.sum() >= reached_first.sum() - 1
    assert second["feasible"][reached_first].all()  # a 35 deg arm can follow a 30 deg arm's path
    cold = sweep("paper-5.1", links=[12], link_lengths=[9.0], theta_max_deg=[30.0, 35.0], warm=False, **kwargs)
    # with retry_cold, a target a seeded or capped run misses is planned again as the cold run
    # plans it, so a warm sweep reaches every target the cold one reaches
    assert not (cold.tasks["feasible"] & ~warm.tasks["feasible"]).any()
    # the targets the first design reached cost the second no more than from scratch
    assert second["evaluations"][reached_first].sum() <= cold.tasks["evaluations"][6:][reached_first].sum()


def test_nearest_design_weighs_each_variable_by_its_range():
    from snakeplan.reach.design_sweep import nearest_design

    done = [Design(12, 5.0, 30.0), Design(16, 9.0, 60.0), Design(12, 9.0, 30.0)]
    assert nearest_design(Design(12, 8.0, 30.0), done, [4, 4, 30]) == 2
    assert nearest_design(Design(16, 9.0, 55.0), done, [4, 4, 30]) == 1
    assert nearest_design(Design(12, 7.0, 30.0), done, [4, 4, 30]) == 0  # a tie: the earlier one
    assert nearest_design(Design(12, 7.0, 30.0), [], [1, 1, 1]) is None
