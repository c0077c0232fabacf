"""The manipulator (Table 1 of the paper): the one Python form of the arm; defaults are the C++
struct's (``_core.Manipulator()``), the planner's sample period (``_core.PlannerOptions()``) and
the engine's module and bend sign (``engine_defaults``)."""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import Any, Mapping

from snakeplan import _core
from snakeplan.engine_defaults import BEND_SIGN, MODULE
from snakeplan.limits import BEND_SIGNS, MODULES

_CORE = _core.Manipulator()


@dataclass(frozen=True)
class Manipulator:
    """n links of length ``link_length`` and diameter ``diameter``; lengths in the scenario's
    unit (cm in the paper), the bend limit in degrees. ``feed_limit`` <= 0 means the arm length;
    ``sample_period`` is the time between two joint commands (s).
    """

    num_links: int = _CORE.num_links
    link_length: float = _CORE.link_length
    diameter: float = _CORE.diameter
    theta_max_deg: float = round(math.degrees(_CORE.theta_max), 9)
    feed_limit: float = _CORE.feed_limit
    sample_period: float = field(default=_core.PlannerOptions().period)
    module: str = MODULE  # "roll-bend" (roll then bend, the paper) or "pitch-yaw" (universal joint)
    bend_sign: str = BEND_SIGN  # "positive" (theta >= 0, the paper) or "signed" (bends either way)

    def __post_init__(self) -> None:
        self.to_core()  # validates every field, raising ValueError naming the bad one
        if self.module not in MODULES:
            raise ValueError(f"manipulator.module must be one of {', '.join(MODULES)} (got {self.module!r})")
        if self.bend_sign not in BEND_SIGNS:
            raise ValueError(f"manipulator.bend_sign must be one of {', '.join(BEND_SIGNS)} (got {self.bend_sign!r})")

    @property
    def arm_length(self) -> float:
        return self.num_links * self.link_length

    @property
    def effective_feed_limit(self) -> float:
        """The base's largest rise: ``feed_limit``, or the arm length when it is <= 0 (the engine's rule)."""
        return float(self.to_core().effective_feed_limit)

    @property
    def theta_max(self) -> float:
        """The bend limit in radians."""
        return math.radians(self.theta_max_deg)

    def to_core(self) -> _core.Manipulator:
        if isinstance(self.num_links, bool) or not isinstance(self.num_links, int):
            raise ValueError(f"manipulator.num_links must be an integer (got {self.num_links!r})")
        return _core.Manipulator(
            num_links=self.num_links,
            link_length=float(self.link_length),
            diameter=float(self.diameter),
            theta_max=math.radians(float(self.theta_max_deg)),
            feed_limit=float(self.feed_limit),
        )

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> "Manipulator":
        return cls(**data)


ManipulatorSpec = Manipulator  # the scenario's name for it
