"""Checks of targets with an approach direction in a plan.json (``target_details``), from the
stored motion alone: the tip's direction of travel on arrival at each target, estimated by the
second-order backward difference of the tip positions at the three steps before and at the
target (exact for a locally quadratic path), is within the target's tolerance plus
``DIRECTION_SLACK_DEG`` (the estimate's own error on a sampled curve), and with a tolerance > 0
the tip link (the last link, where a camera looks) is within it exactly; and the tip stops at the
stand-off: |at - tip| = standoff, on the approach line.
"""
from __future__ import annotations

import math

import numpy as np

from snakeplan.plan_view import Plan

DIRECTION_SLACK_DEG = 0.5


def arrival_directions(tips: np.ndarray, steps: list[int]) -> list[np.ndarray]:
    """Unit direction of travel of the tip arriving at each step in ``steps``."""
    out = []
    for k in steps:
        if k >= 2:
            d = 3.0 * tips[k] - 4.0 * tips[k - 1] + tips[k - 2]
        elif k >= 1:
            d = tips[k] - tips[k - 1]
        else:
            d = np.zeros(3)
        norm = float(np.linalg.norm(d))
        out.append(d / norm if norm > 0 else d)
    return out


def approach_checks(plan: Plan, joints: np.ndarray, tol: float) -> list[tuple[str, bool, str]]:
    """(name, passed, detail) of the "approach directions" and "stand-off" checks."""
    details, targets = plan.target_details or [], plan.targets
    tips = joints[:, -1]
    steps, step = [], 0
    for target in targets:  # the step at which the tip reaches each target, in order
        gaps = np.linalg.norm(tips[step:] - target, axis=1)
        step += int(np.argmin(gaps))
        steps.append(step)
    worst_excess, worst_text, checked = -math.inf, "", 0
    standoff_error, standoff_text = 0.0, ""
    for k, (detail, direction) in enumerate(zip(details, arrival_directions(tips, steps))):
        if detail.get("approach") is None:
            continue
        checked += 1
        a = np.asarray(detail["approach"], dtype=float)
        a = a / np.linalg.norm(a)
        angle = math.degrees(math.acos(max(-1.0, min(1.0, float(direction @ a)))))
        tolerance = float(detail.get("approach_tolerance_deg") or 0.0)
        link = joints[steps[k], -1] - joints[steps[k], -2]
        link_angle = math.degrees(math.acos(max(-1.0, min(1.0, float(link @ a) / float(np.linalg.norm(link))))))
        excess = angle - tolerance - DIRECTION_SLACK_DEG
        if tolerance > 0.0:  # with a tolerance the tip link itself must be within it, exactly
            excess = max(excess, link_angle - tolerance - 1e-9)
        if excess > worst_excess:
            worst_excess = excess
            worst_text = (f"target {k}: arrives {angle:.3f} deg from its approach, tip link {link_angle:.3f} deg "
                          f"(tolerance {tolerance:g} deg)")
        at = np.asarray(detail["at"], dtype=float)
        offset = at - tips[steps[k]]
        along = float(offset @ a)
        error = max(abs(along - float(detail.get("standoff") or 0.0)), float(np.linalg.norm(offset - along * a)))
        if error >= standoff_error:
            standoff_error = error
            standoff_text = (f"target {k}: tip {float(np.linalg.norm(offset)):.6g} from the point, stand-off "
                             f"{float(detail.get('standoff') or 0.0):g}")
    if checked == 0:
        return []
    return [("approach directions", bool(worst_excess <= 0.0),
                  f"{checked} approach(es); worst {worst_text} (+{DIRECTION_SLACK_DEG} deg for the sampled estimate)"),
            ("stand-off", bool(standoff_error <= tol), f"largest error {standoff_error:.3g}; {standoff_text}")]
