"""Executable motion of a plan: the engine's continuous joint commands (unwrapped rolls,
straight modules pre-positioned, optional signed bends, roll-bend or pitch-yaw modules) and
their time-optimal timing under the actuator limits (TOPP-RA over the tip's arc; C++
``joint_trajectory.hpp`` and ``timing.hpp``). No copy of the algorithms lives in Python: this
module only converts a plan dict to the engine's inputs and the results back.
"""
from __future__ import annotations

from typing import Any, Mapping, Optional, Union

import numpy as np

from snakeplan import _core
from snakeplan.engine_defaults import RAIL
from snakeplan.limits import MotionLimits, angle_names
from snakeplan.plan_view import Plan, view_plan

# The engine's real-time follower of a timed motion (``TimedTracker(timed_motion(plan), period)``).
TimedTracker = _core.TimedTracker
TIMING_SUBSTEPS = int(_core.DEFAULT_TIMING_SUBSTEPS)  # timing grid points per plan interval


def timed_motion(plan: Union[Plan, Mapping[str, Any]], limits: Optional[MotionLimits] = None, module: Optional[str] = None,
                 bend_sign: Optional[str] = None, substeps: int = TIMING_SUBSTEPS) -> "_core.TimedMotion":
    """The engine's continuous commands and time-optimal timing of a plan dict (the plan's
    module, bend sign and limits unless given; plans written before these fields existed get the
    defaults). The engine checks the module and bend sign names."""
    plan = view_plan(plan)
    return engine_timing(plan.path_points, plan.stops, plan.entrance_index, plan.joints, plan.base_s,
                         plan.base_rest, plan.link_length, module or plan.module, bend_sign or plan.bend_sign,
                         limits or MotionLimits.from_dict(plan.limits), substeps)


def engine_timing(path_points: np.ndarray, stops: np.ndarray, entrance_index: int, joints: np.ndarray,
                  base_s: np.ndarray, base_rest: np.ndarray, link_length: float, module: str, bend_sign: str,
                  limits: MotionLimits, substeps: int = TIMING_SUBSTEPS) -> "_core.TimedMotion":
    """``timed_motion`` from the arrays it reads (a planning result has them without a ``Plan``)."""
    points = np.asarray(path_points, dtype=float)
    arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    tip_arc = arc[np.asarray(stops, dtype=int)] - arc[int(entrance_index)]
    return _core.timed_motion(joints, tip_arc, base_s, base_rest, RAIL, link_length, module, bend_sign,
                              limits.to_core(), substeps)


def timing_dict(timed: "_core.TimedMotion", limits: MotionLimits) -> dict[str, Any]:
    """plan.json's ``timing`` table: the time of every step and the continuous commands."""
    first, second = angle_names(timed.module)
    return {
        "module": timed.module, "bend_sign": timed.bend_sign, "limits": limits.to_dict(),
        "total_time_s": float(timed.total_time), "substeps": int(timed.substeps),
        "time_s": timed.time.tolist(), "arc": timed.arc.tolist(), "speed": timed.speed.tolist(),
        f"{first}_deg": np.degrees(timed.first).tolist(), f"{second}_deg": np.degrees(timed.second).tolist(),
        "active_limit": list(timed.active), "active_module": [int(i) for i in timed.active_module],
    }


def time_at_step(step_times: Any, step: float) -> float:
    """The time of a fractional step (a dense pose ``pose / substeps``) on the timed clock,
    linear between the step times (the inverse of the report's ``PlanView.step_at``)."""
    times = np.asarray(step_times, dtype=float)
    return float(np.interp(step, np.arange(len(times), dtype=float), times))


def timing_metrics(timed: "_core.TimedMotion") -> dict[str, Any]:
    """Total motion time and, per limit, the share of steps it bounds and their time span."""
    active = list(timed.active)
    time = timed.time
    spans: dict[str, dict[str, float]] = {}
    for k, name in enumerate(active[:-1]):
        entry = spans.setdefault(name, {"steps": 0, "time_s": 0.0})
        entry["steps"] += 1
        entry["time_s"] += float(time[k + 1] - time[k])
    return {"motion_time_s": float(timed.total_time), "active_limits": spans}
