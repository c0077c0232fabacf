"""The planner on the paper's cases, against peer optimisers on the same problem, in one run.

  * Sec. 5.1 (entrance -> (50, 30, 0), 12 x 9 cm links, d = 4, theta_max 30 deg, 42 spheres,
    60 portions) over N seeds with the default planner: success (dense re-check), time and
    evaluations to the first feasible path, final max theta; 1 vs 2 threads on the same seeds.
  * What the defaults buy: the same seeds with uniform initialisation and with the paper's plain
    PSO (constant inertia 0.8, c1 = c2 = 2, uniform start), on 5.1 and on 5.2 (two C1 segments
    through (20, 15, 15) to (50, 40, 0)).
  * Peers from the same seeds on 5.1, each stopped at its first feasible evaluation (at the
    stops; ours also passes the dense re-check first): pyswarms' GlobalBestPSO driving the numpy
    reference evaluation (tests/python/reference_numpy.py, "what a Python user would write"),
    scipy's differential_evolution and CMA-ES (`cma`) on the C++ evaluation. Peers minimise
    J + 100 * violation (no feasibility rules available); times are wall clock from the
    optimiser's start.

Wall-clock times on a shared machine are noisy: compare the ratios printed in the same run.
OMP_WAIT_POLICY defaults to PASSIVE here: with the cores shared, spinning OpenMP workers steal
the CPU from their own descheduled siblings (set it yourself to compare).

    python benchmarks/bench_planner.py [--quick] [--seeds N] [--speedup-only]
"""
from __future__ import annotations

import os

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")  # read when the OpenMP runtime loads

import argparse  # noqa: E402
import math  # noqa: E402
import time  # noqa: E402
from dataclasses import dataclass  # noqa: E402
from typing import Callable, Optional  # noqa: E402

import numpy as np  # noqa: E402

from _shared import reference_numpy as ref  # noqa: E402  (benchmarks/_shared: the numpy reference)
from snakeplan import _core  # noqa: E402
from snakeplan.chaining import chain_map  # noqa: E402
from _shared.planner_core import planner_options, single_target_problem  # noqa: E402

PENALTY = 100.0  # peers' cost: J [rad] + PENALTY * violation [cm]


@dataclass
class Run:
    feasible: bool
    time_to_feasible_s: float  # nan if never
    evaluations_to_feasible: float  # nan if never
    final_theta_deg: float
    evaluations: int
    total_time_s: float


def ours(problem: _core.PlanProblem, seed: int, **settings) -> Run:
    r = _core.plan(problem, planner_options(seed=seed, **settings))
    found = r.time_to_first_feasible_s >= 0
    return Run(r.feasible, r.time_to_first_feasible_s if found else math.nan,
               r.evaluations_to_first_feasible if found else math.nan,
               math.degrees(r.evaluation.max_theta), r.evaluations + r.dense_evaluations, r.total_time_s)


class FirstFeasible(Exception):
    """Raised inside a peer's objective at its first feasible evaluation."""


class Counter:
    """Wraps a (cost, feasible) evaluation: counts calls, stops the peer at the first feasible."""

    def __init__(self, evaluate: Callable[[np.ndarray], tuple[float, bool]], budget: int):
        self.evaluate, self.budget, self.calls = evaluate, budget, 0
        self.start = time.perf_counter()
        self.found_at: Optional[float] = None

    def __call__(self, x: np.ndarray) -> float:
        self.calls += 1
        cost, feasible = self.evaluate(np.asarray(x, dtype=float))
        if feasible:
            self.found_at = time.perf_counter() - self.start
            raise FirstFeasible
        if self.calls >= self.budget:
            raise FirstFeasible  # out of budget: reported as a failure
        return cost

    def run(self) -> Run:
        found = self.found_at is not None
        return Run(found, self.found_at if found else math.nan, self.calls if found else math.nan,
                   math.nan, self.calls, time.perf_counter() - self.start)


def cxx_cost(problem: _core.PlanProblem):
    world = _core.CollisionWorld(problem.tank, problem.obstacles, 0.5 * problem.manipulator.diameter,
                                 problem.safety_margin)
    evaluator = _core.PathEvaluator(problem.manipulator, world)
    m = problem.map

    def cost(x: np.ndarray) -> tuple[float, bool]:
        e = evaluator.evaluate(m.segments(x))
        return e.max_theta + PENALTY * e.violation, e.feasible

    return cost


def numpy_cost(problem: _core.PlanProblem):
    scene = ref.paper_scene()
    m = problem.map

    def cost(x: np.ndarray) -> tuple[float, bool]:
        e = ref.evaluate(list(m.segments(x)), scene)
        return e["max_theta"] + PENALTY * e["violation"], e["feasible"]

    return cost


def peer_pyswarms(problem: _core.PlanProblem, seed: int, budget: int) -> Run:
    import logging

    import pyswarms

    logging.getLogger("pyswarms").setLevel(logging.ERROR)
    m = problem.map
    counter = Counter(numpy_cost(problem), budget)
    np.random.seed(seed)
    optimizer = pyswarms.single.GlobalBestPSO(n_particles=40, dimensions=m.dimension,
                                              options={"c1": 2.0, "c2": 2.0, "w": 0.8},
                                              bounds=(m.lower, m.upper))
    counter.start = time.perf_counter()
    try:
        optimizer.optimize(lambda xs: np.array([counter(x) for x in xs]), iters=budget // 40 + 1, verbose=False)
    except FirstFeasible:
        pass
    return counter.run()


def peer_differential_evolution(problem: _core.PlanProblem, seed: int, budget: int) -> Run:
    from scipy.optimize import differential_evolution

    m = problem.map
    counter = Counter(cxx_cost(problem), budget)
    counter.start = time.perf_counter()
    try:
        differential_evolution(counter, list(zip(m.lower, m.upper)), seed=seed, maxiter=budget, polish=False, tol=0)
    except FirstFeasible:
        pass
    return counter.run()


def peer_cma(problem: _core.PlanProblem, seed: int, budget: int) -> Run:
    import cma

    m = problem.map
    lo, width = m.lower, m.upper - m.lower
    counter = Counter(cxx_cost(problem), budget)
    counter.start = time.perf_counter()
    es = cma.CMAEvolutionStrategy(np.full(m.dimension, 0.5), 0.3,
                                  {"bounds": [0.0, 1.0], "seed": seed, "verbose": -9, "maxfevals": budget})
    try:
        while not es.stop():
            us = es.ask()
            es.tell(us, [counter(lo + width * u) for u in us])
    except FirstFeasible:
        pass
    return counter.run()


def machine_parallelism(problem: _core.PlanProblem, evaluations: int = 3000) -> float:
    """Control for the thread speed-up: the same evaluations on one thread, then split over two
    Python threads (the evaluator releases the GIL). What 2 threads can gain on this machine now."""
    import threading

    world = _core.CollisionWorld(problem.tank, problem.obstacles, 0.5 * problem.manipulator.diameter,
                                 problem.safety_margin)
    path = np.array([(0, 0, 0), (3, 5, 20), (25, 15, 30), (42, 26, 26), (50, 30, 0)], float)
    evaluators = [_core.PathEvaluator(problem.manipulator, world) for _ in range(2)]

    def work(evaluator, count):
        for _ in range(count):
            evaluator.evaluate(path)

    start = time.perf_counter()
    work(evaluators[0], evaluations)
    one = time.perf_counter() - start
    threads = [threading.Thread(target=work, args=(e, evaluations // 2)) for e in evaluators]
    start = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return one / (time.perf_counter() - start)


def median(values) -> float:
    values = [v for v in values if not math.isnan(v)]
    return float(np.median(values)) if values else math.nan


def worst(values) -> float:
    values = [v for v in values if not math.isnan(v)]
    return float(np.max(values)) if values else math.nan


def line(name: str, runs: list[Run], reference_ms: Optional[float] = None, show_theta: bool = True) -> str:
    ok = sum(r.feasible for r in runs)
    tff = median([r.time_to_feasible_s for r in runs]) * 1e3
    text = (f"  {name:<34} success {ok:>2}/{len(runs):<2} ({100.0 * ok / len(runs):5.1f}%)  "
            f"first feasible: median {tff:8.1f} ms, worst {worst([r.time_to_feasible_s for r in runs]) * 1e3:8.1f} ms, "
            f"median {median([r.evaluations_to_feasible for r in runs]):7.0f} evals")
    if show_theta:
        text += (f" | final theta median {median([r.final_theta_deg for r in runs if r.feasible]):6.2f} deg, "
                 f"max {worst([r.final_theta_deg for r in runs if r.feasible]):6.2f} | evals median "
                 f"{median([r.evaluations for r in runs]):6.0f}")
    if reference_ms is not None and not math.isnan(tff):
        text += f" | time to first feasible {tff / reference_ms:7.1f}x ours"
    return text


def case_52_problem() -> _core.PlanProblem:
    tank = _core.Tank()
    chain = chain_map((0.0, 0.0, 0.0), [(20.0, 15.0, 15.0), (50.0, 40.0, 0.0)], order=4)
    return _core.PlanProblem(manipulator=_core.Manipulator(), tank=tank, obstacles=_core.paper_obstacles(),
                             map=chain.to_core(), safety_margin=1.0)


PLAIN_PSO = dict(variant="constant_inertia", inertia=0.8, c1=2.0, c2=2.0, initializer="uniform")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer seeds (a smoke run)")
    parser.add_argument("--seeds", type=int, default=None, help="seeds for our planner on 5.1 (default 50)")
    parser.add_argument("--speedup-only", action="store_true", help="only the 1 vs 2 threads section")
    args = parser.parse_args()
    n = args.seeds or (10 if args.quick else 50)
    n_peer = min(n, 5 if args.quick else 20)
    n_pyswarms = 2 if args.quick else 5
    n_52 = 5 if args.quick else 20
    seeds = list(range(1, n + 1))
    problem = single_target_problem()
    print(f"snakeplan planner benchmark (OMP_WAIT_POLICY={os.environ.get('OMP_WAIT_POLICY')}, "
          f"{os.cpu_count()} cores, load {os.getloadavg()[0]:.1f})")

    print(f"\nSec. 5.1, default planner, seeds 1..{n}, 1 and 2 threads interleaved per seed:")
    one, two = [], []
    for seed in seeds:
        one.append(ours(problem, seed, threads=1))
        two.append(ours(problem, seed, threads=2))
    ref_ms = median([r.time_to_feasible_s for r in two]) * 1e3
    print(line("ours, 2 threads", two))
    print(line("ours, 1 thread", one))
    print(f"  speed-up 1 -> 2 threads: converged run {median([r.total_time_s for r in one]) / median([r.total_time_s for r in two]):.2f}x "
          f"(median total {median([r.total_time_s for r in one]) * 1e3:.0f} -> {median([r.total_time_s for r in two]) * 1e3:.0f} ms), "
          f"time to first feasible {median([r.time_to_feasible_s for r in one]) * 1e3 / ref_ms:.2f}x")
    print(f"  control, same run: independent evaluations on 1 vs 2 Python threads (GIL released): "
          f"{machine_parallelism(problem):.2f}x -- the most 2 threads can gain on this machine right now")
    same = all(a.final_theta_deg == b.final_theta_deg and a.evaluations == b.evaluations for a, b in zip(one, two))
    print(f"  1- and 2-thread plans identical for every seed: {same}")
    if args.speedup_only:
        return

    print(f"\nWhat the defaults buy, Sec. 5.1, seeds 1..{n} (2 threads):")
    print(line("default (arches + constriction)", two))
    print(line("uniform initialisation", [ours(problem, s, threads=2, initializer="uniform") for s in seeds], ref_ms))
    print(line("plain PSO (paper: w 0.8, c 2, uniform)", [ours(problem, s, threads=2, **PLAIN_PSO) for s in seeds], ref_ms))

    p52 = case_52_problem()
    s52 = list(range(1, n_52 + 1))
    print(f"\nSec. 5.2 (two C1 segments), seeds 1..{n_52} (2 threads):")
    d52 = [ours(p52, s, threads=2) for s in s52]
    print(line("default (arches + constriction)", d52))
    ms52 = median([r.time_to_feasible_s for r in d52]) * 1e3
    print(line("uniform initialisation", [ours(p52, s, threads=2, initializer="uniform") for s in s52], ms52))
    print(line("plain PSO (paper: w 0.8, c 2, uniform)", [ours(p52, s, threads=2, **PLAIN_PSO) for s in s52], ms52))

    budget = 12000
    print(f"\nPeers on Sec. 5.1 (stopped at their first feasible evaluation; budget {budget} evaluations, "
          f"pyswarms 2000), ratios to ours with 2 threads ({ref_ms:.1f} ms):")
    mine = two[:n_peer]
    print(line(f"ours, 2 threads (seeds 1..{n_peer})", mine, show_theta=False))
    peers = [
        (f"scipy differential_evolution (C++ eval, seeds 1..{n_peer})",
         [peer_differential_evolution(problem, s, budget) for s in seeds[:n_peer]]),
        (f"CMA-ES, cma (C++ eval, seeds 1..{n_peer})", [peer_cma(problem, s, budget) for s in seeds[:n_peer]]),
        (f"pyswarms + numpy reference (seeds 1..{n_pyswarms})",
         [peer_pyswarms(problem, s, 2000) for s in seeds[:n_pyswarms]]),
    ]
    for name, runs in peers:
        print(line(name, runs, ref_ms, show_theta=False))
    ok_mine = sum(r.feasible for r in mine) / len(mine)
    for name, runs in peers:
        ok = sum(r.feasible for r in runs) / len(runs)
        print(f"  {name.split(' (')[0]:<34} success rate {ok / ok_mine if ok_mine else math.nan:4.2f}x ours")


if __name__ == "__main__":
    main()
