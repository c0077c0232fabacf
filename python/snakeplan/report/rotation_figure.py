"""Fig. 9 / 14 / 17 of the paper: the rotation angles over time — the relative roll each
module executes and the inertial azimuth of each link (Eq. 7)."""
from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from snakeplan.figure_output import new_figure
from snakeplan.report.joint_series import add_joint_colorbar, break_wraps, plot_joint_series
from snakeplan.plan_view import PlanView


def vertical_links_masked(view: PlanView) -> np.ndarray:
    """Azimuths with NaN where link i+1 is (nearly) vertical and its azimuth undefined."""
    links = np.diff(view.joints, axis=1)  # (T, n, 3)
    horizontal = np.hypot(links[..., 0], links[..., 1])
    return np.where(horizontal > 1e-6 * view.link_length, view.phi_azimuth_deg, np.nan)


def _fit_angle_limits(ax, values: np.ndarray) -> None:
    """The data's own range with some room; the full circle in 90° steps once it spans most of it."""
    finite = values[np.isfinite(values)]
    low, high = (float(finite.min()), float(finite.max())) if finite.size else (-10.0, 10.0)
    if high - low > 200:
        ax.set_ylim(-190, 190)
        ax.set_yticks(np.arange(-180, 181, 90))
        return
    pad = max(5.0, 0.1 * (high - low))
    ax.set_ylim(max(-190.0, low - pad), min(190.0, high + pad))


def make_rotation_figure(view: PlanView) -> Figure:
    figure = new_figure(11.0, 6.4, layout="constrained")
    axes = figure.subplots(2, 1, sharex=True)
    series = (("relative roll φ (module command) [deg]", view.phi_relative_deg, "phi-relative"),
              ("azimuth of link i+1, Eq. 7 [deg]\n(not drawn while the link is vertical)",
               vertical_links_masked(view), "phi-azimuth"))
    for ax, (label, values, prefix) in zip(axes, series):
        plot_joint_series(ax, view.times, break_wraps(values), prefix)
        ax.set_ylabel(label, fontsize=9)
        _fit_angle_limits(ax, values)
        ax.grid(True, lw=0.4, alpha=0.6)
    axes[-1].set_xlabel("time [s]")
    add_joint_colorbar(figure, list(axes), view.num_links)
    figure.suptitle(f"{view.name}: rotation angles")
    return figure
