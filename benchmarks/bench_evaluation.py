"""Path evaluation: the C++ engine (through snakeplan._core) against the vectorised numpy
reference (reference_numpy.py), in the same run, on the paper's case and as links and obstacles
grow. Times are thread CPU time (time.thread_time), so other load on the machine inflates them
little; the C++ figure includes the Python call overhead (see bench_evaluation.cpp for the
engine alone).

    python benchmarks/bench_evaluation.py [--quick]
"""
from __future__ import annotations

import argparse
import time
from typing import Callable

import numpy as np

import snakeplan as sp
from _shared import reference_numpy as ref  # benchmarks/_shared: the numpy reference

PATH = np.array([(0, 0, 0), (3, 5, 20), (25, 15, 30), (42, 26, 26), (50, 30, 0)], float)


def cost_us(call: Callable[[], object], budget_s: float) -> float:
    """Median thread-CPU microseconds per call over 5 batches sized to fill the budget."""
    call()
    start = time.thread_time()
    call()
    once = max(time.thread_time() - start, 1e-7)
    per_batch = max(1, int(budget_s / 5 / once))
    samples = []
    for _ in range(5):
        start = time.thread_time()
        for _ in range(per_batch):
            call()
        samples.append((time.thread_time() - start) / per_batch * 1e6)
    return float(np.median(samples))


def guide_polyline() -> np.ndarray:
    points, _, _ = ref.guide_path([PATH], 12, 9.0, 60)
    return points


def scene_and_obstacles(total: int, keep_out: float, rng: np.random.Generator):
    """The paper's 42 spheres plus unit spheres uniform in the tank, none within keep_out of the
    guide polyline when keep_out > 0."""
    paper = ref.paper_scene()
    centers = [paper.centers]
    count = len(paper.centers)
    poly = guide_polyline()
    a, w = poly[:-1], np.diff(poly, axis=0)
    while count < total:
        c = rng.uniform([-60, -40, 0], [60, 40, 30], size=(4 * (total - count), 3))
        if keep_out > 0:
            t = np.clip(np.einsum("cmk,mk->cm", c[:, None] - a[None], w) / np.einsum("mk,mk->m", w, w), 0, 1)
            d = np.linalg.norm(c[:, None] - (a[None] + t[..., None] * w[None]), axis=-1).min(axis=1)
            c = c[d >= keep_out]
        c = c[: total - count]
        centers.append(c)
        count += len(c)
    centers = np.vstack(centers)
    scene = ref.Scene(centers, np.ones(len(centers)), np.arange(len(centers)))
    obstacles = [sp.Obstacle.sphere(k, c, 1.0) for k, c in enumerate(centers)]
    return scene, obstacles


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="shorter timing budget")
    budget = 0.3 if parser.parse_args().quick else 1.5
    rng = np.random.default_rng(2024)
    arm = sp.Manipulator()
    world = sp.build_world(sp.Tank(), sp.paper_obstacles(), arm, safety_margin=1.0)
    evaluator = sp.make_evaluator(arm, world)
    scene = ref.paper_scene()

    result = evaluator.evaluate(PATH)
    mine, theirs = result.to_dict(), ref.evaluate([PATH], scene)
    print("snakeplan path evaluation: C++ engine vs numpy reference (thread CPU time, one core)")
    print(f"path {PATH.tolist()}")
    print(f"paper case: feasible={mine['feasible']} J={np.degrees(mine['max_theta']):.4f} deg "
          f"min clearance={mine['min_clearance']:.4f} cm (obstacle {mine['clearance_obstacle_id']}); "
          f"numpy agrees: J diff {abs(mine['max_theta'] - theirs['max_theta']):.1e}, "
          f"clearance diff {abs(mine['min_clearance'] - theirs['min_clearance']):.1e}")

    cpp = cost_us(lambda: evaluator.evaluate(PATH), budget)
    numpy_us = cost_us(lambda: ref.evaluate([PATH], scene), budget)
    print(f"\n{'paper case (12 links, 60 portions, 42 spheres)':<48} {'us/eval':>10} {'evals/s':>10}")
    print(f"{'  C++ (snakeplan._core.PathEvaluator)':<48} {cpp:>10.2f} {1e6 / cpp:>10.0f}")
    print(f"{'  numpy reference':<48} {numpy_us:>10.2f} {1e6 / numpy_us:>10.0f}")
    print(f"{'  ratio numpy / C++':<48} {numpy_us / cpp:>10.1f}x")

    print(f"\n{'links':<7}{'portions':>9}{'C++ us':>11}{'growth':>8}{'numpy us':>12}{'growth':>8}{'ratio':>8}")
    base_cpp = base_np = None
    for n in (12, 25, 50, 100):
        link = 108.0 / n  # the same 108 cm arm in more, shorter modules
        many = sp.Manipulator(num_links=n, link_length=link)
        e = sp.make_evaluator(many, sp.build_world(sp.Tank(), sp.paper_obstacles(), many, 1.0), portions_per_segment=5 * n)
        c = cost_us(lambda: e.evaluate(PATH), budget)
        base_cpp = base_cpp or c
        if n <= 50:
            p = cost_us(lambda: ref.evaluate([PATH], scene, num_links=n, link_length=link, portions=5 * n), budget)
            base_np = base_np or p
            print(f"{n:<7}{5 * n:>9}{c:>11.2f}{c / base_cpp:>7.1f}x{p:>12.1f}{p / base_np:>7.1f}x{p / c:>7.0f}x")
        else:
            print(f"{n:<7}{5 * n:>9}{c:>11.2f}{c / base_cpp:>7.1f}x{'(skipped)':>12}")

    print(f"\n{'spheres':<9}{'placement':<34}{'C++ us':>9}{'vs 42':>8}{'numpy us':>11}{'ratio':>8}{'clearance':>11}")
    base = None
    for keep_out in (8.0, 0.0):
        for total in (42, 1000, 10000):
            if keep_out == 0.0 and total == 42:
                continue
            s, obstacles = scene_and_obstacles(total, keep_out, rng)
            e = sp.make_evaluator(arm, sp.build_world(sp.Tank(), obstacles, arm, 1.0))
            c = cost_us(lambda: e.evaluate(PATH), budget)
            base = base or c
            p = cost_us(lambda: ref.evaluate([PATH], s), budget if total < 10000 else 0.1)
            label = "the paper's" if total == 42 else ("paper + uniform, >= 8 cm off path" if keep_out else "paper + uniform (path collides)")
            print(f"{total:<9}{label:<34}{c:>9.2f}{c / base:>7.2f}x{p:>11.0f}{p / c:>7.0f}x{e.evaluate(PATH).min_clearance:>11.4f}")

    dense = sp.make_evaluator(arm, world, substeps=10)
    d = cost_us(lambda: dense.evaluate(PATH), budget)
    print(f"\ndense re-check, 10 substeps ({dense.evaluate(PATH).num_poses} poses): {d:.1f} us")


if __name__ == "__main__":
    main()
