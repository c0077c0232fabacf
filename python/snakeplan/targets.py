"""The targets: points the tip passes through, in order; the last is where the arm stops."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence


@dataclass(frozen=True)
class Targets:
    points: tuple[tuple[float, float, float], ...] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "points", tuple(tuple(float(c) for c in p) for p in self.points))

    def to_dict(self) -> list[list[float]]:
        """The scenario dict / plan.json form: a list of [x, y, z]."""
        return [list(p) for p in self.points]

    @classmethod
    def from_dict(cls, data: Sequence[Sequence[Any]]) -> "Targets":
        return cls(tuple(tuple(p) for p in data))


TargetsSpec = Targets  # the scenario's name for it
