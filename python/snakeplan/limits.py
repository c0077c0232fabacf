"""Actuator limits of the arm and the module options: the ``[limits]`` table of a scenario and
``[manipulator] module / bend_sign``. Plain data (no engine import at module level)."""
from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import Any, Mapping, Optional

MODULES = ("roll-bend", "pitch-yaw")
BEND_SIGNS = ("positive", "signed")


@dataclass(frozen=True)
class MotionLimits:
    """Actuator limits, in the scenario's length unit and degrees. Pitch-yaw modules use the bend
    limits for both angles. The defaults suit a slow inspection arm (they are not in the paper)."""

    feed_speed: float = 2.0        # base feed speed |s-dot| (length/s)
    feed_accel: float = 4.0        # base feed acceleration (length/s^2)
    bend_rate_deg: float = 20.0    # bend rate |theta-dot| (deg/s)
    bend_accel_deg: float = 40.0   # bend acceleration (deg/s^2)
    roll_rate_deg: float = 45.0    # roll rate |phi-dot| (deg/s)
    roll_accel_deg: float = 90.0   # roll acceleration (deg/s^2)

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
        from snakeplan import _core

        core = _core.MotionLimits()
        core.feed_speed, core.feed_accel = float(self.feed_speed), float(self.feed_accel)
        core.bend_rate, core.bend_accel = math.radians(self.bend_rate_deg), math.radians(self.bend_accel_deg)
        core.roll_rate, core.roll_accel = math.radians(self.roll_rate_deg), math.radians(self.roll_accel_deg)
        return core

    def angle_limits(self, module: str) -> tuple[tuple[float, float], tuple[float, float]]:
        """((rate, accel) of the first angle, (rate, accel) of the second), deg/s and deg/s^2."""
        bend = (self.bend_rate_deg, self.bend_accel_deg)
        return ((self.roll_rate_deg, self.roll_accel_deg) if module == "roll-bend" else bend), bend
