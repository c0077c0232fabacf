"""Drawing the tank scene on a 3D axes: tank, entrance hole, obstacles (body and envelope),
targets, guide path and arm poses. Only the part of the rail just below the floor is shown,
so the scale stays that of the tank."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection

from snakeplan.geometry import bezier_points
from snakeplan import figure_style as style
from snakeplan.report import approach_arrows
from snakeplan.report.obstacle_meshes import world_polygons
from snakeplan.plan_view import PlanView


OBSTACLE_LABEL = "obstacle (real size)"

# Drawing order (setup_axes turns matplotlib's per-artist depth sorting off): the arm and the
# path stay visible through a dense obstacle field, and bodies show through their envelopes.
Z_TANK, Z_BODY, Z_ENVELOPE, Z_HOLE, Z_PATH, Z_ARM, Z_JOINT, Z_MARK = range(1, 9)


@dataclass(frozen=True)
class SceneBox:
    """The drawn volume: the tank plus a strip below the floor where the rail comes in."""
    lower: np.ndarray
    upper: np.ndarray

    @property
    def extent(self) -> np.ndarray:
        return self.upper - self.lower


def scene_box(view: PlanView, below_floor_fraction: float = 0.2) -> SceneBox:
    lower = view.tank_min.astype(float).copy()
    upper = view.tank_max.astype(float).copy()
    lower[2] -= below_floor_fraction * (upper[2] - lower[2])
    return SceneBox(lower, upper)


def clip_segments(points: np.ndarray, z_min: float) -> np.ndarray:
    """Segments (k, 2, 3) of the polyline ``points`` cut at the plane z = z_min (kept above)."""
    a, b = points[:-1], points[1:]
    keep = (a[:, 2] >= z_min) | (b[:, 2] >= z_min)
    a, b = a[keep].copy(), b[keep].copy()
    for start, end in ((a, b), (b, a)):
        low = start[:, 2] < z_min
        if np.any(low):
            t = (z_min - start[low, 2]) / (end[low, 2] - start[low, 2])
            start[low] = start[low] + t[:, None] * (end[low] - start[low])
    return np.stack([a, b], axis=1) if len(a) else np.zeros((0, 2, 3))


def setup_axes(ax, box: SceneBox, unit: str, zoom: float = 1.0) -> None:
    """Equal scale on all three axes: limits are the scene box and the box aspect its size."""
    ax.set_xlim(box.lower[0], box.upper[0])
    ax.set_ylim(box.lower[1], box.upper[1])
    ax.set_zlim(box.lower[2], box.upper[2])
    ax.set_box_aspect(tuple(box.extent), zoom=zoom)
    ax.set_zticks(np.arange(np.ceil(box.lower[2] / 10) * 10, box.upper[2] + 1e-9, 10))
    ax.set_xlabel(f"x [{unit}]", labelpad=6)
    ax.set_ylabel(f"y [{unit}]", labelpad=6)
    ax.set_zlabel(f"z [{unit}]", labelpad=2)
    ax.tick_params(labelsize=7, pad=1)
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.pane.set_alpha(0.04)
    ax.computed_zorder = False


def tank_edges(view: PlanView) -> np.ndarray:
    """The 12 edges of the tank box, (12, 2, 3) (the static and the interactive 3D views)."""
    lo, hi = view.tank_min, view.tank_max
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    return np.array([corners[[i, j]] for i in range(8) for j in range(i + 1, 8) if bin(i ^ j).count("1") == 1])


def hole_outline(view: PlanView, count: int) -> np.ndarray:
    """``count`` points (closed) round the entrance hole's rim, (count, 3)."""
    angle = np.linspace(0, 2 * np.pi, count)
    radius = view.entrance_diameter / 2
    return np.column_stack([view.entrance[0] + radius * np.cos(angle), view.entrance[1] + radius * np.sin(angle),
                            np.full_like(angle, view.entrance[2])])


def draw_tank(ax, view: PlanView) -> None:
    ax.add_collection3d(Line3DCollection(list(tank_edges(view)), colors=style.TANK_COLOR,
                                         linewidths=0.9, label="tank", zorder=Z_TANK), autolim=False)
    hole = hole_outline(view, 60)
    ax.plot(hole[:, 0], hole[:, 1], hole[:, 2], color=style.HOLE_COLOR, lw=1.6, zorder=Z_HOLE,
            label=f"entrance hole (⌀ {view.entrance_diameter:g} {view.unit})")


POLYGON_BUDGET = 20000  # per 3D view: beyond it matplotlib's depth sorting takes seconds
SOLID_OBSTACLE_LIMIT = 1500  # more obstacles than this are drawn as centre dots in 3D


def mesh_resolution(count: int, finest: int = 12) -> int:
    """Facets around a sphere so that ``count`` bodies and envelopes stay within the budget."""
    return int(np.clip(np.sqrt(POLYGON_BUDGET / max(1, 2 * count)), 4, finest))


def draw_obstacles(ax, view: PlanView, resolution: int = 12, envelopes: bool = True) -> None:
    """Bodies shaded at real size and translucent envelopes; coarser facets for many
    obstacles, and only centre dots past SOLID_OBSTACLE_LIMIT."""
    if len(view.obstacles) > SOLID_OBSTACLE_LIMIT:
        centres = np.array([o.center for o in view.obstacles])
        ax.scatter(centres[:, 0], centres[:, 1], centres[:, 2], s=2, color=style.OBSTACLE_COLOR, depthshade=False,
                   zorder=Z_BODY, label=f"obstacle centres ({len(view.obstacles)})")
        return
    resolution = min(resolution, mesh_resolution(len(view.obstacles)))
    bodies, shells = [], []
    for obstacle in view.obstacles:
        bodies += world_polygons(obstacle, 0.0, resolution)
        if envelopes:
            shells += world_polygons(obstacle, view.envelope_inflation, resolution)
    if shells:
        meshes = any(o.type == "mesh" for o in view.obstacles)
        label = f"envelope (+ d/2 + margin = {view.envelope_inflation:g} {view.unit})" + \
            (", not drawn for meshes" if meshes else "")
        envelope = Poly3DCollection(shells, facecolors=style.ENVELOPE_COLOR, edgecolors="none",
                                    alpha=style.ENVELOPE_ALPHA, label=label, zorder=Z_ENVELOPE)
        ax.add_collection3d(envelope, autolim=False)
    if bodies:
        solid = Poly3DCollection(bodies, facecolors=style.OBSTACLE_COLOR, edgecolors=style.OBSTACLE_COLOR,
                                 linewidths=0.0, alpha=0.95, shade=True, label=OBSTACLE_LABEL, zorder=Z_BODY)
        ax.add_collection3d(solid, autolim=False)


def draw_targets(ax, view: PlanView) -> None:
    """The targets numbered in visiting order, and their approach arrows."""
    if len(view.targets):
        t = view.targets
        ax.scatter(t[:, 0], t[:, 1], t[:, 2], marker="*", s=180, color=style.TARGET_COLOR,
                   edgecolors="k", linewidths=0.5, depthshade=False, zorder=Z_MARK, label="target")
        if len(t) > 1:
            for k, point in enumerate(t):
                ax.text(point[0], point[1], point[2], f" {k + 1}", fontsize=9, zorder=Z_MARK, gid="target-number")
    found = approach_arrows.arrows(view.targets, view.approaches,
                                   approach_arrows.arrow_length(view.tank_min, view.tank_max, view.link_length))
    if found:
        tails = np.array([a.tail for a in found])
        shafts = np.array([a.head - a.tail for a in found])
        quiver = ax.quiver(tails[:, 0], tails[:, 1], tails[:, 2], shafts[:, 0], shafts[:, 1], shafts[:, 2],
                           color=approach_arrows.ARROW_COLOR, linewidths=1.4, arrow_length_ratio=0.3,
                           label=approach_arrows.ARROW_LABEL, zorder=Z_MARK)
        quiver.set_gid("approach-arrows")


def curve_points(segments: list[np.ndarray]) -> np.ndarray:
    t = np.linspace(0.0, 1.0, 80)
    return np.concatenate([bezier_points(seg, t) for seg in segments])


def clip_polyline(points: np.ndarray, z_min: float) -> np.ndarray:
    """The polyline cut at z = z_min as ONE line (NaN rows where it leaves and re-enters), so a
    dash pattern runs along the whole curve instead of restarting on every short segment."""
    segments = clip_segments(points, z_min)
    if not len(segments):
        return np.zeros((0, 3))
    rows = [segments[0, 0]]
    for a, b in segments:
        if not np.array_equal(a, rows[-1]):
            rows += [np.full(3, np.nan), a]
        rows.append(b)
    return np.asarray(rows)


def draw_paths(ax, view: PlanView, box: SceneBox, initial: bool = True) -> None:
    """The guide path (rail and curve), drawn thin over the arm so it stays visible, and, when
    asked and present, the initial path (one dashed line)."""
    if initial and view.initial_segments:
        line = clip_polyline(curve_points(view.initial_segments), box.lower[2])
        ax.plot(line[:, 0], line[:, 1], line[:, 2], color=style.INITIAL_PATH_COLOR, lw=1.2, ls="--",
                label="initial path", zorder=Z_PATH, gid="initial-path")
    line = clip_polyline(view.path_points, box.lower[2])
    ax.plot(line[:, 0], line[:, 1], line[:, 2], color=style.PATH_COLOR, lw=1.3, label="guide path",
            zorder=Z_MARK, gid="guide-path")


def arm_artists(ax, color, label: str, linewidth: float = 3.0, joint_color=None):
    """An empty arm (links as one thick line, joints as dots, the tip as a larger dot) to be
    filled by ``set_arm``."""
    links = Line3DCollection([], colors=color, linewidths=linewidth, label=label, capstyle="round", zorder=Z_ARM)
    ax.add_collection3d(links, autolim=False)
    joint_color = color if joint_color is None else joint_color
    (dots,) = ax.plot([], [], [], linestyle="none", marker="o", markersize=3.5, color=joint_color,
                      markeredgecolor="k", markeredgewidth=0.4, zorder=Z_JOINT)
    (tip,) = ax.plot([], [], [], linestyle="none", marker="o", markersize=6.5, color=color,
                     markeredgecolor="k", markeredgewidth=0.8, zorder=Z_JOINT)
    return links, dots, tip


def set_arm(artists, joints: np.ndarray, z_min: float) -> None:
    links, dots, tip = artists
    links.set_segments(clip_segments(joints, z_min))
    shown = joints[joints[:, 2] >= z_min]
    dots.set_data_3d(shown[:, 0], shown[:, 1], shown[:, 2])
    end = joints[-1:] if joints[-1, 2] >= z_min else joints[:0]
    tip.set_data_3d(end[:, 0], end[:, 1], end[:, 2])


def instant_color(instant) -> str:
    """The arm's colour at a critical instant; targets take turns in a small palette."""
    if instant.kind == "target":
        return style.TARGET_ARM_COLORS[instant.target % len(style.TARGET_ARM_COLORS)]
    return style.CRITICAL_COLORS[instant.kind]


def draw_critical_marks(ax, instants) -> None:
    """✕ at the joint of the largest bend, at the dense re-check's instant."""
    for instant in instants:
        if instant.kind == "max-theta" and instant.joint is not None:
            point = instant.joints[instant.joint]
            ax.scatter([point[0]], [point[1]], [point[2]], marker="X", s=110, color="k", edgecolors="w",
                       linewidths=0.8, depthshade=False, zorder=Z_MARK, label=f"{instant.label}",
                       gid="max-theta-mark")
