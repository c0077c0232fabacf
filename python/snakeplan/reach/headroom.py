"""How far sideways a bend-limited chain can reach below the ceiling: a sound upper bound.

Used by the ``headroom`` certificate (reach/certificates.py). Let joint p be the first joint above
the floor (p = 0 when the base itself is), so joints 0 .. p - 1 lie below the floor within a (the
entrance radius less the link radius) of the rail axis, and let phi_k be link k's angle from +z
(the rail). For every feasible last pose:

- |phi_{k+1} - phi_k| <= the bend between links k and k + 1 < theta_max (the angle between two
  unit vectors is at least the difference of their angles from a third), and phi_1 < theta_max
  from the rail;
- links 1 .. p - 1 have both ends in that cylinder, so sin phi_k <= 2 a / l; when theta_max <=
  pi - 2 beta (beta = asin(min(1, 2 a / l))) none of them can turn downwards (it would have to
  jump over (beta, pi - beta)), so phi_p < beta + theta_max;
- the horizontal distance from joint p - 1 to the tip is at most l sum_{k>=p} sin phi_k.

Without a dip (no joint after p below the floor), every joint after p - 1 lies between the floor
and the ceiling of the interior (a joint above the floor is in the interior box): z_j = z_{p-1} +
l sum_{k<=j} cos phi_k. A dip (a joint after p below the floor again, necessarily in the hole)
is possible only from the first link at which the program below lets a joint go below the floor;
reach/certificates.py then bounds what follows the last joint below the floor, m, with any first
bend, from the hole.

``lateral_reach`` computes the largest such sum over angle sequences ending at the tip's height
by dynamic programming over bins of (phi, z) that over-approximate every real sequence: a bin holds
a range of angles and heights, a link in angle bin j moves the height by l [cos(top of j),
cos(bottom of j)] (widened by a bin), a move to a height bin is kept when it can reach it, and each
link counts the largest sin phi of its bin. Every real sequence passes through a chain of bins the
program keeps, with a sum no larger than the program's, so the bound is never too small (coarser
bins only make it larger). The walls, obstacles and the links' azimuths are ignored: each only
removes chains.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.ndimage import maximum_filter1d

ANGLE_BIN_DEG = 2.0
HEIGHT_BIN = 0.025  # times the link length


@dataclass(frozen=True)
class Chain:
    """The chain from joint p - 1 to the tip and the heights its joints may take (relative to the
    entrance)."""

    links: int            # n - p + 1
    link_length: float
    theta_max: float      # radians
    first_bend: float     # phi_p < first_bend
    start_low: float      # joint p - 1's height range
    start_high: float
    floor: float          # every joint after p - 1 lies between the floor and the ceiling
    ceiling: float
    dip_from: int = 1     # the first link (0-based) whose end could be a dip below the floor


def _angle_bins(theta: float) -> tuple[np.ndarray, np.ndarray, int]:
    count = max(1, math.ceil(180.0 / ANGLE_BIN_DEG))
    edges = np.linspace(0.0, math.pi, count + 1)
    lo, hi = edges[:-1], edges[1:]
    # bins i and j hold angles less than theta apart when (|i - j| - 1) * width < theta
    # (a superset: the program may allow a few more moves than the chain has, never fewer)
    return lo, hi, int(math.floor(theta / (math.pi / count))) + 1


def lateral_reach(chain: Chain, tip_heights: np.ndarray) -> tuple[np.ndarray, int | None]:
    """Upper bound (k,) of the horizontal distance from the chain's first joint to a tip at each
    height (-inf where no chain between the floor and the ceiling ends at that height), and the
    first link (0-based, from ``dip_from``) whose end might lie below the floor (None: none)."""
    heights = np.asarray(tip_heights, dtype=float).reshape(-1)
    l = chain.link_length
    step = HEIGHT_BIN * l
    base = min(chain.start_low, chain.floor) - 2.0 * step
    top = max(chain.ceiling, chain.start_high) + 2.0 * step
    zcount = int(math.ceil((top - base) / step)) + 1
    bottoms = base + step * np.arange(zcount)
    # a bin [bottom, bottom + step] may hold a joint when it meets [floor, ceiling]
    slab = (bottoms + step >= chain.floor) & (bottoms <= chain.ceiling)
    below = bottoms < chain.floor
    dip = None
    lo, hi, reach = _angle_bins(chain.theta_max)
    sin_top = np.where((lo <= 0.5 * math.pi) & (hi >= 0.5 * math.pi), 1.0, np.maximum(np.sin(lo), np.sin(hi)))
    gain = l * sin_top
    # height moves of a link in each angle bin, in whole bins, widened by one on each side
    low_move = np.floor(l * np.cos(hi) / step).astype(int) - 1
    high_move = np.floor(l * np.cos(lo) / step).astype(int) + 2  # + 1 for the bin's own width
    start = (bottoms + step >= chain.start_low) & (bottoms <= chain.start_high)
    first = lo < chain.first_bend
    value = np.full((len(lo), zcount), -np.inf)
    value[np.ix_(first, start)] = 0.0  # "from" values for the first link
    for k in range(chain.links):
        if k > 0:
            value = maximum_filter1d(value, size=2 * reach + 1, axis=0, mode="constant", cval=-np.inf)
        moved = np.full_like(value, -np.inf)
        for shift in range(int(low_move.min()), int(high_move.max()) + 1):
            rows = (low_move <= shift) & (shift <= high_move)
            if not rows.any() or abs(shift) >= zcount:
                continue
            if shift >= 0:
                src, dst = slice(0, zcount - shift), slice(shift, zcount)
            else:
                src, dst = slice(-shift, zcount), slice(0, zcount + shift)
            moved[rows, dst] = np.maximum(moved[rows, dst], value[rows, src] + gain[rows, None])
        if dip is None and k >= chain.dip_from and np.isfinite(moved[:, below]).any():
            dip = k
        moved[:, ~slab] = -np.inf
        value = moved
        if not np.isfinite(value).any():
            return np.full(len(heights), -np.inf), dip
    best = value.max(axis=0)  # per height bin
    index = np.floor((heights - base) / step).astype(int)
    out = np.full(len(heights), -np.inf)
    for offset in (-1, 0, 1):  # a height on a bin edge belongs to both bins; one more for rounding
        near = np.clip(index + offset, 0, zcount - 1)
        inside = (index + offset >= 0) & (index + offset < zcount)
        out = np.where(inside, np.maximum(out, best[near]), out)
    return out, dip
