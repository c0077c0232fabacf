"""export: the timed controller trajectory, sampled at any period."""
import json

import numpy as np
import pytest

from frontend_helpers import hand_plan, read_trajectory
from snakeplan import command_checks, export, timing
from snakeplan.plan_io import dumps_plan


@pytest.fixture(scope="module")
def plan():
    return json.loads(dumps_plan(hand_plan("paper-5.1")))


def test_columns_carry_units_and_run_from_rest_to_rest(plan):
    traj = export.trajectory(plan)
    columns = traj.columns()
    assert columns[:4] == ["time_s", "s_cm", "s_dot_cm_s", "theta_1_deg"] and "phi_12_deg" in columns
    assert columns[-3:] == ["tip_x_cm", "tip_y_cm", "tip_z_cm"]
    assert traj.time[0] == 0 and np.allclose(np.diff(traj.time)[:-1], export.DEFAULT_PERIOD)
    assert traj.s_dot[0] == 0 and abs(traj.s_dot[-1]) < 1e-9
    np.testing.assert_allclose(traj.tip[-1], plan["motion"]["joints"][-1][-1], atol=1e-9)  # ends on the final pose


def test_the_step_times_of_the_plan_are_the_timed_motion(plan):
    timed = timing.timed_motion(plan)
    np.testing.assert_allclose(plan["timing"]["time_s"], timed.time)
    at_steps = export.trajectory_at(plan, timed, timed.time, 1.0)
    np.testing.assert_allclose(at_steps.s, plan["motion"]["base_s"], atol=1e-9)
    np.testing.assert_allclose(at_steps.theta_deg, plan["motion"]["theta_deg"], atol=1e-7)


def test_a_period_that_does_not_divide_ends_on_the_final_pose(plan):
    traj = export.trajectory(plan, 0.7)
    assert np.allclose(np.diff(traj.time)[:-1], 0.7) and 0 < traj.time[-1] - traj.time[-2] <= 0.7
    assert traj.time[-1] == pytest.approx(plan["metrics"]["motion_time_s"])


def test_finer_sampling_only_shrinks_the_steps(plan):
    coarse, fine = export.trajectory(plan, 0.1), export.trajectory(plan, 0.01)
    assert command_checks.largest_step(fine.phi_deg) <= command_checks.largest_step(coarse.phi_deg) + 1e-9


@pytest.mark.parametrize("fmt", ["csv", "json"])
def test_files_round_trip_at_the_written_precision(plan, tmp_path, fmt):
    traj = export.trajectory(plan, 0.05)
    back = read_trajectory(export.write_trajectory(traj, tmp_path / f"trajectory.{fmt}"))
    assert back.columns() == traj.columns()
    np.testing.assert_allclose(back.table(), traj.table(), rtol=0, atol=1e-6)
    np.testing.assert_allclose(back.phi_deg, traj.phi_deg, rtol=0, atol=1e-10)


def test_the_format_follows_the_suffix(plan, tmp_path):
    traj = export.trajectory(plan, 0.5)
    path = export.write_trajectory(traj, tmp_path / "t.json")
    assert json.loads(path.read_text())["format"] == export.TRAJECTORY_FORMAT
    assert export.write_trajectory(traj, tmp_path / "t.csv").read_text().startswith("time_s,")
    with pytest.raises(ValueError, match="suffix"):
        export.write_trajectory(traj, tmp_path / "t.txt")


def test_bad_period_is_refused(plan):
    for period in (0.0, -1.0, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="period"):
            export.trajectory(plan, period)
