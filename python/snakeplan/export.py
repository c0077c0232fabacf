"""The controller's joint trajectory from a plan: time, base rise s, s-dot, bending angles
theta_i and roll angles phi_i (the relative roll each roll-then-bend module executes), at a
fixed period.

At the plan's own period the stored motion is exported as is. At another period the tip's arc
position is interpolated in time (it advances one portion per plan period) and the arm is
placed on the same guide polyline by follow-the-leader, so every row is a pose a controller
can execute exactly, not an interpolation of angles. The last row holds the final pose.
"""
from __future__ import annotations

import csv
import io
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping, Optional, Union

import numpy as np

from snakeplan import replay
from snakeplan.atomic_files import write_text_atomic

FORMATS = ("csv", "json")
TRAJECTORY_FORMAT = "snakeplan.trajectory"


@dataclass(frozen=True)
class Trajectory:
    period: float
    time: np.ndarray        # (R,) s
    s: np.ndarray           # (R,) base rise
    s_dot: np.ndarray       # (R,) (s_k - s_{k-1}) / period, 0 in the first row
    theta_deg: np.ndarray   # (R, n)
    phi_deg: np.ndarray     # (R, n) relative roll

    @property
    def num_links(self) -> int:
        return self.theta_deg.shape[1]

    def columns(self) -> list[str]:
        n = self.num_links
        return (["time", "s", "s_dot"] + [f"theta_{i}_deg" for i in range(n)]
                + [f"phi_{i}_deg" for i in range(n)])

    def table(self) -> np.ndarray:
        return np.column_stack([self.time, self.s, self.s_dot, self.theta_deg, self.phi_deg])


def trajectory(plan: Mapping[str, Any], period: Optional[float] = None) -> Trajectory:
    """The joint trajectory of a plan dict at ``period`` seconds (default: the plan's)."""
    motion = plan["motion"]
    plan_period = float(motion["period"])
    period = plan_period if period is None else float(period)
    if not (math.isfinite(period) and period > 0):
        raise ValueError(f"period must be a finite number > 0, got {period}")
    if math.isclose(period, plan_period, rel_tol=1e-12):
        s = np.asarray(motion["base_s"], dtype=float)
        return Trajectory(period, np.arange(len(s)) * period, s, np.asarray(motion["base_speed"], dtype=float),
                          np.asarray(motion["theta_deg"], dtype=float), np.asarray(motion["phi_relative_deg"], dtype=float))

    arm = plan["manipulator"]
    n, l = int(arm["num_links"]), float(arm["link_length"])
    points = np.asarray(plan["path"]["points"], dtype=float)
    arc = replay.cumulative_arc(points)
    at_stops = arc[np.asarray(plan["path"]["stops"], dtype=int)]
    duration = (len(at_stops) - 1) * plan_period
    rows = int(math.ceil(duration / period - 1e-9)) + 1
    time = np.arange(rows) * period
    tips = np.interp(np.minimum(time, duration) / plan_period, np.arange(len(at_stops)), at_stops)
    joints, bases = replay.replay(points, tips, n, l)
    s = bases - (arc[int(plan["path"]["entrance_index"])] - n * l)
    theta, roll, _ = replay.joint_angles(joints)
    s_dot = np.concatenate([[0.0], np.diff(s) / period])
    return Trajectory(period, time, s, s_dot, np.degrees(theta), np.degrees(roll))


def trajectory_text(traj: Trajectory, fmt: str) -> str:
    if fmt == "csv":
        out = io.StringIO()
        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(traj.columns())
        for row in traj.table():
            writer.writerow([repr(float(v)) for v in row])
        return out.getvalue()
    if fmt == "json":
        return json.dumps({
            "format": TRAJECTORY_FORMAT, "version": 1, "period": traj.period,
            "units": {"time": "s", "s": "length", "s_dot": "length/s", "theta_deg": "deg", "phi_deg": "deg"},
            "time": traj.time.tolist(), "s": traj.s.tolist(), "s_dot": traj.s_dot.tolist(),
            "theta_deg": traj.theta_deg.tolist(), "phi_deg": traj.phi_deg.tolist(),
        }) + "\n"
    raise ValueError(f"format must be one of {', '.join(FORMATS)}, got {fmt!r}")


def write_trajectory(traj: Trajectory, path: Union[str, Path], fmt: Optional[str] = None) -> Path:
    fmt = fmt or Path(path).suffix.lstrip(".").lower()
    return write_text_atomic(path, trajectory_text(traj, fmt))


def read_trajectory(path: Union[str, Path]) -> Trajectory:
    """Reads a trajectory written by ``write_trajectory`` (csv or json by suffix)."""
    text = Path(path).read_text(encoding="utf-8")
    if Path(path).suffix.lower() == ".json":
        data = json.loads(text)
        return Trajectory(float(data["period"]), np.asarray(data["time"]), np.asarray(data["s"]),
                          np.asarray(data["s_dot"]), np.asarray(data["theta_deg"]), np.asarray(data["phi_deg"]))
    rows = list(csv.reader(io.StringIO(text)))
    header, values = rows[0], np.asarray(rows[1:], dtype=float)
    n = (len(header) - 3) // 2
    time = values[:, 0]
    period = float(time[1] - time[0]) if len(time) > 1 else 0.0
    return Trajectory(period, time, values[:, 1], values[:, 2], values[:, 3:3 + n], values[:, 3 + n:])
