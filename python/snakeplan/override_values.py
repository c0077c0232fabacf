"""Overrides (``--threads``, ``plan(..., seed=...)``) checked with the bounds the TOML reader
enforces, plus the size caps that keep a request from exhausting memory or threads.

numpy scalars are taken as the Python numbers they hold (``np.int64(12)``); a string is never
taken as a boolean (``tangent_entry="no"`` is refused, not read as true).
"""
from __future__ import annotations

import math
import numbers
from typing import Any, Mapping

import numpy as np

# field: (low, high) for integers; the reader's bounds, and the sizes that fit.
INTEGER_RANGES = {
    "num_links": (1, 10_000),
    "portions_per_segment": (1, 100_000),
    "dense_substeps": (1, 10_000),
    "threads": (0, 256),
    "seed": (0, 2 ** 64 - 1),
    "swarm_size": (1, 100_000),
    "iterations": (1, 10_000_000),
    "bezier_order": (2, 24),
}
BOOLEANS = ("tangent_entry",)
# The work of one evaluation pass: stops x links must fit the engine's buffers.
MAX_STOP_LINKS = 50_000_000


def plain(value: Any) -> Any:
    """numpy scalars as Python scalars; anything else unchanged."""
    if isinstance(value, np.bool_):
        return bool(value)
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.floating):
        return float(value)
    return value


def override_errors(overrides: Mapping[str, Any], section_of: Mapping[str, str]) -> list[tuple[str, str]]:
    """(field, problem) for every override outside its type or range."""
    errors = []
    for name, value in overrides.items():
        field = f"{section_of.get(name, 'planner')}.{name}"
        if name in BOOLEANS and not isinstance(value, bool):
            errors.append((field, f"must be true or false, got {value!r}"))
        elif name in INTEGER_RANGES and value is not None:
            low, high = INTEGER_RANGES[name]
            if isinstance(value, bool) or not isinstance(value, numbers.Integral):
                errors.append((field, f"must be an integer in [{low}, {high}], got {value!r}"))
            elif not low <= value <= high:
                errors.append((field, f"must be in [{low}, {high}], got {value}"))
        elif isinstance(value, float) and not math.isfinite(value):
            errors.append((field, f"must be a finite number, got {value!r}"))
    return errors


def size_errors(num_links: int, targets: int, portions: int, dense_substeps: int) -> list[tuple[str, str]]:
    """The dense re-check places every link at every dense pose: refuse what cannot fit."""
    work = targets * portions * dense_substeps * (num_links + 1)
    if work > MAX_STOP_LINKS:
        return [("planner.dense_substeps", f"targets x portions_per_segment x dense_substeps x (num_links + 1) = "
                                            f"{work:,} joint positions, more than the {MAX_STOP_LINKS:,} that fit")]
    return []
