"""Plans the targets of a coverage in waves, so that a target starts from its solved neighbours.

Wave 0 plans the anchors (every ``anchor_stride``-th cell in both directions of each surface, and
every target a previous design reached) cold, or from that design's solution. Each later wave
plans every pending target next to a reached one (the front growing from the reached cells),
its swarm seeded with the solutions of up to ``max_seeds`` reached neighbours (nearest first,
ties by index), each moved to the new target, with at most ``warm_attempts`` swarm runs. When no pending target touches a reached one,
the rest run cold in one last wave (and any that are reached start a new front). A target that a
seeded or capped run missed is planned once more as the cold run plans it (same seed, full
budget) in a final wave, so a warm coverage reaches every target a cold one reaches.

Which targets run in which wave, and with which seeds, depends only on the results of earlier
waves, never on how many workers ran them or in which order they finished; each task keeps its
own seed (reach/tasks.py), so the local pool and a Dask cluster give identical results.

Targets certified unreachable (reach/certificates.py) are never planned.
"""
from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from snakeplan.reach.design import design_fields
from snakeplan.reach.tasks import STATUS_CERTIFIED, STATUS_ERROR, PlanTask

RunWave = Callable[[list[PlanTask], str], list[dict[str, Any]]]


@dataclass(frozen=True)
class WaveOptions:
    """How a coverage is scheduled. ``warm=False``: every target cold, all in one wave."""

    warm: bool = True
    certify: bool = True
    anchor_stride: int = 4   # wave 0 plans one cell in anchor_stride^2
    max_seeds: int = 3       # solved neighbours seeding each target at most
    radius: float = 1.5      # neighbours lie within radius * spacing
    # swarm runs at most for a seeded target, and iterations per run (None: the scenario's): a
    # target next to reached ones is usually reached from their paths within a few iterations of
    # the first run (whole tank at 2 cm: median 1 iteration, 99 % within 100), and one that is
    # not rarely is later, while every miss burns the whole budget
    warm_attempts: int = 1
    warm_iterations: int | None = 100
    # swarm runs at most for the targets of a last cold wave (None: the scenario's, as a cold run).
    # They touch no reached target, so most are unreachable (whole tank at 2 cm: 6 of 177 reached,
    # 4 of them within 100 iterations of the first run, for 0.78 CPU-s each uncapped)
    rest_attempts: int | None = 1
    # iterations per run for that last cold wave, and swarm runs at most for the anchors of wave 0
    # (None: the scenario's, as a cold run). Capping them (100 iterations, 2 runs) saved 6 % of the
    # CPU of a whole tank at 2 cm but reached 0.8 % fewer cells (docs/performance.md)
    rest_iterations: int | None = None
    anchor_attempts: int | None = None
    # a missed target is planned warm again (at most this many times) when solved neighbours
    # would now seed it otherwise than in its last run
    second_chances: int = 1
    # a target a seeded or capped run missed is planned again as in a cold run (a final wave)
    retry_cold: bool = False

    def __post_init__(self) -> None:
        """Every field checked by name: an API caller builds these by hand."""
        for name in ("warm", "certify", "retry_cold"):
            if not isinstance(getattr(self, name), bool):
                raise ValueError(f"wave_options.{name} must be true or false (got {getattr(self, name)!r})")
        # (name, smallest, largest, None allowed): the largest as the scenario's planner fields
        for name, low, high, optional in (("anchor_stride", 1, 1_000, False), ("max_seeds", 0, 1_000, False),
                                          ("warm_attempts", 1, 100_000, False), ("second_chances", 0, 1_000, False),
                                          ("warm_iterations", 1, 10_000_000, True), ("rest_attempts", 1, 100_000, True),
                                          ("rest_iterations", 1, 10_000_000, True), ("anchor_attempts", 1, 100_000, True)):
            value = getattr(self, name)
            if value is None and optional:
                continue
            if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
                allowed = f"an integer in [{low}, {high:,}]" + (" or None" if optional else "")
                raise ValueError(f"wave_options.{name} must be {allowed} (got {value!r})")
        if isinstance(self.radius, bool) or not isinstance(self.radius, (int, float)) or not 0 < self.radius <= 100:
            raise ValueError(f"wave_options.radius must be a number in (0, 100] (got {self.radius!r})")


def neighbour_lists(points: np.ndarray, spacing: float, radius: float = 1.5) -> list[np.ndarray]:
    """For each point, the other points within ``radius * spacing``, nearest first (ties by index)."""
    from scipy.spatial import cKDTree

    points = np.asarray(points, dtype=float).reshape(-1, 3)
    if len(points) == 0:
        return []
    tree = cKDTree(points)
    lists = []
    for k, near in enumerate(tree.query_ball_point(points, radius * spacing * (1 + 1e-9))):
        near = np.array([j for j in near if j != k], dtype=int)
        distance = np.linalg.norm(points[near] - points[k], axis=1) if len(near) else np.zeros(0)
        lists.append(near[np.lexsort((near, np.round(distance, 9)))] if len(near) else near)
    return lists


def anchor_mask(surface: np.ndarray, uv: np.ndarray, spacing: float, stride: int) -> np.ndarray:
    """Cells whose column and row on their surface are both stride // 2 modulo ``stride``."""
    anchors = np.zeros(len(surface), dtype=bool)
    for name in np.unique(surface):
        on = surface == name
        cols = np.round((uv[on, 0] - uv[on, 0].min()) / spacing).astype(int)
        rows = np.round((uv[on, 1] - uv[on, 1].min()) / spacing).astype(int)
        anchors[on] = (cols % stride == stride // 2) & (rows % stride == stride // 2)
    return anchors


def moved_segments(segments: Sequence[Any], old_target: Sequence[float], new_target: Sequence[float]) -> list:
    """A solution for ``old_target`` moved to ``new_target``: control point i of the last segment
    (order m) shifted by i / m of the move, so the start stays and the end lands on the target."""
    moved = np.array(segments, dtype=float)
    shift = np.asarray(new_target, dtype=float) - np.asarray(old_target, dtype=float)
    m = moved.shape[1] - 1
    moved[-1] += np.outer(np.arange(m + 1) / m, shift)
    return moved.tolist()


def certified_row(task: PlanTask, reason: str) -> dict[str, Any]:
    """The result of a target a certificate rules out: nothing was planned."""
    row: dict[str, Any] = {"key": task.key, "index": task.index, "target": list(task.target), "seed": task.seed}
    if task.design is not None:
        row.update(design_fields(task.design))
    row.update(status=STATUS_CERTIFIED, feasible=False, max_theta_deg=None, min_clearance=None, evaluations=0,
               reason=f"unreachable (certified: {reason})", verified=None, plan_time_s=0.0, feed_used=None,
               segments=None, warm_seeds=0, wave=-1, time_s=0.0, cpu_s=0.0)
    return row


def _after(earlier: dict[str, Any] | None, row: dict[str, Any]) -> dict[str, Any]:
    """A target's result planned again: the new row, its time and CPU including the earlier runs'."""
    if earlier is None:
        return row
    return {**row, **{name: float(row.get(name) or 0.0) + float(earlier.get(name) or 0.0) for name in ("time_s", "cpu_s")}}


def plan_in_waves(tasks: Sequence[PlanTask], run: RunWave, *, certified: Sequence[str],
                  neighbours: Sequence[np.ndarray] | None, anchors: np.ndarray | None,
                  options: WaveOptions = WaveOptions(),
                  prior: Mapping[int, Any] | None = None) -> list[dict[str, Any]]:
    """Every task's result, in task order. ``certified[k]``: why target k is certified
    unreachable ("" if not); ``neighbours`` / ``anchors`` (None: no grid, every target an anchor);
    ``prior``: target -> a solution of the same target by another design, a warm start."""
    rows: list[dict[str, Any] | None] = [None] * len(tasks)
    pending = []
    for k, task in enumerate(tasks):
        if options.certify and certified[k]:
            rows[k] = certified_row(task, certified[k])
        else:
            pending.append(k)
    prior = prior or {}
    solved: dict[int, Any] = {}
    if not options.warm:
        batch, neighbours = list(pending), None
    else:
        batch = [k for k in pending if anchors is None or anchors[k] or k in prior]
    left = set(pending)
    altered: set[int] = set()  # targets run seeded or capped: not as a cold run would
    used: dict[int, tuple[int, ...]] = {}  # target -> the solved neighbours its last run was seeded from
    chances = dict.fromkeys(pending, 0)  # warm reruns of a missed target so far

    def sources(k: int) -> tuple[int, ...]:
        near = [int(j) for j in (neighbours[k] if neighbours is not None else ()) if int(j) in solved]
        return tuple(near[:options.max_seeds])

    def rerun(k: int) -> bool:  # missed, and now seeded otherwise than in its last run
        return (chances[k] < options.second_chances and not rows[k].get("feasible")
                and rows[k].get("status") != STATUS_ERROR and sources(k) not in ((), used.get(k, ())))

    wave = 0
    while True:
        rest = False
        if not batch:
            front = [k for k in sorted(left) if sources(k)]
            again = [k for k in pending if k not in left and rerun(k)] if options.warm else []
            batch = sorted(front + again)
            for k in again:
                chances[k] += 1
            rest = not batch
            batch = batch or sorted(left)
        if not batch:
            break
        wave_tasks = []
        for k in batch:
            seeds = [prior[k]] if options.warm and k in prior else []
            used[k] = sources(k) if options.warm else ()
            seeds += [moved_segments(solved[j], tasks[j].target, tasks[k].target) for j in used[k]]
            attempts = (options.warm_attempts if seeds else options.rest_attempts if rest and options.warm
                        else options.anchor_attempts if options.warm else None)
            iterations = (options.warm_iterations if seeds else options.rest_iterations if rest and options.warm
                          else None)
            wave_tasks.append(tasks[k].warm(seeds, wave, attempts, iterations))
            if seeds or attempts is not None:
                altered.add(k)
        for k, row in zip(batch, run(wave_tasks, f"wave {wave}")):
            rows[k] = _after(rows[k], row)
            left.discard(k)
            if row.get("feasible") and row.get("segments") is not None:
                solved[k] = row["segments"]
        wave += 1
        batch = []
    retry = sorted(k for k in altered if options.retry_cold and not rows[k].get("feasible"))
    if retry:
        for k, row in zip(retry, run([tasks[k].warm([], wave) for k in retry], f"wave {wave} (cold retry)")):
            rows[k] = _after(rows[k], row)
    return [row for row in rows if row is not None]
