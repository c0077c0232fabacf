"""Reachability maps and design sweeps: many independent single-target plans, on local
processes or a Dask cluster, checkpointed so an interrupted run resumes.

``snakeplan.coverage`` is both this subpackage and the function: calling the module calls
``coverage(...)``, so ``snakeplan.coverage(...)`` and ``import snakeplan.coverage.grid`` both work.
"""
from __future__ import annotations

import sys
import types

from snakeplan.coverage.api import coverage
from snakeplan.coverage.grid import SURFACES, TargetGrid, target_grid
from snakeplan.coverage.results import CoverageResult
from snakeplan.coverage.design_sweep import SweepResult, smallest_design, sweep
from snakeplan.coverage.tasks import Design

__all__ = ["CoverageResult", "Design", "SURFACES", "SweepResult", "TargetGrid", "coverage", "smallest_design",
           "sweep", "target_grid"]


class _CallableModule(types.ModuleType):
    def __call__(self, *args, **kwargs) -> CoverageResult:
        return coverage(*args, **kwargs)


sys.modules[__name__].__class__ = _CallableModule
