"""The targets: points the tip passes through, in order; the last is where the arm stops. Each
may carry an approach direction, a tolerance and a stand-off (``inspection_targets``), and
``order`` says whether they are visited as given or grouped and ordered by the planner."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping, Sequence, Union

from snakeplan.inspection_targets import InspectionTarget

ORDERS = ("given", "best")


@dataclass(frozen=True)
class Targets:
    points: tuple[tuple[float, float, float], ...] = ()
    details: tuple[InspectionTarget, ...] = ()  # empty, or one per point (approach, tolerance, stand-off)
    order: str = "given"

    def __post_init__(self) -> None:
        object.__setattr__(self, "points", tuple(tuple(float(c) for c in p) for p in self.points))

    def inspection(self) -> tuple[InspectionTarget, ...]:
        """Every target as an InspectionTarget (plain points without an approach)."""
        return self.details or tuple(InspectionTarget(p) for p in self.points)  # type: ignore[arg-type]

    @property
    def has_approaches(self) -> bool:
        return any(t.approach is not None for t in self.details)

    def tips(self) -> tuple[tuple[float, float, float], ...]:
        """Where the tip stops at each target (the point itself without a stand-off)."""
        return tuple(t.tip for t in self.inspection())

    def to_dict(self) -> Union[list[list[float]], dict[str, Any]]:
        """The scenario dict form: a list of [x, y, z] (plain points in the given order, as
        before), else {"points": [entry, ...], "order": ...}."""
        if not self.has_approaches and self.order == "given":
            return [list(p) for p in self.points]
        return {"points": [t.to_dict() if t.approach is not None else list(t.at) for t in self.inspection()],
                "order": self.order}

    @classmethod
    def from_dict(cls, data: Union[Sequence[Sequence[Any]], Mapping[str, Any]]) -> "Targets":
        if isinstance(data, Mapping):
            entries = [InspectionTarget.from_dict(e) if isinstance(e, Mapping) else InspectionTarget(tuple(e))
                       for e in data["points"]]
            return cls(tuple(t.at for t in entries), tuple(entries), str(data.get("order", "given")))
        return cls(tuple(tuple(p) for p in data))


TargetsSpec = Targets  # the scenario's name for it
