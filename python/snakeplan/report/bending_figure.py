"""Fig. 7 / 12 of the paper: the bending angle of every joint over time against θmax, for
the initial and the optimised path side by side when the initial one is in the plan."""
from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from snakeplan import figure_style as style
from snakeplan.figure_output import new_figure
from snakeplan.report.joint_series import add_joint_colorbar, plot_joint_series
from snakeplan.plan_view import PlanView


def _panel(ax, times: np.ndarray, theta_deg: np.ndarray, theta_max: float, title: str, prefix: str) -> None:
    plot_joint_series(ax, times, theta_deg, prefix)
    ax.axhline(theta_max, color=style.LIMIT_COLOR, ls="--", lw=1.4, label=f"θmax = {theta_max:g}°")
    step, joint = np.unravel_index(np.argmax(theta_deg), theta_deg.shape)
    peak = theta_deg[step, joint]
    ax.plot(times[step], peak, "o", mfc="none", mec="k", ms=8,
            label=f"max {peak:.1f}° (joint {joint}, t = {times[step]:g} s)")
    ax.set_title(title, fontsize=11)
    ax.set_xlabel("time [s]")
    ax.grid(True, lw=0.4, alpha=0.6)
    ax.legend(loc="upper left", fontsize=8.5, framealpha=0.9)


def _dense_check_note(ax, view: PlanView) -> None:
    """The plan's own max θ comes from the dense re-check (intermediate tip positions), so
    it can exceed the largest value at the stops drawn here; say so instead of leaving a gap."""
    reported = view.metrics.get("max_theta_deg")
    if not isinstance(reported, (int, float)) or abs(reported - float(np.max(view.theta_deg))) < 0.05:
        return
    time, joint = view.metrics.get("max_theta_time_s"), view.metrics.get("max_theta_joint")
    where = f" (joint {joint}, t = {time:g} s)" if isinstance(time, (int, float)) and joint is not None else ""
    ax.plot([], [], " ", label=f"dense re-check max {reported:.2f}°{where}")
    ax.legend(loc="upper left", fontsize=8.5, framealpha=0.9)


def make_bending_figure(view: PlanView) -> Figure:
    panels = [("optimised path", view.theta_deg, "theta")]
    if view.initial_theta_deg is not None:
        panels.insert(0, ("initial path", view.initial_theta_deg, "initial-theta"))
    figure = new_figure(6.0 * len(panels) + 1.0, 4.6, layout="constrained")
    axes = figure.subplots(1, len(panels), sharey=True, squeeze=False)[0]
    top = max(view.theta_max_deg, *(float(np.nanmax(p[1])) for p in panels))
    for ax, (title, theta, prefix) in zip(axes, panels):
        times = np.arange(theta.shape[0]) * view.period
        _panel(ax, times, theta, view.theta_max_deg, title, prefix)
    _dense_check_note(axes[-1], view)
    axes[0].set_ylim(0, top * 1.25 + 1)
    for ax in axes:
        ax.axhspan(view.theta_max_deg, top * 1.25 + 1, color=style.LIMIT_COLOR, alpha=0.06, lw=0)
    axes[0].set_ylabel("bending angle θ [deg]")
    add_joint_colorbar(figure, list(axes), view.num_links)
    figure.suptitle(f"{view.name}: bending angle of every joint (sample period {view.period:g} s)")
    return figure
