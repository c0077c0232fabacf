"""``snakeplan.sweep``: for every design (links x link length x theta_max), the share of the
targets reached, and the smallest design that reaches them all.

The targets are the scenario's own (each planned on its own from the entrance) or a coverage
grid. Tasks run design-major through the same runner as a coverage, with the same per-target
seeds in every design.
"""
from __future__ import annotations

import itertools
import json
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from snakeplan.reach.api import prepare_scenario, scenario_metadata, task_scenario
from snakeplan.reach.grid import target_grid
from snakeplan.reach.results import result_table, table_csv, table_records
from snakeplan.reach.runner import run_tasks
from snakeplan.manipulator import Manipulator
from snakeplan.reach.design import Design, design_fields
from snakeplan.reach.tasks import build_tasks
from snakeplan.scenario import Scenario

CHECKPOINT_NAME = "sweep_tasks.jsonl"
SWEEP_FORMAT = "snakeplan.sweep"

DESIGN_COLUMNS = [("num_links", "i4"), ("link_length", "f8"), ("arm_length", "f8"), ("theta_max_deg", "f8"),
                  ("targets", "i8"), ("reached", "i8"), ("errors", "i8"), ("share", "f8"), ("all_reached", "?"),
                  ("median_max_theta_deg", "f8"), ("mean_time_s", "f8")]


def design_grid(links: Sequence[int], link_lengths: Sequence[float], theta_max_deg: Sequence[float],
                base: Scenario | None = None) -> list[Manipulator]:
    """Every combination, in order: ``base``'s arm with the scenario's overrides (a bad value is an
    error naming the field), or without ``base`` the default arm."""
    combinations = itertools.product(links, link_lengths, theta_max_deg)
    if base is None:
        return [Design(n, length, theta) for n, length, theta in combinations]
    return [base.with_overrides(num_links=int(n), link_length=float(length), theta_max_deg=float(theta)).manipulator
            for n, length, theta in combinations]


def smallest_design(designs: np.ndarray, base: Manipulator = Manipulator()) -> Manipulator | None:
    """The design reaching all targets with the fewest modules, then the shortest arm, then the
    smallest theta_max (``base`` with its variables); None if no design reaches them all."""
    chosen = designs[designs["all_reached"]]
    if len(chosen) == 0:
        return None
    best = min(chosen, key=lambda row: (int(row["num_links"]), float(row["arm_length"]), float(row["theta_max_deg"])))
    return replace(base, num_links=int(best["num_links"]), link_length=float(best["link_length"]),
                   theta_max_deg=float(best["theta_max_deg"]))


def design_table(designs: Sequence[Manipulator], tasks_table: np.ndarray, targets_per_design: int) -> np.ndarray:
    """One row per design, from the per-task table (design-major: task i is design i // targets)."""
    table = np.zeros(len(designs), dtype=np.dtype(DESIGN_COLUMNS))
    owner = tasks_table["index"] // max(targets_per_design, 1)
    for i, design in enumerate(designs):
        mine = tasks_table[owner == i]
        reached = mine["feasible"]
        thetas = mine["max_theta_deg"][reached]
        table[i] = (design.num_links, design.link_length, design.arm_length, design.theta_max_deg, len(mine),
                    int(reached.sum()), int((mine["status"] == "error").sum()),
                    reached.mean() if len(mine) else 0.0, bool(len(mine)) and bool(reached.all()),
                    float(np.median(thetas)) if len(thetas) else np.nan,
                    float(mine["time_s"].mean()) if len(mine) else np.nan)
    return table


@dataclass(frozen=True)
class SweepResult:
    """What ``snakeplan.sweep`` returns: one row per design, one row per plan, and the choice."""

    designs: np.ndarray
    tasks: np.ndarray
    targets: np.ndarray
    smallest: Manipulator | None
    metadata: dict[str, Any]

    def to_pandas(self):
        """The design table as a pandas DataFrame (needs pandas)."""
        import pandas

        return pandas.DataFrame(self.designs)


def sweep(scenario: Scenario | str | Path, *, links: Sequence[int], link_lengths: Sequence[float],
          theta_max_deg: Sequence[float], spacing: float | None = None, surface: str | Sequence[str] = "floor",
          standoff: float = 0.0, seed: int | None = None, swarm_size: int | None = None,
          iterations: int | None = None, stop: str | None = None, verify: bool = False,
          workers: int | None = None, scheduler: str | None = None, out: str | Path | None = None,
          progress: bool = False) -> SweepResult:
    """Plans every design x target. Targets: the scenario's, or with ``spacing`` the grid over
    ``surface``. Execution, seeds and resuming as in ``snakeplan.coverage``; with ``out`` the
    tables (sweep.json, sweep.csv, sweep_plans.csv) and sweep_map.png are written there."""
    base = prepare_scenario(scenario, swarm_size=swarm_size, iterations=iterations, stop=stop)
    designs = design_grid(links, link_lengths, theta_max_deg, base)  # every design a valid arm, or a clear error now
    if not designs:
        raise ValueError("sweep: no design (links, link lengths and theta_max must each have a value)")
    plain = task_scenario(base)
    if spacing is None:
        targets = np.asarray(base.targets.points, dtype=float).reshape(-1, 3)
    else:
        targets = target_grid(plain, spacing, surface, standoff).targets
    base_seed = base.planner.seed if seed is None else int(seed)
    tasks = build_tasks(plain, targets, designs, base_seed, verify=verify)
    out_dir = Path(out) if out is not None else None
    rows = run_tasks(tasks, workers=workers, scheduler=scheduler, progress=progress, label="sweep",
                     checkpoint=out_dir / CHECKPOINT_NAME if out_dir else None)
    leading = [("index", "i8"), ("target", "i8"), ("x", "f8"), ("y", "f8"), ("z", "f8")]
    per_task = result_table(rows, leading, [(t.index, t.index % len(targets), *t.target) for t in tasks])
    per_design = design_table(designs, per_task, len(targets))
    metadata = {**scenario_metadata(plain), "seed": base_seed, "verify": verify,
                "targets_from": "scenario" if spacing is None else {"spacing": spacing, "surface": surface,
                                                                     "standoff": standoff}}
    result = SweepResult(per_design, per_task, targets, smallest_design(per_design, base.manipulator), metadata)
    if out_dir is not None:
        write_sweep(result, out_dir)
    return result


def sweep_document(result: SweepResult) -> dict[str, Any]:
    return {"format": SWEEP_FORMAT, "version": 1, **result.metadata, "targets": result.targets.tolist(),
            "smallest_design": None if result.smallest is None else design_fields(result.smallest),
            "designs": table_records(result.designs)}


def write_sweep(result: SweepResult, out_dir: Path) -> None:
    from snakeplan.reach.sweep_plots import draw_sweep_map  # matplotlib only when drawing
    from snakeplan.atomic_files import write_text_atomic

    out_dir.mkdir(parents=True, exist_ok=True)
    document = sweep_document(result)
    write_text_atomic(out_dir / "sweep.json", json.dumps(document, indent=1, allow_nan=False))
    write_text_atomic(out_dir / "sweep.csv", table_csv(result.designs))
    write_text_atomic(out_dir / "sweep_plans.csv", table_csv(result.tasks))
    draw_sweep_map(document, out_dir / "sweep_map.png")
