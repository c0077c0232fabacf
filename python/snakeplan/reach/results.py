"""Coverage results: the table (a numpy structured array), the summary (share of each surface
reached), and coverage.json / coverage.csv written atomically.

The table is a numpy structured array whatever is installed: numpy is already required, the
return type does not change with the environment, and ``pandas.DataFrame(table)`` (or
``CoverageResult.to_pandas()``) converts it in one call where pandas is wanted.
"""
from __future__ import annotations

import csv
import io
import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from snakeplan.plain_values import json_ready
from snakeplan.reach.grid import TargetGrid

COVERAGE_FORMAT = "snakeplan.coverage"
FORMAT_VERSION = 1

RESULT_COLUMNS: list[tuple[str, str]] = [
    ("num_links", "i4"), ("link_length", "f8"), ("theta_max_deg", "f8"), ("seed", "i8"),
    ("status", "U10"), ("outcome", "U9"), ("feasible", "?"), ("max_theta_deg", "f8"), ("min_clearance", "f8"),
    ("feed_used", "f8"), ("evaluations", "i8"), ("verified", "U6"), ("warm_seeds", "i4"), ("wave", "i4"),
    ("time_s", "f8"), ("cpu_s", "f8"), ("plan_time_s", "f8"),
]
VERIFIED_TEXT = {None: "", True: "passed", False: "failed"}
# status -> outcome: reached (a feasible path, densely re-checked), certified (unreachable by a
# certificate, never planned), not_found (no feasible path within the budget), error
OUTCOME = {"feasible": "reached", "certified": "certified", "infeasible": "not_found", "error": "error"}


def _number(value: Any) -> float:
    return math.nan if value is None else float(value)


def result_table(rows: Sequence[Mapping[str, Any]], leading: list[tuple[str, str]],
                 leading_values: Sequence[Sequence[Any]]) -> np.ndarray:
    """A structured array: the ``leading`` columns, then RESULT_COLUMNS and ``reason``."""
    width = max([len(str(row.get("reason", ""))) for row in rows] + [1])
    dtype = np.dtype(leading + RESULT_COLUMNS + [("reason", f"U{width}")])
    table = np.zeros(len(rows), dtype=dtype)
    for i, (row, lead) in enumerate(zip(rows, leading_values)):
        values = list(lead) + [
            row.get("num_links", 0), _number(row.get("link_length")), _number(row.get("theta_max_deg")),
            row["seed"], row["status"], OUTCOME.get(row["status"], row["status"]), bool(row["feasible"]),
            _number(row.get("max_theta_deg")), _number(row.get("min_clearance")), _number(row.get("feed_used")),
            row.get("evaluations", 0), VERIFIED_TEXT[row.get("verified")], row.get("warm_seeds", 0),
            row.get("wave", 0), _number(row.get("time_s")), _number(row.get("cpu_s")),
            _number(row.get("plan_time_s")), str(row.get("reason", "")),
        ]
        table[i] = tuple(values)
    return table


def coverage_table(grid: TargetGrid, rows: Sequence[Mapping[str, Any]]) -> np.ndarray:
    """One row per planned grid target, in grid order."""
    chosen = np.flatnonzero(grid.is_target)
    if len(chosen) != len(rows):
        raise ValueError(f"{len(rows)} results for {len(chosen)} grid targets")
    leading = [("index", "i8"), ("surface", "U9"), ("u", "f8"), ("v", "f8"), ("x", "f8"), ("y", "f8"), ("z", "f8")]
    values = [(k, grid.surface[i], *grid.uv[i], *grid.points[i]) for k, i in enumerate(chosen)]
    return result_table(rows, leading, values)


def surface_summary(grid: TargetGrid, table: np.ndarray) -> dict[str, dict[str, Any]]:
    """Per surface and in total: cells, targets, reached, certified unreachable, not found,
    errors, and the shares.
    ``share_of_targets`` = reached / planned; ``share_of_surface`` = reached / all cells (the cells
    over obstacles and over the hole count as not reached)."""
    summary: dict[str, dict[str, Any]] = {}
    for name in (*grid.surfaces, "total"):
        cells = grid.surface == name if name != "total" else np.ones(len(grid.points), dtype=bool)
        rows = table["surface"] == name if name != "total" else np.ones(len(table), dtype=bool)
        reached = int(table["feasible"][rows].sum())
        planned = int(rows.sum())
        summary[name] = {
            "cells": int(cells.sum()), "targets": planned, "reached": reached,
            "errors": int((table["status"][rows] == "error").sum()),
            "certified": int((table["outcome"][rows] == "certified").sum()),
            "not_found": int((table["outcome"][rows] == "not_found").sum()),
            "excluded_obstacle": int((grid.excluded[cells] == "obstacle").sum()),
            "excluded_entrance": int((grid.excluded[cells] == "entrance").sum()),
            "share_of_targets": reached / planned if planned else 0.0,
            "share_of_surface": reached / int(cells.sum()) if cells.any() else 0.0,
            "area": (sum(grid.surface_area.values()) if name == "total" else grid.surface_area[name]),
            "area_reached": reached * grid.spacing ** 2,
        }
    return summary


@dataclass(frozen=True)
class CoverageResult:
    """What ``snakeplan.coverage`` returns: the table, the grid it was planned on and the summary."""

    table: np.ndarray
    grid: TargetGrid
    summary: dict[str, dict[str, Any]]
    metadata: dict[str, Any] = field(default_factory=dict)
    paths: tuple = ()  # per table row: the reached path's control points (S, m + 1, 3 lists), else None

    @property
    def share(self) -> float:
        """Share of the chosen surfaces' cells reached."""
        return float(self.summary["total"]["share_of_surface"])

    def to_pandas(self):
        """The table as a pandas DataFrame (needs pandas)."""
        return data_frame(self.table)


def data_frame(table: np.ndarray):
    """A structured table as a pandas DataFrame (pandas is imported only here, when asked for)."""
    import pandas

    return pandas.DataFrame(table)


def table_records(table: np.ndarray) -> list[dict[str, Any]]:
    names = table.dtype.names or ()
    return [{name: json_ready(row[name]) for name in names} for row in table]


def table_csv(table: np.ndarray) -> str:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    names = list(table.dtype.names or ())
    writer.writerow(names)
    for record in table_records(table):
        writer.writerow(["" if record[name] is None else record[name] for name in names])
    return out.getvalue()


def coverage_document(result: CoverageResult) -> dict[str, Any]:
    """The coverage.json content: enough to redraw the maps without the scenario."""
    grid = result.grid
    excluded = np.flatnonzero(~grid.is_target)
    return {
        "format": COVERAGE_FORMAT, "version": FORMAT_VERSION, **result.metadata,
        "grid": {"spacing": grid.spacing, "surfaces": list(grid.surfaces), "surface_area": grid.surface_area},
        "summary": result.summary,
        "points": table_records(result.table),
        "excluded": [{"surface": str(grid.surface[i]), "u": float(grid.uv[i, 0]), "v": float(grid.uv[i, 1]),
                      "point": grid.points[i].tolist(), "reason": str(grid.excluded[i])} for i in excluded],
    }


def write_coverage(result: CoverageResult, out_dir: Path, with_map: bool = False) -> dict[str, Path]:
    """coverage.json, coverage.csv (and with ``with_map`` coverage_map.png): all or none (a
    full disk leaves the previous set, never a table without its map)."""
    from snakeplan.atomic_files import write_files_atomic

    out_dir.mkdir(parents=True, exist_ok=True)
    document = coverage_document(result)
    paths = {"json": out_dir / "coverage.json", "csv": out_dir / "coverage.csv"}
    contents = {paths["json"]: json.dumps(document, indent=1, allow_nan=False).encode("utf-8"),
                paths["csv"]: table_csv(result.table).encode("utf-8")}
    if with_map:
        from snakeplan.reach.plots import coverage_map_png  # matplotlib only when drawing

        paths["map"] = out_dir / "coverage_map.png"
        contents[paths["map"]] = coverage_map_png(document)
    write_files_atomic(contents)
    return paths
