"""Fig. 7 / 12 of the paper: the bending angle of every joint over time against θmax, for
the initial and the optimised path side by side when the initial one is in the plan."""
from __future__ import annotations

from typing import Optional

import numpy as np
from matplotlib.figure import Figure

from snakeplan import figure_style as style
from snakeplan.figure_output import new_figure
from snakeplan.report.critical_instants import CriticalInstant, max_theta_instant
from snakeplan.report.joint_series import add_joint_colorbar, plot_joint_series
from snakeplan.plan_view import PlanView


def _panel(ax, times: np.ndarray, theta_deg: np.ndarray, theta_max: float, title: str, prefix: str,
           peak: Optional[CriticalInstant]) -> None:
    """``peak``: the plan's dense-checked largest bend, marked with a ✕; without it (the
    initial path has no dense re-check) the largest value at the steps is circled."""
    plot_joint_series(ax, times, theta_deg, prefix)
    ax.axhline(theta_max, color=style.LIMIT_COLOR, ls="--", lw=1.4, label=f"θmax = {theta_max:g}°")
    if peak is not None:
        (mark,) = ax.plot(peak.time_s, peak.value, "X", ms=10, color="k", mec="w", mew=0.8, zorder=5,
                          label=f"{peak.label}, dense re-check")
        mark.set_gid("max-theta-mark")
    else:
        step, joint = np.unravel_index(np.argmax(theta_deg), theta_deg.shape)
        value = theta_deg[step, joint]
        ax.plot(times[step], value, "o", mfc="none", mec="k", ms=8,
                label=f"max at the steps {value:.2f}° (joint {joint}, t = {times[step]:g} s)")
    ax.set_title(title, fontsize=11)
    ax.set_xlabel("time [s]")
    ax.grid(True, lw=0.4, alpha=0.6)
    ax.legend(loc="upper left", fontsize=8.5, framealpha=0.9)


def make_bending_figure(view: PlanView) -> Figure:
    panels = [("optimised path", view.theta_deg, "theta", max_theta_instant(view))]
    if view.initial_theta_deg is not None:
        panels.insert(0, ("initial path", view.initial_theta_deg, "initial-theta", None))
    figure = new_figure(6.0 * len(panels) + 1.0, 4.6, layout="constrained")
    axes = figure.subplots(1, len(panels), sharey=True, squeeze=False)[0]
    top = max(view.theta_max_deg, *(float(np.nanmax(p[1])) for p in panels), panels[-1][3].value)
    for ax, (title, theta, prefix, peak) in zip(axes, panels):
        # the initial path was never timed: its steps at the untimed period
        timed = prefix == "theta" and theta.shape[0] == view.num_steps
        times = view.times if timed else np.arange(theta.shape[0]) * view.period
        if not timed and view.timed:
            title += f" (untimed: {view.period:g} s per step)"
        _panel(ax, times, theta, view.theta_max_deg, title, prefix, peak)
    axes[0].set_ylim(0, top * 1.25 + 1)
    for ax in axes:
        ax.axhspan(view.theta_max_deg, top * 1.25 + 1, color=style.LIMIT_COLOR, alpha=0.06, lw=0)
    axes[0].set_ylabel("bending angle θ [deg]")
    add_joint_colorbar(figure, list(axes), view.num_links)
    figure.suptitle(f"{view.name}: bending angle of every joint ({view.clock_text()})")
    return figure
