"""``snakeplan.coverage``: plans to every target of a grid over the tank's surfaces and reports
which are reached, with the max bending angle, clearance and time of each plan."""
from __future__ import annotations

from pathlib import Path
from typing import Any, Sequence

from snakeplan.reach.grid import target_grid
from snakeplan.reach.results import (CoverageResult, coverage_document, coverage_table, surface_summary,
                                       write_coverage)
from snakeplan.reach.runner import run_tasks
from snakeplan.manipulator import Manipulator
from snakeplan.reach.design import design_fields
from snakeplan.reach.tasks import build_tasks
from snakeplan.scenario import Scenario, load_scenario

CHECKPOINT_NAME = "coverage_tasks.jsonl"


def prepare_scenario(scenario: Scenario | str | Path, *, swarm_size: int | None = None,
                     iterations: int | None = None, stop: str | None = None) -> Scenario:
    """The scenario loaded (by name or path) with the optimiser overrides applied and validated."""
    loaded = load_scenario(scenario)
    overrides = {k: v for k, v in {"swarm_size": swarm_size, "iterations": iterations, "stop": stop}.items()
                 if v is not None}
    return loaded.with_overrides(**overrides) if overrides else loaded


def task_scenario(scenario: Scenario) -> dict[str, Any]:
    """The plain dict a task carries: without the scenario's own targets, file path or text,
    so the task keys (and so resuming) depend only on what changes a plan."""
    plain = scenario.with_targets().to_dict()
    plain.update(source="", description="")
    plain["planner"].update(seed=0, threads=1)
    return plain


def scenario_metadata(plain: dict[str, Any]) -> dict[str, Any]:
    return {"scenario": {"name": plain["name"]}, "units": plain["units"], "manipulator": plain["manipulator"],
            "tank": plain["tank"], "safety_margin": plain["safety_margin"], "obstacles": plain["obstacles"],
            "planner": plain["planner"]}


def coverage(scenario: Scenario | str | Path, *, spacing: float = 5.0, surface: str | Sequence[str] = "floor",
             standoff: float = 0.0, seed: int | None = None, design: Manipulator | None = None,
             swarm_size: int | None = None, iterations: int | None = None, stop: str | None = None,
             verify: bool = False, workers: int | None = None, scheduler: str | None = None,
             out: str | Path | None = None, progress: bool = False, approach: str = "free") -> CoverageResult:
    """Plans to the centre of every ``spacing`` cell of ``surface`` ("floor", "walls",
    "ceiling", "all" or surface names) and returns the table and the share reached.

    Each plan uses one thread and a seed derived from ``seed`` (default: the scenario's) and the
    target's coordinates. With ``verify``, a feasible plan counts as reached only if
    ``snakeplan.verify`` also passes it (about 0.4 s more per reached target). ``workers`` local processes (default: all cores), or the Dask cluster at
    ``scheduler``. ``approach="normal"``: each target is approached along its surface normal
    (the tip travels into the surface, within 5 deg). With ``out``, results are checkpointed there as they complete (a rerun resumes)
    and coverage.json, coverage.csv and coverage_map.png are written."""
    chosen = prepare_scenario(scenario, swarm_size=swarm_size, iterations=iterations, stop=stop)
    if design is not None:
        chosen = chosen.with_overrides(**design_fields(design))
    design = chosen.manipulator
    base_seed = chosen.planner.seed if seed is None else int(seed)
    plain = task_scenario(chosen)
    grid = target_grid(plain, spacing, surface, standoff)
    if approach not in ("free", "normal"):
        raise ValueError(f"approach must be 'free' or 'normal' (got {approach!r})")
    tasks = build_tasks(plain, grid.targets, [design], base_seed, verify=verify,
                        approaches=grid.target_approaches() if approach == "normal" else None)
    out_dir = Path(out) if out is not None else None
    rows = run_tasks(tasks, workers=workers, scheduler=scheduler, progress=progress, label="coverage",
                     checkpoint=out_dir / CHECKPOINT_NAME if out_dir else None)
    table = coverage_table(grid, rows)
    metadata = {**scenario_metadata(plain), "seed": base_seed, "standoff": float(standoff), "verify": verify,
                **({"approach": approach} if approach != "free" else {})}
    result = CoverageResult(table=table, grid=grid, summary=surface_summary(grid, table), metadata=metadata)
    if out_dir is not None:
        from snakeplan.reach.plots import draw_coverage_map  # matplotlib only when drawing

        write_coverage(result, out_dir)
        draw_coverage_map(coverage_document(result), out_dir / "coverage_map.png")
    return result
