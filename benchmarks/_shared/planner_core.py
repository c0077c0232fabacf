"""Thin helpers over the C++ planner (``snakeplan._core.plan``) for the single-target case,
shared by the tests and the benchmarks (moved here from the package: no user program used them).

The user-facing entry point is ``snakeplan.plan(scenario)`` (planning.py); these helpers build
the C++ objects directly, without scenario files.
Angles are radians here, as in ``_core``.
"""
from __future__ import annotations

from typing import Any, Callable, Optional, Sequence

import numpy as np
from numpy.typing import ArrayLike

from snakeplan import _core
from snakeplan.engine_defaults import PORTIONS_PER_SEGMENT, SAFETY_MARGIN

PAPER_TARGET_51 = (50.0, 30.0, 0.0)


def planner_options(**settings: Any) -> _core.PlannerOptions:
    """``_core.PlannerOptions`` with the given fields set. Names are PlannerOptions fields
    (``dense_substeps``, ``initializer``, ``seed``, ``threads``, ``stop``, ``swarm_size``,
    ``max_iterations`` ...) or PsoOptions fields (``variant``, ``inertia``, ``c1`` ...);
    an unknown name raises ValueError, a bad value raises ValueError naming the field."""
    options = _core.PlannerOptions()
    for name, value in settings.items():
        if hasattr(options, name):
            setattr(options, name, value)
        elif hasattr(options.pso, name):
            pso = options.pso
            setattr(pso, name, value)
            options.pso = pso
        else:
            raise ValueError(f"unknown planner option {name!r}")
    options.validate()
    return options


def single_target_problem(target: ArrayLike = PAPER_TARGET_51, *,
                          manipulator: Optional[Any] = None,
                          tank: Optional[_core.Tank] = None,
                          obstacles: Optional[Sequence[_core.Obstacle]] = None,
                          safety_margin: float = SAFETY_MARGIN, order: int = 4, tangent_entry: bool = False,
                          portions_per_segment: int = PORTIONS_PER_SEGMENT) -> _core.PlanProblem:
    """One Bezier segment from the tank's entrance to ``target``; defaults are the paper's
    Sec. 5.1 case (12 links x 9 cm, d = 4 cm, theta_max 30 deg, the 42 spheres, 1 cm margin).
    ``manipulator`` may be a ``_core.Manipulator`` or a ``snakeplan.Manipulator``."""
    tank = tank if tank is not None else _core.Tank()
    if manipulator is not None and hasattr(manipulator, "to_core"):  # snakeplan.Manipulator
        manipulator = manipulator.to_core()
    target = np.asarray(target, dtype=float)
    return _core.PlanProblem(
        manipulator=manipulator if manipulator is not None else _core.Manipulator(),
        tank=tank,
        obstacles=list(obstacles) if obstacles is not None else _core.paper_obstacles(),
        map=_core.single_target_map(target, tank, order=order, tangent_entry=tangent_entry),
        safety_margin=safety_margin,
        guide=_core.GuideOptions(portions_per_segment=portions_per_segment),
    )


def plan_single_target(target: ArrayLike = PAPER_TARGET_51, *,
                       progress: Optional[Callable[[_core.PsoProgress], Optional[bool]]] = None,
                       problem_settings: Optional[dict[str, Any]] = None,
                       **options: Any) -> _core.PlanResult:
    """Plans the single-target problem; ``options`` go to ``planner_options``."""
    problem = single_target_problem(target, **(problem_settings or {}))
    return _core.plan(problem, planner_options(**options), progress)
