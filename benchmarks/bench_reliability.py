"""Reliability of the planner on random cluttered scenes that are feasible by construction
(snakeplan.scene_generator) and on the paper's cases: success rate over (scene x seed), median
and p95 time to first feasible, with 1 and 2 threads.

    PYTHONPATH=python python benchmarks/bench_reliability.py --scenes 100 --seeds 5
    PYTHONPATH=python python benchmarks/bench_reliability.py --scenes 10 --seeds 2 --paper-seeds 3   # small

Every plan runs at the defaults with ``stop = "first-feasible"`` (the time to first feasible is
what is measured) and ``relax_time_s = 0``; a pair that ends infeasible counts its full time as
a failure and is listed with the scene's obstacle kinds, so the failing scene types can be read
off.
"""
from __future__ import annotations

import argparse
import time
from collections import Counter

import numpy as np

import snakeplan
from snakeplan.planner_settings import PlannerSettings
from snakeplan.scene_generator import generate_scene


def _summary(label: str, times: list[float], solved: int, total: int) -> str:
    t = np.asarray(times) if times else np.asarray([np.nan])
    return (f"{label:<28} solved {solved:4d}/{total:<4d} ({100.0 * solved / max(total, 1):5.1f} %)  "
            f"first feasible: median {np.median(t) * 1000:8.1f} ms  p95 {np.percentile(t, 95) * 1000:8.1f} ms")


def _run(scenario, seed: int, threads: int) -> tuple[bool, float]:
    r = snakeplan.plan(scenario, seed=seed, threads=threads, stop="first-feasible", relax_time_s=0.0)
    t = r.metrics["time_to_first_feasible_s"]
    return r.feasible, (t if t is not None else r.metrics["total_time_s"])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenes", type=int, default=100, help="generated scenes (default 100)")
    parser.add_argument("--seeds", type=int, default=5, help="planner seeds per scene (default 5)")
    parser.add_argument("--first-scene", type=int, default=1, help="seed of the first generated scene")
    parser.add_argument("--paper-seeds", type=int, default=20, help="seeds 1..N for paper 5.1-5.3 (0 = skip)")
    parser.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    args = parser.parse_args()

    start = time.perf_counter()
    scenes = [generate_scene(k, planner=PlannerSettings(threads=1)) for k in range(args.first_scene, args.first_scene + args.scenes)]
    kinds = Counter(kind for scene in scenes for kind in set(scene.kinds))
    print(f"{len(scenes)} scenes generated in {time.perf_counter() - start:.1f} s; "
          f"targets {Counter(len(s.scenario.targets.points) for s in scenes)}, "
          f"modules {min(s.scenario.manipulator.num_links for s in scenes)}-"
          f"{max(s.scenario.manipulator.num_links for s in scenes)}, "
          f"obstacles per scene median {int(np.median([len(s.kinds) for s in scenes]))}, scenes with {dict(kinds)}")
    for threads in args.threads:
        times, solved, failures = [], 0, []
        for scene in scenes:
            for seed in range(1, args.seeds + 1):
                ok, t = _run(scene.scenario, seed, threads)
                solved += ok
                if ok:
                    times.append(t)
                else:
                    failures.append((scene.seed, seed, t))
        print(_summary(f"generated, {threads} thread(s)", times, solved, len(scenes) * args.seeds))
        for scene_seed, seed, t in failures:
            scene = next(s for s in scenes if s.seed == scene_seed)
            print(f"    failed: scene {scene_seed} seed {seed} ({t:.1f} s): {len(scene.scenario.targets.points)} targets, "
                  f"{scene.scenario.manipulator.num_links} modules, theta_max {scene.scenario.manipulator.theta_max_deg} deg, "
                  f"witness {scene.witness_max_theta_deg:.1f} deg, obstacles {dict(Counter(scene.kinds))}")
    if args.paper_seeds > 0:
        for name in ("paper-5.1", "paper-5.2", "paper-5.3"):
            for threads in args.threads:
                times, solved = [], 0
                for seed in range(1, args.paper_seeds + 1):
                    ok, t = _run(name, seed, threads)
                    solved += ok
                    if ok:
                        times.append(t)
                print(_summary(f"{name}, {threads} thread(s)", times, solved, args.paper_seeds))
    print(f"total {time.perf_counter() - start:.0f} s")


if __name__ == "__main__":
    main()
