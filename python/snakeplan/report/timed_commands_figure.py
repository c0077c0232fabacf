"""The executable motion: each command (feed s, bends, rolls or pitch/yaw) and its rate over the
time-optimal timing, against its limit. Rates are the mean rates between plan steps (finite
differences over the step times), which never exceed the largest rate in between."""
from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from snakeplan.figure_output import new_figure
from snakeplan.limits import MotionLimits, angle_names
from snakeplan.report.joint_series import add_joint_colorbar, plot_joint_series
from snakeplan.plan_view import PlanView


def _rows(view: PlanView) -> list[tuple[str, np.ndarray, float, str]]:
    table = view.timing or {}
    limits = MotionLimits.from_dict(table["limits"])
    first, second = angle_names(table["module"])
    (first_rate, _), (second_rate, _) = limits.angle_limits(table["module"])
    u = view.unit
    return [(f"base feed s [{u}]", view.base_s[:, None], limits.feed_speed, f"{u}/s"),
            (f"{second} [deg]", np.asarray(table[f"{second}_deg"], dtype=float), second_rate, "deg/s"),
            (f"{first} [deg] (unwrapped)", np.asarray(table[f"{first}_deg"], dtype=float), first_rate, "deg/s")]


def make_timed_commands_figure(view: PlanView) -> Figure:
    figure = new_figure(11.0, 8.4, layout="constrained")
    if not view.timing:
        ax = figure.subplots()
        ax.text(0.5, 0.5, "this plan has no timing table", ha="center", va="center")
        ax.set_axis_off()
        return figure
    time = np.asarray(view.timing["time_s"], dtype=float)
    middle = 0.5 * (time[1:] + time[:-1])
    axes = figure.subplots(3, 2, sharex=True)
    for row, (label, values, limit, rate_unit) in zip(axes, _rows(view)):
        rates = np.diff(values, axis=0) / np.diff(time)[:, None]
        plot_joint_series(row[0], time, values, "joint")
        plot_joint_series(row[1], middle, np.abs(rates), "joint")
        row[1].axhline(limit, color="crimson", lw=1.2, ls="--", label=f"limit {limit:g} {rate_unit}")
        row[1].set_ylim(0, 1.15 * limit)
        row[1].legend(loc="upper right", fontsize=8)
        row[0].set_ylabel(label, fontsize=9)
        row[1].set_ylabel(f"|rate| [{rate_unit}]", fontsize=9)
        for ax in row:
            ax.grid(True, lw=0.4, alpha=0.6)
    for ax in axes[-1]:
        ax.set_xlabel("time [s] (time-optimal under the limits)")
    add_joint_colorbar(figure, list(axes.ravel()), view.num_links)
    total = float(view.timing.get("total_time_s", time[-1]))
    figure.suptitle(f"{view.name}: executable commands and their rates ({total:.1f} s, "
                    f"{view.timing['module']}, {view.timing['bend_sign']} bends)")
    return figure
