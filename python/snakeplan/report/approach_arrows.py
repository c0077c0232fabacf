"""The approach arrows of inspection targets, shared by every scene: each arrow ends at the
inspected point and points along the direction the tip travels on arrival, starting a fixed
length before the tip point (so a stand-off shows as the stretch between tip and point)."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping, Optional, Sequence

import numpy as np

ARROW_COLOR = "black"
ARROW_COLOR_HEX = "#000000"
ARROW_LABEL = "approach direction"


@dataclass(frozen=True)
class ApproachArrow:
    target: int        # index of the target (in the plan's visiting order)
    tail: np.ndarray   # (3,)
    head: np.ndarray   # (3,) the inspected point
    direction: np.ndarray  # (3,) unit


def arrow_length(tank_min: np.ndarray, tank_max: np.ndarray, link_length: float) -> float:
    """Two links, or 6 % of the tank's largest side if that is longer: visible at tank scale."""
    return max(2.0 * link_length, 0.06 * float(np.max(np.asarray(tank_max) - np.asarray(tank_min))))


def arrows(tips: np.ndarray, approaches: Sequence[Optional[tuple[np.ndarray, np.ndarray]]],
           length: float) -> list[ApproachArrow]:
    """One arrow per target with an approach: ``approaches[k]`` is (at, unit direction)."""
    out = []
    for k, (tip, item) in enumerate(zip(np.asarray(tips, dtype=float), approaches)):
        if item is None:
            continue
        at, direction = np.asarray(item[0], dtype=float), np.asarray(item[1], dtype=float)
        out.append(ApproachArrow(k, tip - length * direction, at, direction))
    return out


def summary_approaches(targets: Sequence[Mapping[str, Any]]) -> list[Optional[tuple[np.ndarray, np.ndarray]]]:
    """(at, unit approach) per target of an inspection.json ``targets`` list."""
    out: list[Optional[tuple[np.ndarray, np.ndarray]]] = []
    for t in targets:
        if t.get("approach") is None:
            out.append(None)
            continue
        a = np.asarray(t["approach"], dtype=float)
        out.append((np.asarray(t["at"], dtype=float), a / np.linalg.norm(a)))
    return out
