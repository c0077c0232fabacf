"""The C++ planner through _core: the paper's 5.1 case checked by independent numpy code (the
reference evaluation at the stops, and a dense brute-force sweep written here), determinism,
the GIL and the progress hook, Ctrl-C, and input errors."""
from __future__ import annotations

import _thread
import math
import threading
import time

import numpy as np
import pytest

from snakeplan import _core
from _shared.planner_core import planner_options, plan_single_target, single_target_problem

from _shared import reference_numpy as ref  # benchmarks/_shared, on pytest's pythonpath

THETA_MAX = math.radians(30.0)


def dense_brute_force(result: _core.PlanResult, substeps: int = 10) -> dict[str, float]:
    """Places the arm at `substeps` poses per portion on the returned guide path and measures
    bending, sphere clearance, tank box and hole with plain numpy (no engine evaluation code)."""
    path = result.path
    arc, stops = path.arc, np.asarray(path.stops)
    tips = np.concatenate([np.linspace(arc[a], arc[b], substeps, endpoint=False)
                           for a, b in zip(stops[:-1], stops[1:])] + [[arc[stops[-1]]]])
    joints = np.array([_core.place_arm(path, float(t), 12, 9.0) for t in tips])  # (P, 13, 3)
    u = np.diff(joints, axis=1)
    incoming = np.concatenate([np.broadcast_to([0.0, 0.0, 1.0], (len(u), 1, 3)), u[:, :-1]], axis=1)
    cos = np.einsum("pik,pik->pi", incoming, u) / (np.linalg.norm(incoming, axis=-1) * np.linalg.norm(u, axis=-1))
    theta = np.arccos(np.clip(cos, -1.0, 1.0))
    scene = ref.paper_scene()
    a, b = joints[:, :-1, None, :], joints[:, 1:, None, :]
    c = scene.centers[None, None, :, :]
    d = b - a
    k = np.clip(np.einsum("plok,plok->plo", c - a, d) / np.einsum("plok,plok->plo", d, d), 0.0, 1.0)
    dist = np.linalg.norm(a + k[..., None] * d - c, axis=-1)
    clearance = dist - (scene.radii[None, None, :] + 2.0 + 1.0)
    above = joints[..., 2] >= 0.0
    box = np.maximum(np.max(scene.tank_min - joints, axis=-1), np.max(joints - scene.tank_max, axis=-1))
    crossing = (joints[:, :-1, 2] < 0.0) & (joints[:, 1:, 2] > 0.0)
    p0, p1 = joints[:, :-1], joints[:, 1:]
    frac = np.where(crossing, -p0[..., 2] / np.where(crossing, p1[..., 2] - p0[..., 2], 1.0), 0.0)
    cross_point = p0 + frac[..., None] * (p1 - p0)
    hole = np.where(crossing, np.hypot(cross_point[..., 0], cross_point[..., 1]) - 3.0, -np.inf)
    below = np.where(~above, np.hypot(joints[..., 0], joints[..., 1]) - 3.0, -np.inf)
    return {"max_theta": float(theta.max()), "min_clearance": float(clearance.min()),
            "box": float(np.where(above, box, -np.inf).max()), "hole": float(max(hole.max(), below.max())),
            "poses": len(tips)}


def test_paper_case_51_is_feasible_by_independent_checks():
    result = plan_single_target(seed=4, threads=2)
    assert result.feasible, result.reason
    assert result.reason == ""
    # The numpy reference at the stops ...
    at_stops = ref.evaluate(list(result.chain), ref.paper_scene())
    assert at_stops["feasible"]
    assert at_stops["max_theta"] < THETA_MAX
    # ... and a dense sweep, 10 poses per portion.
    dense = dense_brute_force(result)
    assert dense["poses"] == 601
    assert dense["max_theta"] < THETA_MAX
    assert dense["min_clearance"] > 0.0
    assert dense["box"] <= 0.0 and dense["hole"] <= 0.0
    assert dense["max_theta"] == pytest.approx(result.evaluation.max_theta, abs=1e-9)
    assert dense["min_clearance"] == pytest.approx(result.evaluation.min_clearance, abs=1e-9)
    # The sphere above the hole forces about 23.6 deg; the optimum gets close to it.
    assert 23.0 < math.degrees(dense["max_theta"]) < 25.0
    # Shapes of the arrays the frontend turns into plan.json.
    assert result.chain.shape == (1, 5, 3)
    assert result.initial_chain.shape == (1, 5, 3)
    assert result.motion.joints.shape == (61, 13, 3)
    assert result.initial_motion.theta_rad.shape == (61, 12)
    assert np.allclose(result.motion.joints[-1, -1], [50, 30, 0])
    assert len(result.history_objective) == result.iterations + 1
    assert 0 < result.time_to_first_feasible_s <= result.total_time_s
    assert result.threads == 2 and result.seed == 4


def test_same_seed_same_plan_with_one_or_two_threads():
    one = plan_single_target(seed=9, threads=1, max_iterations=40)
    two = plan_single_target(seed=9, threads=2, max_iterations=40)
    assert one.decision.tobytes() == two.decision.tobytes()
    assert one.history_objective.tobytes() == two.history_objective.tobytes()
    assert one.evaluations == two.evaluations


def test_progress_runs_on_the_calling_thread_and_can_stop():
    caller = threading.get_ident()
    seen = []

    def progress(p: _core.PsoProgress) -> bool:
        seen.append((threading.get_ident(), p.iteration, p.evaluations))
        return p.iteration < 3

    result = plan_single_target(progress=progress, threads=2, initializer="uniform")
    assert [s[1] for s in seen] == [0, 1, 2, 3]
    assert all(s[0] == caller for s in seen)
    assert result.stop_reason == "requested"
    assert result.iterations == 3


def test_gil_is_released_during_the_search():
    ticks = 0
    done = threading.Event()

    def count():
        nonlocal ticks
        while not done.is_set():
            ticks += 1
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    try:
        before = ticks
        plan_single_target(max_iterations=60, threads=1)
        during = ticks - before
    finally:
        done.set()
        counter.join()
    assert during > 5  # the Python thread kept running while C++ planned


def test_ctrl_c_stops_the_plan_with_keyboard_interrupt():
    timer = threading.Timer(0.2, _thread.interrupt_main)
    start = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        # A budget that would take many seconds; the interrupt must cut it short.
        plan_single_target(max_iterations=100000, stagnation_iterations=100000, threads=1)
    assert time.perf_counter() - start < 5.0
    timer.cancel()


def test_exceptions_in_progress_propagate():
    def progress(p):
        raise RuntimeError("stop from callback")

    with pytest.raises(RuntimeError, match="stop from callback"):
        plan_single_target(progress=progress)


def test_unreachable_target_is_a_result():
    obstacles = list(_core.paper_obstacles()) + [_core.Obstacle.sphere(99, np.array([50.0, 30.0, 0.0]), 3.0)]
    result = plan_single_target(problem_settings={"obstacles": obstacles}, max_iterations=30)
    assert not result.feasible
    assert "obstacle 99" in result.reason
    assert result.chain.shape == (1, 5, 3)  # the best attempt


@pytest.mark.parametrize("name, value, field", [
    ("dense_substeps", 0, "dense_substeps"),
    ("seeded_fraction", -0.1, "seeded_fraction"),
    ("swarm_size", 0, "swarm_size"),
    ("max_iterations", -1, "max_iterations"),
    ("threads", -2, "threads"),
    ("inertia", float("nan"), "inertia"),
    ("period", 0.0, "period"),
])
def test_bad_options_name_the_field(name, value, field):
    with pytest.raises(ValueError, match=field):
        planner_options(**{name: value})


def test_bad_enum_and_unknown_option():
    with pytest.raises(ValueError, match="stop"):
        planner_options(stop="whenever")
    with pytest.raises(ValueError, match="variant"):
        planner_options(variant="fancy")
    with pytest.raises(ValueError, match="unknown planner option"):
        planner_options(swarmsize=3)


def test_affine_map_round_trip_and_errors():
    m = _core.single_target_map(np.array([50.0, 30.0, 0.0]))
    x = np.arange(9, dtype=float)
    segments = m.segments(x)
    assert segments.shape == (1, 5, 3)
    assert np.array_equal(segments[0, 1], [0, 1, 2])
    assert np.allclose(m.fit(segments), x)
    with pytest.raises(ValueError, match="map.A"):
        _core.AffineMap(np.zeros((14, 9)), np.zeros(15), [0] * 9, [1] * 9)
    with pytest.raises(ValueError, match="inverted"):
        _core.AffineMap(m.A, m.b, m.upper, m.lower)
    tangent = _core.single_target_map(np.array([50.0, 30.0, 0.0]), tangent_entry=True)
    assert tangent.dimension == 7
    with pytest.raises(ValueError, match="order"):
        _core.single_target_map(np.array([50.0, 30.0, 0.0]), order=1)


def test_generic_swarm_on_test_functions():
    options = _core.PsoOptions()
    options.variant = "constriction"
    options.c1 = options.c2 = 2.05
    options.max_iterations = 2000
    options.stagnation_iterations = 300
    sphere = _core._testing.minimize_test_function("sphere", [-5.0] * 4, [5.0] * 4, options)
    assert sphere.best_objective < 1e-8
    rosen = _core._testing.minimize_test_function("rosenbrock", [-2.0] * 3, [2.0] * 3, options)
    assert np.allclose(rosen.best_position, 1.0, atol=0.02)
    with pytest.raises(ValueError, match="function"):
        _core._testing.minimize_test_function("ackley", [-1.0], [1.0])
