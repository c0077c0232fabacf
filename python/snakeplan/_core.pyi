"""Type stubs for the private C++ module snakeplan._core (see cpp/bindings/)."""
from typing import Sequence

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
