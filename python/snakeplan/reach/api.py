"""``snakeplan.coverage``: plans to every target of a grid over the tank's surfaces and reports
which are reached, with the max bending angle, clearance and time of each plan."""
from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from snakeplan.reach.certificates import certify_unreachable
from snakeplan.reach.grid import TargetGrid, target_grid
from snakeplan.reach.results import (CoverageResult, coverage_table, surface_summary,
                                       write_coverage)
from snakeplan.manipulator import Manipulator
from snakeplan.reach.design import design_fields
from snakeplan.reach.runner import available_cores, process_pool, run_tasks
from snakeplan.reach.tasks import PlanTask, build_tasks
from snakeplan.reach.waves import RunWave, WaveOptions, anchor_mask, neighbour_lists, plan_in_waves
from snakeplan.scenario import Scenario, load_scenario

CHECKPOINT_NAME = "coverage_tasks.jsonl"


DEFAULT_STOP = "first-feasible"  # reachability: a target is reached by its first (densely re-checked) feasible path


def prepare_scenario(scenario: Scenario | str | Path, *, swarm_size: int | None = None,
                     iterations: int | None = None, stop: str | None = None) -> Scenario:
    """The scenario loaded (by name or path) with the optimiser overrides applied and validated;
    ``stop`` None means DEFAULT_STOP (``"converged"`` refines each reached target's path). The
    wall-clock limits (``time_limit_s``, ``relax_time_s``) are switched off: each target gets its
    deterministic budget (``max_attempts``), so a table does not depend on the machine's load."""
    loaded = load_scenario(scenario)
    overrides = {k: v for k, v in {"swarm_size": swarm_size, "iterations": iterations,
                                   "stop": stop or DEFAULT_STOP}.items() if v is not None}
    return loaded.with_overrides(**overrides, time_limit_s=0.0, relax_time_s=0.0)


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


@contextmanager
def wave_runner(*, workers: int | None, scheduler: str | None, checkpoint: Path | None, progress: bool,
                label: str) -> Iterator[RunWave]:
    """The function plan_in_waves runs each wave with: run_tasks on one local process pool kept for
    every wave (or on the Dask cluster at ``scheduler``), all waves appending to one checkpoint."""
    count = workers or available_cores()
    pool = process_pool(count) if scheduler is None and count > 1 else None

    def run(tasks: list[PlanTask], wave: str) -> list[dict[str, Any]]:
        return run_tasks(tasks, workers=count, scheduler=scheduler, progress=progress, label=f"{label} {wave}",
                         checkpoint=checkpoint, pool=pool)

    try:
        yield run
    finally:
        if pool is not None:
            pool.shutdown(wait=True, cancel_futures=True)


def grid_layout(grid: TargetGrid, options: WaveOptions) -> tuple[list[np.ndarray], np.ndarray]:
    """The neighbours and anchors of the grid's targets (targets order)."""
    chosen = grid.is_target
    return (neighbour_lists(grid.targets, grid.spacing, options.radius),
            anchor_mask(grid.surface[chosen], grid.uv[chosen], grid.spacing, options.anchor_stride))


def coverage(scenario: Scenario | str | Path, *, spacing: float = 5.0, surface: str | Sequence[str] = "floor",
             standoff: float = 0.0, seed: int | None = None, design: Manipulator | None = None,
             swarm_size: int | None = None, iterations: int | None = None, stop: str | None = None,
             verify: bool = True, workers: int | None = None, scheduler: str | None = None,
             out: str | Path | None = None, progress: bool = False, approach: str = "free",
             warm: bool = True, certify: bool = True, wave_options: WaveOptions | None = None) -> CoverageResult:
    """Plans to the centre of every ``spacing`` cell of ``surface`` ("floor", "walls",
    "ceiling", "all" or surface names) and returns the table and the share reached.

    Each plan uses one thread and a seed derived from ``seed`` (default: the scenario's) and the
    target's coordinates. With ``verify`` (the default), a feasible plan counts as reached only if
    ``snakeplan.verify`` also passes its path (about 0.012 s more per reached target). ``workers`` local processes (default: all cores), or the Dask cluster at
    ``scheduler``. ``approach="normal"``: each target is approached along its surface normal
    (the tip travels into the surface, within 5 deg). With ``out``, results are checkpointed there as they complete (a rerun resumes)
    and coverage.json, coverage.csv and coverage_map.png are written.

    Each target stops at its first feasible path (``stop="converged"`` refines it); targets a
    certificate rules out are not planned (``certify``); with ``warm`` the targets run in waves
    growing from reached cells, each seeded with its solved neighbours' paths (reach/waves.py);
    ``wave_options`` sets every scheduling option at once (then ``warm`` and ``certify`` are ignored)."""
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
    if wave_options is not None and not isinstance(wave_options, WaveOptions):
        raise TypeError(f"wave_options must be a WaveOptions (got {type(wave_options).__name__})")
    options = wave_options or WaveOptions(warm=bool(warm), certify=bool(certify))
    neighbours, anchors = grid_layout(grid, options)
    certified = certify_unreachable(plain, grid.targets) if options.certify else [""] * len(tasks)
    with wave_runner(workers=workers, scheduler=scheduler, progress=progress, label="coverage",
                     checkpoint=out_dir / CHECKPOINT_NAME if out_dir else None) as run:
        plans: list[int] = []  # tasks per wave (reruns included)

        def counted(wave_tasks: list[PlanTask], wave: str) -> list[dict[str, Any]]:
            plans.append(len(wave_tasks))
            return run(wave_tasks, wave)

        rows = plan_in_waves(tasks, counted, certified=certified, neighbours=neighbours, anchors=anchors,
                             options=options)
    table = coverage_table(grid, rows)
    metadata = {**scenario_metadata(plain), "seed": base_seed, "standoff": float(standoff), "verify": verify,
                "warm_start": options.warm, "certificates": options.certify, "waves": 1 + max([int(r.get("wave", 0)) for r in rows] + [0]), "plans": sum(plans),
                **({"approach": approach} if approach != "free" else {})}
    result = CoverageResult(table=table, grid=grid, summary=surface_summary(grid, table), metadata=metadata,
                            paths=tuple(row.get("segments") for row in rows))
    if out_dir is not None:
        write_coverage(result, out_dir, with_map=True)
    return result
