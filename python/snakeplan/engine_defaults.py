"""The engine's defaults and name tables that Python signatures and checks show, read once from
the C++ structs through the bindings (written in C++ only)."""
from __future__ import annotations

from snakeplan import _core

_GUIDE = _core.GuideOptions()
PORTIONS_PER_SEGMENT = int(_GUIDE.portions_per_segment)  # tip stops per Bezier segment (guide_path.hpp: 60)
SAMPLING = str(_GUIDE.sampling)  # guide sampling ("uniform_t": the paper's)
MAX_SPACING = float(_GUIDE.max_spacing)  # 0: no refinement between stops
CHAIN = _core.ChainSpec([0.0, 0.0, 0.0], [[0.0, 0.0, 0.0]])  # ChainSpec's defaults (affine_map.hpp)
BEZIER_ORDER = int(CHAIN.order)  # order of every segment (the paper's 4)
TANGENT_ENTRY = bool(CHAIN.tangent_entry)  # False: the first inner point is free
RAIL = CHAIN.rail_direction  # the rail's direction, (0, 0, 1): the arm is fed up through the floor
RAIL.flags.writeable = False
SAFETY_MARGIN = float(_core.DEFAULT_SAFETY_MARGIN)  # link surface to obstacle surface (planner.hpp: 1)
MODULE = str(_core.DEFAULT_MODULE)  # "roll-bend": roll then bend, the paper (joint_trajectory.hpp)
BEND_SIGN = str(_core.DEFAULT_BEND_SIGN)  # "positive": theta >= 0, the paper
# Largest |coordinate| or size the engine accepts: beyond it squared distances overflow. Every
# number of a scenario, a plan.json or a mesh file is held to it.
MAX_MAGNITUDE = float(_core.MAX_MAGNITUDE)


def engine_names(table: str, underscore: str = "_") -> tuple[str, ...]:
    """The engine's name table ``table`` (``_core.NAME_TABLES``) in table order, with '_' written
    as ``underscore`` (the engine reads '-' and '_' alike)."""
    return tuple(name.replace("_", underscore) for name in _core.NAME_TABLES[table])
