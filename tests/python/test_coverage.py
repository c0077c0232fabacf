"""Coverage: target grids (checked by brute force), seeds, resuming, local vs Dask, outputs."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest
from click.testing import CliRunner
from scipy.spatial import cKDTree

from snakeplan.reach.api import coverage, prepare_scenario, task_scenario
from snakeplan.reach.grid import SURFACES, resolve_surfaces, target_grid
from snakeplan.reach.runner import read_checkpoint, run_tasks
from snakeplan.reach.scenario_dict import single_target_scenario
from snakeplan.reach.design import Design
from snakeplan.reach.tasks import TIMING_FIELDS, build_tasks, run_task, target_seed
from snakeplan.scenario import Scenario, load_scenario

# small budgets: the tests check the machinery, not the optimiser's reach
FAST = {"swarm_size": 16, "iterations": 25, "stop": "first-feasible"}


def paper_dict(name: str = "paper-5.1") -> dict:
    return task_scenario(prepare_scenario(name, **FAST))


def without_timings(rows):
    return [{k: v for k, v in row.items() if k not in TIMING_FIELDS} for row in rows]


def table_without_timings(table: np.ndarray) -> list[tuple]:
    names = [n for n in table.dtype.names if n not in TIMING_FIELDS]
    return [tuple(row[n] for n in names) for row in table]


# --------------------------------------------------------------------------------------
# Grids


def test_floor_grid_is_cell_centred_at_the_spacing():
    grid = target_grid(paper_dict(), 5.0, "floor")
    assert grid.surfaces == ("floor",)
    assert len(grid.points) == 24 * 16
    xs, ys = np.unique(grid.points[:, 0]), np.unique(grid.points[:, 1])
    np.testing.assert_allclose(xs, np.arange(-57.5, 58, 5.0))
    np.testing.assert_allclose(ys, np.arange(-37.5, 38, 5.0))
    assert np.all(grid.points[:, 2] == 0.0)
    # the hole: exactly the cells whose centre is within the entrance radius (5 cm)
    over_hole = np.hypot(grid.points[:, 0], grid.points[:, 1]) < 5.0
    assert over_hole.sum() == 4
    assert np.array_equal(grid.excluded == "entrance", over_hole)
    assert len(grid.targets) == 380  # the paper's spheres are all 6 cm or more above the floor


def test_wall_and_ceiling_grids_lie_on_their_surfaces_without_duplicates():
    grid = target_grid(paper_dict(), 5.0, "all")
    counts = {name: int((grid.surface == name).sum()) for name in SURFACES}
    assert counts == {"floor": 384, "ceiling": 384, "wall_xmin": 16 * 6, "wall_xmax": 16 * 6,
                      "wall_ymin": 24 * 6, "wall_ymax": 24 * 6}
    plane = {"floor": (2, 0.0), "ceiling": (2, 30.0), "wall_xmin": (0, -60.0), "wall_xmax": (0, 60.0),
             "wall_ymin": (1, -40.0), "wall_ymax": (1, 40.0)}
    for name, (axis, value) in plane.items():
        on = grid.points[grid.surface == name]
        assert np.all(on[:, axis] == value), name
        others = np.delete(on, axis, axis=1)
        assert np.all(np.abs(others - np.round(others / 2.5) * 2.5) < 1e-9)  # cell centres at 2.5 + 5k
    assert len(np.unique(grid.points, axis=0)) == len(grid.points)
    assert grid.surface_area["floor"] == 120 * 80 and grid.surface_area["wall_xmin"] == 80 * 30


def test_spacing_that_does_not_divide_the_surface_leaves_equal_margins():
    grid = target_grid(paper_dict(), 7.0, "floor")
    xs, ys = np.unique(grid.points[:, 0]), np.unique(grid.points[:, 1])
    assert len(xs) == 17 and len(ys) == 11  # floor(120 / 7), floor(80 / 7)
    np.testing.assert_allclose(np.diff(xs), 7.0)
    np.testing.assert_allclose(xs[0] + 60, 60 - xs[-1])
    assert xs[0] + 60 >= 3.5 and ys[0] + 40 >= 3.5


def test_wall_clearance_and_standoff_move_the_surfaces_inwards(tmp_path):
    plain = paper_dict()
    plain["tank"]["wall_clearance"] = 2.0
    grid = target_grid(plain, 5.0, "walls,floor", standoff=1.5)
    assert np.all(grid.points[grid.surface == "wall_xmax"][:, 0] == 60 - 2 - 1.5)
    assert np.all(grid.points[grid.surface == "floor"][:, 2] == 0 + 2 + 1.5)
    assert grid.surfaces == ("floor", "wall_xmin", "wall_xmax", "wall_ymin", "wall_ymax")


@pytest.mark.parametrize("bad", [0, -1, math.nan, math.inf, True, "5"])
def test_bad_spacing_is_an_error_naming_it(bad):
    with pytest.raises(ValueError, match="spacing"):
        target_grid(paper_dict(), bad, "floor")


def test_unknown_surface_is_an_error_naming_it():
    with pytest.raises(ValueError, match="surface: unknown surface 'roof'"):
        resolve_surfaces("floor,roof")


CUBE_OBJ = "".join(f"v {x} {y} {z}\n" for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)) + "".join(
    f"f {a} {b} {c}\n" for a, b, c in [(1, 3, 4), (1, 4, 2), (5, 6, 8), (5, 8, 7), (1, 2, 6), (1, 6, 5),
                                       (3, 7, 8), (3, 8, 4), (1, 5, 7), (1, 7, 3), (2, 4, 8), (2, 8, 6)])

SHAPES_TOML = """
name = "shapes"
[manipulator]
diameter = 4.0
[targets]
points = [[50, 30, 0]]
[obstacles]
safety_margin = 1.0
spheres = [{ id = 1, center = [-40, -20, 2], radius = 3 }, { id = 2, center = [20, 38, 15], radius = 2.5 }]
boxes = [{ id = 3, center = [30, -20, 3], half_extents = [6, 3, 4], rotation_deg = [0, 0, 30] }]
cylinders = [{ id = 4, center = [-58, 10, 12], radius = 3, length = 16, axis = [0, 1, 1] }]
capsules = [{ id = 5, center = [0, -30, 27], radius = 2, length = 20, axis = [1, 0, 0] }]
meshes = [{ id = 6, file = "cube.obj", scale = 3.0, center = [-20, 25, 2], rotation_deg = [0, 0, 45] }]
"""


def solid_samples(obstacle: dict, step: float) -> np.ndarray:
    """World points filling each solid, from its definition (not from snakeplan.shapes)."""
    rotation, center = np.asarray(obstacle["rotation"]), np.asarray(obstacle["center"])
    kind, r, half_length = obstacle["type"], obstacle["radius"], 0.5 * obstacle["length"]
    reach = {"sphere": (r, r, r), "box": obstacle["half_extents"], "cylinder": (r, r, half_length),
             "capsule": (r, r, half_length + r), "mesh": (3, 3, 3)}[kind]
    axes = [np.arange(-e, e + 1e-9, step) if e > 0 else np.zeros(1) for e in reach]
    local = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    if kind == "sphere":
        local = local[np.linalg.norm(local, axis=1) <= r]
    elif kind == "cylinder":
        local = local[np.hypot(local[:, 0], local[:, 1]) <= r]
    elif kind == "capsule":
        nearest = np.clip(local[:, 2], -half_length, half_length)
        local = local[np.hypot(np.hypot(local[:, 0], local[:, 1]), local[:, 2] - nearest) <= r]
    return center + local @ rotation.T


def test_points_inside_obstacle_envelopes_are_excluded_as_brute_force_finds(tmp_path):
    (tmp_path / "cube.obj").write_text(CUBE_OBJ)
    (tmp_path / "shapes.toml").write_text(SHAPES_TOML)
    plain = load_scenario(tmp_path / "shapes.toml").to_dict()
    grid = target_grid(plain, 1.0, "all")
    step = 0.25
    samples = np.concatenate([solid_samples(o, step) for o in plain["obstacles"]])
    distance, _ = cKDTree(samples).query(grid.points)
    inflation, tolerance = 2.0 + 1.0, step
    clearly_in, clearly_out = distance < inflation - tolerance, distance > inflation + tolerance
    excluded = grid.excluded == "obstacle"
    assert clearly_in.sum() > 300  # every shape puts points inside: not a vacuous check
    for obstacle in plain["obstacles"]:
        own = cKDTree(solid_samples(obstacle, step)).query(grid.points)[0] < inflation - tolerance
        assert own.sum() > 5, obstacle["type"]
    assert np.all(excluded[clearly_in])
    assert not np.any(excluded[clearly_out])
    assert np.array_equal(grid.targets, grid.points[grid.excluded == ""])


# --------------------------------------------------------------------------------------
# Tasks and seeds


def test_seeds_depend_on_the_base_seed_and_coordinates_only():
    plain = paper_dict()
    targets = [(50.0, 30.0, 0.0), (-20.0, 10.0, 0.0), (0.0, 39.5, 12.5)]
    forward = build_tasks(plain, targets, [Design(12, 9.0, 30.0), Design(14, 7.0, 40.0)], base_seed=7)
    backward = build_tasks(plain, targets[::-1], [Design(12, 9.0, 30.0)], base_seed=7)
    seed_of = {t.target: t.seed for t in backward}
    assert all(t.seed == seed_of[t.target] for t in forward)  # same target, same seed: any order, any design
    assert len({t.seed for t in forward}) == 3
    assert target_seed(7, (50, 30, 0)) == target_seed(7, (50.0, 30.0, -0.0)) == forward[0].seed
    assert target_seed(8, (50, 30, 0)) != forward[0].seed
    assert 0 <= forward[0].seed < 2 ** 63
    assert len({t.key for t in forward}) == 6  # design and target both enter the key
    assert [t.index for t in forward] == list(range(6))
    assert [t.design.num_links for t in forward] == [12, 12, 12, 14, 14, 14]


def test_scenario_dict_round_trips(tmp_path):
    (tmp_path / "cube.obj").write_text(CUBE_OBJ)
    (tmp_path / "shapes.toml").write_text(SHAPES_TOML)
    for source in ("paper-5.2", tmp_path / "shapes.toml"):
        scenario = load_scenario(source)
        plain = scenario.to_dict()
        assert json.loads(json.dumps(plain)) == plain
        back = Scenario.from_dict(json.loads(json.dumps(plain)))
        assert back == scenario  # vertices and triangles are not compared by the dataclass
        assert back.to_dict() == plain


def test_single_target_scenario_has_the_design_seed_and_one_thread():
    s = single_target_scenario(paper_dict("paper-5.2"), (10.0, -5.0, 0.0), Design(14, 6.5, 45.0), seed=99)
    assert s.targets.points == ((10.0, -5.0, 0.0),)
    assert (s.manipulator.num_links, s.manipulator.link_length, s.manipulator.theta_max_deg) == (14, 6.5, 45.0)
    assert (s.planner.seed, s.planner.threads) == (99, 1)
    assert s.manipulator.diameter == 4.0 and len(s.obstacles.items) == 42


# --------------------------------------------------------------------------------------
# Running plans: the real planner, one thread per plan


COARSE = 20.0  # paper-5.1's floor at 20 cm: 24 targets


def coarse_tasks():
    plain = paper_dict()
    return build_tasks(plain, target_grid(plain, COARSE, "floor").targets, [Design(12, 9.0, 30.0)], base_seed=3)


def test_a_task_is_the_plan_snakeplan_plan_makes_with_its_seed():
    from snakeplan.planning import plan

    task = coarse_tasks()[-1]  # (50, 30, 0): the paper's own target
    assert task.target == (50.0, 30.0, 0.0)
    row = run_task(task)
    single = plan("paper-5.1", seed=task.seed, threads=1, **FAST)
    assert row["status"] in ("feasible", "infeasible") and row["feasible"] == single.feasible
    assert row["max_theta_deg"] == single.max_theta_deg
    assert row["evaluations"] == single.metrics["evaluations"]
    assert without_timings([run_task(task)]) == without_timings([row])  # deterministic


def test_a_planner_error_is_recorded_not_raised():
    task = coarse_tasks()[0]
    broken = dict(task.scenario, planner=dict(task.scenario["planner"], swarm_size=0))
    row = run_task(type(task)(task.index, broken, task.target, task.design, task.seed, task.key))
    assert row["status"] == "error" and not row["feasible"] and "swarm_size" in row["reason"]


def test_resume_runs_only_the_missing_tasks_and_gives_the_uninterrupted_result(tmp_path):
    tasks = coarse_tasks()
    uninterrupted = run_tasks(tasks, workers=1)
    checkpoint = tmp_path / "coverage_tasks.jsonl"
    run_tasks(tasks[:9], workers=1, checkpoint=checkpoint)  # "interrupted" after 9 tasks
    with checkpoint.open("a") as out:
        out.write('{"key": "cut short by the interrup')  # a line the interruption left unfinished
    ran = []
    resumed = run_tasks(tasks, workers=1, checkpoint=checkpoint, function=lambda t: ran.append(t.index) or run_task(t))
    assert ran == list(range(9, len(tasks)))
    assert without_timings(resumed) == without_timings(uninterrupted)
    assert len(read_checkpoint(checkpoint, {t.key for t in tasks})) == len(tasks)
    again = []
    run_tasks(tasks, workers=1, checkpoint=checkpoint, function=lambda t: again.append(t) or run_task(t))
    assert again == []


def test_changed_settings_do_not_reuse_old_results(tmp_path):
    checkpoint = tmp_path / "coverage_tasks.jsonl"
    tasks = coarse_tasks()[:3]
    run_tasks(tasks, workers=1, checkpoint=checkpoint)
    plain = dict(tasks[0].scenario, planner=dict(tasks[0].scenario["planner"], swarm_size=17))
    changed = build_tasks(plain, [t.target for t in tasks], [tasks[0].design], base_seed=3)
    ran = []
    run_tasks(changed, workers=1, checkpoint=checkpoint, function=lambda t: ran.append(t.index) or run_task(t))
    assert ran == [0, 1, 2]


def test_local_pool_and_dask_cluster_give_the_same_coverage(tmp_path):
    from distributed import LocalCluster

    from snakeplan.reach.waves import WaveOptions

    kwargs = dict(spacing=COARSE, surface="floor", seed=3, wave_options=WaveOptions(anchor_stride=2), **FAST)
    serial = coverage("paper-5.1", workers=1, **kwargs)
    pooled = coverage("paper-5.1", workers=2, **kwargs)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster:
        distributed = coverage("paper-5.1", scheduler=cluster.scheduler_address, out=tmp_path, **kwargs)
    assert len(serial.table) == 24
    assert table_without_timings(pooled.table) == table_without_timings(serial.table)
    assert table_without_timings(distributed.table) == table_without_timings(serial.table)
    assert serial.table["feasible"].any()  # the comparison covers reached targets too
    assert (serial.table["wave"] > 0).any() and (serial.table["warm_seeds"] > 0).any()  # and warm starts
    assert (serial.table["status"] != "error").all()
    assert distributed.summary == serial.summary


def test_coverage_writes_tables_and_map_and_resumes_from_its_checkpoint(tmp_path):
    kwargs = dict(spacing=COARSE, surface="floor", seed=3, workers=2, **FAST)
    first = coverage("paper-5.1", out=tmp_path / "a", **kwargs)
    document = json.loads((tmp_path / "a" / "coverage.json").read_text())  # strict JSON: no NaN
    total = document["summary"]["total"]
    assert total["targets"] == 24 and total["cells"] == 24
    assert total["reached"] == int(first.table["feasible"].sum())
    assert total["share_of_surface"] == pytest.approx(total["reached"] / 24)
    assert first.share == total["share_of_surface"]
    assert len(document["points"]) == 24 and document["manipulator"]["theta_max_deg"] == 30.0
    assert len((tmp_path / "a" / "coverage.csv").read_text().splitlines()) == 25
    assert (tmp_path / "a" / "coverage_map.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # an interrupted run: its checkpoint holds the first 10 results and half a line
    lines = (tmp_path / "a" / "coverage_tasks.jsonl").read_text().splitlines()
    assert 24 <= len(lines) <= 48 and len({json.loads(line)["key"] for line in lines}) == len(lines)
    (tmp_path / "b").mkdir()
    (tmp_path / "b" / "coverage_tasks.jsonl").write_text("\n".join(lines[:10]) + "\n" + lines[10][:40])
    resumed = coverage("paper-5.1", out=tmp_path / "b", **kwargs)
    after = (tmp_path / "b" / "coverage_tasks.jsonl").read_text().splitlines()
    assert len(after) == len(lines) + 1  # only the missing plans ran (the cut line stays, ignored)
    assert table_without_timings(resumed.table) == table_without_timings(first.table)


def test_coverage_cli_end_to_end(tmp_path):
    from snakeplan.cli import main

    out = tmp_path / "cov"
    args = ["coverage", "paper-5.1", "--grid", "20", "--swarm-size", "16", "--iterations", "25",
            "--stop", "first-feasible", "--workers", "1", "--no-progress", "--out", str(out)]
    result = CliRunner().invoke(main, args)
    assert result.exit_code == 0, result.output
    assert "coverage of paper-5.1" in result.output and "floor" in result.output
    for name in ("coverage.json", "coverage.csv", "coverage_map.png", "coverage_tasks.jsonl"):
        assert (out / name).is_file(), name
    for bad, message in ((["--grid", "0"], "spacing"), (["--surface", "roof"], "surface")):
        failed = CliRunner().invoke(main, ["coverage", "paper-5.1", *bad, "--out", str(tmp_path / "bad")])
        assert failed.exit_code == 2 and message in failed.output, failed.output
    missing = CliRunner().invoke(main, ["coverage", "no-such-scenario", "--out", str(tmp_path / "bad")])
    assert missing.exit_code == 2 and "no-such-scenario" in missing.output


def test_verify_rechecks_reached_plans_independently():
    plain = paper_dict()
    plain_tasks = build_tasks(plain, [(50.0, 30.0, 0.0), (-42.5, 27.5, 0.0)], [Design(12, 9.0, 30.0)], base_seed=3)
    checked = build_tasks(plain, [(50.0, 30.0, 0.0), (-42.5, 27.5, 0.0)], [Design(12, 9.0, 30.0)], base_seed=3,
                          verify=True)
    assert {t.key for t in plain_tasks}.isdisjoint({t.key for t in checked})  # a verified result is another result
    rows = [run_task(t) for t in checked]
    assert any(row["feasible"] for row in rows)
    for row, unchecked in zip(rows, (run_task(t) for t in plain_tasks)):
        assert unchecked["verified"] is None
        if unchecked["feasible"]:
            assert row["verified"] is True and row["feasible"]  # snakeplan.verify agrees with the planner
        else:
            assert row["verified"] is None and not row["feasible"]


def test_the_map_draws_certified_cells_apart_from_not_found_and_reached():
    """Each outcome is one layer of its own colour, the certified cells in CERTIFIED_COLOR and the
    cells not found in UNREACHED_COLOR, and the legend names the three."""
    from matplotlib.colors import to_rgba

    from snakeplan.reach.plots import CERTIFIED_COLOR, UNREACHED_COLOR, coverage_map_figure

    plain = paper_dict()
    statuses = ["feasible", "certified", "infeasible", "certified", "feasible", "infeasible", "certified"]
    points = [{"surface": "floor", "u": 10.0 + 15.0 * k, "v": 40.0, "status": status,
               "feasible": status == "feasible", "max_theta_deg": 20.0 + k if status == "feasible" else None}
              for k, status in enumerate(statuses)]
    document = {"tank": plain["tank"], "grid": {"spacing": 10.0, "surfaces": ["floor"]},
                "manipulator": plain["manipulator"], "safety_margin": plain["safety_margin"], "obstacles": [],
                "points": points, "units": "cm", "scenario": {"name": "paper-5.1"},
                "summary": {"total": {"reached": 2, "targets": 7, "certified": 3, "share_of_surface": 2 / 96}}}
    axes = coverage_map_figure(document).axes[0]
    layers = {c.get_label(): c for c in axes.collections if c.get_label() in ("reached", "certified", "not_found")}
    assert {name: len(layer.get_paths()) for name, layer in layers.items()} == {"reached": 2, "certified": 3,
                                                                                  "not_found": 2}
    assert np.allclose(layers["certified"].get_facecolor()[0], to_rgba(CERTIFIED_COLOR))
    assert np.allclose(layers["not_found"].get_facecolor()[0], to_rgba(UNREACHED_COLOR))
    assert not np.allclose(to_rgba(CERTIFIED_COLOR), to_rgba(UNREACHED_COLOR))
    centres = layers["certified"].get_paths()[0].vertices.mean(axis=0)
    assert centres[0] == pytest.approx(-60.0 + 25.0, abs=1.0)  # the second point (u = 25) is certified
    legend = [text.get_text() for text in axes.get_legend().get_texts()]
    assert {"certified unreachable", "not found within the budget"} <= set(legend)
    assert any(label.startswith("reached") for label in legend)


@pytest.mark.parametrize("count,slots", [(0, 2), (1, 1), (7, 2), (100, 2), (1000, 2), (5000, 3)])
def test_batches_keep_task_order_and_shrink_to_single_tasks_at_the_end(count, slots):
    from snakeplan.reach.runner import MAX_BATCH, _batches

    batches = list(_batches(list(range(count)), slots))
    assert [task for batch in batches for task in batch] == list(range(count))
    sizes = [len(batch) for batch in batches]
    assert all(1 <= size <= MAX_BATCH for size in sizes) and sizes == sorted(sizes, reverse=True)
    assert not sizes or sizes[-1] == 1
