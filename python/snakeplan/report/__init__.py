"""Figures, animation and a self-contained report.html from a plan.json dict.

    from snakeplan.report import build_report
    paths = build_report(plan_dict, Path("out"))

Needs matplotlib and Pillow (``pip install snakeplan[report]``).
"""
from __future__ import annotations

try:
    import matplotlib  # noqa: F401
    import PIL  # noqa: F401
except ImportError as error:  # pragma: no cover - depends on the environment
    raise ImportError(f"snakeplan.report needs matplotlib and Pillow ({error}); "
                      "install them with: pip install 'snakeplan[report]'") from error

from snakeplan.report.builder import FIGURES, build_report
from snakeplan.plan_view import PlanView, view_plan

read_plan = view_plan  # the old name (plan_io.read_plan reads plan.json; this views a plan dict)

__all__ = ["FIGURES", "PlanView", "build_report", "read_plan", "view_plan"]
