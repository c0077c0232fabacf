"""The Python layer's option names and defaults are the engine's: each name tuple is what the
engine's parser accepts (read back from the parser's own refusal, not from NAME_TABLES), and the
defaults of MotionLimits / PlannerSettings are the C++ structs' ones."""
from __future__ import annotations

import math
import re

import numpy as np
import pytest

from snakeplan import _core
from snakeplan.limits import BEND_SIGNS, MODULES, MotionLimits
from snakeplan.planner_settings import INITIALIZERS, OBJECTIVES, PORTIONS_PER_SEGMENT, SAMPLINGS, STOP_RULES, PlannerSettings


def _refused_names(assign) -> tuple[str, ...]:
    """The names the engine lists when it refuses an unknown one ("... must be one of 'a', 'b' (got ...)")."""
    with pytest.raises(_core.SnakeplanError) as caught:
        assign("no-such-name")
    listed = re.search(r"must be one of (.*) \(got", str(caught.value)).group(1)
    return tuple(re.findall(r"'([^']*)'", listed))


def _set(target, field):
    return lambda value: setattr(target, field, value)


def _module(value):
    _core.forward_kinematics_model(value, 0.0, [0.0], [0.0], 1.0, np.zeros(3), np.array([0.0, 0.0, 1.0]))


def _bend_sign(value):
    s = np.array([0.0, 0.5, 1.0])  # a one-link arm rising on the rail
    joints = np.stack([np.column_stack([np.zeros((2, 2)), [z, z + 1.0]]) for z in s])
    _core.timed_motion(joints, s, s, np.zeros(3), np.array([0.0, 0.0, 1.0]), 1.0, "roll-bend", value)


@pytest.mark.parametrize("names, assign, spelled", [
    (MODULES, _module, "-"),
    (BEND_SIGNS, _bend_sign, "_"),
    (SAMPLINGS, _set(_core.GuideOptions(), "sampling"), "_"),
    (INITIALIZERS, _set(_core.PlannerOptions(), "initializer"), "_"),
    (OBJECTIVES, _set(_core.PlannerOptions(), "objective"), "-"),
    (STOP_RULES, _set(_core.PlannerOptions(), "stop"), "-"),
])
def test_python_names_are_the_names_the_engine_parses(names, assign, spelled):
    engine = _refused_names(assign)
    assert names == tuple(name.replace("_", spelled) for name in engine)
    for name in names:  # each Python spelling is accepted as it is written in scenarios
        assign(name)


def test_name_tables_match_their_parsers():
    assert _core.NAME_TABLES["stop_rule"] == _refused_names(_set(_core.PlannerOptions(), "stop"))
    assert set(_core.NAME_TABLES) == {"module", "bend_sign", "sampling", "initializer", "objective", "stop_rule"}


def test_motion_limit_defaults_are_the_engines():
    core, python = _core.MotionLimits(), MotionLimits().to_core()
    for name in ("feed_speed", "feed_accel", "bend_rate", "bend_accel", "roll_rate", "roll_accel"):
        assert getattr(python, name) == pytest.approx(getattr(core, name), rel=1e-15), name
    # the values the docstring states (timing.hpp)
    assert MotionLimits().to_dict() == {"feed_speed": 2.0, "feed_accel": 4.0, "bend_rate_deg": 20.0,
                                        "bend_accel_deg": 40.0, "roll_rate_deg": 45.0, "roll_accel_deg": 90.0}
    assert core.bend_rate == pytest.approx(math.radians(20.0), rel=1e-15)


def test_planner_setting_defaults_are_the_engines():
    settings, core, guide = PlannerSettings(), _core.PlannerOptions(), _core.GuideOptions()
    assert settings.stop.replace("-", "_") == core.stop and settings.stop in STOP_RULES
    assert settings.objective.replace("-", "_") == core.objective and settings.objective in OBJECTIVES
    assert settings.initializer == core.initializer and settings.sampling == guide.sampling
    assert settings.portions_per_segment == PORTIONS_PER_SEGMENT == guide.portions_per_segment == 60


def test_signature_defaults_are_the_engines():
    from snakeplan import engine_defaults
    from _shared.planner_core import single_target_problem

    problem = single_target_problem()  # its safety_margin and portions are engine_defaults'
    bare = _core.PlanProblem(problem.manipulator, problem.tank, [], problem.map)  # the C++ defaults
    assert problem.safety_margin == bare.safety_margin == engine_defaults.SAFETY_MARGIN == 1.0  # the paper's 1 cm
    assert problem.portions_per_segment == bare.portions_per_segment == engine_defaults.PORTIONS_PER_SEGMENT
    guide = _core.GuideOptions()
    assert (engine_defaults.SAMPLING, engine_defaults.MAX_SPACING) == (guide.sampling, guide.max_spacing) == ("uniform_t", 0.0)
