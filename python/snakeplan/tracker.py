"""The real-time tracker: plays a plan tick by tick as a controller would (the tick runs in C++,
allocation-free). Use it to simulate a controller loop or to check a plan at the rate it runs.
"""
from __future__ import annotations

from typing import Sequence, Union

from numpy.typing import ArrayLike

from snakeplan import _core
from snakeplan.geometry import as_segments
from snakeplan.engine_defaults import MAX_SPACING, PORTIONS_PER_SEGMENT, SAMPLING
from snakeplan.manipulator import Manipulator

Segments = Union[ArrayLike, Sequence[ArrayLike]]


def _state(name: str) -> property:
    """A read-only view of the engine tracker's field ``name``."""
    return property(lambda self: getattr(self._core, name))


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

    # The tracker's state after the last call, read from the engine (arrays in radians, lengths
    # in the plan's unit): joints (n+1, 3); theta, phi_relative, phi_azimuth (n,); the rest floats
    # but tick and num_steps (int).
    joints = _state("joints")
    theta = _state("theta")
    phi_relative = _state("phi_relative")
    phi_azimuth = _state("phi_azimuth")
    base_s = _state("base_s")
    base_speed = _state("base_speed")
    travelled = _state("travelled")
    remaining = _state("remaining")
    tick = _state("tick")
    total_travel = _state("total_travel")
    num_steps = _state("num_steps")
    period = _state("period")
