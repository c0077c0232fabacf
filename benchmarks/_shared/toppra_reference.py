"""The reference timing from the ``toppra`` package (PyPI) for the engine's commands: the same
path (monotone cubic Hermite through the step commands over the tip arc, built with SciPy's
PchipInterpolator, an independent implementation), the same grid (the engine's timing grid: the plan's steps split in `substeps`), joint
velocity and acceleration limits (collocation), rest to rest."""
from __future__ import annotations

import numpy as np
import toppra
import toppra.algorithm as algo
import toppra.constraint as constraint
from scipy.interpolate import PchipInterpolator

from snakeplan.timing import MotionLimits


class PchipPath(toppra.interpolator.AbstractGeometricPath):
    def __init__(self, s: np.ndarray, q: np.ndarray) -> None:
        self._s = s
        self._spline = PchipInterpolator(s, q, axis=0)
        self._derivatives = [self._spline, self._spline.derivative(1), self._spline.derivative(2)]

    def __call__(self, path_positions, order: int = 0):
        return self._derivatives[order](path_positions)

    @property
    def dof(self) -> int:
        return self._spline.c.shape[-1]

    @property
    def path_interval(self):
        return np.array([self._s[0], self._s[-1]])

    @property
    def waypoints(self):
        return self._s, self._spline(self._s)


def joint_table(timed) -> tuple[np.ndarray, np.ndarray]:
    """(s, q) with q = [base s, first angles, second angles] per step (T, 1 + 2n)."""
    return np.asarray(timed.arc), np.column_stack([timed.base_s, timed.first, timed.second])


def limit_vectors(timed, limits: MotionLimits) -> tuple[np.ndarray, np.ndarray]:
    core = limits.to_core()
    n = timed.num_links
    first_rate, first_accel = ((core.roll_rate, core.roll_accel) if timed.module == "roll-bend"
                               else (core.bend_rate, core.bend_accel))
    rate = np.concatenate([[core.feed_speed], np.full(n, first_rate), np.full(n, core.bend_rate)])
    accel = np.concatenate([[core.feed_accel], np.full(n, first_accel), np.full(n, core.bend_accel)])
    return rate, accel


def toppra_time(timed, limits: MotionLimits) -> tuple[float, np.ndarray]:
    """(total time, sd at the grid) of toppra on the engine's commands."""
    s, q = joint_table(timed)
    rate, accel = limit_vectors(timed, limits)
    path = PchipPath(s, q)
    velocity = constraint.JointVelocityConstraint(np.column_stack([-rate, rate]))
    acceleration = constraint.JointAccelerationConstraint(
        np.column_stack([-accel, accel]), discretization_scheme=constraint.DiscretizationType.Collocation)
    grid = np.asarray(timed.grid_arc)
    instance = algo.TOPPRA([velocity, acceleration], path, gridpoints=grid, parametrizer="ParametrizeConstAccel")
    _, sd, _ = instance.compute_parameterization(0, 0)
    sd = np.maximum(np.asarray(sd, dtype=float), 0.0)
    return float(np.sum(2 * np.diff(grid) / (sd[:-1] + sd[1:]))), sd

