"""The real-time tracker: plays a plan tick by tick as a controller would (the tick runs in C++,
allocation-free). Use it to simulate a controller loop or to check a plan at the rate it runs.
"""
from __future__ import annotations

from typing import Any, Sequence, Union

from numpy.typing import ArrayLike

from snakeplan import _core
from snakeplan.geometry import as_segments
from snakeplan.engine_defaults import MAX_SPACING, PORTIONS_PER_SEGMENT, SAMPLING
from snakeplan.manipulator import Manipulator

Segments = Union[ArrayLike, Sequence[ArrayLike]]


# The tracker's state after the last call, read from the engine (arrays in radians, lengths in
# the plan's unit): joints (n+1, 3); theta, phi_relative, phi_azimuth (n,); the rest floats but
# tick and num_steps (int).
STATE = ("joints", "theta", "phi_relative", "phi_azimuth", "base_s", "base_speed", "travelled", "remaining", "tick",
         "total_travel", "num_steps", "period")


class Tracker:
    """Follow-the-leader tracker over a plan's Bezier chain.

    ``update(feed)`` advances the tip by ``feed`` (arc length per tick, or a speed along the
    path with ``unit="per_second"``; negative retracts) and returns ``"ok"`` or ``"finished"``;
    an error status (e.g. the base would pass its feed limit) raises ValueError and holds the
    pose. After each call: ``joints`` (n+1, 3), ``theta``/``phi_relative``/``phi_azimuth``
    (n,) in radians, ``base_s``, ``base_speed``, ``travelled``, ``remaining``, ``tick``.
    """

    def __init__(self, segments: Segments, manipulator: Manipulator, period: float,
                 portions_per_segment: int = PORTIONS_PER_SEGMENT, sampling: str = SAMPLING, max_spacing: float = MAX_SPACING,
                 max_links: int = 256, max_path_points: int = 1 << 16) -> None:
        self.manipulator = manipulator
        guide = _core.GuideOptions(portions_per_segment, sampling, float(max_spacing))
        self._core = _core.Tracker(as_segments(segments), manipulator.to_core(), float(period), guide, max_links,
                                   max_path_points)

    def update(self, feed: float, unit: str = "per_tick") -> str:
        return self._core.update(float(feed), unit)

    def reset(self) -> str:
        return self._core.reset()

    def stop_travel(self, step: int) -> float:
        """Arc length from the entrance to the tip's stop at plan step ``step``."""
        return self._core.stop_travel(step)

    def __getattr__(self, name: str) -> Any:
        if name in STATE:  # read-only: each read asks the engine's tracker
            return getattr(self._core, name)
        raise AttributeError(f"'Tracker' object has no attribute {name!r}")

    def __setattr__(self, name: str, value: Any) -> None:
        if name in STATE:
            raise AttributeError(f"Tracker.{name} is the engine's state: read-only")
        super().__setattr__(name, value)
