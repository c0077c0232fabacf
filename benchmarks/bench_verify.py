"""verify against plan on a long plan: the re-check must cost less than the planning.

A scenario with K targets (default 50) on a loop through the paper's tank (Sec. 5.1's 42
spheres, 60 portions per segment), planned with a small swarm; then the independent re-check
(`verify_plan`, dense replay at 10 poses per portion) and, for reference, the distance of every
stored joint to the guide polyline computed both ways (the k-d tree version verify uses and the
all-pairs brute force it replaced).

    python benchmarks/bench_verify.py [--targets K] [--swarm-size S] [--iterations N]
"""
from __future__ import annotations

import argparse
import json
import math
import re
import tempfile
import time
from pathlib import Path

import numpy as np

from snakeplan.planning import plan
from snakeplan.plan_io import dumps_plan
from _shared.polyline_reference import brute_force_distance_to_polyline
from snakeplan.polyline_distance import distance_to_polyline
from snakeplan.scenario import builtin_text
from snakeplan.verify import verify_plan


def loop_targets(count: int) -> list[list[float]]:
    """Points on a wavy loop inside the tank, above the sphere array."""
    angles = np.linspace(0.0, 2 * math.pi, count, endpoint=False) + 0.3
    return [[round(35 * math.cos(a), 3), round(22 * math.sin(a), 3), round(16 + 6 * math.sin(3 * a), 3)]
            for a in angles]


def scenario_text(count: int, swarm_size: int, iterations: int) -> str:
    text = builtin_text("paper-5.1")
    text = re.sub(r"(?m)^points = .*$", f"points = {json.dumps(loop_targets(count))}", text)
    text = re.sub(r"(?m)^# swarm_size = .*$", f"swarm_size = {swarm_size}", text)
    return re.sub(r"(?m)^# iterations = .*$", f"iterations = {iterations}", text)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--targets", type=int, default=50)
    parser.add_argument("--swarm-size", type=int, default=8)
    parser.add_argument("--iterations", type=int, default=20)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "long.toml"
        path.write_text(scenario_text(args.targets, args.swarm_size, args.iterations))
        start = time.perf_counter()
        result = plan(path, stop="converged", seed=1)
        plan_s = time.perf_counter() - start
    data = json.loads(dumps_plan(result.to_dict()))
    start = time.perf_counter()
    report = verify_plan(data)
    verify_s = time.perf_counter() - start
    joints = np.asarray(data["motion"]["joints"], dtype=float).reshape(-1, 3)
    points = np.asarray(data["path"]["points"], dtype=float)
    start = time.perf_counter()
    indexed = distance_to_polyline(joints, points)
    indexed_s = time.perf_counter() - start
    start = time.perf_counter()
    brute = brute_force_distance_to_polyline(joints, points)
    brute_s = time.perf_counter() - start
    print(f"{args.targets} targets, swarm {args.swarm_size}, {args.iterations} iterations: "
          f"{len(data['path']['stops'])} steps, {data['manipulator']['num_links']} links, "
          f"{len(points)} path points, feasible {data['metrics']['feasible']}")
    print(f"plan                      {plan_s:8.3f} s")
    print(f"verify (all checks)       {verify_s:8.3f} s   ({report.num_poses} dense poses; "
          f"{'passed' if report.passed else 'failed: ' + ', '.join(c.name for c in report.failed)})")
    print(f"joints-on-path distance   {indexed_s:8.3f} s k-d tree vs {brute_s:8.3f} s brute force "
          f"(largest difference {float(np.abs(indexed - brute).max()):.2g})")
    print(f"verify / plan             {verify_s / plan_s:8.3f}")


if __name__ == "__main__":
    main()
