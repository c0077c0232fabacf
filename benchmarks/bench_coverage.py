"""Coverage, old against new in one run on one machine: today's cold converged coverage (every
target planned from scratch to convergence) against the new default (first feasible path,
certificates of unreachability, warm starts in waves growing from reached cells), on paper-5.1's
floor at 5 cm and on the whole tank (floor, walls, ceiling) at 2 cm; then the projected time of a
full design sweep (12-16 modules x 5-9 cm x 30-60 deg) at 2 cm on a 100-core Dask cluster.

    python benchmarks/bench_coverage.py [--floor-grid 5] [--tank-grid 2] [--workers 1,2]
        [--old-every K] [--tank-old-every K] [--verify-sample N] [--skip-tank]
    python benchmarks/bench_coverage.py --summarise DIR   (a finished `snakeplan coverage --out DIR`)

The old runs may plan every K-th target only (--old-every, --tank-old-every); their totals are
then extrapolated (printed as such; their shares are those of the sample). Throughput is plans
run (reruns included) and targets decided per CPU-second of the plans (not inflated by other
load on the machine); wall times are as measured. The new default verifies every reached cell
(snakeplan.verify's path checks). The last lines compare the whole tank's new run with the target
(<= 4 min wall with the largest worker count, a reached share no lower than the cold run's).
"""
from __future__ import annotations

import argparse
import os
import time

import numpy as np

from snakeplan.reach.api import coverage, prepare_scenario, task_scenario
from snakeplan.reach.design_sweep import design_grid
from snakeplan.reach.grid import target_grid
from snakeplan.reach.runner import run_tasks
from snakeplan.reach.design import Design
from snakeplan.reach.tasks import TIMING_FIELDS, build_tasks

SWEEP = dict(links=range(12, 17), link_lengths=[5.0, 6.0, 7.0, 8.0, 9.0], theta_max_deg=range(30, 61, 5))
CLUSTER_CORES = 100
SCENARIO = "paper-5.1"


def old_run(spacing: float, surface: str, every: int, workers: int) -> dict:
    """Today's coverage: cold, converged, every (every-th) target planned."""
    scenario = prepare_scenario(SCENARIO, stop="converged")
    plain = task_scenario(scenario)
    arm = scenario.manipulator
    targets = target_grid(plain, spacing, surface).targets
    tasks = build_tasks(plain, targets[::every], [Design(arm.num_links, arm.link_length, arm.theta_max_deg)], 1)
    start = time.perf_counter()
    rows = run_tasks(tasks, workers=workers)
    wall = time.perf_counter() - start
    reached = sum(bool(r["feasible"]) for r in rows)
    return {"targets": len(targets), "planned": len(tasks), "plans": len(tasks), "wall": wall,
            "cpu": sum(r["cpu_s"] for r in rows), "reached": reached, "certified": 0, "not_found": len(rows) - reached,
            "rows": rows}


def new_run(spacing: float, surface: str, workers: int) -> dict:
    start = time.perf_counter()
    result = coverage(SCENARIO, spacing=spacing, surface=surface, seed=1, workers=workers)
    wall = time.perf_counter() - start
    table = result.table
    total = result.summary["total"]
    return {"targets": len(table), "planned": int((table["outcome"] != "certified").sum()),
            "plans": int(result.metadata["plans"]), "wall": wall,
            "cpu": float(table["cpu_s"].sum()), "reached": total["reached"], "certified": total["certified"],
            "not_found": total["not_found"], "waves": result.metadata["waves"], "table": table, "result": result}


def share(run: dict, key: str) -> str:
    return f"{100 * run[key] / run['planned' if key != 'certified' else 'targets']:.1f} %" if run["planned"] else "-"


def report(label: str, run: dict, workers: int) -> None:
    scale = run["targets"] / run["planned"] if run["planned"] else 1.0
    sampled = run.get("table") is None and run["planned"] < run["targets"]
    wall = run["wall"] * (scale if sampled else 1.0)
    cpu = run["cpu"] * (scale if sampled else 1.0)
    note = f" (planned {run['planned']} of {run['targets']}, totals extrapolated x{scale:.1f})" if sampled else ""
    base = run["targets"] if not sampled else run["planned"]
    plans = run["plans"] * (scale if sampled else 1.0)
    print(f"  {label:<26} {workers} worker{'s' if workers > 1 else ' '}: wall {wall:8.1f} s, CPU {cpu:8.1f} s, "
          f"{plans / cpu if cpu else float('inf'):6.2f} plans and {run['targets'] / cpu if cpu else float('inf'):6.2f} "
          f"targets per CPU-s; reached "
          f"{100 * run['reached'] / base:.1f} %, certified {100 * run['certified'] / base:.1f} %, not found "
          f"{100 * run['not_found'] / base:.1f} %" + (f", {run['waves']} waves" if "waves" in run else "") + note)


def compare(old: dict, new: dict, surface: str, workers: int) -> None:
    """The same-run comparison, and for the whole tank the target: <= 4 min wall, reached share no
    lower than the cold run's (the cold one's from its sample when sampled)."""
    scale = old["targets"] / old["planned"] if old["planned"] else 1.0
    old_share, new_share = 100 * old["reached"] / old["planned"], 100 * new["reached"] / new["targets"]
    sampled = f" (cold: {old['planned']} of {old['targets']} targets planned, CPU x{scale:.1f} projected)" \
        if old["planned"] < old["targets"] else ""
    print(f"  new vs old, {workers} worker{'s' if workers > 1 else ''}: {old['cpu'] * scale / new['cpu']:.1f}x less CPU"
          f", wall {old['wall'] * scale / new['wall']:.1f}x; reached {new_share:.1f} % vs {old_share:.1f} %{sampled}")
    if surface == "all":
        met = new["wall"] <= 240.0 and new_share >= old_share
        print(f"  TARGET whole tank, {workers} worker{'s' if workers > 1 else ''}: wall {new['wall']:.1f} s (<= 240 s), "
              f"reached {new_share:.1f} % (>= the cold run's {old_share:.1f} %), every reached cell verified: "
              f"{'met' if met else 'NOT met'}")


def verify_sample(run: dict, count: int) -> str:
    """Re-checks the paths of reached cells with snakeplan.verify (numpy, independent of the engine)."""
    from snakeplan.pipeline import verified_plan
    from snakeplan.planning import plan_from_segments
    from snakeplan.reach.scenario_dict import single_target_scenario

    result = run["result"]
    # one segment per target: plans with via points (more segments) are not re-planned here
    reached = [k for k in range(len(result.table)) if result.table["feasible"][k] and len(result.paths[k]) == 1]
    chosen = reached[:: max(1, len(reached) // max(count, 1))][:count]
    data = task_scenario(prepare_scenario(SCENARIO))
    passed = 0
    start = time.perf_counter()
    for k in chosen:
        row = result.table[k]
        scenario = single_target_scenario(data, (row["x"], row["y"], row["z"]), None, int(row["seed"]))
        again = plan_from_segments(scenario, np.asarray(result.paths[k]))
        _, check = verified_plan(again)
        passed += bool(again.feasible and check.passed)
    return (f"{passed} of {len(chosen)} reached cells without via points (every "
            f"{max(1, len(reached) // max(count, 1))}th) pass "
            f"snakeplan.verify, {time.perf_counter() - start:.1f} s")


def sweep_projection(tank_targets: int, per_target_cpu: float, source: str) -> None:
    designs = design_grid(**SWEEP)
    plans = len(designs) * tank_targets
    seconds = plans * per_target_cpu / CLUSTER_CORES
    print(f"projection: {len(designs)} designs ({len(SWEEP['links'])} x {len(SWEEP['link_lengths'])} x "
          f"{len(SWEEP['theta_max_deg'])}) x {tank_targets} whole-tank targets = {plans} "
          f"targets x {per_target_cpu:.4f} CPU-s (the paper design's measured mean on {source}, certified ones "
          f"included) / {CLUSTER_CORES} cores = {seconds:.0f} s = {seconds / 60:.1f} min")
    print("  (cores as fast as this machine's; designs with shorter arms certify more and cost less, longer ones "
          "may cost more; no scheduling overhead counted)")


def summarise(out_dir: str) -> None:
    """Figures of a finished `snakeplan coverage ... --out DIR` run, from its coverage.json and
    its checkpoint (every plan run, retries included), and the sweep projection from them."""
    import json
    from pathlib import Path

    document = json.loads((Path(out_dir) / "coverage.json").read_text())
    points = document["points"]
    planned = [json.loads(line) for line in (Path(out_dir) / "coverage_tasks.jsonl").read_text().splitlines()
               if line.strip()]
    cpu = sum(float(row["cpu_s"]) for row in planned)
    total = document["summary"]["total"]
    count = len(points)
    where = f"{','.join(document['grid']['surfaces'])} at {document['grid']['spacing']:g}"
    print(f"{out_dir}: {count} targets ({where}); {len(planned)} plans run ({document['waves']} waves, cold retries "
          f"included), CPU {cpu:.1f} s, {len(planned) / cpu if cpu else float('inf'):.2f} plans and "
          f"{count / cpu if cpu else float('inf'):.2f} targets per CPU-s; reached "
          f"{100 * total['reached'] / count:.1f} %, certified {100 * total['certified'] / count:.1f} %, not found "
          f"{100 * total['not_found'] / count:.1f} %")
    spent = {"reached": 0.0, "not_found": 0.0}
    final = {int(p["index"]): p["outcome"] for p in points}
    for row in planned:
        outcome = final.get(int(row["index"]))
        if outcome in spent:
            spent[outcome] += float(row["cpu_s"])
    print(f"  CPU on targets finally reached {spent['reached']:.1f} s, on targets not found {spent['not_found']:.1f} s")
    sweep_projection(count, cpu / count, where)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--summarise", metavar="DIR", default=None,
                        help="only print the figures of a finished `snakeplan coverage --out DIR` run")
    parser.add_argument("--floor-grid", type=float, default=5.0)
    parser.add_argument("--tank-grid", type=float, default=2.0)
    parser.add_argument("--workers", default="1,2", help="worker counts to time, comma-separated")
    parser.add_argument("--old-every", type=int, default=1, help="old floor run: plan every K-th target")
    parser.add_argument("--tank-old-every", type=int, default=40, help="old whole-tank run: plan every K-th target")
    parser.add_argument("--verify-sample", type=int, default=10, help="reached cells re-checked by snakeplan.verify")
    parser.add_argument("--skip-tank", action="store_true", help="only the floor comparison")
    args = parser.parse_args()
    if args.summarise:
        summarise(args.summarise)
        return
    workers = [int(w) for w in args.workers.split(",")]
    print(f"load average at the start: {' '.join(f'{v:.1f}' for v in os.getloadavg())} on {os.cpu_count()} cores "
          "(other work slows wall times; CPU times are the plans' own)")
    cases = [("floor", args.floor_grid, args.old_every)]
    if not args.skip_tank:
        cases.append(("all", args.tank_grid, args.tank_old_every))
    for surface, spacing, every in cases:
        print(f"{SCENARIO}, {surface} at {spacing:g} cm:")
        new_rows = None
        for w in workers:
            old = old_run(spacing, surface, every, w)
            report("old (cold, converged)", old, w)
            new = new_run(spacing, surface, w)
            report("new (default)", new, w)
            strip = [tuple(r[n] for n in new["table"].dtype.names if n not in TIMING_FIELDS) for r in new["table"]]
            if new_rows is not None:
                assert strip == new_rows, "1 and 2 workers must give identical coverage"
            new_rows = strip
            compare(old, new, surface, w)
        print(f"  the new default gave identical tables with {args.workers} workers")
        print(f"  {verify_sample(new, args.verify_sample)}")
        per_target_cpu = new["cpu"] / new["targets"]  # the last case's: the whole tank's when it ran
        source = f"{surface} at {spacing:g} cm"
    tank_targets = len(target_grid(task_scenario(prepare_scenario(SCENARIO)), args.tank_grid, "all").targets)
    sweep_projection(tank_targets, per_target_cpu, source)
    print(f"load average at the end: {' '.join(f'{v:.1f}' for v in os.getloadavg())}")


if __name__ == "__main__":
    main()
