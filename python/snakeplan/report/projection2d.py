"""Orthographic views (top, front, side) of the tank scene on 2D axes at equal scale:
spheres as exact circles, other obstacles as their projected faces."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from matplotlib.collections import LineCollection, PatchCollection, PolyCollection
from matplotlib.patches import Circle, Rectangle

from snakeplan.geometry import bezier_points
from snakeplan import figure_style as style
from snakeplan.report import approach_arrows
from snakeplan.report.obstacle_meshes import world_polygons
from snakeplan.plan_view import PlanView
from snakeplan.report.scene3d import SceneBox, clip_polyline, clip_segments, instant_color


@dataclass(frozen=True)
class Projection:
    title: str
    axes: tuple[int, int]  # world axes shown horizontally and vertically

    @property
    def names(self) -> tuple[str, str]:
        return "xyz"[self.axes[0]], "xyz"[self.axes[1]]


TOP = Projection("top view (x–y)", (0, 1))
FRONT = Projection("front view (x–z)", (0, 2))
SIDE = Projection("side view (y–z)", (1, 2))


def _obstacle_patches(view: PlanView, projection: Projection):
    i, j = projection.axes
    inflation = view.envelope_inflation
    bodies, shells, circles, rings = [], [], [], []
    for obstacle in view.obstacles:
        if obstacle.type == "sphere":
            centre = obstacle.center[[i, j]]
            circles.append(Circle(centre, obstacle.radius))
            rings.append(Circle(centre, obstacle.radius + inflation))
            continue
        bodies += [poly[:, [i, j]] for poly in world_polygons(obstacle, 0.0, 16)]
        shells += [poly[:, [i, j]] for poly in world_polygons(obstacle, inflation, 16)]
    return bodies, shells, circles, rings


def _draw_tank(ax, view: PlanView, i: int, j: int) -> None:
    lo, hi = view.tank_min, view.tank_max
    ax.add_patch(Rectangle((lo[i], lo[j]), hi[i] - lo[i], hi[j] - lo[j], fill=False, edgecolor=style.TANK_COLOR,
                           linewidth=1.0))
    radius = view.entrance_diameter / 2
    centre = view.entrance[[i, j]]
    if j == 2:  # seen from the side the hole is a gap in the floor line
        ax.plot([centre[0] - radius, centre[0] + radius], [centre[1]] * 2, color=style.HOLE_COLOR, lw=3,
                solid_capstyle="butt")
    else:
        ax.add_patch(Circle(centre, radius, fill=False, edgecolor=style.HOLE_COLOR, linewidth=1.6))


def _draw_obstacles(ax, view: PlanView, projection: Projection) -> None:
    bodies, shells, circles, rings = _obstacle_patches(view, projection)
    ax.add_collection(PatchCollection(rings, facecolor=style.ENVELOPE_COLOR, edgecolor="none",
                                      alpha=style.ENVELOPE_ALPHA), autolim=False)
    ax.add_collection(PolyCollection(shells, facecolors=style.ENVELOPE_COLOR, edgecolors="none",
                                     alpha=style.ENVELOPE_ALPHA / 3), autolim=False)
    ax.add_collection(PatchCollection(circles, facecolor=style.OBSTACLE_COLOR, edgecolor="none"), autolim=False)
    ax.add_collection(PolyCollection(bodies, facecolors=style.OBSTACLE_COLOR, edgecolors="none", alpha=0.5),
                      autolim=False)


def _draw_closest(ax, view: PlanView, i: int, j: int) -> None:
    """Outlines the envelope of the obstacle where the smallest clearance occurs."""
    closest = view.closest_obstacle()
    if closest is None:
        return
    inflation = view.envelope_inflation
    if closest.type == "sphere":
        ax.add_patch(Circle(closest.center[[i, j]], closest.radius + inflation, fill=False,
                            edgecolor=style.CLOSEST_COLOR, linewidth=1.6, zorder=4))
        return
    outline = [poly[:, [i, j]] for poly in world_polygons(closest, inflation, 16)]
    ax.add_collection(PolyCollection(outline, facecolors="none", edgecolors=style.CLOSEST_COLOR, linewidths=0.6,
                                     zorder=4), autolim=False)


def _draw_paths_and_arms(ax, view: PlanView, i: int, j: int, z_min: float, arms) -> None:
    """The paths and the arm poses ``arms`` ((joints, colour) pairs, drawn in reverse order so
    the first stays on top); the guide path thin over the arms, so it stays visible."""
    if view.initial_segments:
        t = np.linspace(0.0, 1.0, 80)
        initial = clip_polyline(np.concatenate([bezier_points(seg, t) for seg in view.initial_segments]), z_min)
        ax.plot(initial[:, i], initial[:, j], color=style.INITIAL_PATH_COLOR, lw=1.1, ls="--", gid="initial-path")
    for joints, color in reversed(list(arms)):
        ax.add_collection(LineCollection(clip_segments(joints, z_min)[:, :, [i, j]], colors=[color],
                                         linewidths=3.0, capstyle="round"), autolim=False)
        shown = joints[joints[:, 2] >= z_min]
        ax.plot(shown[:, i], shown[:, j], "o", ms=3.5, color=color, mec="k", mew=0.4)
        if joints[-1, 2] >= z_min:
            ax.plot(joints[-1, i], joints[-1, j], "o", ms=6.5, color=color, mec="k", mew=0.8)
    path = clip_polyline(view.path_points, z_min)
    ax.plot(path[:, i], path[:, j], color=style.PATH_COLOR, lw=1.3, zorder=5, gid="guide-path")


def draw_projection(ax, view: PlanView, projection: Projection, box: SceneBox, instants) -> None:
    """One orthographic view at equal scale: the tank, obstacles and envelopes, the closest
    envelope outlined, the paths, the arm at the critical ``instants``, the ✕ at the joint of
    the (dense-checked) largest bend and the targets."""
    i, j = projection.axes
    _draw_tank(ax, view, i, j)
    _draw_obstacles(ax, view, projection)
    _draw_closest(ax, view, i, j)
    _draw_paths_and_arms(ax, view, i, j, box.lower[2],
                         [(instant.joints, instant_color(instant)) for instant in instants])
    for instant in instants:
        if instant.kind == "max-theta" and instant.joint is not None:
            worst = instant.joints[instant.joint]
            ax.plot(worst[i], worst[j], "X", ms=10, color="k", mec="w", mew=0.8, zorder=6, gid="max-theta-mark")
    if len(view.targets):
        ax.plot(view.targets[:, i], view.targets[:, j], "*", ms=14, color=style.TARGET_COLOR, mec="k", mew=0.5,
                zorder=6)
        if len(view.targets) > 1:
            for k, point in enumerate(view.targets):
                ax.annotate(str(k + 1), (point[i], point[j]), textcoords="offset points", xytext=(5, 5), fontsize=8,
                            zorder=7, gid="target-number")
    for arrow in approach_arrows.arrows(view.targets, view.approaches,
                                        approach_arrows.arrow_length(view.tank_min, view.tank_max, view.link_length)):
        ax.annotate("", xy=(arrow.head[i], arrow.head[j]), xytext=(arrow.tail[i], arrow.tail[j]), zorder=7,
                    arrowprops={"arrowstyle": "->", "color": approach_arrows.ARROW_COLOR, "lw": 1.2},
                    gid="approach-arrow")
    ax.set_xlim(box.lower[i], box.upper[i])
    ax.set_ylim(box.lower[j], box.upper[j])
    ax.set_aspect("equal")
    horizontal, vertical = projection.names
    ax.set_xlabel(f"{horizontal} [{view.unit}]")
    ax.set_ylabel(f"{vertical} [{view.unit}]")
    ax.set_title(projection.title, fontsize=10)
    ax.tick_params(labelsize=8)
    ax.grid(True, linewidth=0.4, alpha=0.5)
