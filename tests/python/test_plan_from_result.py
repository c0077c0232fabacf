"""``Plan.from_result`` reads a PlanResult's fields directly and gives the plan that the plan.json
dict of the same result gives (field by field), so verify and export agree on both."""
from __future__ import annotations

import dataclasses
import json

import numpy as np

from frontend_helpers import PATH_51
from snakeplan.export import trajectory
from snakeplan.plan_io import dumps_plan
from snakeplan.plan_view import Plan, view_plan
from snakeplan.planning import plan_from_segments
from snakeplan.verify import verify_plan


def _same(a, b, name):
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        np.testing.assert_array_equal(np.asarray(a, float), np.asarray(b, float), err_msg=name)
    elif isinstance(a, list) and a and isinstance(a[0], np.ndarray):
        assert len(a) == len(b), name
        for x, y in zip(a, b):
            np.testing.assert_array_equal(x, y, err_msg=name)
    elif isinstance(a, (dict, list)):
        assert json.loads(json.dumps(a, default=list)) == json.loads(json.dumps(b, default=list)), name
    else:
        assert a == b, name


def test_from_result_is_the_plan_of_its_plan_json():
    result = plan_from_segments("paper-5.1", np.asarray(PATH_51, dtype=float))
    direct = Plan.from_result(result)
    written = view_plan(json.loads(dumps_plan(result.to_dict())))
    assert direct.timed and direct.num_steps == written.num_steps > 10
    for f in dataclasses.fields(Plan):
        if f.name in ("source", "obstacles", "approaches"):
            continue
        _same(getattr(direct, f.name), getattr(written, f.name), f.name)
    assert [o.to_dict() for o in direct.obstacles] == [o.to_dict() for o in written.obstacles]
    np.testing.assert_array_equal(direct.obstacles[0].center, written.obstacles[0].center)
    assert verify_plan(direct).checks == verify_plan(written).checks  # (this hand path touches obstacle 17)
    a, b = trajectory(direct), trajectory(written)
    np.testing.assert_array_equal(a.time, b.time)
    np.testing.assert_array_equal(a.theta_deg, b.theta_deg)
