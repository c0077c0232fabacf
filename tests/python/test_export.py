"""export: the controller trajectory at the plan's period and resampled in time."""
import json

import numpy as np
import pytest

from frontend_helpers import hand_plan
from snakeplan import export
from snakeplan.plan_io import dumps_plan


@pytest.fixture(scope="module")
def plan():
    return json.loads(dumps_plan(hand_plan("paper-5.1")))


def test_at_the_plans_period_it_is_the_stored_motion(plan):
    traj = export.trajectory(plan)
    motion = plan["motion"]
    steps = len(motion["base_s"])
    np.testing.assert_allclose(traj.time, np.arange(steps) * motion["period"])
    np.testing.assert_array_equal(traj.s, motion["base_s"])
    np.testing.assert_array_equal(traj.theta_deg, motion["theta_deg"])
    np.testing.assert_array_equal(traj.phi_deg, motion["phi_relative_deg"])
    np.testing.assert_allclose(traj.s_dot[1:], np.diff(traj.s) / motion["period"])
    assert traj.columns()[:4] == ["time", "s", "s_dot", "theta_0_deg"] and traj.columns()[-1] == "phi_11_deg"


def test_a_finer_period_replays_the_same_poses_and_fills_in_between(plan):
    coarse, fine = export.trajectory(plan), export.trajectory(plan, 0.25)
    assert len(fine.time) == 4 * (len(coarse.time) - 1) + 1
    np.testing.assert_allclose(fine.theta_deg[::4], coarse.theta_deg, atol=1e-8)
    np.testing.assert_allclose(fine.s[::4], coarse.s, atol=1e-9)
    # Roll angles agree where they are defined (a straight joint has no roll).
    defined = np.asarray(coarse.theta_deg) > 1e-6
    np.testing.assert_allclose(fine.phi_deg[::4][defined], coarse.phi_deg[defined], atol=1e-6)
    np.testing.assert_allclose(fine.s_dot[1:], np.diff(fine.s) / 0.25)
    # Between the stops the base rises monotonically and the angles stay near their neighbours.
    assert np.all(np.diff(fine.s) >= -1e-12)
    assert np.abs(np.diff(fine.theta_deg, axis=0)).max() < np.abs(np.diff(coarse.theta_deg, axis=0)).max() + 1e-9


def test_a_period_that_does_not_divide_ends_on_the_final_pose(plan):
    traj = export.trajectory(plan, 0.7)
    duration = (len(plan["motion"]["base_s"]) - 1) * plan["motion"]["period"]
    assert traj.time[-2] < duration <= traj.time[-1]
    np.testing.assert_allclose(np.diff(traj.time), 0.7)
    np.testing.assert_allclose(traj.theta_deg[-1], plan["motion"]["theta_deg"][-1], atol=1e-8)
    np.testing.assert_allclose(traj.s[-1], plan["motion"]["base_s"][-1], atol=1e-9)


@pytest.mark.parametrize("fmt", ["csv", "json"])
@pytest.mark.parametrize("period", [None, 0.5])
def test_files_round_trip(plan, tmp_path, fmt, period):
    traj = export.trajectory(plan, period)
    path = export.write_trajectory(traj, tmp_path / f"trajectory.{fmt}")
    back = export.read_trajectory(path)
    assert back.period == pytest.approx(traj.period)
    for name in ("time", "s", "s_dot", "theta_deg", "phi_deg"):
        np.testing.assert_array_equal(getattr(back, name), getattr(traj, name))
    assert not list(tmp_path.glob(".*tmp"))  # the atomic write left no temporary file


def test_bad_period_is_refused(plan):
    for period in (0.0, -1.0, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="period must be a finite number > 0"):
            export.trajectory(plan, period)
