"""The interactive 3D view of an inspection (plotly): the tank and obstacles, every insertion's
guide path in its own colour with the arm at the end of the insertion, the targets numbered in
visiting order (insertion by insertion), their approach arrows, and targets no insertion
reaches crossed out."""
from __future__ import annotations

from typing import Any, Mapping, Sequence

import numpy as np

from snakeplan.plan_view import Plan, view_plan
from snakeplan.report.approach_arrows import arrow_length, arrows, summary_approaches
from snakeplan.report.interactive_scene import (SceneOptions, _line_trace, _round, approach_traces, scene_layout,
                                                target_trace, world_traces)

# plotly's default qualitative colours, as matplotlib's C0, C1, ... in inspection.png
INSERTION_COLORS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
                    "#bcbd22", "#17becf")


def visiting_numbers(summary: Mapping[str, Any]) -> dict[int, int]:
    """Target index -> its number in the visiting order over all insertions (1, 2, ...)."""
    number: dict[int, int] = {}
    for insertion in summary["insertions"]:
        for k in insertion["targets"]:
            number.setdefault(int(k), len(number) + 1)
    return number


def inspection_figure_dict(summary: Mapping[str, Any], plans: Sequence[Plan | Mapping[str, Any]],
                           options: SceneOptions = SceneOptions()) -> dict:
    """``summary``: the inspection.json dict; ``plans``: each insertion's plan (``Plan`` or
    plan.json dict), in order."""
    plans = [view_plan(plan) for plan in plans]
    view = plans[0]
    traces = world_traces(view, options)
    for i, (plan, insertion) in enumerate(zip(plans, summary["insertions"])):
        colour = INSERTION_COLORS[i % len(INSERTION_COLORS)]
        path = plan.path_points
        name = f"insertion {i + 1}: targets {', '.join(str(k) for k in insertion['targets'])}"
        line = _line_trace(path, name, colour, 5)
        line["legendgroup"] = f"insertion-{i + 1}"
        traces.append(line)
        arm = plan.joints[-1]
        traces.append({"type": "scatter3d", "mode": "lines+markers", "name": f"arm at the end of insertion {i + 1}",
                       "legendgroup": f"insertion-{i + 1}", "showlegend": False,
                       "x": _round(arm[:, 0]), "y": _round(arm[:, 1]), "z": _round(arm[:, 2]),
                       "line": {"color": colour, "width": 7}, "marker": {"size": 3, "color": "#222222"},
                       "hoverinfo": "name"})
    targets = list(summary["targets"])
    number = visiting_numbers(summary)
    tips = np.asarray([t.get("tip", t["at"]) for t in targets], dtype=float).reshape(-1, 3)
    reached = [k for k in range(len(targets)) if k in number]
    if reached:
        order = sorted(reached, key=lambda k: number[k])
        traces.append(target_trace(tips[order], [str(number[k]) for k in order], "target (visiting order)"))
    missed = [k for k in range(len(targets)) if k not in number]
    if missed:
        traces.append({"type": "scatter3d", "mode": "markers+text", "name": "not reached",
                       "x": _round(tips[missed, 0]), "y": _round(tips[missed, 1]), "z": _round(tips[missed, 2]),
                       "text": [f"{k}: unreached" for k in missed], "textposition": "top center",
                       "marker": {"symbol": "x", "size": 6, "color": "#dc143c"}, "hoverinfo": "text"})
    traces += approach_traces(arrows(tips, summary_approaches(targets),
                                     arrow_length(view.tank_min, view.tank_max, view.link_length)))
    title = (f"{view.name}: {summary['reached']} of {len(targets)} targets in {len(plans)} insertion"
             f"{'s' if len(plans) != 1 else ''} (drag to rotate, scroll to zoom)")
    return {"data": traces, "layout": scene_layout(view, title), "frames": []}
