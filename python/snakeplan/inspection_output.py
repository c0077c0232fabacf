"""Writing an inspection result: one directory per insertion (``insertion-1/`` ...) holding its
plan.json and its trajectory (insertion, then retraction along the same path back to the rest
pose), and at the top ``inspection.json`` (the order, the groups, unreachable targets, totals)
``inspection.png`` (every insertion drawn, targets numbered, approach arrows) and ``report.html``
(the totals, one row per insertion, the interactive 3D view of every insertion, the overview)."""
from __future__ import annotations

import dataclasses
import json
from pathlib import Path
from typing import Optional

import numpy as np

from snakeplan.export import Trajectory, trajectory, write_trajectory
from snakeplan.atomic_files import write_bytes_atomic, write_text_atomic
from snakeplan.plain_values import json_ready
from snakeplan.plan_io import write_plan
from snakeplan.plan_view import Plan


def with_retraction(traj: Trajectory) -> Trajectory:
    """The trajectory followed by its mirror image in time: follow-the-leader backwards, so every
    pose of the way out is a pose of the way in, at the same speeds (so within the same limits);
    ends at the rest pose."""
    back = slice(len(traj.s) - 2, None, -1)  # the final pose is not repeated
    total = traj.time[-1]
    return dataclasses.replace(
        traj, time=np.concatenate([traj.time, 2 * total - traj.time[back]]),
        s=np.concatenate([traj.s, traj.s[back]]), s_dot=np.concatenate([traj.s_dot, -traj.s_dot[back]]),
        theta_deg=np.concatenate([traj.theta_deg, traj.theta_deg[back]]),
        phi_deg=np.concatenate([traj.phi_deg, traj.phi_deg[back]]), tip=np.concatenate([traj.tip, traj.tip[back]]))


def write_inspection(result, out_dir: Path, fmt: str = "csv", period: Optional[float] = None,
                     figure: bool = True) -> list[Path]:
    """Writes ``result`` (an ``InspectionResult``) into ``out_dir``; returns the files."""
    out_dir = Path(out_dir)
    written = []
    plans = []
    for i, insertion in enumerate(result.insertions, start=1):
        folder = out_dir / f"insertion-{i}"
        folder.mkdir(parents=True, exist_ok=True)
        written.append(write_plan(insertion.to_dict(), folder / "plan.json"))
        plan = Plan.from_result(insertion)  # the timing is computed once, for both
        plans.append(plan)
        written.append(write_trajectory(with_retraction(trajectory(plan, period)), folder / f"trajectory.{fmt}", fmt))
    summary = result.summary()
    written.append(write_text_atomic(out_dir / "inspection.json", json.dumps(json_ready(summary), indent=1) + "\n"))
    if figure and plans:
        from snakeplan.report.inspection_figure import inspection_png
        from snakeplan.report.inspection_page import inspection_page

        png = inspection_png(summary, plans)
        written.append(write_bytes_atomic(out_dir / "inspection.png", png))
        written.append(write_text_atomic(out_dir / "report.html", inspection_page(summary, plans, png)))
    return written

