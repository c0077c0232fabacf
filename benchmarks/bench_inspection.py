"""Inspection tasks in the paper's tank: K random floor and wall targets (K = 5, 10, 20), in the
given order (cut into as many insertions as it needs) and in the "best" order (grouping and
order searched: exact for <= 7 targets, nearest neighbour + 2-opt/or-opt beyond; every
insertion checked by the planner). Two target kinds:

  * ``approach``: each target approached along its surface normal (the tip travels into the
    floor or wall), tolerance 5 deg, stand-off 0 - such a target must end its insertion;
  * ``points``: the same points without an approach (any number per insertion).

Printed per case: targets reached, insertions, total feed (base travel in and out), total
motion time (each insertion's time-optimal timing under the default actuator limits, in and
out; "feed" in the objective column when an insertion could not be timed and the feed was
compared instead), planning time, planner calls, the search, and for "best" which candidate won
(the given order's split is always one). The planner stops at the first feasible path here
(``--stop converged`` to change). Wall-clock times on a shared machine are noisy.

    python benchmarks/bench_inspection.py [--sizes 5 10 20] [--seed 1] [--budget 180]
"""
from __future__ import annotations

import os

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

import argparse  # noqa: E402
import sys  # noqa: E402

import numpy as np  # noqa: E402

from snakeplan.inspection import plan_inspection  # noqa: E402
from snakeplan.inspection_targets import make_target  # noqa: E402
from snakeplan.scenario import load_scenario  # noqa: E402


def random_targets(k: int, rng: np.random.Generator, with_approach: bool):
    """Half on the floor (away from the hole), half on the four walls (z in [5, 25])."""
    out = []
    while len(out) < k:
        if len(out) % 2 == 0:
            at = (float(rng.uniform(-55, 55)), float(rng.uniform(-35, 35)), 0.0)
            if np.hypot(at[0], at[1]) < 15:
                continue
            normal = (0.0, 0.0, -1.0)
        else:
            wall = int(rng.integers(4))
            z = float(rng.uniform(5, 25))
            if wall < 2:
                at = (60.0 if wall == 0 else -60.0, float(rng.uniform(-35, 35)), z)
                normal = (1.0 if wall == 0 else -1.0, 0.0, 0.0)
            else:
                at = (float(rng.uniform(-55, 55)), 40.0 if wall == 2 else -40.0, z)
                normal = (0.0, 1.0 if wall == 2 else -1.0, 0.0)
        target, errors = make_target(at, normal if with_approach else None, 5.0)
        assert not errors
        out.append(target)
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sizes", type=int, nargs="+", default=[5, 10, 20])
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--budget", type=float, default=180.0, help="Time budget (s) of one order search.")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--stop", default="first-feasible", choices=["first-feasible", "converged"])
    args = parser.parse_args(argv)
    s = load_scenario("paper-5.1").with_overrides(threads=args.threads, stop=args.stop)
    header = f"{'kind':9} {'K':>3} {'order':6} {'reached':>8} {'insertions':>10} {'feed':>9} {'motion s':>9} " \
             f"{'objective':>9} {'planning s':>10} {'plans':>6} {'search':>13} {'chosen':>6}"
    print(header)
    print("-" * len(header))
    for kind in ("approach", "points"):
        for k in args.sizes:
            targets = random_targets(k, np.random.default_rng(args.seed * 1000 + k), kind == "approach")
            for order in ("given", "best"):
                r = plan_inspection(s, targets, order=order, time_budget_s=args.budget, split_given=True)
                plans = r.planner_calls
                search = ("exact" if r.exact else "heuristic") + ("" if r.complete else "+cut")
                time_s = r.total_motion_time_s
                motion = f"{time_s:9.1f}" if time_s is not None else f"{'-':>9}"
                objective = "time" if r.objective == "motion_time_s" else "feed"
                print(f"{kind:9} {k:3d} {order:6} {r.reached:5d}/{k:<2d} {len(r.insertions):10d} {r.total_feed:9.1f} "
                      f"{motion} {objective:>9} {r.planning_time_s:10.1f} {plans:6d} {search:>13} "
                      f"{r.chosen if order == 'best' else '':>6}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
