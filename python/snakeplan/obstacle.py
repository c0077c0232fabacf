"""Obstacles: the one Python form (``Obstacle``), its plan.json dict and its C++ object.

The world position of a local point p is ``center + rotation @ p``; ``length`` is the full
length along the local z axis (cylinder, capsule's straight part); mesh ``vertices`` are local
(already scaled). Building one validates it in the engine (ValueError naming the field), unless
``check=False`` (a plan.json read by the independent numpy checks, taken as it is).
"""
from __future__ import annotations

from dataclasses import InitVar, dataclass, field, fields
from typing import Any, Mapping, Optional, Sequence, Union

import numpy as np
from numpy.typing import ArrayLike

from snakeplan import _core
from snakeplan.engine_defaults import SAFETY_MARGIN

KINDS: tuple[str, ...] = tuple(_core.OBSTACLE_TYPES)  # the engine's name table
_IDENTITY = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))


def _triple(values: ArrayLike) -> tuple[float, float, float]:
    return tuple(float(v) for v in np.asarray(values, float).reshape(3))  # type: ignore[return-value]


def _matrix(values: Optional[ArrayLike]) -> tuple[tuple[float, ...], ...]:
    return _IDENTITY if values is None else tuple(_triple(row) for row in np.asarray(values, float).reshape(3, 3))


@dataclass(frozen=True)
class Obstacle:
    """One obstacle of type sphere, box, cylinder, capsule or mesh."""

    id: int
    type: str
    center: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rotation: tuple[tuple[float, ...], ...] = _IDENTITY
    radius: float = 0.0
    half_extents: tuple[float, float, float] = (0.0, 0.0, 0.0)
    length: float = 0.0
    vertices: Optional[np.ndarray] = field(default=None, compare=False, repr=False)
    triangles: Optional[np.ndarray] = field(default=None, compare=False, repr=False)
    source: str = ""
    check: InitVar[bool] = True

    def __post_init__(self, check: bool) -> None:
        if self.type not in KINDS:
            raise ValueError(f"obstacle {self.id}: type must be sphere, box, cylinder, capsule or mesh (got {self.type!r})")
        object.__setattr__(self, "center", _triple(self.center))
        object.__setattr__(self, "rotation", _matrix(self.rotation))
        object.__setattr__(self, "half_extents", _triple(self.half_extents))
        if self.vertices is not None:
            object.__setattr__(self, "vertices", np.asarray(self.vertices, float).reshape(-1, 3))
        if self.triangles is not None:
            object.__setattr__(self, "triangles", np.asarray(self.triangles, np.int64).reshape(-1, 3))
        if check:
            self.to_core()  # validates in the engine

    @classmethod
    def sphere(cls, id: int, center: ArrayLike, radius: float) -> "Obstacle":
        return cls(int(id), "sphere", center, radius=float(radius))

    @classmethod
    def box(cls, id: int, center: ArrayLike, half_extents: ArrayLike, rotation: Optional[ArrayLike] = None) -> "Obstacle":
        return cls(int(id), "box", center, rotation, half_extents=half_extents)

    @classmethod
    def cylinder(cls, id: int, center: ArrayLike, radius: float, length: float,
                 rotation: Optional[ArrayLike] = None) -> "Obstacle":
        return cls(int(id), "cylinder", center, rotation, radius=float(radius), length=float(length))

    @classmethod
    def capsule(cls, id: int, center: ArrayLike, radius: float, length: float,
                rotation: Optional[ArrayLike] = None) -> "Obstacle":
        return cls(int(id), "capsule", center, rotation, radius=float(radius), length=float(length))

    @classmethod
    def mesh(cls, id: int, vertices: ArrayLike, triangles: Sequence[Sequence[int]], center: ArrayLike = (0.0, 0.0, 0.0),
             rotation: Optional[ArrayLike] = None, source: str = "") -> "Obstacle":
        return cls(int(id), "mesh", center, rotation, vertices=vertices, triangles=triangles, source=source)

    def to_core(self) -> _core.Obstacle:
        center, rotation = np.asarray(self.center, float), np.asarray(self.rotation, float)
        if self.type == "sphere":
            return _core.Obstacle.sphere(self.id, center, self.radius)
        if self.type == "box":
            return _core.Obstacle.box(self.id, center, np.asarray(self.half_extents, float), rotation)
        if self.type in ("cylinder", "capsule"):
            return getattr(_core.Obstacle, self.type)(self.id, center, self.radius, self.length, rotation)
        triangles = [tuple(int(v) for v in t) for t in np.asarray(self.triangles)]
        return _core.Obstacle.mesh(self.id, np.asarray(self.vertices, float), triangles, center, rotation)

    def to_dict(self) -> dict[str, Any]:
        """The plan.json form."""
        return {
            "id": self.id, "type": self.type, "center": list(self.center),
            "rotation": [list(row) for row in self.rotation], "radius": self.radius,
            "half_extents": list(self.half_extents), "length": self.length,
            "vertices": None if self.vertices is None else self.vertices.tolist(),
            "triangles": None if self.triangles is None else self.triangles.tolist(),
        }

    as_dict = to_dict

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], check: bool = True) -> "Obstacle":
        """From the plan.json form (missing fields take their defaults)."""
        kind = data.get("type", "sphere")
        mesh = kind == "mesh"
        return cls(id=int(data["id"]), type=str(kind), center=data.get("center", (0.0, 0.0, 0.0)),
                   rotation=data.get("rotation"), radius=float(data.get("radius", 0.0) or 0.0),
                   half_extents=data.get("half_extents") or (0.0, 0.0, 0.0), length=float(data.get("length", 0.0) or 0.0),
                   vertices=data.get("vertices") if mesh else None, triangles=data.get("triangles") if mesh else None,
                   source=str(data.get("source", "")), check=check)

    @classmethod
    def from_core(cls, obstacle: _core.Obstacle) -> "Obstacle":
        mesh = obstacle.type == "mesh"
        return cls(obstacle.id, obstacle.type, obstacle.center, obstacle.rotation, obstacle.radius, obstacle.half_extents,
                   obstacle.length, obstacle.vertices if mesh else None, list(obstacle.triangles) if mesh else None)


@dataclass(frozen=True, eq=False)
class ArrayObstacle(Obstacle):
    """The same obstacle holding read-only numpy arrays for ``center``, ``rotation`` and
    ``half_extents`` (what a plan's checks and figures compute with): a ``Plan``'s obstacles."""

    def __post_init__(self, check: bool) -> None:
        super().__post_init__(check)
        for name in ("center", "rotation", "half_extents"):
            value = np.array(getattr(self, name), dtype=float)
            value.flags.writeable = False
            object.__setattr__(self, name, value)

    @classmethod
    def of(cls, obstacle: Obstacle) -> "ArrayObstacle":
        return cls(*(getattr(obstacle, f.name) for f in fields(Obstacle)), check=False)


ObstacleLike = Union[Obstacle, _core.Obstacle, Mapping[str, Any]]


def as_obstacle(obstacle: ObstacleLike) -> Obstacle:
    """The one Python form of any form of obstacle (a plan.json dict is read at this boundary,
    as it is: the engine checks it when it is converted with ``to_core``)."""
    if isinstance(obstacle, Obstacle):
        return obstacle
    if isinstance(obstacle, _core.Obstacle):
        return Obstacle.from_core(obstacle)
    return Obstacle.from_dict({"id": 0, **obstacle}, check=False)  # a shape without an id (a figure's, a test's)


def core_obstacle(obstacle: ObstacleLike) -> _core.Obstacle:
    """The engine's object for any form of obstacle."""
    return obstacle if isinstance(obstacle, _core.Obstacle) else as_obstacle(obstacle).to_core()


@dataclass(frozen=True)
class Obstacles:
    """The obstacles and the smallest distance kept between a link body and any of them."""

    safety_margin: float = SAFETY_MARGIN
    items: tuple[Obstacle, ...] = ()

    def to_core(self) -> list[_core.Obstacle]:
        return [o.to_core() for o in self.items]


ObstacleSpec = Obstacle  # the scenario's names for them
ObstaclesSpec = Obstacles
