"""One coverage task = (scenario as a plain dict, target, design, seed), and the pure function that
runs its single-target plan in a worker with one planner thread and returns a plain dict.

Tasks and results are plain data so they travel to a process pool or a Dask cluster unchanged.
A task's seed depends only on the base seed and the target's coordinates (not on its position in
the grid, nor on the design): the same target gets the same random stream in every run and in
every design of a sweep, so designs are compared on common random numbers.
"""
from __future__ import annotations

import hashlib
import json
import math
import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from snakeplan.manipulator import Manipulator
from snakeplan.reach.design import design_fields
from snakeplan.reach.scenario_dict import plan_metrics
from snakeplan.sizes import MAX_TASKS, check_count

TIMING_FIELDS = ("time_s", "cpu_s", "plan_time_s")
STATUS_FEASIBLE, STATUS_INFEASIBLE, STATUS_ERROR = "feasible", "infeasible", "error"
STATUS_CERTIFIED = "certified"  # unreachable by a certificate (reach/certificates.py); never planned


@dataclass(frozen=True)
class PlanTask:
    index: int
    scenario: Mapping[str, Any]
    target: tuple[float, float, float]
    design: Manipulator | None  # the arm to plan with (its design variables override the scenario's)
    seed: int
    key: str  # identifies the task's inputs across runs (resume matches on it)
    verify: bool = False  # re-check a feasible plan with snakeplan.verify before counting it reached
    approach: tuple[float, float, float] | None = None  # the tip's direction of arrival (None: free)
    warm_start: tuple = ()  # control points (S, m + 1, 3 nested lists) of paths the swarm starts from
    wave: int = 0  # the planning wave it ran in (reach/waves.py)
    max_attempts: int | None = None  # swarm runs at most (None: the scenario's planner.max_attempts)
    max_iterations: int | None = None  # iterations per swarm run at most (None: the scenario's)

    def warm(self, warm_start: Sequence[Any], wave: int, max_attempts: int | None = None,
             max_iterations: int | None = None) -> "PlanTask":
        """This task seeded with ``warm_start``, with at most ``max_attempts`` swarm runs of at
        most ``max_iterations`` iterations (None: the scenario's); its key then covers the seeds
        and the limits too."""
        from dataclasses import replace

        seeds = tuple(warm_start)
        changed = bool(seeds) or max_attempts is not None or max_iterations is not None
        limits = [max_attempts] + ([max_iterations] if max_iterations is not None else [])
        key = fingerprint([self.key, [_rounded(s) for s in seeds], *limits]) if changed else self.key
        return replace(self, warm_start=seeds, wave=wave, key=key, max_attempts=max_attempts,
                       max_iterations=max_iterations)


def _quantised(value: float) -> str:
    return f"{round(float(value), 6) + 0.0:.6f}"  # + 0.0 turns -0.0 into 0.0


def _rounded(segments: Any) -> list:
    return [round(float(v), 9) + 0.0 for v in _flat(segments)]


def _flat(values: Any):
    if isinstance(values, (list, tuple)):
        for value in values:
            yield from _flat(value)
    else:
        yield values


def target_seed(base_seed: int, target: Sequence[float]) -> int:
    """A 63-bit seed from the base seed and the target's coordinates (rounded to 1e-6)."""
    text = "|".join([str(int(base_seed)), *(_quantised(c) for c in target)])
    return int.from_bytes(hashlib.blake2b(text.encode(), digest_size=8).digest(), "little") >> 1


def fingerprint(data: Any) -> str:
    """A short stable hash of JSON-able data."""
    text = json.dumps(data, sort_keys=True, separators=(",", ":"), allow_nan=True)
    return hashlib.sha256(text.encode()).hexdigest()[:20]


def build_tasks(scenario: Mapping[str, Any], targets: Iterable[Sequence[float]],
                designs: Sequence[Manipulator | None], base_seed: int, verify: bool = False,
                approaches: Sequence[Sequence[float]] | None = None) -> list[PlanTask]:
    """Tasks for every design x target, design-major, indexed in that order; ``approaches``
    (one per target) fixes each target's direction of arrival."""
    points = [tuple(float(c) for c in target) for target in targets]
    check_count("designs x targets", len(designs) * len(points), MAX_TASKS, "plans")
    scenario_print = fingerprint(scenario)
    seeds = [target_seed(base_seed, target) for target in points]
    tasks = []
    for design in designs:
        design_dict = design_fields(design) if design else None
        for k, (target, seed) in enumerate(zip(points, seeds)):
            approach = None if approaches is None else tuple(float(c) for c in approaches[k])
            inputs = [scenario_print, [_quantised(c) for c in target], design_dict, seed, verify]
            key = fingerprint(inputs if approach is None else inputs + [list(approach)])
            tasks.append(PlanTask(len(tasks), scenario, target, design, seed, key, verify, approach))
    return tasks


def _finite_or_none(value: Any) -> float | None:
    return float(value) if value is not None and math.isfinite(float(value)) else None


def run_task(task: PlanTask) -> dict[str, Any]:
    """Plans to the task's target with one thread. An unreachable target is a result; an error in
    the planner is recorded as status "error" (one bad task must not end a long sweep)."""
    start, cpu_start = time.perf_counter(), time.process_time()
    row: dict[str, Any] = {"key": task.key, "index": task.index, "target": list(task.target), "seed": task.seed}
    if task.design is not None:
        row.update(design_fields(task.design))
    try:
        metrics = plan_metrics(task.scenario, task.target, task.design, task.seed, task.verify, task.approach,
                               task.warm_start, task.max_attempts, task.max_iterations)
        row.update(status=STATUS_FEASIBLE if metrics["feasible"] else STATUS_INFEASIBLE,
                   feasible=bool(metrics["feasible"]),
                   max_theta_deg=_finite_or_none(metrics["max_theta_deg"]),
                   min_clearance=_finite_or_none(metrics["min_clearance"]),
                   evaluations=int(metrics["evaluations"]), reason=str(metrics["reason"]),
                   verified=metrics.get("verified"), plan_time_s=float(metrics["total_time_s"]),
                   feed_used=_finite_or_none(metrics.get("max_base_s")),
                   segments=metrics["segments"] if metrics["feasible"] else None)
    except Exception as error:  # noqa: BLE001 - recorded in the result and reported by the caller
        row.update(status=STATUS_ERROR, feasible=False, max_theta_deg=None, min_clearance=None,
                   evaluations=0, verified=None, reason=f"{type(error).__name__}: {error}", plan_time_s=None,
                   feed_used=None, segments=None)
    row.update(warm_seeds=len(task.warm_start), wave=task.wave)
    row["time_s"] = time.perf_counter() - start
    row["cpu_s"] = time.process_time() - cpu_start  # this process's CPU time: the plan runs on one thread
    return row


def run_batch(tasks: Sequence[PlanTask], function: Callable[[PlanTask], dict[str, Any]] = run_task) -> list[dict[str, Any]]:
    """Runs tasks one after the other. Tasks of a batch share one scenario dict, which pickle
    then sends once for the whole batch instead of once per task."""
    return [function(task) for task in tasks]
