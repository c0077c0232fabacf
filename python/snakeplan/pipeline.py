"""The plan → verify → write pipeline shared by ``snakeplan plan`` and coverage runs."""
from __future__ import annotations

import shutil
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Optional

from snakeplan.atomic_files import staged_folder
from snakeplan.export import trajectory, write_trajectory
from snakeplan.output_files import PLAN_FILES
from snakeplan.plan_io import write_plan
from snakeplan.planning import PlanResult
from snakeplan.verify import VerifyReport, verify_plan


@dataclass(frozen=True)
class PipelineOutcome:
    plan: dict[str, Any]              # the plan.json dict, ``metrics.verified`` set
    verification: VerifyReport
    written: list[Path]               # inside the staging folder, moved into out_dir since
    report_error: Optional[str] = None  # why the report was not written (the plan still was)


def verified_plan(result: PlanResult, stopped_by_user: bool = False,
                  run: Optional[dict[str, Any]] = None) -> tuple[dict[str, Any], VerifyReport]:
    """The plan.json dict of ``result``, re-checked by ``verify`` (``metrics.verified``), with
    ``run`` (how it was made: ``created``, ``command``) when given."""
    plan = result.to_dict()
    if run is not None:
        plan["run"] = dict(run)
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
    """plan.json, trajectory.csv (when the motion could be timed) and what ``draw`` writes
    (None: nothing more)."""
    written = [write_plan(plan, folder / "plan.json")]
    if plan.get("timing") is not None:  # None: metrics.timing_error says why there is no trajectory
        written.append(write_trajectory(trajectory(plan), folder / "trajectory.csv", "csv"))
    if draw is not None:
        written.extend(draw(plan, folder))
    return written


def draw_or_explain(plan: dict[str, Any], folder: Path, draw: Draw) -> tuple[list[Path], Optional[str]]:
    """``draw``'s files, or (whatever went wrong: a missing plotting library, a figure failing)
    no report files and why: a failing report never costs the plan (issue 13). A disk fault
    (OSError) is not a report problem and propagates."""
    try:
        return draw(plan, folder), None
    except OSError:
        raise
    except Exception as error:  # noqa: BLE001 - any report failure leaves the plan intact
        for item in folder.iterdir():
            if item.name not in PLAN_FILES:
                shutil.rmtree(item) if item.is_dir() else item.unlink()
        return [], f"{type(error).__name__}: {error}"


def plan_verify_write(run: Callable[[], PlanResult], out_dir: Path, *, draw: Optional[Draw] = draw_report,
                      stopped: Callable[[], bool] = lambda: False,
                      provenance: Optional[dict[str, Any]] = None) -> PipelineOutcome:
    """Runs ``run`` (a plan), verifies it and writes every output into ``out_dir``, all built
    in a staging folder first so an error leaves no partial output; ``out_dir`` then holds
    exactly this run's outputs (the staged folder replaces its whole content)."""
    with staged_folder(out_dir) as staging:
        plan, verification = verified_plan(run(), stopped(), provenance)
        written = write_outputs(plan, staging, None)
        report_error = None
        if draw is not None:
            drawn, report_error = draw_or_explain(plan, staging, draw)
            written.extend(drawn)
    return PipelineOutcome(plan, verification, written, report_error)
