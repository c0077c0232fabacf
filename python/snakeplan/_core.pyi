"""
snakeplan C++ engine (private; use the snakeplan package)
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['AffineMap', 'ApproachConstraint', 'BLOCKER_KINDS', 'Blocker', 'ChainSpec', 'ChainTarget', 'CollisionWorld', 'DEFAULT_BEND_SIGN', 'DEFAULT_MODULE', 'DEFAULT_SAFETY_MARGIN', 'DEFAULT_TIMING_SUBSTEPS', 'GuideOptions', 'GuidePath', 'MAX_MAGNITUDE', 'Manipulator', 'Motion', 'MotionLimits', 'NAME_TABLES', 'OBSTACLE_TYPES', 'Obstacle', 'PathEvaluation', 'PathEvaluator', 'PlanProblem', 'PlanResult', 'PlannerOptions', 'PsoOptions', 'PsoProgress', 'PsoResult', 'Route', 'RouteSearchOptions', 'STATUS_CODES', 'SnakeplanError', 'Tank', 'TimedMotion', 'TimedTracker', 'Tracker', 'ViaPointChoice', 'ViaPointOptions', 'arch_guesses', 'bezier_arc_length', 'bezier_derivatives', 'bezier_points', 'build_guide_path', 'chain_map', 'choose_via_points', 'compute_motion', 'end_direction', 'evaluate_path', 'fit_route', 'forward_kinematics', 'forward_kinematics_model', 'guide_path_from_polyline', 'joint_angles', 'paper_obstacles', 'place_arm', 'plan', 'route_guesses', 'sample_curve', 'search_route', 'single_target_map', 'target_chain_map', 'timed_motion']
class SnakeplanError(ValueError):
    """
    An engine call failed: .status names the engine's Status, .code is its number (see status.hpp); the message names the field and the problem.
    """
class Manipulator:
    """
    The arm: n links of length l, diameter d, bend limit (rad).
    """
    def __init__(self, num_links: typing.SupportsInt | typing.SupportsIndex = 12, link_length: typing.SupportsFloat | typing.SupportsIndex = 9.0, diameter: typing.SupportsFloat | typing.SupportsIndex = 4.0, theta_max: typing.SupportsFloat | typing.SupportsIndex = 0.5235987755982988, feed_limit: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        An arm of num_links links (feed_limit 0: n * l); raises SnakeplanError naming a bad field.
        """
    def __repr__(self) -> str:
        ...
    @property
    def arm_length(self) -> float:
        ...
    @property
    def diameter(self) -> float:
        ...
    @property
    def effective_feed_limit(self) -> float:
        """
        The base's largest rise: feed_limit, or the arm length when feed_limit <= 0.
        """
    @property
    def feed_limit(self) -> float:
        ...
    @property
    def link_length(self) -> float:
        ...
    @property
    def num_links(self) -> int:
        ...
    @property
    def theta_max(self) -> float:
        ...
class GuideOptions:
    """
    How a chain is sampled into the guide path the arm follows.
    """
    def __init__(self, portions_per_segment: typing.SupportsInt | typing.SupportsIndex = 60, sampling: str = 'uniform_t', max_spacing: typing.SupportsFloat | typing.SupportsIndex = 0.0, rail_direction: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] = ...) -> None:
        """
        Guide sampling options (defaults from the C++ GuideOptions).
        """
    @property
    def max_spacing(self) -> float:
        """
        If > 0, refine between stops so no chord exceeds it.
        """
    @max_spacing.setter
    def max_spacing(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def portions_per_segment(self) -> int:
        """
        Tip stops per Bezier segment (paper: 60).
        """
    @portions_per_segment.setter
    def portions_per_segment(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def rail_direction(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Direction in which the base feeds the arm (unit).
        """
    @rail_direction.setter
    def rail_direction(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> None:
        ...
    @property
    def sampling(self) -> str:
        """
        'uniform_t' (the paper) or 'arc_length'.
        """
    @sampling.setter
    def sampling(self, arg1: str) -> None:
        ...
class GuidePath:
    """
    The polyline the arm follows: rail, entrance, sampled curve.
    """
    @property
    def arc(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def entrance_index(self) -> int:
        ...
    @property
    def max_curve_spacing(self) -> float:
        ...
    @property
    def num_steps(self) -> int:
        ...
    @property
    def points(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def rail_direction(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def rest_base_arc(self) -> float:
        ...
    @property
    def stops(self) -> list[int]:
        ...
class Motion:
    """
    Follow-the-leader motion: T steps, n links.
    """
    @property
    def base_s(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def base_speed(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def joint_arcs(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def joints(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Joint positions (T, n+1, 3), base first.
        """
    @property
    def num_links(self) -> int:
        ...
    @property
    def num_steps(self) -> int:
        ...
    @property
    def period(self) -> float:
        ...
    @property
    def phi_azimuth(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Inertial azimuth, Eq. 7 (T, n), rad.
        """
    @property
    def phi_relative(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Relative roll (T, n), rad.
        """
    @property
    def theta(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Deprecated: Motion.theta_rad (bending angles (T, n), rad).
        """
    @property
    def theta_rad(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Bending angles (T, n), rad.
        """
class Tank:
    """
    Tank box with the entrance hole in its floor (z = min_corner.z).
    """
    def __init__(self, min_corner: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] = ..., max_corner: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] = ..., entrance: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] = ..., entrance_diameter: typing.SupportsFloat | typing.SupportsIndex = 10.0, wall_clearance: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        A tank box (raises SnakeplanError naming a bad field).
        """
    def interior(self) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        (min_corner, max_corner) of the region the link axes may occupy above the floor: the box shrunk by wall_clearance at the sides and ceiling, the floor exempt.
        """
    @property
    def entrance(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def entrance_diameter(self) -> float:
        ...
    @property
    def max_corner(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def min_corner(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def wall_clearance(self) -> float:
        ...
class Obstacle:
    """
    An obstacle shape with an id; build it with the static constructors.
    """
    @staticmethod
    def box(id: typing.SupportsInt | typing.SupportsIndex, center: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], half_extents: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], rotation: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] = ...) -> Obstacle:
        """
        A box of `half_extents` (local frame) about `center`, turned by `rotation` (local -> world).
        """
    @staticmethod
    def capsule(id: typing.SupportsInt | typing.SupportsIndex, center: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], radius: typing.SupportsFloat | typing.SupportsIndex, length: typing.SupportsFloat | typing.SupportsIndex, rotation: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] = ...) -> Obstacle:
        """
        Straight length `length` along the local z axis.
        """
    @staticmethod
    def cylinder(id: typing.SupportsInt | typing.SupportsIndex, center: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], radius: typing.SupportsFloat | typing.SupportsIndex, length: typing.SupportsFloat | typing.SupportsIndex, rotation: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] = ...) -> Obstacle:
        """
        Full height `length` along the local z axis.
        """
    @staticmethod
    def mesh(id: typing.SupportsInt | typing.SupportsIndex, vertices: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], triangles: collections.abc.Sequence[typing.Annotated[collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], "FixedSize(3)"]], center: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] = ..., rotation: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] = ...) -> Obstacle:
        """
        Triangles over vertices given in the local frame.
        """
    @staticmethod
    def sphere(id: typing.SupportsInt | typing.SupportsIndex, center: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], radius: typing.SupportsFloat | typing.SupportsIndex) -> Obstacle:
        """
        A sphere of `radius` about `center`.
        """
    def __repr__(self) -> str:
        ...
    @property
    def center(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def half_extents(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def id(self) -> int:
        ...
    @property
    def length(self) -> float:
        ...
    @property
    def radius(self) -> float:
        ...
    @property
    def rotation(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def triangles(self) -> list[typing.Annotated[list[int], "FixedSize(3)"]]:
        ...
    @property
    def type(self) -> str:
        ...
    @property
    def vertices(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
class CollisionWorld:
    """
    Tank + obstacles in an FCL broadphase; thread-safe queries.
    """
    def __init__(self, tank: Tank, obstacles: collections.abc.Sequence[Obstacle], link_radius: typing.SupportsFloat | typing.SupportsIndex, safety_margin: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        The world of `obstacles` in `tank` for links of `link_radius` kept `safety_margin` away.
        """
    def containment_excess(self, a: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], b: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], rail_direction: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] = ...) -> tuple[float, float]:
        """
        (workspace excess, entrance excess) of the link axis a-b, both >= 0.
        """
    def index_of_id(self, id: typing.SupportsInt | typing.SupportsIndex) -> int:
        """
        Index of the obstacle with `id` (-1 if none).
        """
    def link_clearance(self, a: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], b: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], index: typing.SupportsInt | typing.SupportsIndex) -> float:
        """
        Signed clearance of the link axis a-b from obstacle `index`'s envelope.
        """
    def link_clearance_fcl(self, a: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], b: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], index: typing.SupportsInt | typing.SupportsIndex) -> float:
        """
        link_clearance computed by FCL (the cross-check).
        """
    def query_box(self, lo: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], hi: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> list[int]:
        """
        Indices of obstacles whose bounding box meets [lo, hi].
        """
    @property
    def inflation(self) -> float:
        ...
    @property
    def link_radius(self) -> float:
        ...
    @property
    def num_obstacles(self) -> int:
        ...
    @property
    def obstacles(self) -> list[Obstacle]:
        ...
    @property
    def safety_margin(self) -> float:
        ...
    @property
    def tank(self) -> Tank:
        ...
class Blocker:
    """
    One violated constraint of an infeasible path (find_blockers).
    """
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        ...
    @property
    def excess(self) -> float:
        """
        Beyond the limit, >= 0: rad (bend_limit, approach) or length.
        """
    @property
    def joint(self) -> int:
        """
        bend_limit: the joint, base first (-1: n/a).
        """
    @property
    def kind(self) -> str:
        """
        'bend_limit', 'obstacle', 'tank', 'entrance', 'feed' or 'approach'.
        """
    @property
    def link(self) -> int:
        """
        obstacle, tank, entrance: the link, base first (-1: n/a).
        """
    @property
    def obstacle_id(self) -> int:
        """
        obstacle: its id (-1: n/a).
        """
    @property
    def pose(self) -> int:
        """
        Pose index of the evaluation (time step pose / substeps; -1: n/a).
        """
    @property
    def target(self) -> int:
        """
        approach: the target (-1: n/a).
        """
    @property
    def value(self) -> float:
        """
        The measured value (angle rad, clearance, base rise, excess).
        """
class PathEvaluation:
    """
    Objective and constraints of one path (Eq. 12).
    """
    def __repr__(self) -> str:
        ...
    def blockers(self, manipulator: Manipulator) -> list[Blocker]:
        """
        What blocks the path (empty if feasible).
        """
    def reason(self, manipulator: Manipulator, substeps: typing.SupportsInt | typing.SupportsIndex = 1) -> str:
        """
        Why the path is not feasible ('' if it is); substeps: the evaluation's poses per portion.
        """
    def to_dict(self) -> dict:
        """
        The evaluation's fields as a dict (angles also in degrees).
        """
    @property
    def approach_angle(self) -> float:
        """
        rad
        """
    @property
    def approach_excess(self) -> float:
        """
        rad beyond the approach tolerance
        """
    @property
    def approach_target(self) -> int:
        ...
    @property
    def clearance_checks(self) -> int:
        ...
    @property
    def clearance_link(self) -> int:
        ...
    @property
    def clearance_obstacle_id(self) -> int:
        ...
    @property
    def clearance_step(self) -> int:
        ...
    @property
    def entrance_link(self) -> int:
        ...
    @property
    def entrance_step(self) -> int:
        ...
    @property
    def entrance_violation(self) -> float:
        ...
    @property
    def feasible(self) -> bool:
        ...
    @property
    def feed_excess(self) -> float:
        ...
    @property
    def max_base_s(self) -> float:
        ...
    @property
    def max_theta(self) -> float:
        """
        J (rad)
        """
    @property
    def max_theta_deg(self) -> float:
        ...
    @property
    def max_theta_joint(self) -> int:
        ...
    @property
    def max_theta_step(self) -> int:
        ...
    @property
    def message(self) -> str:
        ...
    @property
    def min_clearance(self) -> float:
        ...
    @property
    def num_poses(self) -> int:
        ...
    @property
    def status(self) -> str:
        ...
    @property
    def violation(self) -> float:
        ...
    @property
    def workspace_link(self) -> int:
        ...
    @property
    def workspace_step(self) -> int:
        ...
    @property
    def workspace_violation(self) -> float:
        ...
class PathEvaluator:
    """
    Reusable evaluator (scratch buffers); one per thread.
    """
    def __init__(self, manipulator: Manipulator, world: typing.Any, guide: GuideOptions = ..., substeps: typing.SupportsInt | typing.SupportsIndex = 1) -> None:
        """
        An evaluator of paths for `manipulator` in `world`; `substeps` poses per portion.
        """
    def evaluate(self, segments: typing.Any) -> PathEvaluation:
        """
        Evaluates one segment (m+1, 3) or a chain; ValueError on invalid input.
        """
    def evaluate_brute_force(self, segments: typing.Any) -> PathEvaluation:
        """
        The same evaluation without pruning (every link against every obstacle).
        """
    @property
    def last_joints(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Joints of the last evaluated motion (poses, n+1, 3).
        """
class Tracker:
    """
    Real-time follow-the-leader tracker: each update() advances the tip by the feed.
    """
    def __init__(self, segments: typing.Any, manipulator: Manipulator, period: typing.SupportsFloat | typing.SupportsIndex, guide: GuideOptions = ..., max_links: typing.SupportsInt | typing.SupportsIndex = 256, max_path_points: typing.SupportsInt | typing.SupportsIndex = 65536) -> None:
        """
        A tracker along `segments` (buffers sized here: no allocation in update()).
        """
    def reset(self) -> str:
        """
        Tip back at the entrance; returns 'ok'.
        """
    def stop_travel(self, step: typing.SupportsInt | typing.SupportsIndex) -> float:
        """
        Arc length from the entrance to the tip's stop at plan step k.
        """
    def update(self, feed: typing.SupportsFloat | typing.SupportsIndex, unit: str = 'per_tick') -> str:
        """
        Advances the tip by feed (arc length per tick, or a speed with unit='per_second'); returns 'ok' or 'finished', raises ValueError on an error status (the pose is held).
        """
    @property
    def base_s(self) -> float:
        ...
    @property
    def base_speed(self) -> float:
        ...
    @property
    def joints(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Joint positions (n+1, 3), base first.
        """
    @property
    def num_steps(self) -> int:
        ...
    @property
    def period(self) -> float:
        ...
    @property
    def phi_azimuth(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Inertial azimuth, Eq. 7 (n,), rad.
        """
    @property
    def phi_relative(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Relative roll (n,), rad.
        """
    @property
    def remaining(self) -> float:
        ...
    @property
    def theta(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Bending angles (n,), rad.
        """
    @property
    def tick(self) -> int:
        ...
    @property
    def total_travel(self) -> float:
        ...
    @property
    def travelled(self) -> float:
        ...
class PsoOptions:
    """
    Particle swarm settings (Eq. 13; paper: inertia 0.8, c1 = c2 = 2).
    """
    def __init__(self) -> None:
        """
        The C++ defaults.
        """
    def __repr__(self) -> str:
        ...
    def validate(self) -> None:
        """
        Raises ValueError naming a bad field.
        """
    @property
    def bound_handling(self) -> str:
        """
        'reflect', 'random' (re-draw inside) or 'absorb' (clamp; piles particles on walls).
        """
    @bound_handling.setter
    def bound_handling(self, arg1: str) -> None:
        ...
    @property
    def c1(self) -> float:
        ...
    @c1.setter
    def c1(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def c2(self) -> float:
        ...
    @c2.setter
    def c2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def inertia(self) -> float:
        ...
    @inertia.setter
    def inertia(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def inertia_final(self) -> float:
        ...
    @inertia_final.setter
    def inertia_final(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_evaluations(self) -> int:
        """
        Evaluation budget; 0 = none.
        """
    @max_evaluations.setter
    def max_evaluations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_iterations(self) -> int:
        """
        Iteration budget over all restarts.
        """
    @max_iterations.setter
    def max_iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def restarts(self) -> int:
        """
        Re-seeds of a swarm that stagnates while infeasible.
        """
    @restarts.setter
    def restarts(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def seed(self) -> int:
        ...
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def stagnation_iterations(self) -> int:
        ...
    @stagnation_iterations.setter
    def stagnation_iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def stagnation_tolerance(self) -> float:
        ...
    @stagnation_tolerance.setter
    def stagnation_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stop_rule(self) -> str:
        """
        'converged' (stagnation or budget) or 'first_feasible' (the paper's Steps 2 and 6).
        """
    @stop_rule.setter
    def stop_rule(self, arg1: str) -> None:
        ...
    @property
    def swarm_size(self) -> int:
        ...
    @swarm_size.setter
    def swarm_size(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def threads(self) -> int:
        """
        OpenMP threads; 0 = all cores.
        """
    @threads.setter
    def threads(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def variant(self) -> str:
        """
        'constant_inertia' (paper), 'linear_inertia' (inertia -> inertia_final) or 'constriction'.
        """
    @variant.setter
    def variant(self, arg1: str) -> None:
        ...
    @property
    def velocity_clamp(self) -> float:
        """
        |v_j| <= clamp * bound width; 0 = none.
        """
    @velocity_clamp.setter
    def velocity_clamp(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class PsoProgress:
    """
    Passed to the progress callback after the initial swarm and each iteration.
    """
    @property
    def best_objective(self) -> float:
        """
        Best J (rad).
        """
    @property
    def best_violation(self) -> float:
        ...
    @property
    def elapsed_s(self) -> float:
        ...
    @property
    def evaluations(self) -> int:
        ...
    @property
    def found_feasible(self) -> bool:
        ...
    @property
    def iteration(self) -> int:
        ...
    @property
    def restart(self) -> int:
        ...
class PsoResult:
    """
    Result of the generic swarm.
    """
    @property
    def best_objective(self) -> float:
        ...
    @property
    def best_position(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def best_violation(self) -> float:
        ...
    @property
    def evaluations(self) -> int:
        ...
    @property
    def found_feasible(self) -> bool:
        ...
    @property
    def history_objective(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def iterations(self) -> int:
        ...
    @property
    def restarts(self) -> int:
        ...
    @property
    def stop_reason(self) -> str:
        ...
    @property
    def time_to_first_feasible_s(self) -> float:
        ...
    @property
    def total_time_s(self) -> float:
        ...
class AffineMap:
    """
    Decision vector x -> control points: points = A @ x + b, lower <= x <= upper. Rows of A are the chain's control points flattened segment-major: ((k * (order + 1) + i) * 3 + axis).
    """
    def __init__(self, A: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], b: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], lower: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], upper: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], num_segments: typing.SupportsInt | typing.SupportsIndex = 1, order: typing.SupportsInt | typing.SupportsIndex = 4, variable_names: collections.abc.Sequence[str] = []) -> None:
        """
        A map from its matrices and bounds (checked: sizes agree, bounds ordered).
        """
    def fit(self, segments: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        The x in the bounds whose chain best matches `segments` (least squares).
        """
    def segments(self, x: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.float64]:
        """
        Control points (S, order + 1, 3) for decision vector x.
        """
    @property
    def A(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def approaches(self) -> list[ApproachConstraint]:
        """
        Approach constraints (judged by the evaluation).
        """
    @property
    def b(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def dimension(self) -> int:
        ...
    @property
    def lower(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def num_segments(self) -> int:
        ...
    @property
    def order(self) -> int:
        ...
    @property
    def target_segments(self) -> list[int]:
        """
        The segment ending at each target (more segments than targets with via points).
        """
    @property
    def upper(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def variable_names(self) -> tuple:
        """
        Names of the decision variables, e.g. 'P2,3.x' ('P1,1.h': tangent-entry height); empty if unnamed.
        """
class ChainSpec:
    """
    A C1 chain of Bezier segments from the entrance through the targets (Sec. 5.2), one segment of `order` per target; free control points in the box [lower, upper].
    """
    def __init__(self, entrance: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], targets: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], order: typing.SupportsInt | typing.SupportsIndex = 4, lower: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] = ..., upper: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] = ..., tangent_entry: bool = False, rail_direction: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] = ..., via_points: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex] = []) -> None:
        """
        A chain from `entrance` through `targets` (k, 3), with `via_points[i]` free via points before target i.
        """
    @property
    def entrance(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def lower(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def order(self) -> int:
        ...
    @property
    def rail_direction(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def tangent_entry(self) -> bool:
        ...
    @property
    def targets(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def upper(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def via_points(self) -> list[int]:
        """
        Free via points per target (empty: none).
        """
class PlanProblem:
    """
    One planning task: arm, tank, obstacles, margin, affine map, guide sampling.
    """
    def __init__(self, manipulator: Manipulator, tank: Tank, obstacles: collections.abc.Sequence[Obstacle], map: AffineMap, safety_margin: typing.SupportsFloat | typing.SupportsIndex = 1.0, guide: GuideOptions = ...) -> None:
        """
        A planning task (validated: raises SnakeplanError naming a bad field).
        """
    @property
    def guide(self) -> GuideOptions:
        ...
    @property
    def manipulator(self) -> Manipulator:
        ...
    @property
    def map(self) -> AffineMap:
        ...
    @property
    def obstacles(self) -> list[Obstacle]:
        ...
    @property
    def portions_per_segment(self) -> int:
        ...
    @property
    def safety_margin(self) -> float:
        ...
    @property
    def tank(self) -> Tank:
        ...
class PlannerOptions:
    """
    Planner settings: the swarm (`pso`, or the shortcuts swarm_size, max_iterations, seed, threads, stop), the initialiser and the dense re-check.
    """
    pso: PsoOptions
    def __init__(self) -> None:
        """
        The C++ defaults.
        """
    def validate(self) -> None:
        """
        Raises ValueError naming a bad field.
        """
    @property
    def dense_substeps(self) -> int:
        """
        Poses per portion of the feasibility re-check.
        """
    @dense_substeps.setter
    def dense_substeps(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def gathered_fraction(self) -> float:
        """
        Share of a later run gathered round a guess.
        """
    @gathered_fraction.setter
    def gathered_fraction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gathered_spread(self) -> float:
        """
        Half-width of the gathering box / bound width.
        """
    @gathered_spread.setter
    def gathered_spread(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def initial_guesses(self) -> list[list[float]]:
        """
        Warm starts: decision vectors placed first in the initial swarm (e.g. AffineMap.fit of a neighbouring target's solution); empty = cold start.
        """
    @initial_guesses.setter
    def initial_guesses(self, arg0: collections.abc.Sequence[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]]) -> None:
        ...
    @property
    def initializer(self) -> str:
        """
        'arches' (part of the swarm seeded with arch-shaped paths) or 'uniform' (the paper).
        """
    @initializer.setter
    def initializer(self, arg1: str) -> None:
        ...
    @property
    def max_attempts(self) -> int:
        """
        Swarm runs at most while infeasible (>= 1).
        """
    @max_attempts.setter
    def max_attempts(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_dense_per_iteration(self) -> int:
        """
        Dense re-checks per iteration at most (0 = no limit).
        """
    @max_dense_per_iteration.setter
    def max_dense_per_iteration(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_iterations(self) -> int:
        ...
    @max_iterations.setter
    def max_iterations(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def objective(self) -> str:
        """
        'min-theta' (the paper) or 'max-clearance' (subject to theta < theta_max).
        """
    @objective.setter
    def objective(self, arg1: str) -> None:
        ...
    @property
    def period(self) -> float:
        """
        Sample period tau of the motion.
        """
    @period.setter
    def period(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def refine_min_improvement(self) -> float:
        """
        Gains in J (rad) below this are not re-checked densely.
        """
    @refine_min_improvement.setter
    def refine_min_improvement(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def route_seeds(self) -> int:
        """
        Seeds from the global route search (0 = none).
        """
    @route_seeds.setter
    def route_seeds(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def search_margin(self) -> float:
        """
        Extra clearance demanded during the search.
        """
    @search_margin.setter
    def search_margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def seed(self) -> int:
        ...
    @seed.setter
    def seed(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def seeded_fraction(self) -> float:
        ...
    @seeded_fraction.setter
    def seeded_fraction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stop(self) -> str:
        """
        'converged' or 'first_feasible' ('first-feasible' accepted).
        """
    @stop.setter
    def stop(self, arg1: str) -> None:
        ...
    @property
    def swarm_size(self) -> int:
        ...
    @swarm_size.setter
    def swarm_size(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def threads(self) -> int:
        """
        0 = all cores.
        """
    @threads.setter
    def threads(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def time_limit_s(self) -> float:
        """
        Wall-clock limit over all runs (s); 0 = none.
        """
    @time_limit_s.setter
    def time_limit_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class PlanResult:
    """
    A plan: best path, motion, dense metrics, history. Angles in radians.
    """
    def __repr__(self) -> str:
        ...
    @property
    def attempts(self) -> int:
        """
        Swarm runs made.
        """
    @property
    def blockers(self) -> list[Blocker]:
        """
        What blocks the best attempt (empty when feasible).
        """
    @property
    def chain(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Best control points (S, m + 1, 3).
        """
    @property
    def decision(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def dense_evaluations(self) -> int:
        ...
    @property
    def evaluation(self) -> PathEvaluation:
        """
        Dense evaluation of the best path.
        """
    @property
    def evaluations(self) -> int:
        ...
    @property
    def evaluations_to_first_feasible(self) -> int:
        ...
    @property
    def feasible(self) -> bool:
        """
        From the dense re-check.
        """
    @property
    def history_objective(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Best J (rad) after the initial swarm and each iteration.
        """
    @property
    def history_violation(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def initial_chain(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The first arch guess (S, m + 1, 3), the 'before optimisation' path.
        """
    @property
    def initial_evaluation(self) -> PathEvaluation:
        ...
    @property
    def initial_motion(self) -> Motion:
        ...
    @property
    def iterations(self) -> int:
        ...
    @property
    def motion(self) -> Motion:
        ...
    @property
    def path(self) -> GuidePath:
        ...
    @property
    def reason(self) -> str:
        """
        Why not feasible ('' when feasible).
        """
    @property
    def restarts(self) -> int:
        ...
    @property
    def route_seeds(self) -> int:
        """
        Routes found by the global route search.
        """
    @property
    def seed(self) -> int:
        ...
    @property
    def stop_reason(self) -> str:
        ...
    @property
    def threads(self) -> int:
        ...
    @property
    def time_limited(self) -> bool:
        """
        The time limit cut the search short.
        """
    @property
    def time_to_first_feasible_s(self) -> float:
        """
        -1 if never feasible.
        """
    @property
    def total_time_s(self) -> float:
        ...
class MotionLimits:
    """
    Actuator limits (length/s, length/s^2, rad/s, rad/s^2).
    """
    def __init__(self) -> None:
        """
        The C++ defaults.
        """
    @property
    def bend_accel(self) -> float:
        ...
    @bend_accel.setter
    def bend_accel(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def bend_rate(self) -> float:
        ...
    @bend_rate.setter
    def bend_rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def feed_accel(self) -> float:
        ...
    @feed_accel.setter
    def feed_accel(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def feed_speed(self) -> float:
        ...
    @feed_speed.setter
    def feed_speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def roll_accel(self) -> float:
        ...
    @roll_accel.setter
    def roll_accel(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def roll_rate(self) -> float:
        ...
    @roll_rate.setter
    def roll_rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TimedMotion:
    """
    Continuous commands and their time-optimal timing.
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> TimedMotion:
        ...
    def __deepcopy__(self, memo: dict) -> TimedMotion:
        ...
    def sample(self, times: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> dict:
        """
        The commands at the given times: dict of arrays time, arc, speed, base_s, base_rate, first, second, first_rate, second_rate.
        """
    @property
    def active(self) -> list[str]:
        """
        Name of the limit that bounds each step ('none', 'feed_speed', ..., 'roll_accel').
        """
    @property
    def active_module(self) -> list[int]:
        ...
    @property
    def arc(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def base_s(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def bend_sign(self) -> str:
        ...
    @property
    def first(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Roll phi (roll-bend) or pitch (pitch-yaw) per step, (T, n), rad, unwrapped.
        """
    @property
    def grid_arc(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def grid_time(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def module(self) -> str:
        ...
    @property
    def num_links(self) -> int:
        ...
    @property
    def num_steps(self) -> int:
        ...
    @property
    def second(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Bend theta (roll-bend) or yaw (pitch-yaw) per step, (T, n), rad.
        """
    @property
    def speed(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def substeps(self) -> int:
        ...
    @property
    def time(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def total_time(self) -> float:
        ...
class TimedTracker:
    """
    Real-time follower of a timed plan: each update() advances the clock by the period and writes the continuous commands of the time-optimal timing at that instant (C++ TimedTracker, allocation-free on the tick).
    """
    def __init__(self, timed: TimedMotion, period: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Loads `timed` (from timed_motion) for a controller ticking every `period` s; ValueError on period <= 0 or an empty plan. Starts at time 0.
        """
    def reset(self) -> str:
        """
        Back to time 0 (tick 0) and that pose; returns 'ok'.
        """
    def update(self) -> str:
        """
        time += period (clamped to the end), commands at that time; returns 'ok', or 'finished' at the end.
        """
    @property
    def arc(self) -> float:
        """
        Tip arc from the entrance.
        """
    @property
    def base_rate(self) -> float:
        """
        s-dot.
        """
    @property
    def base_s(self) -> float:
        """
        Base rise s.
        """
    @property
    def first(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Roll phi (roll-bend) or pitch (pitch-yaw) (n,), rad, unwrapped.
        """
    @property
    def first_rate(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (n,), rad/s.
        """
    @property
    def joints(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Joint positions (n+1, 3) from the commands' FK, base first.
        """
    @property
    def period(self) -> float:
        """
        s.
        """
    @property
    def second(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Bend theta (roll-bend) or yaw (pitch-yaw) (n,), rad.
        """
    @property
    def second_rate(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (n,), rad/s.
        """
    @property
    def speed(self) -> float:
        """
        Tip speed along the path.
        """
    @property
    def tick(self) -> int:
        ...
    @property
    def time(self) -> float:
        """
        Clock, s.
        """
    @property
    def total_time(self) -> float:
        """
        s.
        """
class ChainTarget:
    """
    A target: `at`, optional `approach` (direction of travel on arrival; zero = free), `tolerance` (rad, [0, pi/2]; 0 = exactly along the approach) and `standoff` (the tip stops that far before `at`, on the approach line).
    """
    def __init__(self, at: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], approach: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] = ..., tolerance: typing.SupportsFloat | typing.SupportsIndex = 0.0, standoff: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        A target (validated: raises SnakeplanError naming a bad field).
        """
    @property
    def approach(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def at(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def has_approach(self) -> bool:
        ...
    @property
    def standoff(self) -> float:
        ...
    @property
    def tip_point(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Where the tip stops: at - standoff * unit(approach).
        """
    @property
    def tolerance(self) -> float:
        ...
class ApproachConstraint:
    """
    The end tangent of chain segment `segment` within `tolerance` (rad) of `direction`.
    """
    @property
    def direction(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def segment(self) -> int:
        ...
    @property
    def tolerance(self) -> float:
        ...
class RouteSearchOptions:
    """
    Settings of the global route search.
    """
    def __init__(self) -> None:
        """
        The C++ defaults.
        """
    @property
    def azimuths(self) -> int:
        """
        Directions tried round the heading.
        """
    @azimuths.setter
    def azimuths(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def clearance(self) -> float:
        """
        Clearance kept from the envelopes.
        """
    @clearance.setter
    def clearance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def heuristic_weight(self) -> float:
        """
        Weight of the distance to go (>= 1).
        """
    @heuristic_weight.setter
    def heuristic_weight(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_expansions(self) -> int:
        """
        Expansion budget.
        """
    @max_expansions.setter
    def max_expansions(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def turn_fraction(self) -> float:
        """
        Largest turn per link length / theta_max.
        """
    @turn_fraction.setter
    def turn_fraction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Route:
    """
    A polyline from the entrance through every target.
    """
    @property
    def expansions(self) -> int:
        ...
    @property
    def found(self) -> bool:
        ...
    @property
    def length(self) -> float:
        ...
    @property
    def points(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def target_index(self) -> list[int]:
        ...
    @property
    def turn_fraction(self) -> float:
        """
        The search's turn_fraction (1: no bending to spare).
        """
class ViaPointOptions:
    """
    Settings of the automatic via points (defaults documented in C++).
    """
    def __init__(self) -> None:
        ...
    @property
    def max_per_target(self) -> int:
        """
        Via points added per target at most.
        """
    @max_per_target.setter
    def max_per_target(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def tolerance(self) -> float:
        """
        Largest fit deviation, fraction of a link length.
        """
    @tolerance.setter
    def tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ViaPointChoice:
    """
    The chain spec with the via points the route needs.
    """
    @property
    def added(self) -> list[int]:
        """
        Via points added per target.
        """
    @property
    def deviation_after(self) -> float:
        ...
    @property
    def deviation_before(self) -> float:
        ...
    @property
    def route_found(self) -> bool:
        ...
    @property
    def spec(self) -> ChainSpec:
        ...
    @property
    def total_added(self) -> int:
        ...
def arch_guesses(map: AffineMap, tank: Tank = ..., count: typing.SupportsInt | typing.SupportsIndex = 15, rail_direction: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] = ...) -> numpy.typing.NDArray[numpy.float64]:
    """
    The arch-shaped initial guesses (count, dimension) the planner seeds its swarm with.
    """
def bezier_arc_length(control_points: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], t0: typing.SupportsFloat | typing.SupportsIndex = 0.0, t1: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> float:
    """
    Arc length of the Bezier curve between parameters t0 and t1.
    """
def bezier_derivatives(control_points: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], t: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.float64]:
    """
    B'(t) (Eq. 14) -> (k, 3).
    """
def bezier_points(control_points: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], t: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.float64]:
    """
    B(t) for control points (m+1, 3) at parameters t (k,) -> (k, 3).
    """
def build_guide_path(segments: typing.Any, manipulator: Manipulator, guide: GuideOptions = ...) -> GuidePath:
    """
    Guide path for one segment (m+1, 3) or a chain (S, m+1, 3) / list of segments.
    """
def chain_map(spec: ChainSpec) -> AffineMap:
    """
    The affine map of the C1 chain: P_{k+1,1} = 2 P_{k,m} - P_{k,m-1} at each junction (Eq. 18); free P_{1,1..m-1} and P_{k,2..m-1} (k >= 2), or h for P_{1,1} = entrance + h * rail with tangent_entry.
    """
def choose_via_points(arm: Manipulator, world: CollisionWorld, spec: ChainSpec, max_per_target: typing.SupportsInt | typing.SupportsIndex = 1, tolerance: typing.SupportsFloat | typing.SupportsIndex = 0.2) -> ViaPointChoice:
    """
    Adds free via points where one segment per target cannot follow the route search's route (tolerance: fraction of a link length).
    """
def compute_motion(path: GuidePath, manipulator: Manipulator, period: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> Motion:
    """
    Follow-the-leader motion of the arm along the guide path, one step per stop, `period` s apart.
    """
def end_direction(control_points: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.float64]:
    """
    Unit direction of travel at the end of one Bezier segment (m+1, 3).
    """
def evaluate_path(segments: typing.Any, manipulator: Manipulator, world: CollisionWorld, guide: GuideOptions = ..., substeps: typing.SupportsInt | typing.SupportsIndex = 1) -> PathEvaluation:
    """
    Runs the follow-the-leader motion of the path and measures J and every constraint (GIL released).
    """
def fit_route(map: AffineMap, route: Route) -> tuple[list[float], float]:
    """
    (x, max_deviation): the decision vector following the route best.
    """
def forward_kinematics(base_s: typing.SupportsFloat | typing.SupportsIndex, theta: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], phi_relative: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], link_length: typing.SupportsFloat | typing.SupportsIndex, base_rest: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], rail_direction: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] = ...) -> numpy.typing.NDArray[numpy.float64]:
    """
    Joint positions (n+1, 3) from (s, theta, phi).
    """
def forward_kinematics_model(module: str, base_s: typing.SupportsFloat | typing.SupportsIndex, first: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], second: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], link_length: typing.SupportsFloat | typing.SupportsIndex, base_rest: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], rail_direction: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.float64]:
    """
    Joints (n+1, 3) of the commands `first`, `second` (rad) of a `module` model with the base at `base_s`.
    """
def guide_path_from_polyline(points: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> GuidePath:
    """
    A guide path from a raw polyline (k, 3); no rail is added.
    """
def joint_angles(joints: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], rail_direction: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] = ...) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
    """
    (theta, phi_relative, phi_azimuth), each (n,), from joint positions (n+1, 3).
    """
def paper_obstacles() -> list[Obstacle]:
    """
    The 42 spheres of Sec. 5 (6 rows x 7, r = 1), ids 0..41.
    """
def place_arm(path: GuidePath, tip_arc: typing.SupportsFloat | typing.SupportsIndex, num_links: typing.SupportsInt | typing.SupportsIndex, link_length: typing.SupportsFloat | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float64]:
    """
    Joint positions (n+1, 3) with the tip at arc position tip_arc.
    """
def plan(problem: PlanProblem, options: PlannerOptions = ..., progress: typing.Any = None) -> PlanResult:
    """
    Plans with the C++ swarm, GIL released. progress(PsoProgress) runs on the calling thread between iterations; returning False stops the search (the best so far is returned). Ctrl-C stops it and raises KeyboardInterrupt. An unreachable target returns feasible=False with a reason; bad input raises ValueError.
    """
def route_guesses(arm: Manipulator, world: CollisionWorld, map: AffineMap, rail_direction: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], count: typing.SupportsInt | typing.SupportsIndex = 4) -> list[list[float]]:
    """
    Route seeds fitted to the map (decision vectors).
    """
def sample_curve(control_points: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], portions: typing.SupportsInt | typing.SupportsIndex = 60, sampling: str = 'uniform_t') -> numpy.typing.NDArray[numpy.float64]:
    """
    Samples (portions + 1, 3), uniform in t or in arc length.
    """
def search_route(arm: Manipulator, world: CollisionWorld, targets: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], rail_direction: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], options: RouteSearchOptions = ...) -> Route:
    """
    Best-first search of one curvature-limited route.
    """
def single_target_map(target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], tank: Tank = ..., order: typing.SupportsInt | typing.SupportsIndex = 4, tangent_entry: bool = False, rail_direction: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] = ...) -> AffineMap:
    """
    The default map: one segment from tank.entrance (fixed) to target (fixed), interior points free in the tank box (shrunk by wall_clearance). tangent_entry: P1 = entrance + h * rail (one number).
    """
def target_chain_map(targets: collections.abc.Sequence[ChainTarget], tank: Tank, order: typing.SupportsInt | typing.SupportsIndex = 4, tangent_entry: bool = False, rail_direction: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] = ..., min_approach_length: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> AffineMap:
    """
    The C1 chain from tank.entrance through the targets' tip points, free points in tank.interior(); an approach fixes each segment's last inner point to its approach line (see target_chain_map.hpp).
    """
def timed_motion(joints: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], tip_arc: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], base_s: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], base_rest: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], rail_direction: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], link_length: typing.SupportsFloat | typing.SupportsIndex, module: str = 'roll-bend', bend_sign: str = 'positive', limits: MotionLimits = ..., substeps: typing.SupportsInt | typing.SupportsIndex = 128) -> TimedMotion:
    """
    Continuous commands of the poses `joints` (T, n+1, 3) at tip arcs `tip_arc` (from the entrance) and their time-optimal timing under `limits`.
    """
BLOCKER_KINDS: tuple = ('bend_limit', 'obstacle', 'tank', 'entrance', 'feed', 'approach')
DEFAULT_BEND_SIGN: str = 'positive'
DEFAULT_MODULE: str = 'roll-bend'
DEFAULT_SAFETY_MARGIN: float = 1.0
DEFAULT_TIMING_SUBSTEPS: int = 128
MAX_MAGNITUDE: float = 1000000000000.0
NAME_TABLES: dict = {'module': ('roll_bend', 'pitch_yaw'), 'bend_sign': ('positive', 'signed'), 'sampling': ('uniform_t', 'arc_length'), 'initializer': ('arches', 'uniform'), 'objective': ('min_theta', 'max_clearance'), 'stop_rule': ('converged', 'first_feasible')}
OBSTACLE_TYPES: tuple = ('sphere', 'box', 'cylinder', 'capsule', 'mesh')
STATUS_CODES: dict = {'ok': 0, 'finished': 1, 'non-finite value': -100, 'invalid number of links': -101, 'invalid link length': -102, 'invalid diameter': -103, 'theta_max out of range': -104, 'too few control points': -105, 'invalid number of portions': -106, 'invalid parameter': -107, 'discontinuous chain': -108, 'invalid workspace': -109, 'invalid obstacle': -110, 'dimension mismatch': -111, 'degenerate path': -200, 'path too short': -201, 'feed limit exceeded': -202, 'capacity exceeded': -300, 'not initialized': -301, 'callback failed': -400}
__version__: str = '0.1.0'
