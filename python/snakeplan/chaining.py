"""Multitarget C1 chaining (paper Sec. 5.2, Eq. 14-18) as an affine map ``points = A x + b``.

One Bezier segment of order m per target: segment k starts where segment k-1 ends (at target
k-1, the first at the entrance) and ends at target k. C1 continuity at each junction,
B_k'(1) = B_{k+1}'(0), gives P_{k+1,1} = 2 P_{k,m} - P_{k,m-1} (Eq. 18). What is left free
forms the decision vector x: P_{1,1..m-1} and P_{k,2..m-1} for k >= 2 (two 4th-order
segments: 3 + 2 = 5 points, as in the paper). With ``tangent_entry`` P_{1,1} is the entrance
plus h along the rail direction (one number h instead of three), so the path leaves the hole
tangent to the rail.

``points`` is the chain's control points flattened segment-major: index
((k * (m + 1) + i) * 3 + axis). Bounds keep every free point inside the tank box (shrunk by
the wall clearance) and h in [0, tank height].
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np
from numpy.typing import ArrayLike


@dataclass(frozen=True)
class ChainMap:
    """``points = A @ x + b`` with ``lower <= x <= upper``."""

    A: np.ndarray            # (S * (m + 1) * 3, D)
    b: np.ndarray            # (S * (m + 1) * 3,)
    lower: np.ndarray        # (D,)
    upper: np.ndarray        # (D,)
    num_segments: int
    order: int
    variable_names: tuple[str, ...]

    @property
    def dimension(self) -> int:
        return self.A.shape[1]

    def segments(self, x: ArrayLike) -> np.ndarray:
        """Control points (S, m + 1, 3) of the chain for decision vector x (D,)."""
        x = np.asarray(x, dtype=float)
        if x.shape != (self.dimension,):
            raise ValueError(f"x must have shape ({self.dimension},), got {x.shape}")
        return (self.A @ x + self.b).reshape(self.num_segments, self.order + 1, 3)

    def decision_vector(self, segments: ArrayLike) -> np.ndarray:
        """The x whose chain is ``segments`` (least squares; exact if the chain satisfies the
        constraints)."""
        flat = np.asarray(segments, dtype=float).reshape(-1) - self.b
        return np.linalg.lstsq(self.A, flat, rcond=None)[0]

    def to_core(self):
        """The C++ planner's AffineMap."""
        from snakeplan import _core

        return _core.AffineMap(A=self.A, b=self.b, lower=self.lower, upper=self.upper,
                               num_segments=self.num_segments, order=self.order)


def chain_map(entrance: ArrayLike, targets: Sequence[ArrayLike], order: int = 4,
              box_min: ArrayLike = (-60.0, -40.0, 0.0), box_max: ArrayLike = (60.0, 40.0, 30.0),
              tangent_entry: bool = False, rail_direction: ArrayLike = (0.0, 0.0, 1.0)) -> ChainMap:
    """The affine map of a C1 chain from ``entrance`` through ``targets`` (K >= 1 points)."""
    entrance = np.asarray(entrance, dtype=float)
    targets = [np.asarray(t, dtype=float) for t in targets]
    box_min, box_max = np.asarray(box_min, dtype=float), np.asarray(box_max, dtype=float)
    rail = np.asarray(rail_direction, dtype=float)
    rail = rail / np.linalg.norm(rail)
    if not targets:
        raise ValueError("targets: at least one target is needed")
    if not isinstance(order, (int, np.integer)) or order < 2:
        raise ValueError(f"order must be an integer >= 2 for a C1 chain, got {order!r}")

    # Columns of A, allocated as free coordinates are met.
    names: list[str] = []
    lower: list[float] = []
    upper: list[float] = []

    def free_point(label: str) -> "_Pending":
        start = len(names)
        for axis, letter in enumerate("xyz"):
            names.append(f"{label}.{letter}")
            lower.append(float(box_min[axis]))
            upper.append(float(box_max[axis]))
        return _Pending(start, 3)

    def fixed(point: np.ndarray) -> "_Pending":
        return _Pending.constant(point)

    segments: list[list[_Pending]] = []
    for k, target in enumerate(targets):
        start = entrance if k == 0 else targets[k - 1]
        points = [fixed(start)]
        if k == 0:
            if tangent_entry:
                names.append("P1,1.h")
                lower.append(0.0)
                upper.append(float(np.max((box_max - entrance) * np.abs(rail))))
                points.append(_Pending(len(names) - 1, 1, direction=rail, const=entrance))
            else:
                points.append(free_point("P1,1"))
            first_free = 2
        else:
            previous = segments[k - 1]
            points.append(_Pending.combine([(2.0, previous[order]), (-1.0, previous[order - 1])]))
            first_free = 2
        for i in range(first_free, order):
            points.append(free_point(f"P{k + 1},{i}"))
        points.append(fixed(target))
        segments.append(points)

    dimension = len(names)
    rows = []
    consts = []
    for points in segments:
        for pending in points:
            coef, const = pending.resolve(dimension)
            rows.append(coef)
            consts.append(const)
    A = np.concatenate(rows, axis=0)
    b = np.concatenate(consts)
    return ChainMap(A=A, b=b, lower=np.asarray(lower), upper=np.asarray(upper), num_segments=len(targets),
                    order=int(order), variable_names=tuple(names))


class _Pending:
    """A control point as a sum of terms over free columns, resolved once D is known."""

    def __init__(self, start: int = 0, count: int = 0, direction: np.ndarray | None = None,
                 const: np.ndarray | None = None):
        self.terms: list[tuple[float, "_Pending"]] = []
        self.start, self.count = start, count
        self.direction = direction
        self.const = np.zeros(3) if const is None else np.asarray(const, dtype=float)

    @staticmethod
    def constant(point: np.ndarray) -> "_Pending":
        return _Pending(const=point)

    @staticmethod
    def combine(terms: list[tuple[float, "_Pending"]]) -> "_Pending":
        out = _Pending()
        out.terms = terms
        return out

    def resolve(self, dimension: int) -> tuple[np.ndarray, np.ndarray]:
        coef = np.zeros((3, dimension))
        const = self.const.copy()
        if self.count == 3:
            coef[:, self.start:self.start + 3] = np.eye(3)
        elif self.count == 1:
            coef[:, self.start] = self.direction
        for factor, term in self.terms:
            c, k = term.resolve(dimension)
            coef += factor * c
            const += factor * k
        return coef, const


def single_target_map(entrance: ArrayLike, target: ArrayLike, order: int = 4, **kwargs) -> ChainMap:
    """The paper's Sec. 5.1 map: P0 = entrance, P_m = target, P1..P_{m-1} free."""
    return chain_map(entrance, [target], order, **kwargs)
