"""Sizes of requested work, checked before anything is allocated.

Every option that multiplies into an array (export --period, verify --substeps, coverage
--grid, sweep ranges, links, portions, dense substeps, threads) is sized first; a request that
cannot fit is refused with a ``SizeError`` naming the option, instead of a MemoryError (or an
abort in the OpenMP runtime) minutes later.
"""
from __future__ import annotations

import math

# Largest arrays a single request may ask for. A joint position is 3 doubles; the dense replay
# and the clearance check hold a few arrays of that size at once.
MAX_JOINT_POSITIONS = 4_000_000
MAX_TRAJECTORY_ROWS = 2_000_000
MAX_GRID_CELLS = 2_000_000
MAX_SWEEP_RUNS = 10_000      # designs in one sweep (and values in one range)
MAX_TASKS = 1_000_000        # plans in one coverage or sweep (designs x targets)
MAX_LINKS = 10_000           # modules of an arm (scenario and plan.json)
MAX_DENSE_SUBSTEPS = 10_000  # dense re-check poses per portion (scenario and plan.json)


class SizeError(ValueError):
    """A request too large to fit; the message names the option."""


def check_count(option: str, count: float, limit: int, what: str) -> int:
    """``count`` (may be a float, infinite or an int too large for a float) as an int, or SizeError
    if it exceeds ``limit``."""
    try:
        count = float(count)
    except OverflowError:
        count = math.inf
    if not math.isfinite(count) or count > limit:
        shown = "an unbounded number of" if not math.isfinite(count) else f"{count:.4g}"
        raise SizeError(f"{option}: would need {shown} {what} (at most {limit:,}); choose a smaller request")
    return int(count)
