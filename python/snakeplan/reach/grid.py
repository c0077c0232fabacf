"""Target grids over the tank's surfaces: the floor, the four walls and the ceiling.

Each grid point is the centre of a square cell of side ``spacing`` on a surface; cells are centred
on the surface so no point sits on an edge shared by two surfaces. The surfaces are those of the
workspace (the tank box shrunk by its wall clearance), moved inwards by an optional standoff (a
camera inspecting a wall stands off it). Points inside an obstacle's envelope (the solid grown by
the link radius plus the safety margin) and floor points over the entrance hole are kept but
marked excluded, so maps can show them.
"""
from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from snakeplan.reach.envelope import inside_envelopes
from snakeplan.sizes import MAX_GRID_CELLS, check_count

SURFACES = ("floor", "wall_xmin", "wall_xmax", "wall_ymin", "wall_ymax", "ceiling")
WALLS = ("wall_xmin", "wall_xmax", "wall_ymin", "wall_ymax")
SURFACE_GROUPS = {"floor": ("floor",), "walls": WALLS, "ceiling": ("ceiling",), "all": SURFACES}

# The approach of a target on each surface with ``--approach normal``: the tip travels into the
# surface, against its inward normal.
SURFACE_APPROACH = {"floor": (0.0, 0.0, -1.0), "ceiling": (0.0, 0.0, 1.0), "wall_xmin": (-1.0, 0.0, 0.0),
                    "wall_xmax": (1.0, 0.0, 0.0), "wall_ymin": (0.0, -1.0, 0.0), "wall_ymax": (0.0, 1.0, 0.0)}

EXCLUDED_OBSTACLE = "obstacle"
EXCLUDED_ENTRANCE = "entrance"


@dataclass(frozen=True)
class Surface:
    """A rectangle of the workspace: point(u, v) = origin + u * u_axis + v * v_axis."""

    name: str
    origin: np.ndarray
    u_axis: np.ndarray
    v_axis: np.ndarray
    u_length: float
    v_length: float

    @property
    def area(self) -> float:
        return self.u_length * self.v_length

    def point(self, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        return self.origin + np.outer(u, self.u_axis) + np.outer(v, self.v_axis)


@dataclass(frozen=True)
class TargetGrid:
    """Every cell centre of the chosen surfaces; ``excluded`` is "" for a target, else the reason."""

    spacing: float
    surfaces: tuple[str, ...]
    points: np.ndarray      # (N, 3)
    surface: np.ndarray     # (N,) surface name of each point
    uv: np.ndarray          # (N, 2) coordinates on that surface
    excluded: np.ndarray    # (N,) "", "obstacle" or "entrance"
    surface_area: dict[str, float]

    @property
    def is_target(self) -> np.ndarray:
        return self.excluded == ""

    @property
    def targets(self) -> np.ndarray:
        """The points to plan to, (M, 3), in grid order."""
        return self.points[self.is_target]

    def target_approaches(self) -> list[tuple[float, float, float]]:
        """The normal approach of each target (``targets`` order): into its surface."""
        return [SURFACE_APPROACH[str(name)] for name in self.surface[self.is_target]]


def resolve_surfaces(surface: str | Sequence[str]) -> tuple[str, ...]:
    """"floor", "walls", "ceiling", "all", one surface name or a comma-separated mix, in SURFACES order."""
    names = surface.split(",") if isinstance(surface, str) else list(surface)
    chosen: set[str] = set()
    for name in (n.strip() for n in names):
        if name in SURFACE_GROUPS:
            chosen.update(SURFACE_GROUPS[name])
        elif name in SURFACES:
            chosen.add(name)
        else:
            raise ValueError(f"surface: unknown surface {name!r} (expected one of "
                             f"{', '.join([*SURFACE_GROUPS, *SURFACES[1:5]])})")
    if not chosen:
        raise ValueError("surface: no surface given")
    return tuple(name for name in SURFACES if name in chosen)


def workspace_surfaces(tank: Mapping[str, Any], standoff: float = 0.0) -> dict[str, Surface]:
    """The six surfaces of the tank box shrunk by ``wall_clearance`` and then by ``standoff``."""
    clearance = float(tank.get("wall_clearance", 0.0))
    lo = np.asarray(tank["min"], dtype=float) + clearance
    hi = np.asarray(tank["max"], dtype=float) - clearance
    size = hi - lo
    if np.any(size <= 2 * standoff):
        raise ValueError(f"standoff: {standoff} leaves no room inside the workspace {lo.tolist()} .. {hi.tolist()}")
    ex, ey, ez = np.eye(3)

    def at(axis: int, value: float) -> np.ndarray:
        origin = lo.copy()
        origin[axis] = value
        return origin

    return {
        "floor": Surface("floor", at(2, lo[2] + standoff), ex, ey, size[0], size[1]),
        "wall_xmin": Surface("wall_xmin", at(0, lo[0] + standoff), ey, ez, size[1], size[2]),
        "wall_xmax": Surface("wall_xmax", at(0, hi[0] - standoff), ey, ez, size[1], size[2]),
        "wall_ymin": Surface("wall_ymin", at(1, lo[1] + standoff), ex, ez, size[0], size[2]),
        "wall_ymax": Surface("wall_ymax", at(1, hi[1] - standoff), ex, ez, size[0], size[2]),
        "ceiling": Surface("ceiling", at(2, hi[2] - standoff), ex, ey, size[0], size[1]),
    }


def cell_centres(length: float, spacing: float) -> np.ndarray:
    """Centres of floor(length / spacing) cells (at least one), centred on [0, length]."""
    count = max(1, math.floor(length / spacing + 1e-9))
    return 0.5 * (length - count * spacing) + (np.arange(count) + 0.5) * spacing


def target_grid(scenario: Mapping[str, Any], spacing: float, surface: str | Sequence[str] = "floor",
                standoff: float = 0.0) -> TargetGrid:
    """The grid over ``surface`` of a scenario dict (its "tank", "obstacles", "manipulator" and
    "safety_margin"), with points in obstacle envelopes and over the entrance marked excluded."""
    if isinstance(spacing, bool) or not isinstance(spacing, (int, float)) or not math.isfinite(spacing) \
            or spacing <= 0:
        raise ValueError(f"grid spacing must be a positive number (got {spacing!r})")
    if not math.isfinite(standoff) or standoff < 0:
        raise ValueError(f"standoff must be a non-negative number (got {standoff!r})")
    names = resolve_surfaces(surface)
    tank = scenario["tank"]
    surfaces = workspace_surfaces(tank, standoff)
    cells = sum(max(1.0, math.floor(surfaces[n].u_length / spacing + 1e-9)) *
                max(1.0, math.floor(surfaces[n].v_length / spacing + 1e-9)) for n in names)
    check_count(f"spacing (--grid {spacing:g})", cells, MAX_GRID_CELLS, "grid cells")  # before any array
    points, labels, uvs = [], [], []
    for name in names:
        s = surfaces[name]
        u, v = np.meshgrid(cell_centres(s.u_length, spacing), cell_centres(s.v_length, spacing), indexing="ij")
        u, v = u.ravel(), v.ravel()
        points.append(s.point(u, v))
        uvs.append(np.column_stack([u, v]))
        labels.append(np.full(len(u), name))
    all_points = np.concatenate(points)
    excluded = np.full(len(all_points), "", dtype="<U8")
    inflation = 0.5 * float(scenario["manipulator"]["diameter"]) + float(scenario.get("safety_margin", 0.0))
    excluded[inside_envelopes(all_points, scenario.get("obstacles", []), inflation)] = EXCLUDED_OBSTACLE
    surface_of = np.concatenate(labels)
    entrance = np.asarray(tank.get("entrance", (0.0, 0.0, 0.0)), dtype=float)
    over_hole = (surface_of == "floor") & (
        np.hypot(all_points[:, 0] - entrance[0], all_points[:, 1] - entrance[1])
        < 0.5 * float(tank.get("entrance_diameter", 0.0)))
    excluded[over_hole] = EXCLUDED_ENTRANCE
    return TargetGrid(spacing=float(spacing), surfaces=names, points=all_points, surface=surface_of,
                      uv=np.concatenate(uvs), excluded=excluded,
                      surface_area={name: surfaces[name].area for name in names})
