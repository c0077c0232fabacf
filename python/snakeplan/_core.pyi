"""Type stubs for the private C++ module snakeplan._core (see cpp/bindings/)."""
from typing import Callable, Sequence

import numpy as np
from numpy.typing import NDArray

__version__: str

# --- geometry (bind_geometry.cpp) -------------------------------------------------------
class Manipulator:
    num_links: int
    link_length: float
    diameter: float
    theta_max: float
    feed_limit: float
    arm_length: float
    def __init__(self, num_links: int = 12, link_length: float = 9.0, diameter: float = 4.0,
                 theta_max: float = ..., feed_limit: float = 0.0) -> None: ...

class GuidePath:
    points: NDArray[np.float64]  # (P, 3)
    arc: NDArray[np.float64]  # (P,)
    stops: list[int]  # (T,)
    entrance_index: int
    rest_base_arc: float
    rail_direction: NDArray[np.float64]
    num_steps: int
    max_curve_spacing: float

class Motion:
    num_steps: int
    num_links: int
    period: float
    joints: NDArray[np.float64]  # (T, n+1, 3)
    joint_arcs: NDArray[np.float64]  # (T, n+1)
    theta: NDArray[np.float64]  # (T, n) rad
    phi_relative: NDArray[np.float64]  # (T, n) rad
    phi_azimuth: NDArray[np.float64]  # (T, n) rad
    base_s: NDArray[np.float64]  # (T,)
    base_speed: NDArray[np.float64]  # (T,)

def bezier_points(control_points: NDArray[np.float64], t: NDArray[np.float64]) -> NDArray[np.float64]: ...
def bezier_derivatives(control_points: NDArray[np.float64], t: NDArray[np.float64]) -> NDArray[np.float64]: ...
def bezier_arc_length(control_points: NDArray[np.float64], t0: float = 0.0, t1: float = 1.0) -> float: ...
def sample_curve(control_points: NDArray[np.float64], portions: int = 60, sampling: str = "uniform_t") -> NDArray[np.float64]: ...
def build_guide_path(segments: NDArray[np.float64] | Sequence[NDArray[np.float64]], manipulator: Manipulator,
                     portions_per_segment: int = 60, sampling: str = "uniform_t", max_spacing: float = 0.0) -> GuidePath: ...
def guide_path_from_polyline(points: NDArray[np.float64]) -> GuidePath: ...
def compute_motion(path: GuidePath, manipulator: Manipulator, period: float = 1.0) -> Motion: ...
def place_arm(path: GuidePath, tip_arc: float, num_links: int, link_length: float) -> NDArray[np.float64]: ...
def joint_angles(joints: NDArray[np.float64], rail_direction: NDArray[np.float64] = ...) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]: ...
def forward_kinematics(base_s: float, theta: NDArray[np.float64], phi_relative: NDArray[np.float64], link_length: float,
                       base_rest: NDArray[np.float64], rail_direction: NDArray[np.float64] = ...) -> NDArray[np.float64]: ...

# --- tracker (bind_tracker.cpp) ---------------------------------------------------------
class Tracker:
    joints: NDArray[np.float64]  # (n+1, 3)
    theta: NDArray[np.float64]  # (n,) rad
    phi_relative: NDArray[np.float64]  # (n,) rad
    phi_azimuth: NDArray[np.float64]  # (n,) rad
    base_s: float
    base_speed: float
    travelled: float
    remaining: float
    tick: int
    total_travel: float
    num_steps: int
    period: float
    def __init__(self, segments: NDArray[np.float64] | Sequence[NDArray[np.float64]], manipulator: Manipulator,
                 period: float, portions_per_segment: int = 60, sampling: str = "uniform_t",
                 max_spacing: float = 0.0, max_links: int = 256, max_path_points: int = 65536) -> None: ...
    def update(self, feed: float, unit: str = "per_tick") -> str: ...
    def reset(self) -> str: ...
    def stop_travel(self, step: int) -> float: ...

# --- world and evaluation (bind_world.cpp) ------------------------------------------------
class Tank:
    min_corner: NDArray[np.float64]
    max_corner: NDArray[np.float64]
    entrance: NDArray[np.float64]
    entrance_diameter: float
    wall_clearance: float
    def __init__(self, min_corner: NDArray[np.float64] = ..., max_corner: NDArray[np.float64] = ...,
                 entrance: NDArray[np.float64] = ..., entrance_diameter: float = 10.0,
                 wall_clearance: float = 0.0) -> None: ...

class Obstacle:
    id: int
    type: str
    center: NDArray[np.float64]
    rotation: NDArray[np.float64]
    radius: float
    half_extents: NDArray[np.float64]
    length: float
    vertices: NDArray[np.float64]
    triangles: list[tuple[int, int, int]]
    @staticmethod
    def sphere(id: int, center: NDArray[np.float64], radius: float) -> Obstacle: ...
    @staticmethod
    def box(id: int, center: NDArray[np.float64], half_extents: NDArray[np.float64],
            rotation: NDArray[np.float64] = ...) -> Obstacle: ...
    @staticmethod
    def cylinder(id: int, center: NDArray[np.float64], radius: float, length: float,
                 rotation: NDArray[np.float64] = ...) -> Obstacle: ...
    @staticmethod
    def capsule(id: int, center: NDArray[np.float64], radius: float, length: float,
                rotation: NDArray[np.float64] = ...) -> Obstacle: ...
    @staticmethod
    def mesh(id: int, vertices: NDArray[np.float64], triangles: Sequence[tuple[int, int, int]],
             center: NDArray[np.float64] = ..., rotation: NDArray[np.float64] = ...) -> Obstacle: ...

def paper_obstacles() -> list[Obstacle]: ...

class CollisionWorld:
    tank: Tank
    obstacles: list[Obstacle]
    num_obstacles: int
    link_radius: float
    safety_margin: float
    inflation: float
    def __init__(self, tank: Tank, obstacles: Sequence[Obstacle], link_radius: float, safety_margin: float = 0.0) -> None: ...
    def index_of_id(self, id: int) -> int: ...
    def link_clearance(self, a: NDArray[np.float64], b: NDArray[np.float64], index: int) -> float: ...
    def link_clearance_fcl(self, a: NDArray[np.float64], b: NDArray[np.float64], index: int) -> float: ...
    def containment_excess(self, a: NDArray[np.float64], b: NDArray[np.float64],
                           rail_direction: NDArray[np.float64] = ...) -> tuple[float, float]: ...
    def query_box(self, lo: NDArray[np.float64], hi: NDArray[np.float64]) -> list[int]: ...

class PathEvaluation:
    status: str
    message: str
    feasible: bool
    max_theta: float
    max_theta_deg: float
    max_theta_step: int
    max_theta_joint: int
    min_clearance: float
    clearance_step: int
    clearance_link: int
    clearance_obstacle_id: int
    workspace_violation: float
    workspace_step: int
    workspace_link: int
    entrance_violation: float
    entrance_step: int
    entrance_link: int
    max_base_s: float
    feed_excess: float
    approach_excess: float  # rad
    approach_target: int
    approach_angle: float  # rad
    violation: float
    num_poses: int
    clearance_checks: int
    def to_dict(self) -> dict[str, object]: ...

class PathEvaluator:
    last_joints: NDArray[np.float64]
    def __init__(self, manipulator: Manipulator, world: CollisionWorld, portions_per_segment: int = 60,
                 substeps: int = 1, sampling: str = "uniform_t", max_spacing: float = 0.0) -> None: ...
    def evaluate(self, segments: NDArray[np.float64] | Sequence[NDArray[np.float64]]) -> PathEvaluation: ...
    def evaluate_brute_force(self, segments: NDArray[np.float64] | Sequence[NDArray[np.float64]]) -> PathEvaluation: ...

def evaluate_path(segments: NDArray[np.float64] | Sequence[NDArray[np.float64]], manipulator: Manipulator,
                  world: CollisionWorld, portions_per_segment: int = 60, substeps: int = 1,
                  sampling: str = "uniform_t", max_spacing: float = 0.0) -> PathEvaluation: ...

# --- particle swarm and planner (bind_planner.cpp) --------------------------------------
class PsoOptions:
    swarm_size: int
    max_iterations: int  # over all restarts
    max_evaluations: int  # 0 = no limit
    variant: str  # "constant_inertia" (paper) | "linear_inertia" | "constriction"
    inertia: float
    inertia_final: float
    c1: float
    c2: float
    velocity_clamp: float  # fraction of each bound's width; 0 = none
    bound_handling: str  # "reflect" | "random" | "absorb"
    stop_rule: str  # "converged" | "first_feasible"
    stagnation_iterations: int
    stagnation_tolerance: float
    restarts: int
    seed: int
    threads: int  # setting 0 means all cores
    def __init__(self) -> None: ...
    def validate(self) -> None: ...

class PsoProgress:
    iteration: int
    restart: int
    evaluations: int
    best_objective: float  # rad
    best_violation: float
    found_feasible: bool
    elapsed_s: float

class PsoResult:
    best_position: NDArray[np.float64]
    best_objective: float
    best_violation: float
    stop_reason: str
    iterations: int
    restarts: int
    evaluations: int
    found_feasible: bool
    time_to_first_feasible_s: float
    total_time_s: float
    history_objective: NDArray[np.float64]

def minimize_test_function(function: str, lower: Sequence[float], upper: Sequence[float],
                           options: PsoOptions = ...) -> PsoResult: ...

class AffineMap:
    A: NDArray[np.float64]  # (S * (m + 1) * 3, D)
    b: NDArray[np.float64]  # (S * (m + 1) * 3,)
    lower: NDArray[np.float64]  # (D,)
    upper: NDArray[np.float64]  # (D,)
    num_segments: int
    order: int
    dimension: int
    def __init__(self, A: NDArray[np.float64], b: NDArray[np.float64], lower: Sequence[float],
                 upper: Sequence[float], num_segments: int = 1, order: int = 4) -> None: ...
    def segments(self, x: NDArray[np.float64]) -> NDArray[np.float64]: ...  # (S, m + 1, 3)
    def fit(self, segments: NDArray[np.float64] | Sequence[NDArray[np.float64]]) -> NDArray[np.float64]: ...
    approaches: list[ApproachConstraint]

class ChainTarget:
    at: NDArray[np.float64]
    approach: NDArray[np.float64]
    tolerance: float  # rad
    standoff: float
    has_approach: bool
    tip_point: NDArray[np.float64]
    def __init__(self, at: NDArray[np.float64], approach: NDArray[np.float64] = ..., tolerance: float = 0.0,
                 standoff: float = 0.0) -> None: ...

class ApproachConstraint:
    segment: int
    direction: NDArray[np.float64]
    tolerance: float  # rad

def target_chain_map(targets: Sequence[ChainTarget], tank: Tank, order: int = 4, tangent_entry: bool = False,
                     rail_direction: NDArray[np.float64] = ..., min_approach_length: float = 0.0) -> AffineMap: ...
def end_direction(control_points: NDArray[np.float64]) -> NDArray[np.float64]: ...

def single_target_map(target: NDArray[np.float64], tank: Tank = ..., order: int = 4, tangent_entry: bool = False,
                      rail_direction: NDArray[np.float64] = ...) -> AffineMap: ...
def arch_guesses(map: AffineMap, tank: Tank = ..., count: int = 15,
                 rail_direction: NDArray[np.float64] = ...) -> NDArray[np.float64]: ...

class PlanProblem:
    manipulator: Manipulator
    tank: Tank
    obstacles: list[Obstacle]
    safety_margin: float
    map: AffineMap
    portions_per_segment: int
    def __init__(self, manipulator: Manipulator, tank: Tank, obstacles: Sequence[Obstacle], map: AffineMap,
                 safety_margin: float = 1.0, portions_per_segment: int = 60, sampling: str = "uniform_t",
                 max_spacing: float = 0.0, rail_direction: NDArray[np.float64] = ...) -> None: ...

class PlannerOptions:
    pso: PsoOptions
    initializer: str  # "arches" | "uniform"
    seeded_fraction: float
    dense_substeps: int
    search_margin: float
    refine_min_improvement: float  # rad
    max_dense_per_iteration: int
    period: float
    # shortcuts into pso
    swarm_size: int
    max_iterations: int
    seed: int
    threads: int  # setting 0 means all cores
    stop: str  # "converged" | "first_feasible" ("first-feasible" accepted)
    def __init__(self) -> None: ...
    def validate(self) -> None: ...

class PlanResult:
    feasible: bool  # from the dense re-check
    reason: str
    decision: NDArray[np.float64]
    chain: NDArray[np.float64]  # (S, m + 1, 3)
    path: GuidePath
    motion: Motion
    evaluation: PathEvaluation  # dense
    initial_chain: NDArray[np.float64]  # (S, m + 1, 3)
    initial_evaluation: PathEvaluation
    initial_motion: Motion
    history_objective: NDArray[np.float64]  # rad
    history_violation: NDArray[np.float64]
    evaluations: int
    dense_evaluations: int
    evaluations_to_first_feasible: int
    iterations: int
    restarts: int
    time_to_first_feasible_s: float  # -1 if never
    total_time_s: float
    seed: int
    threads: int
    stop_reason: str  # "first_feasible" | "stagnated" | "budget" | "requested"

def plan(problem: PlanProblem, options: PlannerOptions = ...,
         progress: Callable[[PsoProgress], bool | None] | None = None) -> PlanResult: ...
