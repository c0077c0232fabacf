"""Reachability maps and design sweeps: many independent single-target plans, on local
processes or a Dask cluster, checkpointed so an interrupted run resumes.

``snakeplan.coverage(...)`` and ``snakeplan.sweep(...)`` are the functions ``coverage`` and
``sweep`` of this subpackage (formerly ``snakeplan.coverage``).
"""
from __future__ import annotations

from snakeplan.reach.api import coverage
from snakeplan.reach.grid import SURFACES, TargetGrid, target_grid
from snakeplan.reach.results import CoverageResult
from snakeplan.reach.design_sweep import SweepResult, smallest_design, sweep
from snakeplan.reach.design import Design

__all__ = ["CoverageResult", "Design", "SURFACES", "SweepResult", "TargetGrid", "coverage", "smallest_design",
           "sweep", "target_grid"]

