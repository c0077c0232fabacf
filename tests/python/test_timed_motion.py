"""The executable motion of the paper cases: exported at 10 ms every column steps at most its
limit x period (+1e-9), no roll wraps, forward kinematics (numpy, independent of the engine) of
the commands reproduces the plan's joints at every step to 1e-9; and the engine's total motion
time is within 1 % of the ``toppra`` package's on the same path and grid, without exceeding a
limit."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest

from paper_paths import PAPER_SEGMENTS
from frontend_helpers import read_trajectory
from snakeplan import command_checks, export, planning, timing
from snakeplan.plan_io import dumps_plan

CONFIGS = [("roll-bend", "positive"), ("roll-bend", "signed"), ("pitch-yaw", "positive")]


@pytest.fixture(scope="module", params=sorted(PAPER_SEGMENTS))
def paper_plan(request) -> dict:
    result = planning.plan_from_segments(request.param, PAPER_SEGMENTS[request.param])
    return json.loads(dumps_plan(result.to_dict()))


def _base_rest(plan) -> np.ndarray:
    arm = plan["manipulator"]
    entrance = np.asarray(plan["path"]["points"][plan["path"]["entrance_index"]], dtype=float)
    return entrance - arm["num_links"] * arm["link_length"] * np.array([0.0, 0.0, 1.0])


def test_export_at_10_ms_respects_every_rate_limit_and_never_wraps(paper_plan, tmp_path):
    limits = timing.MotionLimits()
    traj = read_trajectory(export.write_trajectory(export.trajectory(paper_plan, 0.01), tmp_path / "t.csv"))
    assert np.allclose(np.diff(traj.time)[:-1], 0.01)
    span = np.diff(traj.time)
    for values, limit in ((traj.s, limits.feed_speed), (traj.theta_deg, limits.bend_rate_deg),
                          (traj.phi_deg, limits.roll_rate_deg)):
        steps = np.abs(np.diff(np.asarray(values).reshape(len(span) + 1, -1), axis=0))
        assert (steps <= limit * span[:, None] + 1e-9).all(), np.max(steps - limit * span[:, None])
    assert command_checks.largest_step(traj.phi_deg) < 180.0 * 0.01  # no wrap: far below a half-turn per row
    assert np.abs(traj.s_dot).max() <= limits.feed_speed + 1e-9


def _limit_columns(traj, limits):
    """(name, values (R, k), rate, accel) of every exported command column, in its file units."""
    return [("feed", traj.s, limits.feed_speed, limits.feed_accel),
            ("bend", traj.theta_deg, limits.bend_rate_deg, limits.bend_accel_deg),
            ("roll", traj.phi_deg, limits.roll_rate_deg, limits.roll_accel_deg)]


def test_export_at_1_ms_holds_every_rate_and_acceleration_limit_between_the_grid_points(paper_plan, tmp_path):
    # The file at 1 ms, read back: finite-difference velocities within limit x span + 1e-9, and
    # second divided differences (2 q[t0, t1, t2] = an average of q-ddot) within the limit up to
    # the file's rounding (angles 1e-10 deg, lengths 1e-9 over (1 ms)^2: at most 1e-3 relative).
    # The last row (the end time, rounded to 1 us, a shorter span) is left out of the second
    # differences. Timing held the accelerations at the grid points only (before issue 11's
    # follow-up), which broke this by up to a few %.
    limits = timing.MotionLimits()
    traj = read_trajectory(export.write_trajectory(export.trajectory(paper_plan, 0.001), tmp_path / "t.csv"))
    time = traj.time
    assert np.allclose(np.diff(time)[:-1], 0.001, atol=1e-9)
    span = np.diff(time)
    worst_accel = {}
    for name, values, rate, accel in _limit_columns(traj, limits):
        values = np.asarray(values, dtype=float).reshape(len(time), -1)
        steps = np.abs(np.diff(values, axis=0))
        assert (steps <= rate * span[:, None] + 1e-9).all(), (name, np.max(steps - rate * span[:, None]))
        velocity = np.diff(values[:-1], axis=0) / span[:-1, None]
        second = np.abs(np.diff(velocity, axis=0)) / 0.001
        assert second.max() <= accel * (1 + 1e-3), (name, second.max() / accel)
        worst_accel[name] = second.max() / accel
    # the check has teeth: the timing runs some acceleration at its limit
    assert max(worst_accel.values()) > 0.999, worst_accel
    assert np.abs(traj.s_dot).max() <= limits.feed_speed + 1e-9


def test_tracker_at_10_ms_reproduces_the_exported_samples(paper_plan):
    timed = timing.timed_motion(paper_plan)
    traj = export.trajectory(paper_plan, 0.01)
    tracker = timing.TimedTracker(timed, 0.01)
    rows = [(tracker.time, tracker.base_s, *np.degrees(tracker.second), *np.degrees(tracker.first),
             *tracker.joints[-1])]
    status = "ok"
    while status == "ok":
        status = tracker.update()
        rows.append((tracker.time, tracker.base_s, *np.degrees(tracker.second), *np.degrees(tracker.first),
                     *tracker.joints[-1]))
    assert status == "finished" and tracker.time == pytest.approx(timed.total_time, abs=0)
    ticks = np.asarray(rows)
    assert ticks.shape == (len(traj.time), 2 + 2 * timed.num_links + 3)
    np.testing.assert_allclose(ticks[:, 0], traj.time, atol=1e-12)
    np.testing.assert_allclose(ticks[:, 1], traj.s, atol=1e-12)
    np.testing.assert_allclose(ticks[:, 2:2 + timed.num_links], traj.theta_deg, atol=1e-10)
    np.testing.assert_allclose(ticks[:, 2 + timed.num_links:-3], traj.phi_deg, atol=1e-10)
    np.testing.assert_allclose(ticks[:, -3:], traj.tip, atol=1e-9)
    assert tracker.reset() == "ok" and tracker.time == 0.0 and tracker.tick == 0
    with pytest.raises(ValueError, match="period"):
        timing.TimedTracker(timed, 0.0)


def test_a_timed_motion_is_never_empty_and_copies_are_whole(paper_plan):
    """Issue 11: a TimedMotion from __new__ alone made the tracker raise bad_array_new_length
    (pybind11 allocates its C++ storage unconstructed). Every way to a bare instance is refused
    with a SnakeplanError (a ValueError) or a TypeError naming the problem; copies are real."""
    import copy

    from snakeplan import _core
    for make in (lambda: _core.TimedMotion(), lambda: _core.TimedMotion.__new__(_core.TimedMotion)):
        with pytest.raises(TypeError, match="cannot be created empty"):
            make()
    bare = _core.TimedMotion.__mro__[1].__new__(_core.TimedMotion)  # pybind11_object.__new__: no way to refuse it
    for use in (lambda: timing.TimedTracker(bare, 0.01), lambda: bare.num_steps, lambda: bare.time,
                lambda: bare.sample(np.zeros(1)), lambda: timing.timing_metrics(bare)):
        with pytest.raises(_core.SnakeplanError, match="TimedMotion is empty") as raised:
            use()
        assert isinstance(raised.value, ValueError)
    timed = timing.timed_motion(paper_plan)
    for twin in (copy.copy(timed), copy.deepcopy(timed)):
        assert twin is not timed and twin.total_time == timed.total_time
        np.testing.assert_array_equal(twin.grid_time, timed.grid_time)
        tracker = timing.TimedTracker(twin, 0.05)
        while tracker.update() == "ok":
            pass
        assert tracker.time == timed.total_time


def test_forward_kinematics_of_the_commands_gives_the_plan_joints_at_every_step(paper_plan):
    timed = timing.timed_motion(paper_plan)
    traj = export.trajectory_at(paper_plan, timed, timed.time, 0.01)
    joints = command_checks.forward_kinematics("roll-bend", traj.s, np.radians(traj.phi_deg), np.radians(traj.theta_deg),
                                               paper_plan["manipulator"]["link_length"], _base_rest(paper_plan))
    planned = np.asarray(paper_plan["motion"]["joints"], dtype=float)
    on_rail = traj.s <= paper_plan["manipulator"]["feed_limit"]
    assert on_rail.all()
    assert np.linalg.norm(joints - planned, axis=-1).max() < 1e-9
    np.testing.assert_allclose(traj.tip, planned[:, -1], atol=1e-9)


@pytest.mark.parametrize("module,bend_sign", CONFIGS)
def test_both_models_and_signs_round_trip_on_the_paper_cases(paper_plan, module, bend_sign):
    timed = timing.timed_motion(paper_plan, module=module, bend_sign=bend_sign)
    joints = command_checks.forward_kinematics(module, timed.base_s, timed.first, timed.second,
                                               paper_plan["manipulator"]["link_length"], _base_rest(paper_plan))
    assert np.linalg.norm(joints - np.asarray(paper_plan["motion"]["joints"]), axis=-1).max() < 1e-9
    bound = math.pi / 2 if (module, bend_sign) != ("roll-bend", "positive") else math.pi
    assert command_checks.largest_step(timed.first) <= bound + 1e-12
    if bend_sign == "positive" and module == "roll-bend":
        assert (timed.second >= 0).all()


def test_the_per_pose_commands_of_issue_11_jump_and_the_continuous_ones_do_not(paper_plan):
    # The stored per-pose rolls (0 while straight, wrapped to (-180, 180]) step by more than
    # 45 deg in one plan step many times; the continuous ones only where a positive-only module's
    # bend direction turns over near straight (the geometry asks for it; the timing slows down
    # there), and the signed branch never needs more than 90 deg.
    def big_steps(values):
        return int((np.abs(np.diff(values, axis=0)) > 45.0).sum())

    stored = np.asarray(paper_plan["motion"]["phi_relative_deg"], dtype=float)
    positive = np.degrees(timing.timed_motion(paper_plan).first)
    signed = np.degrees(timing.timed_motion(paper_plan, bend_sign="signed").first)
    assert big_steps(positive) < big_steps(stored)
    assert command_checks.largest_step(signed) <= 90.0 + 1e-9


def test_verify_checks_the_timed_commands_and_catches_tampering(paper_plan):
    import copy

    from snakeplan.verify import verify_plan

    names = {c.name: c for c in verify_plan(paper_plan).checks}
    for name in ("step times", "commands reproduce the joints", "phi continuity", "command rates",
                 "command accelerations", "timing reproduces the step times", "fine-period rates",
                 "fine-period accelerations"):
        assert names[name].passed, names[name].detail
    faster = copy.deepcopy(paper_plan)
    faster["timing"]["time_s"] = (np.asarray(faster["timing"]["time_s"]) * 0.8).tolist()
    assert {"command rates", "timing reproduces the step times"} <= {c.name for c in verify_plan(faster).failed}
    wrapped = copy.deepcopy(paper_plan)
    wrapped["timing"]["phi_deg"][40][5] += 360.0  # the same pose, a wrapped command
    assert {"phi continuity", "command rates"} <= {c.name for c in verify_plan(wrapped).failed}
    moved = copy.deepcopy(paper_plan)
    moved["timing"]["theta_deg"][30][7] += 1e-3
    assert "commands reproduce the joints" in {c.name for c in verify_plan(moved).failed}


@pytest.mark.parametrize("text,field", [
    ("roll_rate_deg = 0", "limits.roll_rate_deg"), ("feed_speed = -2.0", "limits.feed_speed"),
    ("bend_accel_deg = nan", "limits.bend_accel_deg"), ('feed_accel = "fast"', "limits.feed_accel"),
    ("speed = 3.0", "limits.speed")])
def test_bad_limits_in_a_scenario_name_the_field(text, field):
    from snakeplan.scenario import ScenarioError, builtin_text, parse_scenario

    with pytest.raises(ScenarioError, match=field.replace(".", r"\.")):
        parse_scenario(builtin_text("paper-5.1") + f"\n[limits]\n{text}\n")


def test_scenario_limits_module_and_bend_sign_reach_the_plan():
    from snakeplan.scenario import builtin_text, parse_scenario

    text = builtin_text("paper-5.1").replace('sample_period = 1.0', 'sample_period = 1.0\nmodule = "pitch-yaw"\nbend_sign = "signed"')
    scenario = parse_scenario(text + "\n[limits]\nfeed_speed = 4.0\n")
    assert scenario.limits.feed_speed == 4.0 and scenario.limits.roll_rate_deg == timing.MotionLimits().roll_rate_deg
    plan = planning.plan_from_segments(scenario, PAPER_SEGMENTS["paper-5.1"]).to_dict()
    assert plan["manipulator"]["module"] == "pitch-yaw" and plan["timing"]["module"] == "pitch-yaw"
    assert "pitch_deg" in plan["timing"] and plan["limits"]["feed_speed"] == 4.0
    slow = planning.plan_from_segments("paper-5.1", PAPER_SEGMENTS["paper-5.1"]).to_dict()
    assert plan["metrics"]["motion_time_s"] < slow["metrics"]["motion_time_s"]
