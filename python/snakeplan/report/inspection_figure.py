"""The inspection overview: every insertion's path in its own colour, seen from above and from
the side, each target numbered in visiting order (insertion by insertion) with its approach
arrow; targets no insertion reaches are crossed out."""
from __future__ import annotations

from typing import Any, Mapping, Sequence

import numpy as np

from snakeplan.figure_output import new_figure, png_bytes
from snakeplan.figure_style import HOLE_COLOR, LIMIT_COLOR, TANK_COLOR
from snakeplan.plan_view import Plan, view_plan

VIEWS = ((0, 1, "top view (x, y)"), (0, 2, "side view (x, z)"))


def inspection_png(summary: Mapping[str, Any], plans: Sequence[Plan | Mapping[str, Any]]) -> bytes:
    """``summary``: the inspection.json dict; ``plans``: each insertion's plan (``Plan`` or
    plan.json dict), in order."""
    figure = new_figure(11.0, 4.6)
    plans = [view_plan(plan) for plan in plans]
    tank = plans[0] if plans else None
    targets = summary["targets"]
    colours = [f"C{i % 10}" for i in range(len(plans))]
    number = {}
    for insertion in summary["insertions"]:
        for k in insertion["targets"]:
            number.setdefault(k, len(number) + 1)
    for column, (u, v, title) in enumerate(VIEWS):
        axes = figure.add_subplot(1, 2, column + 1)
        axes.set_title(title, fontsize=10)
        axes.set_aspect("equal")
        if tank is not None:
            lo, hi = tank.tank_min, tank.tank_max
            axes.plot([lo[u], hi[u], hi[u], lo[u], lo[u]], [lo[v], lo[v], hi[v], hi[v], lo[v]], color=TANK_COLOR, lw=0.8)
            entrance = tank.entrance
            axes.plot(entrance[u], entrance[v], "o", color=HOLE_COLOR, ms=5)
        for i, (plan, colour) in enumerate(zip(plans, colours)):
            points = plan.path_points[plan.entrance_index:]
            axes.plot(points[:, u], points[:, v], color=colour, lw=1.4, label=f"insertion {i + 1}")
        span = float(np.ptp(np.asarray([t["at"] for t in targets], dtype=float)[:, [u, v]])) if targets else 1.0
        arrow = 0.08 * max(span, 1.0)
        for k, t in enumerate(targets):
            at = np.asarray(t["at"], dtype=float)
            reached = k in number
            axes.plot(at[u], at[v], "o" if reached else "x", color="black" if reached else LIMIT_COLOR, ms=4)
            if t.get("approach") is not None:
                a = np.asarray(t["approach"], dtype=float)
                axes.annotate("", xy=(at[u], at[v]), xytext=(at[u] - arrow * a[u], at[v] - arrow * a[v]),
                              arrowprops={"arrowstyle": "->", "color": "black", "lw": 0.9})
            label = str(number[k]) if reached else f"{k}: unreached"
            axes.annotate(label, (at[u], at[v]), textcoords="offset points", xytext=(4, 4), fontsize=8)
        if column == 0 and plans:
            axes.legend(fontsize=7, loc="lower left")
    figure.tight_layout()
    return png_bytes(figure)
