"""The tank: an axis-aligned box with the entrance hole in its floor; defaults are the C++
struct's (``_core.Tank()``)."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np

from snakeplan import _core

_CORE = _core.Tank()


def _triple(values: Any) -> tuple[float, float, float]:
    return tuple(float(v) for v in values)  # type: ignore[return-value]


@dataclass(frozen=True)
class Tank:
    """Axis-aligned tank box; the entrance hole (centre, diameter) lies on the floor
    ``z = min_corner[2]``. ``wall_clearance`` keeps link axes off the side walls and ceiling.
    Scenario files and plan.json call the corners ``min`` and ``max``."""

    min_corner: tuple[float, float, float] = _triple(_CORE.min_corner)
    max_corner: tuple[float, float, float] = _triple(_CORE.max_corner)
    entrance: tuple[float, float, float] = _triple(_CORE.entrance)
    entrance_diameter: float = _CORE.entrance_diameter
    wall_clearance: float = _CORE.wall_clearance

    def __post_init__(self) -> None:
        for name in ("min_corner", "max_corner", "entrance"):
            object.__setattr__(self, name, _triple(getattr(self, name)))
        self.to_core()  # validates, raising ValueError naming the bad field

    @property
    def min(self) -> tuple[float, float, float]:
        return self.min_corner

    @property
    def max(self) -> tuple[float, float, float]:
        return self.max_corner

    def to_core(self) -> _core.Tank:
        return _core.Tank(np.asarray(self.min_corner, float), np.asarray(self.max_corner, float),
                          np.asarray(self.entrance, float), float(self.entrance_diameter),
                          float(self.wall_clearance))

    def to_dict(self) -> dict[str, Any]:
        """The scenario / plan.json form."""
        return {"min": list(self.min_corner), "max": list(self.max_corner), "entrance": list(self.entrance),
                "entrance_diameter": self.entrance_diameter, "wall_clearance": self.wall_clearance}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> "Tank":
        return cls(min_corner=data["min"], max_corner=data["max"], entrance=data["entrance"],
                   entrance_diameter=float(data["entrance_diameter"]), wall_clearance=float(data["wall_clearance"]))


TankSpec = Tank  # the scenario's name for it
