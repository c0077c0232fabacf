"""The plan → verify → write pipeline shared by ``snakeplan plan`` and coverage runs."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Optional

from snakeplan.atomic_files import staged_folder
from snakeplan.export import trajectory, write_trajectory
from snakeplan.plan_io import write_plan
from snakeplan.planning import PlanResult
from snakeplan.verify import VerifyReport, verify_plan


@dataclass(frozen=True)
class PipelineOutcome:
    plan: dict[str, Any]              # the plan.json dict, ``metrics.verified`` set
    verification: VerifyReport
    written: list[Path]               # inside the staging folder, moved into out_dir since


def verified_plan(result: PlanResult, stopped_by_user: bool = False) -> tuple[dict[str, Any], VerifyReport]:
    """The plan.json dict of ``result``, re-checked by ``verify`` (``metrics.verified``)."""
    plan = result.to_dict()
    if stopped_by_user:
        plan["metrics"]["stopped_by_user"] = True
    verification = verify_plan(plan)
    plan["metrics"]["verified"] = verification.passed
    return plan, verification


Draw = Callable[[dict[str, Any], Path], list[Path]]


def draw_report(plan: dict[str, Any], folder: Path) -> list[Path]:
    """The figures, the animation and report.html."""
    from snakeplan.report import build_report  # matplotlib only when drawing

    return build_report(plan, folder)


def write_outputs(plan: dict[str, Any], folder: Path, draw: Optional[Draw] = draw_report) -> list[Path]:
    """plan.json, trajectory.csv and what ``draw`` writes (None: nothing more)."""
    written = [write_plan(plan, folder / "plan.json")]
    written.append(write_trajectory(trajectory(plan), folder / "trajectory.csv", "csv"))
    if draw is not None:
        written.extend(draw(plan, folder))
    return written


def plan_verify_write(run: Callable[[], PlanResult], out_dir: Path, *, draw: Optional[Draw] = draw_report,
                      stopped: Callable[[], bool] = lambda: False) -> PipelineOutcome:
    """Runs ``run`` (a plan), verifies it and writes every output into ``out_dir``, all built
    in a staging folder first so an error leaves no partial output."""
    with staged_folder(out_dir) as staging:
        plan, verification = verified_plan(run(), stopped())
        written = write_outputs(plan, staging, draw)
    return PipelineOutcome(plan, verification, written)
