"""Fig. 10 / 14 / 17 of the paper: the base feed s along the rail and its speed ṡ (Eq. 8)."""
from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from snakeplan import figure_style as style
from snakeplan.figure_output import new_figure
from snakeplan.plan_view import PlanView


def base_speed(view: PlanView) -> np.ndarray:
    """ṡ leaving every step on the plan's clock: Δs / Δt between timed steps (0 after the last),
    or the stored per-portion speed of an untimed plan."""
    if not view.timed or view.num_steps < 2:
        return view.base_speed
    return np.append(np.diff(view.base_s) / np.diff(view.times), 0.0)


def make_base_figure(view: PlanView) -> Figure:
    figure = new_figure(9.0, 5.6, layout="constrained")
    top, bottom = figure.subplots(2, 1, sharex=True)
    (line,) = top.plot(view.times, view.base_s, color="tab:blue", lw=1.8, label="base displacement s")
    line.set_gid("base-s")
    top.axhline(view.feed_limit, color=style.LIMIT_COLOR, ls="--", lw=1.3,
                label=f"feed limit {view.feed_limit:g} {view.unit}")
    top.set_ylim(min(0.0, float(view.base_s.min())) - 2, max(view.feed_limit, float(view.base_s.max())) * 1.08)
    top.set_ylabel(f"s [{view.unit}]")
    top.legend(loc="upper left", fontsize=9)
    (line,) = bottom.plot(view.times, base_speed(view), color="tab:orange", lw=1.6, drawstyle="steps-post",
                          label="base speed ṡ" + (" (mean between steps)" if view.timed else ""))
    line.set_gid("base-speed")
    bottom.set_ylabel(f"ṡ [{view.unit}/s]")
    bottom.set_xlabel("time [s]")
    bottom.legend(loc="lower right", fontsize=9)
    for ax in (top, bottom):
        ax.grid(True, lw=0.4, alpha=0.6)
    figure.suptitle(f"{view.name}: base feed along the rail ({view.clock_text()})")
    return figure
