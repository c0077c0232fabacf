"""Actuator limits of the arm and the module options: the ``[limits]`` table of a scenario and
``[manipulator] module / bend_sign``. Defaults and names are the engine's (``timing.hpp``'s
``MotionLimits``, the name tables ``_core.NAME_TABLES``), read once through the bindings."""
from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import Any, Mapping, Optional

from snakeplan import _core
from snakeplan.engine_defaults import engine_names

MODULES = engine_names("module", "-")  # ("roll-bend", "pitch-yaw")
BEND_SIGNS = engine_names("bend_sign")  # ("positive", "signed")
_CORE = _core.MotionLimits()  # the engine's defaults (SI angles)


def angle_names(module: str) -> tuple[str, str]:
    """Column stems of a module's two angles: (roll, bend) as (phi, theta), or (pitch, yaw)."""
    return ("phi", "theta") if module == "roll-bend" else ("pitch", "yaw")


@dataclass(frozen=True)
class MotionLimits:
    """Actuator limits, in the scenario's length unit and degrees. Pitch-yaw modules use the bend
    limits for both angles. The defaults (the engine's) suit a slow inspection arm (they are not
    in the paper): feed 2 length/s and 4 length/s^2, bend 20 deg/s and 40 deg/s^2, roll 45 deg/s
    and 90 deg/s^2."""

    feed_speed: float = float(_CORE.feed_speed)                       # base feed speed |s-dot| (length/s)
    feed_accel: float = float(_CORE.feed_accel)                       # base feed acceleration (length/s^2)
    bend_rate_deg: float = round(math.degrees(_CORE.bend_rate), 9)    # bend rate |theta-dot| (deg/s)
    bend_accel_deg: float = round(math.degrees(_CORE.bend_accel), 9)  # bend acceleration (deg/s^2)
    roll_rate_deg: float = round(math.degrees(_CORE.roll_rate), 9)    # roll rate |phi-dot| (deg/s)
    roll_accel_deg: float = round(math.degrees(_CORE.roll_accel), 9)  # roll acceleration (deg/s^2)

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ValueError(f"limits.{f.name}: must be a number, got {type(value).__name__} {value!r}")
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"limits.{f.name}: must be a finite number > 0, got {value!r}")

    @classmethod
    def from_dict(cls, data: Optional[Mapping[str, Any]]) -> "MotionLimits":
        data = dict(data or {})
        unknown = sorted(set(data) - {f.name for f in fields(cls)})
        if unknown:
            raise ValueError(f"limits.{unknown[0]}: unknown field (known: {', '.join(f.name for f in fields(cls))})")
        return cls(**data)

    def to_dict(self) -> dict[str, float]:
        return {f.name: float(getattr(self, f.name)) for f in fields(self)}

    def to_core(self) -> Any:
        """The engine's MotionLimits (SI angles: rad/s, rad/s^2)."""
        core = _core.MotionLimits()
        core.feed_speed, core.feed_accel = float(self.feed_speed), float(self.feed_accel)
        core.bend_rate, core.bend_accel = math.radians(self.bend_rate_deg), math.radians(self.bend_accel_deg)
        core.roll_rate, core.roll_accel = math.radians(self.roll_rate_deg), math.radians(self.roll_accel_deg)
        return core

    def angle_limits(self, module: str) -> tuple[tuple[float, float], tuple[float, float]]:
        """((rate, accel) of the first angle, (rate, accel) of the second), deg/s and deg/s^2."""
        bend = (self.bend_rate_deg, self.bend_accel_deg)
        return ((self.roll_rate_deg, self.roll_accel_deg) if module == "roll-bend" else bend), bend
