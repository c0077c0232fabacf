"""Path shape and optimiser settings of a scenario; the defaults are the C++ ``ChainSpec``'s,
``GuideOptions``' and ``PlannerOptions``' (read once through the bindings)."""
from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any, Mapping, Optional

from snakeplan import _core
from snakeplan.engine_defaults import BEZIER_ORDER, PORTIONS_PER_SEGMENT, SAMPLING, TANGENT_ENTRY, engine_names

_CORE = _core.PlannerOptions()
# The engine's name tables, in the scenario's spelling
STOP_RULES = engine_names("stop_rule", "-")  # ("converged", "first-feasible")
SAMPLINGS = engine_names("sampling")  # ("uniform_t", "arc_length")
INITIALIZERS = engine_names("initializer")  # ("arches", "uniform")
OBJECTIVES = engine_names("objective", "-")  # ("min-theta", "max-clearance")


@dataclass(frozen=True)
class PlannerSettings:
    """``threads`` 0 = all cores; ``swarm_size`` / ``iterations`` None = the planner's tuned
    default; ``initializer`` "arches" or "uniform" (the paper); ``search_margin`` is extra
    clearance demanded during the search only; ``max_attempts`` swarm runs at most while no
    feasible path is found (the deterministic budget); ``objective`` "min-theta" (the paper) or
    "max-clearance" (the most distance to the envelopes subject to theta < theta_max), ``time_limit_s`` wall-clock seconds over
    all runs (0 = none; it only cuts the search short, and the result says so); ``max_via_points``
    free via points per target the planner may add where one Bezier segment per target cannot
    follow the route search's route (0 = never; the result's ``via_points`` says how many)."""

    bezier_order: int = BEZIER_ORDER
    portions_per_segment: int = PORTIONS_PER_SEGMENT
    sampling: str = SAMPLING
    tangent_entry: bool = TANGENT_ENTRY
    swarm_size: Optional[int] = None
    iterations: Optional[int] = None
    stop: str = str(_CORE.stop).replace("_", "-")
    seed: int = int(_CORE.seed)
    threads: int = int(_CORE.threads)
    dense_substeps: int = int(_CORE.dense_substeps)
    initializer: str = str(_CORE.initializer)
    search_margin: float = float(_CORE.search_margin)
    objective: str = str(_CORE.objective).replace("_", "-")
    max_attempts: int = int(_CORE.max_attempts)
    time_limit_s: float = float(_CORE.time_limit_s)
    max_via_points: int = int(_core.ViaPointOptions().max_per_target)
    relax_time_s: float = 5.0  # seconds for the search of a relaxation when no feasible path is found; 0 = none

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> "PlannerSettings":
        return cls(**data)
