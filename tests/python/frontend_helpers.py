"""Plan dicts for the frontend tests, built from hand-made control points with the core's
geometry (no optimiser), in the exact plan.json form ``snakeplan plan`` writes."""
from __future__ import annotations

import csv
import io
import json
from pathlib import Path

import numpy as np

from snakeplan import export
from snakeplan.planning import plan_from_segments
from snakeplan.scenario import builtin_text

# Sec. 5.1 by hand: straight up through the sphere above the hole (id 17), over the array, down to
# (50, 30, 0): it collides in paper-5.1 and is feasible once that sphere is removed.
PATH_51 = [[(0, 0, 0), (0, 0, 28), (15, 10, 32), (45, 28, 25), (50, 30, 0)]]


def scenario_without_sphere_17(tmp_path) -> Path:
    """paper-5.1 without the sphere above the hole (id 17), where PATH_51 is feasible."""
    text = builtin_text("paper-5.1")
    line = "  { id = 17, center = [0, 0, 10], radius = 1.0 },\n"
    assert line in text
    path = tmp_path / "open_hole.toml"
    path.write_text(text.replace(line, "").replace('name = "paper-5.1"', 'name = "open-hole"'))
    return path


def hand_plan(scenario="paper-5.1", segments=PATH_51) -> dict:
    """The plan.json dict of a given path (no optimiser): motion and dense metrics from the core."""
    return plan_from_segments(scenario, np.asarray(segments, dtype=float)).to_dict()


def read_trajectory(path):
    """Reads a trajectory written by ``export.write_trajectory`` (csv or json by suffix): the
    tests' independent reader of the file format."""
    text = Path(path).read_text(encoding="utf-8")
    if Path(path).suffix.lower() == ".json":
        data = json.loads(text)
        header, values, period = data["columns"], np.asarray(data["rows"], dtype=float), float(data["period_s"])
    else:
        rows = list(csv.reader(io.StringIO(text)))
        header, values = rows[0], np.asarray(rows[1:], dtype=float)
        period = float(values[1, 0] - values[0, 0]) if len(values) > 1 else 0.0
    n = (len(header) - 6) // 2
    module = "roll-bend" if header[3].startswith("theta_") else "pitch-yaw"
    unit = header[1][2:]
    a, b = values[:, 3:3 + n], values[:, 3 + n:3 + 2 * n]
    theta, phi = (a, b) if module == "roll-bend" else (b, a)
    return export.Trajectory(period, values[:, 0], values[:, 1], values[:, 2], theta, phi, values[:, -3:], module, unit)
