"""Inspection targets: a point with an optional approach direction, tolerance and stand-off.

A ``[targets] points`` entry is either ``[x, y, z]`` or a table
``{ at = [x, y, z], approach = [dx, dy, dz], approach_tolerance_deg = 5.0, standoff = 0.0 }``.
``approach`` is the direction the tip travels when it arrives; the tip stops ``standoff``
before ``at`` on the approach line (``tip``). Tolerance 0 means exactly along the approach.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping, Optional, Sequence

import numpy as np

DEFAULT_TOLERANCE_DEG = 5.0


@dataclass(frozen=True)
class InspectionTarget:
    at: tuple[float, float, float]
    approach: Optional[tuple[float, float, float]] = None  # unit length once built by ``make``
    approach_tolerance_deg: float = DEFAULT_TOLERANCE_DEG
    standoff: float = 0.0

    @property
    def tip(self) -> tuple[float, float, float]:
        """Where the tip stops: at - standoff * approach."""
        if self.approach is None:
            return self.at
        return tuple(float(a - self.standoff * d) for a, d in zip(self.at, self.approach))  # type: ignore[return-value]

    def to_core(self):
        from snakeplan import _core

        approach = np.zeros(3) if self.approach is None else np.asarray(self.approach, dtype=float)
        return _core.ChainTarget(np.asarray(self.at, dtype=float), approach,
                                 math.radians(self.approach_tolerance_deg), float(self.standoff))

    def to_dict(self) -> dict[str, Any]:
        """The plan.json form (``approach`` None for a plain point)."""
        return {"at": list(self.at), "approach": None if self.approach is None else list(self.approach),
                "approach_tolerance_deg": self.approach_tolerance_deg if self.approach is not None else None,
                "standoff": self.standoff, "tip": list(self.tip)}

    @staticmethod
    def from_dict(data: Mapping[str, Any]) -> "InspectionTarget":
        approach = data.get("approach")
        if approach is not None:
            approach = np.asarray(approach, dtype=float) / np.linalg.norm(approach)
        return InspectionTarget(at=tuple(float(v) for v in data["at"]),  # type: ignore[arg-type]
                                approach=None if approach is None else tuple(float(v) for v in approach),  # type: ignore[arg-type]
                                approach_tolerance_deg=float(DEFAULT_TOLERANCE_DEG if data.get("approach_tolerance_deg") is None
                                                             else data["approach_tolerance_deg"]),
                                standoff=float(data.get("standoff") or 0.0))


def make_target(at: Sequence[float], approach: Optional[Sequence[float]] = None,
                approach_tolerance_deg: float = DEFAULT_TOLERANCE_DEG, standoff: float = 0.0,
                name: str = "target") -> tuple[Optional[InspectionTarget], list[tuple[str, str]]]:
    """A validated target (approach normalised) and the problems found, as (field, problem)."""
    errors: list[tuple[str, str]] = []
    point = _vector(at, f"{name}.at", errors)
    direction = None
    if approach is not None:
        direction = _vector(approach, f"{name}.approach", errors)
        if direction is not None:
            norm = float(np.linalg.norm(direction))
            if not norm > 1e-12:
                errors.append((f"{name}.approach", f"must not be zero-length, got {list(direction)}"))
                direction = None
            else:
                direction = tuple(float(v / norm) for v in direction)
    if not _finite_number(approach_tolerance_deg) or not 0.0 <= float(approach_tolerance_deg) <= 90.0:
        errors.append((f"{name}.approach_tolerance_deg", f"must be in [0, 90] degrees, got {approach_tolerance_deg!r}"))
    if not _finite_number(standoff) or float(standoff) < 0.0:
        errors.append((f"{name}.standoff", f"must be a finite number >= 0, got {standoff!r}"))
    elif float(standoff) > 0.0 and approach is None:
        errors.append((f"{name}.standoff", "needs an approach direction (the tip stops on the approach line)"))
    if errors or point is None:
        return None, errors
    return InspectionTarget(point, direction, float(approach_tolerance_deg), float(standoff)), errors  # type: ignore[arg-type]


def _finite_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _vector(value: Any, name: str, errors: list[tuple[str, str]]) -> Optional[tuple[float, float, float]]:
    if isinstance(value, (str, bytes, Mapping)) or not isinstance(value, Sequence) and not isinstance(value, np.ndarray):
        errors.append((name, f"must be a list of 3 numbers [x, y, z], got {type(value).__name__}"))
        return None
    items = list(value)
    if len(items) != 3 or not all(isinstance(v, (int, float, np.floating, np.integer)) and not isinstance(v, bool)
                                  for v in items):
        errors.append((name, f"must be a list of 3 numbers [x, y, z], got {items!r}"))
        return None
    if not all(math.isfinite(float(v)) for v in items):
        errors.append((name, f"must be finite, got {[float(v) for v in items]}"))
        return None
    return tuple(float(v) for v in items)  # type: ignore[return-value]
