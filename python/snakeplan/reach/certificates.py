"""Cheap certificates that no plan can reach a target, checked before any search.

They bound the arm's last pose only, which every feasible plan must have (the evaluation's own
constraints, cpp/src/evaluation.cpp and tank.cpp): the base on the rail line through the
entrance (along +z) at B = entrance + t z with t <= feed_limit - arm_length (the base starts
arm_length below the entrance and rises at most the feed limit); n links of length l, link 1
bent at most theta_max from the rail and each next link at most theta_max from the one before,
so link k points within alpha_k = min(k theta_max, pi) of +z; every joint below the floor plane
within a = entrance radius - link radius of the rail axis.

- ``feed``: |T - B| <= n l for some admissible t (the arm cannot be longer than itself).
- ``curvature``: let joint m be the last joint below the floor (m = 0: none but possibly the
  base). It lies within a of the axis, at most one link below the floor (joint m + 1 is not
  below it), and links m .. n - 1 lead from it to the tip. For every unit d at angle psi from +z
  in the plane of z and T's radial direction, d . (T - J_m) <= l sum_{k > m} cos(max(0, psi -
  alpha_k)) (the support function of the cones the links point in). Sampling psi keeps only
  some of these necessary conditions, so the certificate stays sound; each is linear in J_m's
  height, so the admissible heights form an interval. A target is certified when that interval
  is empty for every m.

Obstacles, the walls and the ceiling are ignored (each only removes paths), so a certified target
is unreachable by every planner run; tests/python/test_certificates.py checks this against
random chains and against the planner itself.
"""
from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

FEED = "feed"
CURVATURE = "curvature"
PSI_SAMPLES = 181
_TOLERANCE = 1e-9  # relative to the arm length: targets on the boundary are never certified


def _arm(scenario: Mapping[str, Any]) -> tuple[int, float, float, float]:
    arm = scenario["manipulator"]
    n, l = int(arm["num_links"]), float(arm["link_length"])
    feed = float(arm.get("feed_limit") or 0.0)
    feed = feed if feed > 0.0 else n * l
    return n, l, math.radians(float(arm["theta_max_deg"])), feed


def _some_height_fits(rho: np.ndarray, zeta: np.ndarray, support: np.ndarray, psi: np.ndarray, low: float,
                      high: float, tol: float) -> np.ndarray:
    """Mask of the points (rho, zeta) for which some height z in [low, high] meets
    rho sin(psi) + (zeta - z) cos(psi) <= support(psi) at every sampled psi."""
    s, c = np.sin(psi), np.cos(psi)
    g = support[None, :] + tol - rho[:, None] * s[None, :] - zeta[:, None] * c[None, :]  # -z cos <= g
    level = np.abs(c) < 1e-12
    bound = -g / np.where(level, 1.0, c)[None, :]
    lower = np.maximum(np.where((c > 0) & ~level, bound, -np.inf).max(axis=1), low)
    upper = np.minimum(np.where((c < 0) & ~level, bound, np.inf).min(axis=1), high)
    return ~(level[None, :] & (g < 0)).any(axis=1) & (lower <= upper + tol)


def certify_unreachable(scenario: Mapping[str, Any], tips: np.ndarray) -> list[str]:
    """For each tip point (k, 3): "" if it may be reachable, else the reason it is certified
    unreachable (its first word is the certificate, ``feed`` or ``curvature``)."""
    tips = np.asarray(tips, dtype=float).reshape(-1, 3)
    n, l, theta, feed = _arm(scenario)
    length = n * l
    tank = scenario["tank"]
    entrance = np.asarray(tank.get("entrance", (0.0, 0.0, 0.0)), dtype=float)
    floor = float(tank["min"][2]) - entrance[2] if "min" in tank else 0.0
    hole = max(0.0, 0.5 * float(tank.get("entrance_diameter", 0.0)) - 0.5 * float(scenario["manipulator"]["diameter"]))
    rel = tips - entrance
    rho = np.hypot(rel[:, 0], rel[:, 1])
    zeta = rel[:, 2]
    t_max = feed - length
    tol = _TOLERANCE * length
    nearest = np.hypot(rho, np.maximum(zeta - t_max, 0.0))  # feed: the nearest admissible base point
    beyond = nearest > length + tol
    alphas = np.minimum(theta * np.arange(1, n + 1), math.pi)
    psi = np.linspace(0.0, math.pi, PSI_SAMPLES)
    cones = l * np.cos(np.maximum(0.0, psi[:, None] - alphas[None, :]))  # (P, n): link k's share
    possible = (zeta < floor) & (rho <= hole + tol)  # m = n: the tip itself below the floor, in the hole
    todo = ~beyond & ~possible
    for m in range(n):
        if not todo.any():
            break
        support = cones[:, m:].sum(axis=1)
        high = t_max if m == 0 else floor
        fits = _some_height_fits(rho[todo] - (0.0 if m == 0 else hole), zeta[todo], support, psi, floor - l, high, tol)
        possible[np.flatnonzero(todo)[fits]] = True
        todo &= ~possible
    reasons = []
    for k in range(len(tips)):
        if beyond[k]:
            reasons.append(f"{FEED}: {nearest[k]:.3g} from the nearest base position the feed limit {feed:g} "
                           f"allows, more than the arm's {length:g}")
        elif not possible[k]:
            reasons.append(f"{CURVATURE}: no chain of {n} x {l:g} bending at most "
                           f"{math.degrees(theta):g} deg per joint and entering through the hole ends here")
        else:
            reasons.append("")
    return reasons


def certificate_kind(reason: str) -> str:
    """``feed``, ``curvature`` or "" (not certified) from a reason of ``certify_unreachable``."""
    return reason.split(":", 1)[0] if reason else ""

