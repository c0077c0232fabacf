"""Per-seed reliability of the planner on the built-in paper scenarios at their default settings.

For each scenario and seed: feasible (dense re-check), max theta, time to the first feasible
path, total time, swarm runs (attempts), route seeds, via points added. The scenario's own
seed is overridden; every other setting is the built-in file's.

    python benchmarks/bench_paper_seeds.py [--scenarios paper-5.3 ...] [--seeds 1-20] [--threads 1]
"""
from __future__ import annotations

import os

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")  # read when the OpenMP runtime loads

import argparse  # noqa: E402
import statistics  # noqa: E402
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


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenarios", nargs="+", default=["paper-5.1", "paper-5.2", "paper-5.3"])
    parser.add_argument("--seeds", default="1-20")
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args()
    seeds = seed_range(args.seeds)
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
