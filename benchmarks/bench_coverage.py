"""Coverage throughput: plans per second for a 5 cm floor grid of paper-5.1 with 1 and 2 local
worker processes (one planner thread each), and the projected time of a full design sweep
(12-16 modules x 5-9 cm links x 30-60 deg) at 2 cm on a 100-core cluster.

    python benchmarks/bench_coverage.py [--every K] [--sample N]

--every K plans every K-th grid target only (default 1: the whole grid); the projection's time
per plan comes from N random (design, target) pairs of the full 2 cm sweep, since plans with
longer arms, more modules or tighter limits do not cost the same as the paper's design.
"""
from __future__ import annotations

import argparse
import os
import random
import time

import numpy as np

from snakeplan.reach.api import prepare_scenario, task_scenario
from snakeplan.reach.grid import target_grid
from snakeplan.reach.runner import run_tasks
from snakeplan.reach.design_sweep import design_grid
from snakeplan.reach.tasks import TIMING_FIELDS, Design, build_tasks

SWEEP = dict(links=range(12, 17), link_lengths=[5.0, 6.0, 7.0, 8.0, 9.0], theta_max_deg=range(30, 61, 5))
CLUSTER_CORES = 100


def strip(rows: list[dict]) -> list[dict]:
    return [{k: v for k, v in r.items() if k not in TIMING_FIELDS} for r in rows]


def timed_run(tasks, workers: int) -> tuple[float, list[dict]]:
    start = time.perf_counter()
    rows = run_tasks(tasks, workers=workers)
    return time.perf_counter() - start, rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--every", type=int, default=1, help="plan every K-th target of the 5 cm grid")
    parser.add_argument("--sample", type=int, default=48, help="random sweep plans timed for the projection")
    args = parser.parse_args()

    scenario = prepare_scenario("paper-5.1")
    plain = task_scenario(scenario)
    arm = scenario.manipulator
    grid = target_grid(plain, 5.0, "floor")
    targets = grid.targets[:: args.every]
    tasks = build_tasks(plain, targets, [Design(arm.num_links, arm.link_length, arm.theta_max_deg)], base_seed=1)
    p = scenario.planner
    print(f"load average at the start: {' '.join(f'{v:.1f}' for v in os.getloadavg())} (other work slows wall times)")
    print(f"paper-5.1, 5 cm floor grid: {len(grid.targets)} targets, planning {len(tasks)}"
          + (f" (every {args.every}th)" if args.every > 1 else " (all)")
          + f"; swarm {p.swarm_size or 'default'}, iterations {p.iterations or 'default'}, stop {p.stop}; "
          f"{os.cpu_count()} cores")
    one_s, one = timed_run(tasks, 1)
    two_s, two = timed_run(tasks, 2)
    assert strip(one) == strip(two), "1 and 2 workers must give identical results"
    reached = sum(r["feasible"] for r in one)
    plan_cpu = np.array([r["cpu_s"] for r in one])
    print(f"  reached {reached} of {len(tasks)} ({100 * reached / len(tasks):.1f} %); CPU time per plan: "
          f"mean {plan_cpu.mean() * 1e3:.1f} ms, median {np.median(plan_cpu) * 1e3:.1f} ms, max {plan_cpu.max() * 1e3:.0f} ms")
    rate_one, rate_two = len(tasks) / one_s, len(tasks) / two_s
    from distributed import LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster:
        start = time.perf_counter()
        on_dask = run_tasks(tasks, scheduler=cluster.scheduler_address)
        dask_s = time.perf_counter() - start
    assert strip(on_dask) == strip(one), "Dask must give the same results as the local pool"
    used = lambda rows, wall: sum(r["cpu_s"] for r in rows) / wall  # noqa: E731 - cores the plans got
    print(f"  1 worker : {one_s:7.2f} s  {rate_one:7.2f} plans/s  (the plans got {used(one, one_s):.2f} cores)")
    print(f"  2 workers: {two_s:7.2f} s  {rate_two:7.2f} plans/s  (the plans got {used(two, two_s):.2f} cores)   "
          f"ratio 2/1 = {rate_two / rate_one:.2f}x")
    cpu_two = float(np.mean([r["cpu_s"] for r in two]))
    print(f"  CPU time per plan, 2 workers / 1 worker = {cpu_two * 1e3:.1f} / {plan_cpu.mean() * 1e3:.1f} ms = "
          f"{cpu_two / plan_cpu.mean():.2f} (about 1: parallel plans do not slow each other down, so the 2/1 "
          f"wall ratio is bounded by the cores the machine has free, not by the runner)")
    print(f"  Dask, local cluster of 2 workers: {dask_s:7.2f} s  {len(tasks) / dask_s:7.2f} plans/s   "
          f"ratio to the 2-process pool = {two_s / dask_s:.2f}x (cluster start-up excluded, client connection included)")

    designs = design_grid(**SWEEP)
    full_floor = target_grid(plain, 2.0, "floor").targets
    full_all = target_grid(plain, 2.0, "all").targets
    rng = random.Random(7)
    pairs = [(rng.choice(designs), tuple(full_floor[rng.randrange(len(full_floor))])) for _ in range(args.sample)]
    sample = [t for d, target in pairs for t in build_tasks(plain, [target], [d], base_seed=1)]
    sample_s, sample_rows = timed_run(sample, 2)
    per_plan = float(np.mean([r["cpu_s"] for r in sample_rows]))  # CPU seconds: not inflated by other load
    print(f"projection: {len(designs)} designs ({len(SWEEP['links'])} x {len(SWEEP['link_lengths'])} x "
          f"{len(SWEEP['theta_max_deg'])}); {len(sample)} random (design, 2 cm floor target) plans: mean CPU time "
          f"{per_plan:.3f} s per plan (reached {sum(r['feasible'] for r in sample_rows)})")
    for label, count in (("floor", len(full_floor)), ("all surfaces", len(full_all))):
        plans = len(designs) * count
        hours = plans * per_plan / CLUSTER_CORES / 3600
        print(f"  2 cm {label}: {len(designs)} x {count} = {plans} plans x {per_plan:.3f} CPU-s / "
              f"{CLUSTER_CORES} cores = {plans * per_plan / CLUSTER_CORES:.0f} s = {hours:.2f} h")
    print("  (cores as fast as this machine's, one plan per core, no scheduling overhead counted)")
    print(f"load average at the end: {' '.join(f'{v:.1f}' for v in os.getloadavg())} on {os.cpu_count()} cores")


if __name__ == "__main__":
    main()
