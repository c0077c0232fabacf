"""The instants an engineer looks at: the largest bend and the smallest clearance as found by
the plan's dense re-check (between the stored steps too), and each target reached. The arm at
an instant between two steps is replayed on the guide polyline (follow-the-leader), so every
figure shows the same maxima as the summary table."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np

from snakeplan import replay
from snakeplan.plan_view import PlanView


@dataclass(frozen=True)
class CriticalInstant:
    kind: str  # "max-theta" | "min-clearance" | "target"
    label: str  # e.g. "max θ 23.57° (joint 8, t = 30.9 s)"
    short: str  # e.g. "max θ (t = 30.9 s)", for legends
    time_s: float
    joints: np.ndarray  # (n + 1, 3), base first
    joint: Optional[int] = None  # max θ: the joint; min clearance: the link (0-based, as in the metrics)
    value: Optional[float] = None
    target: int = 0  # "target": which one (0-based)


def _number(value) -> Optional[float]:
    if value is None or isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
        return None
    value = float(value)
    return value if np.isfinite(value) else None


def tip_arc_at(view: PlanView, time_s: float) -> float:
    """The tip's arc position at ``time_s``: linear in arc length between consecutive stops, as
    the dense re-check samples it."""
    arc = replay.cumulative_arc(view.path_points)
    at_stops = arc[np.asarray(view.stops, dtype=int)]
    if len(at_stops) == 1:
        return float(at_stops[0])
    position = min(max(view.step_at(time_s), 0.0), len(at_stops) - 1.0)
    k = min(int(np.floor(position)), len(at_stops) - 2)
    fraction = position - k
    return float(at_stops[k] + fraction * (at_stops[k + 1] - at_stops[k]))


def arm_at(view: PlanView, time_s: float) -> np.ndarray:
    """Joints (n + 1, 3) at any time; at a stored step this is that step's pose."""
    step = view.step_at(time_s)
    if abs(step - round(step)) < 1e-9 and 0 <= round(step) < view.num_steps:
        return view.joints[int(round(step))]
    arc = replay.cumulative_arc(view.path_points)
    joints, _ = replay.place_arm(view.path_points, arc, tip_arc_at(view, time_s), view.num_links,
                                 view.link_length)
    return joints


def max_theta_instant(view: PlanView) -> CriticalInstant:
    """The dense-checked largest bend (metrics max_theta_deg/_joint/_time_s); the sampled one
    when the plan has no dense metrics."""
    m = view.metrics
    value, time, joint = _number(m.get("max_theta_deg")), _number(m.get("max_theta_time_s")), m.get("max_theta_joint")
    if value is None or time is None or not isinstance(joint, int):
        step, joint, value = view.worst_bend()
        time = float(view.times[step])
    return CriticalInstant("max-theta", f"max θ {value:.2f}° (joint {joint}, t = {time:.1f} s)",
                           f"max θ (t = {time:.1f} s)", time,
                           arm_at(view, time), int(joint), value)


def min_clearance_instant(view: PlanView) -> Optional[CriticalInstant]:
    m = view.metrics
    value, time = _number(m.get("min_clearance")), _number(m.get("clearance_time_s"))
    if value is None or time is None:
        return None
    link = m.get("clearance_link")
    obstacle = m.get("clearance_obstacle_id")
    where = ", ".join(part for part in (f"link {link}" if isinstance(link, int) else "",
                                        f"obstacle #{obstacle}" if isinstance(obstacle, int) else "",
                                        f"t = {time:.1f} s") if part)
    return CriticalInstant("min-clearance", f"min clearance {format_length(value, view.unit)} ({where})",
                           f"min clearance (t = {time:.1f} s)", time,
                           arm_at(view, time), link if isinstance(link, int) else None, value)


def target_instants(view: PlanView) -> list[CriticalInstant]:
    """For each target the first step where the tip is closest to it."""
    tips = view.joints[:, -1]
    out = []
    for k, target in enumerate(view.targets):
        step = int(np.argmin(np.linalg.norm(tips - target, axis=1)))
        time = float(view.times[step])
        label = f"target {k + 1} reached (t = {time:.1f} s)"
        out.append(CriticalInstant("target", label, label, time, view.joints[step], target=k))
    return out


def critical_instants(view: PlanView) -> list[CriticalInstant]:
    """Max θ, min clearance (when there are obstacles), then each target, in that order;
    instants at the same time are kept once (the first kind wins)."""
    candidates = [max_theta_instant(view), min_clearance_instant(view), *target_instants(view)]
    out: list[CriticalInstant] = []
    for instant in candidates:
        if instant is not None and all(abs(instant.time_s - o.time_s) > 1e-9 for o in out):
            out.append(instant)
    return out


def format_length(value: float, unit: str) -> str:
    """A length with a sensible number of digits; small ones also in µm when the unit is cm/mm/m."""
    micro = {"m": 1e6, "cm": 1e4, "mm": 1e3}.get(unit)
    text = f"{value:.3g} {unit}"
    if micro is not None and value != 0 and abs(value) * micro < 1000:
        text += f" ({value * micro:.0f} µm)"
    return text
