"""The manipulator description (Table 1 of the paper)."""
from __future__ import annotations

import math
from dataclasses import dataclass

from snakeplan import _core


@dataclass(frozen=True)
class Manipulator:
    """n links of length ``link_length`` and diameter ``diameter``; lengths in the scenario's
    unit (cm in the paper), the bend limit in degrees. ``feed_limit`` <= 0 means the arm length.
    """

    num_links: int = 12
    link_length: float = 9.0
    diameter: float = 4.0
    theta_max_deg: float = 30.0
    feed_limit: float = 0.0

    def __post_init__(self) -> None:
        self.to_core()  # validates every field, raising ValueError naming the bad one

    @property
    def arm_length(self) -> float:
        return self.num_links * self.link_length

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
