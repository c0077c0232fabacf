"""Per-seed reliability of the planner on the built-in paper scenarios at their default settings.

For each scenario and seed: feasible (dense re-check), max theta, time to the first feasible
path, total time, swarm runs (attempts), route seeds, via points added. The scenario's own
seed is overridden; every other setting is the built-in file's.

With --baseline DIR (a `python/` directory of another build, e.g. /work/main/python) every seed is
planned by both builds in turn, each in its own worker process, and the time to the first
feasible path is compared in the same run (the median ratio now / baseline).

    python benchmarks/bench_paper_seeds.py [--scenarios paper-5.3 ...] [--seeds 1-20] [--threads 1]
                                           [--baseline DIR]
"""
from __future__ import annotations

import os

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")  # read when the OpenMP runtime loads

import argparse  # noqa: E402
import json  # noqa: E402
import statistics  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
from pathlib import Path  # noqa: E402
from typing import Any  # noqa: E402

import snakeplan  # noqa: E402


def seed_range(text: str) -> list[int]:
    """'1-20' or '1,3,5' -> list of seeds."""
    if "-" in text:
        low, high = text.split("-")
        return list(range(int(low), int(high) + 1))
    return [int(v) for v in text.split(",")]


def run(name: str, seed: int, threads: int) -> dict[str, Any]:
    r = snakeplan.plan(name, seed=seed, threads=threads)
    return {"feasible": r.feasible, "theta": r.metrics["max_theta_deg"],
            "first": r.metrics["time_to_first_feasible_s"], "total": r.metrics["total_time_s"],
            "attempts": r.optimizer["attempts"], "routes": r.optimizer["route_seeds"],
            "via": r.optimizer.get("via_points", 0)}


def worker() -> None:
    """Plans "name seed threads" lines from stdin with the snakeplan on PYTHONPATH; JSON out."""
    for line in sys.stdin:
        name, seed, threads = line.split()
        print(json.dumps(run(name, int(seed), int(threads))), flush=True)


def compare(names: list[str], seeds: list[int], threads: int, baseline: str) -> None:
    here = str(Path(snakeplan.__file__).resolve().parents[1])
    workers = {label: subprocess.Popen([sys.executable, __file__, "--worker"], stdin=subprocess.PIPE,
                                       stdout=subprocess.PIPE, text=True, env={**os.environ, "PYTHONPATH": path})
               for label, path in (("baseline", baseline), ("now", here))}

    def ask(label: str, name: str, seed: int) -> dict[str, Any]:
        w = workers[label]
        w.stdin.write(f"{name} {seed} {threads}\n")
        w.stdin.flush()
        return json.loads(w.stdout.readline())

    for name in names:
        print(f"\n{name}, threads {threads}: time to first feasible, baseline ({baseline}) vs now, interleaved")
        print("| seed | baseline feasible | baseline first (s) | now feasible | now first (s) |")
        print("|---:|:---:|---:|:---:|---:|")
        ratios, medians = [], {"baseline": [], "now": []}
        for seed in seeds:
            old, new = ask("baseline", name, seed), ask("now", name, seed)
            cells = [f"{'yes' if r['feasible'] else 'no'} | " + (f"{r['first']:.4f}" if r["first"] is not None else "-")
                     for r in (old, new)]
            print(f"| {seed} | {cells[0]} | {cells[1]} |", flush=True)
            if old["first"] and new["first"]:
                ratios.append(new["first"] / old["first"])
                medians["baseline"].append(old["first"])
                medians["now"].append(new["first"])
        if ratios:
            print(f"{name}: median ratio now / baseline {statistics.median(ratios):.2f} over {len(ratios)} seeds; "
                  f"median first feasible baseline {statistics.median(medians['baseline']):.4f} s, "
                  f"now {statistics.median(medians['now']):.4f} s")
    for w in workers.values():
        w.stdin.close()
        w.wait()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenarios", nargs="+", default=["paper-5.1", "paper-5.2", "paper-5.3"])
    parser.add_argument("--seeds", default="1-20")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--baseline", help="python/ directory of the build to compare with")
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker:
        worker()
        return
    seeds = seed_range(args.seeds)
    if args.baseline:
        compare(args.scenarios, seeds, args.threads, args.baseline)
        return
    for name in args.scenarios:
        print(f"\n{name}, threads {args.threads}")
        print("| seed | feasible | max theta (deg) | first feasible (s) | total (s) | runs | routes | via points |")
        print("|---:|:---:|---:|---:|---:|---:|---:|---:|")
        rows = []
        for seed in seeds:
            row = run(name, seed, args.threads)
            rows.append(row)
            first = f"{row['first']:.3f}" if row["first"] is not None else "-"
            print(f"| {seed} | {'yes' if row['feasible'] else 'no'} | {row['theta']:.2f} | {first} | {row['total']:.3f} "
                  f"| {row['attempts']} | {row['routes']} | {row['via']} |", flush=True)
        firsts = [r["first"] for r in rows if r["first"] is not None]
        ok = sum(r["feasible"] for r in rows)
        median = f"{statistics.median(firsts):.3f} s" if firsts else "-"
        print(f"{name}: feasible {ok}/{len(rows)}; median time to first feasible {median}")


if __name__ == "__main__":
    main()
