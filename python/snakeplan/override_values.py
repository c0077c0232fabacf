"""Overrides (``--links``, ``plan(..., num_links=np.int64(12))``) before the field table checks
them (numpy scalars are taken as the Python numbers they hold by ``plain_values.plain``): the
size cap that keeps the combination of links, portions and dense substeps from exhausting memory (each field alone is
bounded by the table in ``scenario/fields.py``).
"""
from __future__ import annotations

# The work of one evaluation pass: stops x links must fit the engine's buffers.
MAX_STOP_LINKS = 50_000_000


def size_errors(num_links: int, targets: int, portions: int, dense_substeps: int) -> list[tuple[str, str]]:
    """The dense re-check places every link at every dense pose: refuse what cannot fit."""
    work = targets * portions * dense_substeps * (num_links + 1)
    if work > MAX_STOP_LINKS:
        return [("planner.dense_substeps", f"targets x portions_per_segment x dense_substeps x (num_links + 1) = "
                                            f"{work:,} joint positions, more than the {MAX_STOP_LINKS:,} that fit")]
    return []
