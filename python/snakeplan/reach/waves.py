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
from snakeplan.reach.tasks import STATUS_CERTIFIED, PlanTask

RunWave = Callable[[list[PlanTask], str], list[dict[str, Any]]]


@dataclass(frozen=True)
class WaveOptions:
    """How a coverage is scheduled. ``warm=False``: every target cold, all in one wave."""

    warm: bool = True
    certify: bool = True
    anchor_stride: int = 4   # wave 0 plans one cell in anchor_stride^2
    max_seeds: int = 3       # solved neighbours seeding each target at most
    radius: float = 1.5      # neighbours lie within radius * spacing
    # swarm runs at most for a seeded target: a target next to reached ones is usually reached
    # from their paths in the first run, and one that is not rarely is in later runs
    warm_attempts: int = 2
    # swarm runs at most for the targets of a last cold wave (None: the scenario's, as a cold run).
    # They touch no reached target, so most are unreachable; but with retry_cold a capped run that
    # misses is planned again in full from the same seed, repeating its first runs, so uncapped
    # is cheaper then (measured on paper-5.1's floor: 17 such targets, 26 CPU-s repeated)
    rest_attempts: int | None = None
    # a target a seeded or capped run missed is planned again as in a cold run (a final wave)
    retry_cold: bool = True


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
    wave = 0
    while left:
        rest = False
        if not batch:
            batch = [k for k in sorted(left) if neighbours is not None and any(int(j) in solved for j in neighbours[k])]
            rest = not batch
            batch = batch or sorted(left)
        wave_tasks = []
        for k in batch:
            seeds = [prior[k]] if options.warm and k in prior else []
            for j in (neighbours[k] if neighbours is not None else ()):
                if len(seeds) >= options.max_seeds + (k in prior):
                    break
                if int(j) in solved:
                    seeds.append(moved_segments(solved[int(j)], tasks[int(j)].target, tasks[k].target))
            attempts = options.warm_attempts if seeds else options.rest_attempts if rest and options.warm else None
            wave_tasks.append(tasks[k].warm(seeds, wave, attempts))
            if seeds or attempts is not None:
                altered.add(k)
        for k, row in zip(batch, run(wave_tasks, f"wave {wave}")):
            rows[k] = row
            left.discard(k)
            if row.get("feasible") and row.get("segments") is not None:
                solved[k] = row["segments"]
        wave += 1
        batch = []
    retry = sorted(k for k in altered if options.retry_cold and not rows[k].get("feasible"))
    if retry:
        for k, row in zip(retry, run([tasks[k].warm([], wave) for k in retry], f"wave {wave} (cold retry)")):
            rows[k] = row
    return [row for row in rows if row is not None]
