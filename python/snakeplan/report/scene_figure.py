"""Fig. 8 / 13 of the paper: the tank, obstacles, targets, path and the arm at several
instants, seen from several perspectives at equal scale."""
from __future__ import annotations

import textwrap
from dataclasses import dataclass

import numpy as np
from matplotlib import colormaps
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from snakeplan import figure_style as style
from snakeplan.report import projection2d, scene3d
from snakeplan.figure_output import new_figure
from snakeplan.plan_view import PlanView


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


def arm_colors(count: int) -> np.ndarray:
    return colormaps[style.ARM_INSTANT_CMAP](np.linspace(0.05, 0.8, count))


def draw_scene(ax, view: PlanView, perspective: Perspective, steps: np.ndarray, colors) -> None:
    box = scene3d.scene_box(view)
    scene3d.setup_axes(ax, box, view.unit, perspective.zoom)
    scene3d.draw_tank(ax, view)
    scene3d.draw_obstacles(ax, view)
    scene3d.draw_paths(ax, view, box)
    # the poses overlap along the path (follow-the-leader): draw the latest first so each
    # earlier, shorter pose stays visible on top of it, its tip marking its progress
    for step, color in reversed(list(zip(steps, colors))):
        artists = scene3d.arm_artists(ax, color, f"arm at t = {view.times[step]:g} s (step {step})")
        scene3d.set_arm(artists, view.joints[step], box.lower[2])
    scene3d.draw_targets(ax, view)
    scene3d.draw_worst_bend(ax, view)
    ax.view_init(elev=perspective.elev, azim=perspective.azim)
    ax.set_title(perspective.title, fontsize=10, pad=0)


def _legend(figure: Figure, ax, view: PlanView) -> None:
    handles, labels = ax.get_legend_handles_labels()
    arms = [k for k, label in enumerate(labels) if label.startswith("arm")]
    others = [k for k in range(len(labels)) if k not in arms]
    order = others + arms[::-1]  # arms in time order
    handles = [Patch(facecolor=style.OBSTACLE_COLOR) if label == scene3d.OBSTACLE_LABEL else handle
               for handle, label in zip(handles, labels)]  # the shaded collection's own swatch is dark
    handles, labels = [handles[k] for k in order], [labels[k] for k in order]
    closest = view.closest_obstacle()
    if closest is not None:
        clearance = view.metrics.get("min_clearance")
        text = f"{clearance:.3g} {view.unit}" if isinstance(clearance, (int, float)) else "?"
        handles.append(Line2D([], [], color=style.CLOSEST_COLOR, lw=1.6))
        labels.append(f"closest envelope: #{closest.id} ({text})")
    figure.legend(handles, labels, loc="upper left",
                  bbox_to_anchor=(0.755, 0.92), fontsize=9, frameon=False)


def make_scene_figure(view: PlanView, instants: int = 5) -> Figure:
    """Two 3D perspectives (top row) and the three orthographic projections (bottom row),
    all at equal scale in x, y and z."""
    steps = scene3d.instant_steps(view, instants)
    colors = arm_colors(len(steps))
    box = scene3d.scene_box(view)
    reason = str(view.metrics.get("reason") or "")
    verdict = "feasible" if view.feasible else "INFEASIBLE"
    reason_lines = textwrap.wrap(reason, 170) if not view.feasible else []
    figure = new_figure(14.5, 10.0)
    top = 0.94 - 0.022 * len(reason_lines)
    grid = figure.add_gridspec(2, 2, left=0.05, right=0.75, bottom=0.05, top=top, wspace=0.08, hspace=0.04,
                               height_ratios=(1.2, 1.0))
    axes3d = [figure.add_subplot(grid[0, k], projection="3d") for k in range(2)]
    for ax, perspective in zip(axes3d, PERSPECTIVES):
        draw_scene(ax, view, perspective, steps, colors)
    right = grid[1, 1].subgridspec(2, 1, hspace=0.45)
    for cell, projection in ((grid[1, 0], projection2d.TOP), (right[0], projection2d.FRONT),
                             (right[1], projection2d.SIDE)):
        projection2d.draw_projection(figure.add_subplot(cell), view, projection, box, steps, colors)
    _legend(figure, axes3d[0], view)
    targets = len(view.targets)
    figure.suptitle(f"{view.name}: {view.num_links} × {view.link_length:g} {view.unit} arm, "
                    f"{len(view.obstacles)} obstacles, {targets} target{'s' if targets != 1 else ''} — {verdict}",
                    fontsize=12, y=0.985)
    if reason_lines:
        figure.text(0.5, 0.955, "\n".join(reason_lines), ha="center", va="top", fontsize=10,
                    color=style.LIMIT_COLOR, gid="infeasible-reason")
    return figure
