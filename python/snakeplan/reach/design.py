"""The design variables of a sweep (Table 1 of the paper); the rest of the arm comes from the
scenario (``snakeplan.Manipulator``)."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True, order=True)
class Design:
    """The design variables of a sweep (Table 1 of the paper); the rest comes from the scenario."""

    num_links: int
    link_length: float
    theta_max_deg: float

    @property
    def arm_length(self) -> float:
        return self.num_links * self.link_length

    def as_dict(self) -> dict[str, Any]:
        return {"num_links": self.num_links, "link_length": self.link_length, "theta_max_deg": self.theta_max_deg}
