"""Fig. 8 / 13 of the paper: the tank, obstacles, targets, path and the arm at its critical
instants (largest bend, smallest clearance, each target reached, as found by the dense
re-check), seen from several perspectives at equal scale."""
from __future__ import annotations

import textwrap
from dataclasses import dataclass

from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from snakeplan import figure_style as style
from snakeplan.figure_output import new_figure
from snakeplan.plan_view import PlanView
from snakeplan.report import projection2d, scene3d
from snakeplan.report.critical_instants import CriticalInstant, critical_instants


@dataclass(frozen=True)
class Perspective:
    title: str
    elev: float
    azim: float
    zoom: float = 1.0


PERSPECTIVES = (
    Perspective("3D view", 24, -128),
    Perspective("3D view from the far corner", 30, 52),
)


def draw_scene(ax, view: PlanView, perspective: Perspective, instants: list[CriticalInstant]) -> None:
    box = scene3d.scene_box(view)
    scene3d.setup_axes(ax, box, view.unit, perspective.zoom)
    scene3d.draw_tank(ax, view)
    scene3d.draw_obstacles(ax, view)
    # the poses overlap along the path (follow-the-leader): the first instant is drawn last,
    # so it stays on top
    for instant in reversed(instants):
        artists = scene3d.arm_artists(ax, scene3d.instant_color(instant), f"arm at {instant.short}")
        scene3d.set_arm(artists, instant.joints, box.lower[2])
    scene3d.draw_paths(ax, view, box)
    scene3d.draw_targets(ax, view)
    scene3d.draw_critical_marks(ax, instants)
    ax.view_init(elev=perspective.elev, azim=perspective.azim)
    ax.set_title(perspective.title, fontsize=10, pad=0)


def _legend(figure: Figure, ax, view: PlanView) -> None:
    handles, labels = ax.get_legend_handles_labels()
    arms = [k for k, label in enumerate(labels) if label.startswith("arm")]
    others = [k for k in range(len(labels)) if k not in arms]
    order = others + arms[::-1]  # arms in the order of the instants
    handles = [Patch(facecolor=style.OBSTACLE_COLOR) if label == scene3d.OBSTACLE_LABEL else handle
               for handle, label in zip(handles, labels)]  # the shaded collection's own swatch is dark
    handles, labels = [handles[k] for k in order], [labels[k] for k in order]
    closest = view.closest_obstacle()
    if closest is not None:
        handles.append(Line2D([], [], color=style.CLOSEST_COLOR, lw=1.6))
        clearance = view.metrics.get("min_clearance")
        text = f"{clearance:.3g} {view.unit}" if isinstance(clearance, (int, float)) else "?"
        labels.append(f"closest envelope: #{closest.id} ({text})")
    figure.legend(handles, labels, loc="upper left", bbox_to_anchor=(0.735, 0.93), fontsize=9, frameon=False)


def make_scene_figure(view: PlanView) -> Figure:
    """Two 3D perspectives (top row, the legend at their right) and the three orthographic
    projections (bottom row, across the whole width), all at equal scale in x, y and z."""
    instants = critical_instants(view)
    box = scene3d.scene_box(view)
    reason = str(view.metrics.get("reason") or "")
    verdict = "feasible" if view.feasible else "INFEASIBLE"
    reason_lines = textwrap.wrap(reason, 170) if not view.feasible else []
    figure = new_figure(14.5, 10.0)
    top = 0.94 - 0.022 * len(reason_lines)
    upper = figure.add_gridspec(1, 2, left=0.045, right=0.70, bottom=0.50, top=top, wspace=0.22)
    axes3d = [figure.add_subplot(upper[0, k], projection="3d") for k in range(2)]
    for ax, perspective in zip(axes3d, PERSPECTIVES):
        draw_scene(ax, view, perspective, instants)
    lower = figure.add_gridspec(1, 2, left=0.05, right=0.98, bottom=0.05, top=0.46, wspace=0.12,
                                width_ratios=(1.0, 1.05))
    right = lower[0, 1].subgridspec(2, 1, hspace=0.45)
    for cell, projection in ((lower[0, 0], projection2d.TOP), (right[0], projection2d.FRONT),
                             (right[1], projection2d.SIDE)):
        projection2d.draw_projection(figure.add_subplot(cell), view, projection, box, instants)
    _legend(figure, axes3d[0], view)
    targets = len(view.targets)
    figure.suptitle(f"{view.name}: {view.num_links} × {view.link_length:g} {view.unit} arm, "
                    f"{len(view.obstacles)} obstacles, {targets} target{'s' if targets != 1 else ''} — {verdict}",
                    fontsize=12, y=0.985)
    if reason_lines:
        figure.text(0.5, 0.955, "\n".join(reason_lines), ha="center", va="top", fontsize=10,
                    color=style.LIMIT_COLOR, gid="infeasible-reason")
    return figure
