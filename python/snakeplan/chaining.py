"""Multitarget C1 chaining (paper Sec. 5.2, Eq. 14-18) as an affine map ``points = A x + b``.

One Bezier segment of order m per target, C1 at each junction (P_{k+1,1} = 2 P_{k,m} -
P_{k,m-1}, Eq. 18); free: P_{1,1..m-1} and P_{k,2..m-1} for k >= 2 (two 4th-order segments:
3 + 2 = 5 points, as in the paper), or h for P_{1,1} = entrance + h * rail with
``tangent_entry``. The map is built by the engine (``chain_map`` in ``affine_map.hpp``);
this module wraps it. ``points`` is the chain's control points flattened segment-major: index
((k * (m + 1) + i) * 3 + axis).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np
from numpy.typing import ArrayLike

from snakeplan import _core
from snakeplan.engine_defaults import CHAIN as _SPEC


@dataclass(frozen=True)
class ChainMap:
    """``points = A @ x + b`` with ``lower <= x <= upper`` (a view of the engine's AffineMap)."""

    core: _core.AffineMap

    A = property(lambda self: np.asarray(self.core.A))            # (S * (m + 1) * 3, D)
    b = property(lambda self: np.asarray(self.core.b))            # (S * (m + 1) * 3,)
    lower = property(lambda self: np.asarray(self.core.lower))    # (D,)
    upper = property(lambda self: np.asarray(self.core.upper))    # (D,)
    num_segments = property(lambda self: self.core.num_segments)
    order = property(lambda self: self.core.order)
    variable_names = property(lambda self: self.core.variable_names)
    dimension = property(lambda self: self.core.dimension)

    def segments(self, x: ArrayLike) -> np.ndarray:
        """Control points (S, m + 1, 3) of the chain for decision vector x (D,)."""
        x = np.asarray(x, dtype=float)
        if x.shape != (self.dimension,):
            raise ValueError(f"x must have shape ({self.dimension},), got {x.shape}")
        return np.asarray(self.core.segments(x))

    def decision_vector(self, segments: ArrayLike) -> np.ndarray:
        """The x in the bounds whose chain best matches ``segments`` (least squares; exact if the
        chain satisfies the constraints and lies in the bounds)."""
        return np.asarray(self.core.fit(np.asarray(segments, dtype=float)))

    def to_core(self) -> _core.AffineMap:
        """The C++ planner's AffineMap."""
        return self.core


def chain_map(entrance: ArrayLike, targets: Sequence[ArrayLike], order: int = _SPEC.order,
              box_min: ArrayLike = tuple(_SPEC.lower.tolist()), box_max: ArrayLike = tuple(_SPEC.upper.tolist()),
              tangent_entry: bool = _SPEC.tangent_entry, rail_direction: ArrayLike = tuple(_SPEC.rail_direction.tolist())) -> ChainMap:
    """The affine map of a C1 chain from ``entrance`` through ``targets`` (K >= 1 points)."""
    points = np.asarray([np.asarray(t, dtype=float) for t in targets], dtype=float).reshape(-1, 3)
    if not isinstance(order, (int, np.integer)):
        raise ValueError(f"order must be an integer >= 2 for a C1 chain, got {order!r}")
    spec = _core.ChainSpec(np.asarray(entrance, dtype=float), points, int(order), np.asarray(box_min, dtype=float),
                           np.asarray(box_max, dtype=float), bool(tangent_entry),
                           np.asarray(rail_direction, dtype=float))
    return ChainMap(_core.chain_map(spec))


def single_target_map(entrance: ArrayLike, target: ArrayLike, order: int = _SPEC.order, **kwargs) -> ChainMap:
    """The paper's Sec. 5.1 map: P0 = entrance, P_m = target, P1..P_{m-1} free."""
    return chain_map(entrance, [target], order, **kwargs)
