"""Coverage maps (matplotlib Agg): the tank's surfaces unfolded around the floor like a box net,
each grid cell coloured by the max bending angle of its plan when reached, light grey with a
cross when no path was found within the budget, dark slate when a certificate proved it
unreachable (never planned), hatched over obstacles; obstacles' footprints (real size filled, envelope dashed) and
the entrance drawn on every surface. Drawn from the coverage.json document alone."""
from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import matplotlib
import matplotlib.cm
import numpy as np
from matplotlib.collections import PolyCollection
from matplotlib.colors import Normalize
from matplotlib.patches import Circle, Polygon
from scipy.spatial import ConvexHull, QhullError

from snakeplan.figure_output import new_figure, png_bytes
from snakeplan.figure_style import ENVELOPE_COLOR, HOLE_COLOR, JOINT_CMAP, OBSTACLE_COLOR, TANK_COLOR

UNREACHED_COLOR = "0.82"  # not found within the budget
CERTIFIED_COLOR = "#4a5a6a"  # certified unreachable (reach/certificates.py)
ERROR_COLOR = "tab:red"


class Net:
    """Maps (surface, u, v) to 2D coordinates of the unfolded tank: walls folded out from the
    floor's edges, the ceiling folded over the top of the y-max wall."""

    def __init__(self, tank: Mapping[str, Any]):
        clearance = float(tank.get("wall_clearance", 0.0))
        self.lo = np.asarray(tank["min"], dtype=float) + clearance
        self.hi = np.asarray(tank["max"], dtype=float) - clearance
        self.size = self.hi - self.lo

    def place(self, surface: str, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        lo, hi, size = self.lo, self.hi, self.size
        u, v = np.asarray(u, dtype=float), np.asarray(v, dtype=float)
        layout = {
            "floor": (lo[0] + u, lo[1] + v),
            "wall_ymin": (lo[0] + u, lo[1] - v),
            "wall_ymax": (lo[0] + u, hi[1] + v),
            "wall_xmin": (lo[0] - v, lo[1] + u),
            "wall_xmax": (hi[0] + v, lo[1] + u),
            "ceiling": (lo[0] + u, hi[1] + size[2] + size[1] - v),
        }
        x, y = layout[surface]
        return np.column_stack([x, y])

    def project(self, surface: str, points: np.ndarray) -> np.ndarray:
        """World points seen on a surface: dropped onto its plane, then placed on the net."""
        axes = {"floor": (0, 1), "ceiling": (0, 1), "wall_ymin": (0, 2), "wall_ymax": (0, 2),
                "wall_xmin": (1, 2), "wall_xmax": (1, 2)}[surface]
        return self.place(surface, points[:, axes[0]] - self.lo[axes[0]], points[:, axes[1]] - self.lo[axes[1]])

    def outline(self, surface: str) -> np.ndarray:
        u_len, v_len = {"floor": self.size[[0, 1]], "ceiling": self.size[[0, 1]],
                        "wall_ymin": self.size[[0, 2]], "wall_ymax": self.size[[0, 2]],
                        "wall_xmin": self.size[[1, 2]], "wall_xmax": self.size[[1, 2]]}[surface]
        return self.place(surface, np.array([0, u_len, u_len, 0]), np.array([0, 0, v_len, v_len]))


def _unit_sphere(count: int = 200) -> np.ndarray:
    """Nearly even directions (Fibonacci sphere)."""
    k = np.arange(count) + 0.5
    polar, azimuth = np.arccos(1 - 2 * k / count), np.pi * (1 + 5 ** 0.5) * k
    return np.column_stack([np.cos(azimuth) * np.sin(polar), np.sin(azimuth) * np.sin(polar), np.cos(polar)])


def solid_samples(obstacle: Mapping[str, Any], grow: float = 0.0) -> np.ndarray:
    """Points whose convex hull covers the obstacle grown by ``grow`` (the hull of a mesh is used)."""
    center = np.asarray(obstacle["center"], dtype=float)
    rotation = np.asarray(obstacle.get("rotation") if obstacle.get("rotation") is not None else np.eye(3), dtype=float)
    kind = obstacle["type"]
    sphere = _unit_sphere()
    if kind == "sphere":
        return center + sphere * (float(obstacle["radius"]) + grow)
    if kind == "box":
        corners = np.array(np.meshgrid([-1, 1], [-1, 1], [-1, 1], indexing="ij")).reshape(3, -1).T
        local = corners * np.asarray(obstacle["half_extents"], dtype=float)
    elif kind in ("cylinder", "capsule"):
        half, radius = 0.5 * float(obstacle["length"]), float(obstacle["radius"])
        if kind == "capsule":
            local = np.concatenate([sphere * radius + [0, 0, -half], sphere * radius + [0, 0, half]])
        else:
            angle = np.linspace(0, 2 * np.pi, 48, endpoint=False)
            ring = np.column_stack([radius * np.cos(angle), radius * np.sin(angle), np.zeros_like(angle)])
            local = np.concatenate([ring + [0, 0, -half], ring + [0, 0, half]])
    else:
        local = np.asarray(obstacle["vertices"], dtype=float).reshape(-1, 3)
    world = center + local @ rotation.T
    if grow > 0:
        world = (world[:, None, :] + grow * sphere[None, ::4, :]).reshape(-1, 3)
    return world


def _hull(points: np.ndarray) -> np.ndarray:
    try:
        return points[ConvexHull(points).vertices]
    except (QhullError, ValueError):
        return points


def coverage_map_png(document: Mapping[str, Any]) -> bytes:
    """The coverage map of a coverage.json document, as PNG bytes."""
    return png_bytes(coverage_map_figure(document), bbox_inches="tight")


def coverage_map_figure(document: Mapping[str, Any]):
    """The coverage map of a coverage.json document, as a matplotlib Figure."""
    net = Net(document["tank"])
    spacing = float(document["grid"]["spacing"])
    surfaces = list(document["grid"]["surfaces"])
    shown = ["floor", "wall_xmin", "wall_xmax", "wall_ymin", "wall_ymax"] + (["ceiling"] if "ceiling" in surfaces else [])
    theta_max = float(document["manipulator"]["theta_max_deg"])
    inflation = 0.5 * float(document["manipulator"]["diameter"]) + float(document["safety_margin"])
    corners = np.concatenate([net.outline(name) for name in shown if name in surfaces or name == "floor"])
    extent = corners.max(axis=0) - corners.min(axis=0)
    figure = new_figure(min(16.0, 2.0 + 9.0 * extent[0] / max(extent[1], 1e-9)), 9.0)
    axes = figure.add_subplot(1, 1, 1)
    reached_theta = [p["max_theta_deg"] for p in document["points"] if p["feasible"] and p["max_theta_deg"] is not None]
    low = 5.0 * np.floor(min(reached_theta) / 5.0) if reached_theta else 0.0
    norm = Normalize(vmin=min(low, theta_max - 5.0), vmax=theta_max)
    cmap = matplotlib.colormaps[JOINT_CMAP]
    half = 0.5 * spacing * 0.96
    square = np.array([[-half, -half], [half, -half], [half, half], [-half, half]])

    def cells(rows: list[Mapping[str, Any]]) -> np.ndarray:
        if not rows:
            return np.zeros((0, 2))
        return np.concatenate([net.place(r["surface"], [r["u"]], [r["v"]]) for r in rows])

    points = document["points"]
    reached = [p for p in points if p["feasible"]]
    certified = [p for p in points if p["status"] == "certified"]
    unreached = [p for p in points if not p["feasible"] and p["status"] not in ("error", "certified")]
    errors = [p for p in points if p["status"] == "error"]
    excluded = document.get("excluded", [])
    if reached:
        centres = cells(reached)
        colours = cmap(norm(np.array([p["max_theta_deg"] if p["max_theta_deg"] is not None else np.nan for p in reached])))
        axes.add_collection(PolyCollection(centres[:, None, :] + square[None], facecolors=colours, edgecolors="none",
                                           label="reached"))
    for rows, colour, name in ((unreached, UNREACHED_COLOR, "not_found"), (errors, ERROR_COLOR, "error")):
        if rows:
            centres = cells(rows)
            axes.add_collection(PolyCollection(centres[:, None, :] + square[None], facecolors=colour, edgecolors="none",
                                               label=name))
            axes.plot(centres[:, 0], centres[:, 1], "x", color="0.35", markersize=max(2.0, 40.0 * spacing / extent[0]))
    if certified:
        centres = cells(certified)
        axes.add_collection(PolyCollection(centres[:, None, :] + square[None], facecolors=CERTIFIED_COLOR,
                                           edgecolors="none", label="certified"))
    if excluded:
        by_surface = [{"surface": e["surface"], "u": e["u"], "v": e["v"]} for e in excluded if e["reason"] == "obstacle"]
        if by_surface:
            centres = cells(by_surface)
            axes.add_collection(PolyCollection(centres[:, None, :] + square[None], facecolors="white",
                                               edgecolors="0.6", hatch="////", linewidths=0.3))
    for name in shown:
        if name not in surfaces and name != "floor":
            continue
        for obstacle in document.get("obstacles", []):
            for grow, style in ((inflation, dict(fill=False, edgecolor=ENVELOPE_COLOR, linestyle="--", linewidth=0.6)),
                                (0.0, dict(fill=True, facecolor=OBSTACLE_COLOR, alpha=0.55, edgecolor="none"))):
                outline = _hull(net.project(name, solid_samples(obstacle, grow)))
                axes.add_patch(Polygon(outline, closed=True, **style))
    entrance = document["tank"]["entrance"]
    hole = net.project("floor", np.asarray([entrance], dtype=float))[0]
    axes.add_patch(Circle(hole, 0.5 * float(document["tank"]["entrance_diameter"]), fill=False,
                          edgecolor=HOLE_COLOR, linewidth=1.5))
    mappable = matplotlib.cm.ScalarMappable(norm=norm, cmap=cmap)
    colourbar = figure.colorbar(mappable, ax=axes, shrink=0.8)
    colourbar.set_label("max bending angle of the plan [deg]")
    total = document["summary"]["total"]
    design = document["manipulator"]
    axes.set_title(f"{document.get('scenario', {}).get('name', '')}: {design['num_links']} x "
                   f"{design['link_length']:g} {document.get('units', '')}, theta_max {theta_max:g} deg, "
                   f"grid {spacing:g}: reached {total['reached']} of {total['targets']} targets "
                   f"({100 * total['share_of_surface']:.1f} % of the surface cells), certified unreachable "
                   f"{total.get('certified', 0)}", fontsize=10)
    lo, hi = corners.min(axis=0) - spacing, corners.max(axis=0) + spacing
    axes.set_xlim(lo[0], hi[0])
    axes.set_ylim(lo[1], hi[1])
    axes.set_aspect("equal")
    for name in shown:
        if name in surfaces or name == "floor":
            axes.add_patch(Polygon(net.outline(name), closed=True, fill=False, edgecolor=TANK_COLOR, linewidth=1.6,
                                   zorder=5))
        if name in surfaces and len(surfaces) > 1:
            corners = net.outline(name)
            centre = corners.mean(axis=0) if name != "floor" else corners[3] + [2 * spacing, -2 * spacing]
            axes.text(centre[0], centre[1], name.replace("_", " "), ha="center", va="center", fontsize=9, zorder=6,
                      rotation=90 if name in ("wall_xmin", "wall_xmax") else 0,
                      bbox=dict(facecolor="white", alpha=0.75, edgecolor="none", pad=1.5))
    unfolded = any(name in surfaces for name in shown if name != "floor")
    unit = document.get("units") or "length units"
    axes.set_xlabel(f"x [{unit}]; the walls unfolded outwards from the floor's edges" if unfolded else f"x [{unit}]")
    axes.set_ylabel(f"y [{unit}]")
    handles = [Polygon(square, facecolor=cmap(0.75), label="reached (colour: max bend)"),
               Polygon(square, facecolor=UNREACHED_COLOR, label="not found within the budget"),
               Polygon(square, facecolor=CERTIFIED_COLOR, label="certified unreachable"),
               Polygon(square, facecolor="white", edgecolor="0.6", hatch="////", label="inside an obstacle envelope"),
               Polygon(square, facecolor=OBSTACLE_COLOR, alpha=0.55, label="obstacle (footprint)"),
               Polygon(square, fill=False, edgecolor=ENVELOPE_COLOR, linestyle="--", label="envelope"),
               Circle((0, 0), 1, fill=False, edgecolor=HOLE_COLOR, label="entrance")]
    if errors:
        handles.insert(3, Polygon(square, facecolor=ERROR_COLOR, label="planner error"))
    axes.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.07), ncol=(len(handles) + 1) // 2,
                fontsize=8, frameon=False)
    return figure
