"""Realistic plan dicts (plan.json schema) built from the core, for the report tests: a
hand-made path from the entrance up, over and down to (50, 30, 0) among the paper's 42
spheres (§5), and variants (two targets, other obstacle types, infeasible)."""
from __future__ import annotations

import json
import math
from typing import Optional

import numpy as np

import snakeplan
from snakeplan.limits import MotionLimits
from snakeplan.plan_io import dumps_plan
from snakeplan.planning import timed_fields
from snakeplan.timing import timed_motion

# §5 of the paper: six rows of seven spheres, r = 1 cm (rows "Obstacle 1" .. "Obstacle 6")
PAPER_ROWS = ((30, 10), (-30, 10), (0, 10), (50, 20), (-50, 20), (0, 20))  # (x, z); y = -30 .. 30
PAPER_SPHERE_RADIUS = 1.0
ARM_DIAMETER = 4.0
SAFETY_MARGIN = 1.0

# clear of every envelope (0.3 cm) with max theta 28.1 deg: it leaves the vertical at once to
# pass beside the sphere at (0, 0, 10) right above the hole
PATH_51 = [[(0, 0, 0), (0, 0, 3), (10, 6, 35), (48, 29, 25), (50, 30, 0)]]
PATH_51_INITIAL = [[(0, 0, 0), (0, 0, 12), (20, 12, 30), (55, 33, 30), (50, 30, 0)]]  # max theta 33 deg
PATH_TWO_TARGETS = [
    [(0, 0, 0), (0, 0, 24), (5, 4, 28), (14, 10, 22), (20, 15, 15)],
    [(20, 15, 15), (26, 20, 8), (36, 30, 12), (48, 38, 14), (50, 40, 0)],
]


def paper_spheres() -> list[dict]:
    spheres = []
    for x, z in PAPER_ROWS:
        for y in range(-30, 31, 10):
            spheres.append({"id": len(spheres), "type": "sphere", "center": [float(x), float(y), float(z)],
                            "radius": PAPER_SPHERE_RADIUS})
    return spheres


def mixed_obstacles() -> list[dict]:
    """One of every non-sphere type, placed away from the test paths."""
    turn = math.radians(30)
    rot_z = [[math.cos(turn), -math.sin(turn), 0.0], [math.sin(turn), math.cos(turn), 0.0], [0.0, 0.0, 1.0]]
    lying = [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]  # local z along world y
    tetra = [[0.0, 0.0, 0.0], [8.0, 0.0, 0.0], [0.0, 8.0, 0.0], [0.0, 0.0, 8.0]]
    return [
        {"id": 100, "type": "box", "center": [-30.0, -20.0, 5.0], "half_extents": [6.0, 4.0, 5.0], "rotation": rot_z},
        {"id": 101, "type": "cylinder", "center": [-40.0, 20.0, 10.0], "radius": 3.0, "length": 20.0},
        {"id": 102, "type": "capsule", "center": [30.0, -10.0, 15.0], "radius": 2.0, "length": 24.0,
         "rotation": lying},
        {"id": 103, "type": "mesh", "center": [-10.0, -35.0, 0.0], "vertices": tetra,
         "triangles": [[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]]},
    ]


def sphere_clearance(joints: np.ndarray, obstacles: list[dict], inflation: float) -> tuple[float, int, int, int]:
    """Brute force over every step, link and sphere: (clearance, step, link, obstacle id) of the
    link axis closest to a sphere envelope (other obstacle types are not counted)."""
    spheres = [o for o in obstacles if o["type"] == "sphere"]
    if not spheres:
        return math.inf, -1, -1, -1
    centers = np.array([o["center"] for o in spheres])
    radii = np.array([o["radius"] for o in spheres]) + inflation
    a, d = joints[:, :-1], np.diff(joints, axis=1)  # (T, n, 3)
    rel = centers[None, None] - a[:, :, None]  # (T, n, S, 3)
    t = np.clip(np.einsum("tlk,tlsk->tls", d, rel) / np.einsum("tlk,tlk->tl", d, d)[..., None], 0.0, 1.0)
    gap = np.linalg.norm(rel - t[..., None] * d[:, :, None], axis=-1) - radii
    step, link, index = np.unravel_index(int(np.argmin(gap)), gap.shape)
    return float(gap[step, link, index]), int(step), int(link), int(spheres[index]["id"])


def _motion_dict(segments, manipulator: snakeplan.Manipulator, period: float):
    path = snakeplan.build_guide_path([np.asarray(s, float) for s in segments], manipulator)
    motion = snakeplan.compute_motion(path, manipulator, period)
    deg = np.degrees
    motion_dict = {
        "period": period,
        "joints": np.asarray(motion.joints).tolist(),
        "theta_deg": deg(motion.theta_rad).tolist(),
        "phi_relative_deg": deg(motion.phi_relative).tolist(),
        "phi_azimuth_deg": deg(motion.phi_azimuth).tolist(),
        "base_s": np.asarray(motion.base_s).tolist(),
        "base_speed": np.asarray(motion.base_speed).tolist(),
    }
    path_dict = {"points": np.asarray(path.points).tolist(), "stops": list(map(int, path.stops)),
                 "entrance_index": int(path.entrance_index)}
    return motion_dict, path_dict, np.asarray(motion.joints), np.degrees(np.asarray(motion.theta_rad))


def _history(iterations: int, final_deg: float, first_feasible: Optional[int], final_violation: float) -> dict:
    """A PSO-like history: J falls towards its final value, the violation reaches 0 at the
    first feasible iteration (or levels off at the plan's violation)."""
    k = np.arange(iterations)
    best = final_deg + 25.0 * np.exp(-k / 6.0)
    violation = np.where(k < (first_feasible if first_feasible is not None else iterations),
                         8.0 * np.exp(-k / 3.0) + max(final_violation, 1e-3), 0.0)
    return {"best_objective_deg": best.tolist(), "violation": violation.tolist()}


def make_plan(segments=None, initial_segments=None, targets=None, obstacles=None, theta_max_deg: float = 30.0,
              feasible: Optional[bool] = None, reason: str = "", name: str = "paper-5.1", period: float = 0.5,
              iterations: int = 40) -> dict:
    segments = PATH_51 if segments is None else segments
    targets = [list(segments[-1][-1])] if targets is None else targets
    obstacles = paper_spheres() if obstacles is None else obstacles
    manipulator = snakeplan.Manipulator(num_links=12, link_length=9.0, diameter=ARM_DIAMETER,
                                        theta_max_deg=theta_max_deg)
    motion, path, joints, theta = _motion_dict(segments, manipulator, period)
    max_theta = float(theta.max())
    step, joint = np.unravel_index(int(np.argmax(theta)), theta.shape)
    inflation = ARM_DIAMETER / 2 + SAFETY_MARGIN
    clearance, clearance_step, clearance_link, clearance_id = sphere_clearance(joints, obstacles, inflation)
    if feasible is None:
        feasible = max_theta < theta_max_deg and clearance >= 0
    first = iterations // 3 if feasible else None
    violation = 0.0 if feasible else max(0.0, max_theta - theta_max_deg) + max(0.0, -clearance)
    plan = {
        "format": "snakeplan.plan",
        "version": 1,
        "scenario": {"name": name, "units": "cm"},
        "manipulator": {"num_links": 12, "link_length": 9.0, "diameter": ARM_DIAMETER, "theta_max_deg": theta_max_deg,
                        "feed_limit": 108.0},
        "tank": {"min": [-60.0, -40.0, 0.0], "max": [60.0, 40.0, 30.0], "entrance": [0.0, 0.0, 0.0],
                 "entrance_diameter": 10.0, "wall_clearance": 0.0},
        "safety_margin": SAFETY_MARGIN,
        "obstacles": obstacles,
        "targets": [list(map(float, t)) for t in targets],
        "segments": [[list(map(float, p)) for p in s] for s in segments],
        "initial_segments": None,
        "path": path,
        "motion": motion,
        "initial_motion": None,
        "metrics": {"feasible": bool(feasible), "reason": reason or ("" if feasible else "theta_limit"),
                    "max_theta_deg": max_theta, "max_theta_step": int(step), "max_theta_joint": int(joint),
                    "min_clearance": clearance, "clearance_step": clearance_step, "clearance_link": clearance_link,
                    "clearance_obstacle_id": clearance_id,
                    "workspace_violation": 0.0, "entrance_violation": 0.0, "feed_excess": 0.0,
                    "violation": violation,
                    "evaluations": 40 * iterations,
                    "time_to_first_feasible_s": 0.21 if feasible else None, "total_time_s": 0.74,
                    "dense_substeps": 10},
        "optimizer": {"swarm_size": 40, "iterations": iterations, "seed": 7, "threads": 2,
                      "stop": "first-feasible"},
        "history": _history(iterations, max_theta, first, violation),
    }
    if initial_segments is not None:
        initial_motion = _motion_dict(initial_segments, manipulator, period)[0]
        plan["initial_segments"] = [[list(map(float, p)) for p in s] for s in initial_segments]
        plan["initial_motion"] = {"theta_deg": initial_motion["theta_deg"]}
    plan = json.loads(dumps_plan(plan))
    plan["timing"], added = timed_fields(timed_motion(plan), plan["metrics"], MotionLimits())  # as plan() writes it
    plan["metrics"].update(added)
    return plan


def paper_51_plan() -> dict:
    return make_plan(initial_segments=PATH_51_INITIAL)


def two_target_mixed_plan() -> dict:
    return make_plan(segments=PATH_TWO_TARGETS, targets=[(20, 15, 15), (50, 40, 0)],
                     obstacles=paper_spheres()[:14] + mixed_obstacles(), name="two-targets-mixed")


def infeasible_plan() -> dict:
    return make_plan(theta_max_deg=20.0, reason="theta_limit: max theta 28.1 deg exceeds theta_max 20 deg",
                     name="too-stiff")


def with_dense_metrics(plan: dict, substeps: int = 10) -> dict:
    """The plan with its max θ and min clearance metrics as a dense re-check finds them: the
    arm replayed at ``substeps`` tip positions per step (independently of the report code), θ
    from the joints, the clearance to the spheres by brute force; the times are those of pose / substeps
    on the timed clock (plan.json timing.time_s, linear between steps)."""
    from snakeplan import replay

    points = np.asarray(plan["path"]["points"], dtype=float)
    stops = np.asarray(plan["path"]["stops"], dtype=int)
    arm = plan["manipulator"]
    tips = replay.tip_arcs(replay.cumulative_arc(points), stops, substeps)
    dense, _ = replay.replay(points, tips, arm["num_links"], arm["link_length"])
    theta = np.degrees(replay.joint_angles(dense)[0])
    pose, joint = np.unravel_index(int(np.argmax(theta)), theta.shape)
    inflation = arm["diameter"] / 2 + plan["safety_margin"]
    clearance, c_pose, link, obstacle = sphere_clearance(dense, plan["obstacles"], inflation)
    steps = np.arange(len(stops), dtype=float)
    clock = (np.asarray(plan["timing"]["time_s"], dtype=float) if plan.get("timing")
             else steps * plan["motion"]["period"])

    def at(dense_pose: int) -> float:  # the timed clock, linear between steps
        return float(np.interp(dense_pose / substeps, steps, clock))

    plan["metrics"].update(max_theta_deg=float(theta[pose, joint]), max_theta_pose=int(pose),
                           max_theta_time_s=at(pose), max_theta_joint=int(joint),
                           min_clearance=clearance, clearance_pose=c_pose, clearance_time_s=at(c_pose),
                           clearance_link=link, clearance_obstacle_id=obstacle, dense_substeps=substeps)
    return plan
