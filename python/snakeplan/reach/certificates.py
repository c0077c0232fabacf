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

- ``headroom``: for the same m, the tip's horizontal distance from J_m is at most the largest
  l sum sin(phi_k) of angle sequences that keep the joints after m between the floor and the
  ceiling of the interior and end at the tip's height (reach/headroom.py: a dynamic program over
  bins that over-approximate every sequence). A target is certified by ``curvature`` when the
  cones alone rule out every m, else by ``headroom`` when for every m the cones or the headroom
  bound rule it out.
- ``workspace``: the tip itself (a joint) lies above the floor outside the interior box (the tank
  shrunk by its wall clearance), or below the floor farther from the rail axis than a.
- ``obstacle``: the tip lies closer to an obstacle than the link radius plus the safety margin
  (the tip link's clearance is then negative); for a mesh the unsigned distance to its triangles
  is used, which is never more than the distance the engine measures.

Apart from the ceiling and floor in ``headroom`` and the tip in ``workspace`` and ``obstacle``,
obstacles and walls are ignored (each only removes paths), so a certified target is unreachable by
every planner run; tests/python/test_certificates.py checks this against random chains and
against the planner itself.
"""
from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from snakeplan.reach.headroom import Chain, lateral_reach

FEED = "feed"
CURVATURE = "curvature"
HEADROOM = "headroom"
WORKSPACE = "workspace"
OBSTACLE = "obstacle"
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


def _tip_outside(scenario: Mapping[str, Any], tips: np.ndarray, hole: float, tol: float) -> tuple[np.ndarray, np.ndarray]:
    """(workspace, obstacle) masks: tips no last pose can hold (the workspace and obstacle certificates)."""
    from snakeplan.shapes import bounding_radius, signed_distance

    tank = scenario["tank"]
    entrance = np.asarray(tank.get("entrance", (0.0, 0.0, 0.0)), dtype=float)
    workspace = np.zeros(len(tips), dtype=bool)
    if "min" in tank and "max" in tank:
        clearance = float(tank.get("wall_clearance", 0.0))
        lo = np.asarray(tank["min"], dtype=float) + [clearance, clearance, 0.0]
        hi = np.asarray(tank["max"], dtype=float) - clearance
        above = tips[:, 2] >= lo[2]
        outside = np.maximum(lo - tips, tips - hi).max(axis=1)
        off_axis = np.hypot(tips[:, 0] - entrance[0], tips[:, 1] - entrance[1])
        workspace = np.where(above, outside > tol, off_axis > hole + tol)
    obstacle = np.zeros(len(tips), dtype=bool)
    inflation = 0.5 * float(scenario["manipulator"]["diameter"]) + float(scenario.get("safety_margin", 0.0))
    for shape in scenario.get("obstacles", []):
        near = ~obstacle & (np.linalg.norm(tips - np.asarray(shape["center"], dtype=float), axis=1)
                            < bounding_radius(shape) + inflation)
        if near.any():
            distance = signed_distance(tips[near], shape)
            if shape["type"] == "mesh":
                distance = np.abs(distance)  # unsigned: the engine may treat the mesh as a surface
            obstacle[np.flatnonzero(near)] = distance < inflation - tol
    return workspace, obstacle


def _headroom_chain(p: int, n: int, l: float, theta: float, hole: float, floor: float, ceiling: float,
                    t_max: float) -> Chain | None:
    """The chain from joint p - 1 (p: the first joint above the floor) for reach/headroom.py, or
    None when no pose has that p."""
    if p == 0:  # the base above the floor
        return Chain(n, l, theta, theta, floor, min(t_max, ceiling), floor, ceiling, 0) if t_max >= floor else None
    beta = math.asin(min(1.0, 2.0 * hole / l))
    first_bend = theta if p == 1 else min(p * theta, beta + theta if theta <= math.pi - 2.0 * beta else math.pi)
    low, high = floor - l, min(floor, t_max) if p == 1 else floor
    return Chain(n - p + 1, l, theta, first_bend, low, high, floor, ceiling) if high >= low else None


def _headroom_possible(rho: np.ndarray, zeta: np.ndarray, n: int, l: float, theta: float, hole: float,
                       floor: float, ceiling: float, t_max: float, tol: float) -> np.ndarray:
    """Mask of the tips the headroom bound allows (reach/headroom.py): for some p without a dip,
    or after the last joint below the floor m, at or after the first joint that can dip."""
    allowed = np.zeros(len(rho), dtype=bool)
    first_dip = n + 1
    for p in range(n + 1):
        chain = _headroom_chain(p, n, l, theta, hole, floor, ceiling, t_max)
        if chain is None:
            continue
        reach, dip = lateral_reach(chain, zeta)
        allowed |= rho <= (0.0 if p <= 1 else hole) + reach + tol
        if dip is not None:
            first_dip = min(first_dip, p + dip)  # joint p + dip: the end of link p + dip (1-based)
    for m in range(first_dip, n):  # a dip: m is in the hole; any bend, no later joint below the floor
        chain = Chain(n - m, l, theta, math.pi, floor - l, floor, floor, ceiling, n)
        allowed |= rho <= hole + lateral_reach(chain, zeta)[0] + tol
    return allowed


def certify_unreachable(scenario: Mapping[str, Any], tips: np.ndarray) -> list[str]:
    """For each tip point (k, 3): "" if it may be reachable, else the reason it is certified
    unreachable (its first word is the certificate: ``feed``, ``workspace``, ``obstacle``,
    ``curvature`` or ``headroom``)."""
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
    workspace, obstacle = _tip_outside(scenario, tips, hole, tol)
    ceiling = min(float(tank["max"][2]) - float(tank.get("wall_clearance", 0.0)) - entrance[2] if "max" in tank
                  else math.inf, max(floor, t_max) + length)  # no joint rises higher than that anyway
    alphas = np.minimum(theta * np.arange(1, n + 1), math.pi)
    psi = np.linspace(0.0, math.pi, PSI_SAMPLES)
    cones = l * np.cos(np.maximum(0.0, psi[:, None] - alphas[None, :]))  # (P, n): link k's share
    possible = (zeta < floor) & (rho <= hole + tol)  # m = n: the tip itself below the floor, in the hole
    by_cones = possible.copy()  # some m the cones allow
    todo = ~beyond & ~workspace & ~obstacle & ~possible
    for m in range(n):
        if not todo.any():
            break
        at = np.flatnonzero(todo)
        fits = _some_height_fits(rho[at] - (0.0 if m == 0 else hole), zeta[at], cones[:, m:].sum(axis=1), psi,
                                 floor - l, t_max if m == 0 else floor, tol)
        by_cones[at[fits]] = True
        todo &= ~by_cones
    by_headroom = possible.copy()  # the headroom bound allows
    todo = by_cones & ~beyond & ~workspace & ~obstacle & ~possible
    if todo.any():
        at = np.flatnonzero(todo)
        by_headroom[at] = _headroom_possible(rho[at], zeta[at], n, l, theta, hole, floor, ceiling, t_max, tol)
    possible = by_cones & by_headroom
    reasons = []
    for k in range(len(tips)):
        if beyond[k]:
            reasons.append(f"{FEED}: {nearest[k]:.3g} from the nearest base position the feed limit {feed:g} "
                           f"allows, more than the arm's {length:g}")
        elif workspace[k]:
            reasons.append(f"{WORKSPACE}: the tip would lie outside the tank interior (the tank shrunk by its wall "
                           "clearance) and not in the entrance hole")
        elif obstacle[k]:
            reasons.append(f"{OBSTACLE}: the tip would lie inside an obstacle's envelope (link radius + safety margin)")
        elif not by_cones[k]:
            reasons.append(f"{CURVATURE}: no chain of {n} x {l:g} bending at most "
                           f"{math.degrees(theta):g} deg per joint and entering through the hole ends here")
        elif not possible[k]:
            reasons.append(f"{HEADROOM}: no chain of {n} x {l:g} bending at most {math.degrees(theta):g} deg per "
                           f"joint and staying between the floor and the ceiling (z <= {ceiling + entrance[2]:g}) "
                           "ends here")
        else:
            reasons.append("")
    return reasons
