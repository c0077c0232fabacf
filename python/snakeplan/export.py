"""The controller's timed joint trajectory from a plan, sampled at a fixed period.

The commands are the engine's continuous ones (``timing.timed_motion``: unwrapped rolls,
straight modules pre-positioned, the plan's module model and bend sign) and the time is the
time-optimal timing under the plan's limits, so every column respects its rate limit between
any two samples. Columns carry their units: ``time_s, s_<u>, s_dot_<u>_s``, then the module
angles (``theta_1_deg .. theta_n_deg, phi_1_deg .. phi_n_deg`` for roll-bend modules,
``pitch_i_deg, yaw_i_deg`` for pitch-yaw), then the tip position ``tip_x_<u>, tip_y_<u>,
tip_z_<u>`` (forward kinematics of the commands). The last row is the final pose.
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

from snakeplan import _core, timing
from snakeplan.atomic_files import write_text_atomic
from snakeplan.engine_defaults import MODULE
from snakeplan.limits import angle_names
from snakeplan.plan_view import Plan, view_plan
from snakeplan.sizes import MAX_TRAJECTORY_ROWS, check_count

FORMATS = ("csv", "json")
TRAJECTORY_FORMAT = "snakeplan.trajectory"
DEFAULT_PERIOD = 0.01
# Decimal places written: time (us), lengths, angles (deg). Enough for FK of the written
# commands to reproduce the joints to ~1e-9 of the plan's length unit.
DECIMALS = {"time": 6, "length": 9, "angle": 10}


@dataclass(frozen=True)
class Trajectory:
    period: float
    time: np.ndarray        # (R,) s
    s: np.ndarray           # (R,) base rise
    s_dot: np.ndarray       # (R,) base feed speed
    theta_deg: np.ndarray   # (R, n) second angle: bend theta (roll-bend) or yaw (pitch-yaw)
    phi_deg: np.ndarray     # (R, n) first angle: relative roll phi (roll-bend) or pitch (pitch-yaw)
    tip: np.ndarray         # (R, 3)
    module: str = MODULE
    unit: str = "cm"

    @property
    def num_links(self) -> int:
        return self.theta_deg.shape[1]

    def angle_columns(self) -> tuple[list[str], list[str]]:
        """(first-angle columns, second-angle columns), numbered 1..n from the rail."""
        first, second = angle_names(self.module)
        n = range(1, self.num_links + 1)
        return [f"{first}_{i}_deg" for i in n], [f"{second}_{i}_deg" for i in n]

    def columns(self) -> list[str]:
        u = self.unit
        first, second = self.angle_columns()
        # roll-bend keeps the theta-then-phi order; pitch-yaw lists pitch then yaw
        angles = second + first if self.module == "roll-bend" else first + second
        return ["time_s", f"s_{u}", f"s_dot_{u}_s"] + angles + [f"tip_x_{u}", f"tip_y_{u}", f"tip_z_{u}"]

    def table(self) -> np.ndarray:
        angles = ([self.theta_deg, self.phi_deg] if self.module == "roll-bend" else [self.phi_deg, self.theta_deg])
        return np.column_stack([self.time, self.s, self.s_dot, *angles, self.tip])

    def column_decimals(self) -> list[int]:
        n = self.num_links
        return ([DECIMALS["time"], DECIMALS["length"], DECIMALS["length"]] + [DECIMALS["angle"]] * (2 * n)
                + [DECIMALS["length"]] * 3)


def sample_times(total: float, period: float) -> np.ndarray:
    """0, P, 2P, ... and the end time (the final pose) as the last row."""
    rows = check_count("period", math.floor(total / period + 1e-9) + 1, MAX_TRAJECTORY_ROWS,
                       f"trajectory rows at {period:g} s over {total:g} s")
    times = np.arange(rows) * period
    return times if math.isclose(times[-1], total, rel_tol=0, abs_tol=1e-9) else np.append(times, total)


def trajectory(plan: Union[Plan, Mapping[str, Any]], period: Optional[float] = None) -> Trajectory:
    """The timed trajectory of a plan (a ``Plan`` or a plan dict) sampled every ``period`` seconds (default 10 ms)."""
    period = DEFAULT_PERIOD if period is None else float(period)
    if not (math.isfinite(period) and period > 0):
        raise ValueError(f"period must be a finite number > 0, got {period}")
    plan = view_plan(plan)
    timed = timing.timed_motion(plan)
    return trajectory_at(plan, timed, sample_times(timed.total_time, period), period)


def trajectory_at(plan: Union[Plan, Mapping[str, Any]], timed: "_core.TimedMotion", times: np.ndarray, period: float) -> Trajectory:
    """The timed commands at the given times (and the tip from forward kinematics)."""
    plan = view_plan(plan)
    sample = timed.sample(np.asarray(times, dtype=float))
    tip = np.array([_core.forward_kinematics_model(timed.module, s, f, q, plan.link_length, plan.base_rest, timing.RAIL)[-1]
                    for s, f, q in zip(sample["base_s"], sample["first"], sample["second"])])
    return Trajectory(period, sample["time"], sample["base_s"], sample["base_rate"], np.degrees(sample["second"]),
                      np.degrees(sample["first"]), tip.reshape(-1, 3), timed.module, plan.unit)


def trajectory_text(traj: Trajectory, fmt: str) -> str:
    if fmt == "csv":
        out = io.StringIO()
        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(traj.columns())
        decimals = traj.column_decimals()
        for row in traj.table():
            writer.writerow([f"{v:.{d}f}" for v, d in zip(row, decimals)])
        return out.getvalue()
    if fmt == "json":
        return json.dumps({
            "format": TRAJECTORY_FORMAT, "version": 2, "period_s": traj.period, "module": traj.module,
            "units": {"time": "s", "length": traj.unit, "angles": "deg"},
            "columns": traj.columns(), "rows": [[round(float(v), d) for v, d in zip(row, traj.column_decimals())]
                                                for row in traj.table()],
        }) + "\n"
    raise ValueError(f"format must be one of {', '.join(FORMATS)}, got {fmt!r}")


def format_for(path: Union[str, Path], fmt: Optional[str] = None) -> str:
    """The explicit format, else the file's suffix; ValueError for an unknown suffix."""
    if fmt:
        return fmt
    suffix = Path(path).suffix.lstrip(".").lower()
    if suffix not in FORMATS:
        raise ValueError(f"cannot tell the format from the suffix {Path(path).suffix!r}: "
                         f"use .csv or .json, or give --format")
    return suffix


def write_trajectory(traj: Trajectory, path: Union[str, Path], fmt: Optional[str] = None) -> Path:
    return write_text_atomic(path, trajectory_text(traj, format_for(path, fmt)))
