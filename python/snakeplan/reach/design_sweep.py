"""``snakeplan.sweep``: for every design (links x link length x theta_max), the share of the
targets reached, and the smallest design that reaches them all.

The targets are the scenario's own (each planned on its own from the entrance) or a coverage
grid. Tasks run design-major through the same runner as a coverage, with the same per-target
seeds in every design.

Work shared across designs: the grid and its neighbour lists are built once; the certificates
(which depend only on the arm) are computed once per distinct arm; designs run one after the
other in design_grid order, and each starts from the nearest design already run: every target
that design reached runs in wave 0, seeded with its path there (reach/waves.py).
"""
from __future__ import annotations

import itertools
import json
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from snakeplan.reach.api import grid_layout, prepare_scenario, scenario_metadata, task_scenario, wave_runner
from snakeplan.reach.certificates import certify_unreachable
from snakeplan.reach.grid import target_grid
from snakeplan.reach.results import data_frame, result_table, table_csv, table_records
from snakeplan.manipulator import Manipulator
from snakeplan.reach.design import Design, design_fields
from snakeplan.reach.tasks import build_tasks
from snakeplan.reach.waves import WaveOptions, plan_in_waves
from snakeplan.scenario import Scenario
from snakeplan.sizes import MAX_SWEEP_RUNS, check_count

CHECKPOINT_NAME = "sweep_tasks.jsonl"
SWEEP_FORMAT = "snakeplan.sweep"

DESIGN_COLUMNS = [("num_links", "i4"), ("link_length", "f8"), ("arm_length", "f8"), ("theta_max_deg", "f8"),
                  ("targets", "i8"), ("reached", "i8"), ("errors", "i8"), ("share", "f8"), ("all_reached", "?"),
                  ("median_max_theta_deg", "f8"), ("mean_time_s", "f8")]


def design_grid(links: Sequence[int], link_lengths: Sequence[float], theta_max_deg: Sequence[float],
                base: Scenario | None = None) -> list[Manipulator]:
    """Every combination, in order: ``base``'s arm with the scenario's overrides (a bad value is an
    error naming the field), or without ``base`` the default arm. More than MAX_SWEEP_RUNS values
    or designs is refused (SizeError naming the ranges) before any is made."""
    for name, values in (("links", links), ("link_lengths (--length)", link_lengths),
                         ("theta_max_deg (--theta-max)", theta_max_deg)):
        check_count(name, len(values), MAX_SWEEP_RUNS, "values")
    check_count("links x link_lengths x theta_max_deg (--links, --length, --theta-max)",
                len(links) * len(link_lengths) * len(theta_max_deg), MAX_SWEEP_RUNS, "designs")
    combinations = itertools.product(links, link_lengths, theta_max_deg)
    if base is None:
        return [Design(n, length, theta) for n, length, theta in combinations]
    return [base.with_overrides(num_links=int(n), link_length=float(length), theta_max_deg=float(theta)).manipulator
            for n, length, theta in combinations]


def nearest_design(design: Manipulator, done: Sequence[Manipulator], scale: Sequence[float]) -> int | None:
    """Index in ``done`` of the design nearest ``design`` (each variable divided by its ``scale``;
    ties: the earlier one); None if ``done`` is empty."""
    def distance(other: Manipulator) -> float:
        return sum(((a - b) / s) ** 2 for a, b, s in zip(
            (design.num_links, design.link_length, design.theta_max_deg),
            (other.num_links, other.link_length, other.theta_max_deg), scale))
    return min(range(len(done)), key=lambda i: (distance(done[i]), i)) if done else None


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
        return data_frame(self.designs)


def sweep(scenario: Scenario | str | Path, *, links: Sequence[int], link_lengths: Sequence[float],
          theta_max_deg: Sequence[float], spacing: float | None = None, surface: str | Sequence[str] = "floor",
          standoff: float = 0.0, seed: int | None = None, swarm_size: int | None = None,
          iterations: int | None = None, stop: str | None = None, verify: bool = True,
          workers: int | None = None, scheduler: str | None = None, out: str | Path | None = None,
          progress: bool = False, warm: bool = True, certify: bool = True,
          wave_options: WaveOptions | None = None) -> SweepResult:
    """Plans every design x target. Targets: the scenario's, or with ``spacing`` the grid over
    ``surface``. Execution, seeds and resuming as in ``snakeplan.coverage``; with ``out`` the
    tables (sweep.json, sweep.csv, sweep_plans.csv) and sweep_map.png are written there.
    ``wave_options`` sets every scheduling option at once (then ``warm`` and ``certify`` are ignored)."""
    base = prepare_scenario(scenario, swarm_size=swarm_size, iterations=iterations, stop=stop)
    designs = design_grid(links, link_lengths, theta_max_deg, base)  # every design a valid arm, or a clear error now
    if not designs:
        raise ValueError("sweep: no design (links, link lengths and theta_max must each have a value)")
    plain = task_scenario(base)
    if wave_options is not None and not isinstance(wave_options, WaveOptions):
        raise TypeError(f"wave_options must be a WaveOptions (got {type(wave_options).__name__})")
    options = wave_options or WaveOptions(warm=bool(warm), certify=bool(certify))
    warm, certify = options.warm, options.certify
    neighbours = anchors = None
    if spacing is None:
        targets = np.asarray(base.targets.points, dtype=float).reshape(-1, 3)
    else:
        grid = target_grid(plain, spacing, surface, standoff)
        targets = grid.targets
        neighbours, anchors = grid_layout(grid, options)
    base_seed = base.planner.seed if seed is None else int(seed)
    tasks = build_tasks(plain, targets, designs, base_seed, verify=verify)
    out_dir = Path(out) if out is not None else None
    count = len(targets)
    scale = [max(1.0, float(np.ptp([getattr(d, name) for d in designs])))
             for name in ("num_links", "link_length", "theta_max_deg")]
    certificates: dict[tuple, list[str]] = {}
    rows: list[dict[str, Any]] = []
    with wave_runner(workers=workers, scheduler=scheduler, progress=progress, label="sweep",
                     checkpoint=out_dir / CHECKPOINT_NAME if out_dir else None) as run:
        for d, design in enumerate(designs):
            arm = (design.num_links, design.link_length, design.theta_max_deg)
            if certify and arm not in certificates:
                arm_dict = {**plain, "manipulator": {**plain["manipulator"], **design_fields(design)}}
                certificates[arm] = certify_unreachable(arm_dict, targets)
            near = nearest_design(design, designs[:d], scale) if warm else None
            prior = {} if near is None else {
                k: row["segments"] for k, row in enumerate(rows[near * count:(near + 1) * count])
                if row.get("feasible") and row.get("segments") is not None}
            rows.extend(plan_in_waves(tasks[d * count:(d + 1) * count], run,
                                      certified=certificates.get(arm, [""] * count), neighbours=neighbours,
                                      anchors=anchors, options=options, prior=prior))
    leading = [("index", "i8"), ("target", "i8"), ("x", "f8"), ("y", "f8"), ("z", "f8")]
    per_task = result_table(rows, leading, [(t.index, t.index % len(targets), *t.target) for t in tasks])
    per_design = design_table(designs, per_task, len(targets))
    metadata = {**scenario_metadata(plain), "seed": base_seed, "verify": verify, "warm_start": warm,
                "certificates": certify,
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
    """sweep.json, sweep.csv, sweep_plans.csv and sweep_map.png: all or none."""
    from snakeplan.reach.sweep_plots import sweep_map_png  # matplotlib only when drawing
    from snakeplan.atomic_files import write_files_atomic

    out_dir.mkdir(parents=True, exist_ok=True)
    document = sweep_document(result)
    write_files_atomic({out_dir / "sweep.json": json.dumps(document, indent=1, allow_nan=False).encode("utf-8"),
                        out_dir / "sweep.csv": table_csv(result.designs).encode("utf-8"),
                        out_dir / "sweep_plans.csv": table_csv(result.tasks).encode("utf-8"),
                        out_dir / "sweep_map.png": sweep_map_png(document)})
