"""Each constraint of a plan with its value, its limit, the margin left and where it is reached,
flagged when the margin is thin. The numbers are the plan's dense-checked metrics, the same
ones the figures mark."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

from snakeplan.report.critical_instants import format_length
from snakeplan.plan_view import PlanView

DEFAULT_THIN_FRACTION = 0.05


@dataclass(frozen=True)
class MarginPolicy:
    """A margin is thin when it is below ``thin_fraction`` of the constraint's scale: θmax for
    the bend, the link diameter for the clearance, the feed limit for the feed."""
    thin_fraction: float = DEFAULT_THIN_FRACTION


@dataclass(frozen=True)
class ConstraintRow:
    name: str
    value: str
    limit: str
    margin: str
    where: str
    applies: bool  # False: nothing to check (no obstacles)
    violated: bool
    thin: bool  # satisfied with a margin below the policy's fraction of the scale

    @property
    def status(self) -> str:
        if not self.applies:
            return "n/a"
        return "violated" if self.violated else "thin margin" if self.thin else "ok"


def _float(value) -> Optional[float]:
    if value is None or isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    return float(value)


def _time(value) -> str:
    value = _float(value)
    return "" if value is None else f"t = {value:.1f} s"


def _join(*parts: str) -> str:
    return ", ".join(p for p in parts if p) or "—"


def constraint_rows(view: PlanView, policy: MarginPolicy = MarginPolicy()) -> list[ConstraintRow]:
    m, unit, thin = view.metrics, view.unit, policy.thin_fraction
    rows: list[ConstraintRow] = []

    theta = _float(m.get("max_theta_deg"))
    if theta is not None:
        margin = view.theta_max_deg - theta
        joint = m.get("max_theta_joint")
        rows.append(ConstraintRow("bending angle θ ≤ θmax", f"{theta:.2f}°", f"{view.theta_max_deg:g}°",
                                  f"{margin:.2f}°", _join(_time(m.get("max_theta_time_s")),
                                                         f"joint {joint}" if isinstance(joint, int) else ""),
                                  True, margin <= 0, 0 < margin < thin * view.theta_max_deg))

    clearance = _float(m.get("min_clearance"))
    if clearance is None or not view.obstacles:
        rows.append(ConstraintRow("clearance to the obstacle envelopes ≥ 0", "no obstacles", "0", "—", "—", False,
                                  False, False))
    else:
        link, obstacle = m.get("clearance_link"), m.get("clearance_obstacle_id")
        rows.append(ConstraintRow("clearance to the obstacle envelopes ≥ 0", format_length(clearance, unit),
                                  f"0 {unit}", format_length(clearance, unit),
                                  _join(_time(m.get("clearance_time_s")),
                                        f"link {link}" if isinstance(link, int) else "",
                                        f"obstacle #{obstacle}" if isinstance(obstacle, int) else ""),
                                  True, clearance <= 0, 0 < clearance < thin * view.diameter))

    for key, name in (("workspace_violation", "distance outside the tank (wall clearance included)"),
                      ("entrance_violation", "miss of the entrance hole")):
        value = _float(m.get(key))
        if value is not None:
            rows.append(ConstraintRow(f"{name} = 0", format_length(value, unit), f"0 {unit}",
                                      "none" if value == 0 else f"exceeded by {format_length(value, unit)}", "—",
                                      True, value > 0, False))

    rise = _float(m.get("max_base_s"))
    if rise is not None:
        margin = view.feed_limit - rise
        rows.append(ConstraintRow("base feed ≤ feed limit", format_length(rise, unit),
                                  format_length(view.feed_limit, unit), format_length(margin, unit), "—",
                                  True, margin < 0, 0 <= margin < thin * view.feed_limit))
    return rows
