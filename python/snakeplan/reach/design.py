"""A sweep's design is an arm (``snakeplan.Manipulator``): the scenario's, with the design
variables of Table 1 of the paper set through the scenario's overrides."""
from __future__ import annotations

from typing import Any

from snakeplan.manipulator import Manipulator

SWEPT = ("num_links", "link_length", "theta_max_deg")  # what a sweep varies, keys its tasks by and writes


def Design(num_links: int, link_length: float, theta_max_deg: float) -> Manipulator:  # noqa: N802 - the earlier class
    """The default arm with these design variables (``snakeplan.Design``, in the earlier class's order)."""
    return Manipulator(num_links=int(num_links), link_length=float(link_length), theta_max_deg=float(theta_max_deg))


def design_fields(arm: Manipulator) -> dict[str, Any]:
    """The design variables of ``arm`` (as the overrides that set them)."""
    return {name: getattr(arm, name) for name in SWEPT}
