"""Time-optimal timing of the paper cases: total motion time under the default limits, the
engine (timing.hpp) vs the toppra package on the same path and grid, and the cost of the timing
as a share of the planning time.

    PYTHONPATH=python python benchmarks/bench_timing.py [--substeps 128] [--repeat 20]

Plans paper-5.1, 5.2 and 5.3 with their built-in settings (5.3 pins seed 6), then times the
continuous commands + timing (C++ through the binding, best of --repeat) and toppra 0.6 on the
engine's grid (the plan's steps split into --substeps). Prints one row per case. "timing ms" is
what planning pays for the timing (``PlanResult.timing_fields``: the engine's commands and timing
from the result's arrays, plan.json's timing table), best of --repeat; reading a plan.json dict
back (``view_plan``, ~1-2 ms) is not part of planning and is not counted.
"""
from __future__ import annotations

import argparse
import time

from _shared.toppra_reference import toppra_time
from snakeplan import planning, timing


def timing_cost(result: planning.PlanResult, substeps: int) -> None:
    """The timing work ``PlanResult.to_dict`` does (``PlanResult.timing_fields``), at ``substeps``."""
    planning.timed_fields(result.timed_motion(substeps), result.metrics, result.scenario.limits)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--substeps", type=int, default=timing.TIMING_SUBSTEPS)
    parser.add_argument("--repeat", type=int, default=20)
    args = parser.parse_args()
    limits = timing.MotionLimits()
    print(f"default limits: {limits.to_dict()}; timing grid: {args.substeps} substeps per plan interval")
    print(f"{'case':10} {'steps':>5} {'ours s':>9} {'toppra s':>9} {'ours/toppra':>11} {'timing ms':>10} "
          f"{'toppra ms':>10} {'plan s':>7} {'timing share':>12}")
    for case in ("paper-5.1", "paper-5.2", "paper-5.3"):
        start = time.perf_counter()
        result = planning.plan(case)
        plan_seconds = time.perf_counter() - start
        plan = result.to_dict()
        timed = timing.timed_motion(plan, substeps=args.substeps)
        best = float("inf")
        for _ in range(args.repeat):  # what planning pays for the timing: the typed plan, the engine, the table
            t0 = time.perf_counter()
            timing_cost(result, args.substeps)
            best = min(best, time.perf_counter() - t0)
        t0 = time.perf_counter()
        reference, _ = toppra_time(timed, limits)
        toppra_seconds = time.perf_counter() - t0
        print(f"{case:10} {timed.num_steps:5d} {timed.total_time:9.3f} {reference:9.3f} "
              f"{timed.total_time / reference:11.4f} {1e3 * best:10.2f} {1e3 * toppra_seconds:10.1f} "
              f"{plan_seconds:7.2f} {best / plan_seconds:12.3%}")


if __name__ == "__main__":
    main()
