"""Independent (numpy, not the engine) checks of a plan's timed joint commands: forward
kinematics of both module models written from their definitions, finite differences of the
commands against the actuator limits, and roll continuity.

Module i turns link i+1 relative to link i's frame (the rail frame for i = 0: z along the rail,
x the world x axis): roll-bend = Rz(phi) Ry(theta); pitch-yaw = Rx(pitch) Ry(yaw).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

RAIL_FRAME = np.eye(3)  # the rail is the world z axis; its frame's x is the world x axis
ACCEL_TOLERANCE = 0.05  # relative: second differences of step commands approximate the acceleration


def _rotation(axis: int, angle: np.ndarray) -> np.ndarray:
    """(..., 3, 3) rotations about the x (0), y (1) or z (2) axis."""
    c, s = np.cos(angle), np.sin(angle)
    r = np.zeros(np.shape(angle) + (3, 3))
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    r[..., axis, axis] = 1.0
    r[..., i, i], r[..., j, j], r[..., i, j], r[..., j, i] = c, c, -s, s
    return r


def forward_kinematics(module: str, base_s: np.ndarray, first: np.ndarray, second: np.ndarray,
                       link_length: float, base_rest: np.ndarray) -> np.ndarray:
    """Joints (T, n + 1, 3) from base rise (T,) and module angles (T, n) in radians."""
    first, second = np.atleast_2d(first), np.atleast_2d(second)
    steps, n = first.shape
    frame = np.broadcast_to(RAIL_FRAME, (steps, 3, 3)).copy()
    joints = np.empty((steps, n + 1, 3))
    joints[:, 0] = base_rest + np.outer(base_s, [0.0, 0.0, 1.0])
    first_axis = 2 if module == "roll-bend" else 0
    for i in range(n):
        frame = frame @ _rotation(first_axis, first[:, i]) @ _rotation(1, second[:, i])
        joints[:, i + 1] = joints[:, i] + link_length * frame[:, :, 2]
    return joints


@dataclass(frozen=True)
class RateCheck:
    name: str          # e.g. "roll rate"
    worst: float       # largest |difference| / (limit x time span)
    where: int         # step of the worst ratio
    tolerance: float   # allowed excess (absolute for rates, relative for accelerations)

    @property
    def passed(self) -> bool:
        return self.worst <= 1.0 + self.tolerance


def rate_ratio(values: np.ndarray, time: np.ndarray, limit: float, slack: float = 1e-9) -> tuple[float, int]:
    """Largest |Δq| / (limit Δt + slack) over consecutive samples, and where."""
    values = np.asarray(values, dtype=float).reshape(len(time), -1)
    ratio = np.abs(np.diff(values, axis=0)).max(axis=1) / (limit * np.diff(time) + slack)
    k = int(np.argmax(ratio))
    return float(ratio[k]), k


def accel_ratio(values: np.ndarray, time: np.ndarray, limit: float) -> tuple[float, int]:
    """Largest |second difference| / limit over consecutive triples, and where."""
    values = np.asarray(values, dtype=float).reshape(len(time), -1)
    dt = np.diff(time)
    velocity = np.diff(values, axis=0) / dt[:, None]
    accel = np.diff(velocity, axis=0) / (0.5 * (dt[:-1] + dt[1:]))[:, None]
    ratio = np.abs(accel).max(axis=1) / limit
    k = int(np.argmax(ratio)) + 1
    return float(ratio[k - 1]), k


def largest_step(values: np.ndarray) -> float:
    """Largest |Δ| between consecutive rows (a wrap at +-180 deg shows as ~360)."""
    values = np.asarray(values, dtype=float)
    return float(np.abs(np.diff(values, axis=0)).max()) if len(values) > 1 else 0.0


def limits_table(limits: dict, module: str) -> Sequence[tuple[str, str, float, float]]:
    """(column group, label, rate, accel) for the feed, the first and the second angles."""
    first = ("roll", limits["roll_rate_deg"], limits["roll_accel_deg"]) if module == "roll-bend" else \
        ("pitch", limits["bend_rate_deg"], limits["bend_accel_deg"])
    second = ("bend", limits["bend_rate_deg"], limits["bend_accel_deg"]) if module == "roll-bend" else \
        ("yaw", limits["bend_rate_deg"], limits["bend_accel_deg"])
    return (("s", "feed", limits["feed_speed"], limits["feed_accel"]), ("first", *first), ("second", *second))
