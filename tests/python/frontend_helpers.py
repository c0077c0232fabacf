"""Plan dicts for the frontend tests, built from hand-made control points with the core's
geometry (no optimiser), in the exact plan.json form ``snakeplan plan`` writes."""
from __future__ import annotations

from pathlib import Path

import numpy as np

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
