"""Independent (numpy, not the engine) checks of a plan's timed joint commands: forward
kinematics of both module models written from their definitions, finite differences of the
commands against the actuator limits, and roll continuity.

Module i turns link i+1 relative to link i's frame (the rail frame for i = 0: z along the rail,
x the world x axis): roll-bend = Rz(phi) Ry(theta); pitch-yaw = Rx(pitch) Ry(yaw).
"""
from __future__ import annotations

from typing import Sequence

import numpy as np

from snakeplan import timing
from snakeplan._core import SnakeplanError
from snakeplan.limits import MotionLimits, angle_names
from snakeplan.plan_view import Plan
from snakeplan.replay import axis_rotation

RAIL_FRAME = np.eye(3)  # the rail is the world z axis; its frame's x is the world x axis
ACCEL_TOLERANCE = 0.05  # relative: second differences of step commands approximate the acceleration
# The fine-period check samples the timed motion every FINE_PERIOD s (coarser when that would
# exceed FINE_MAX_ROWS samples). A function whose derivative (second derivative) stays within a
# limit has first (second divided) differences within it too, so the only tolerance is rounding.
FINE_PERIOD = 0.001
FINE_MAX_ROWS = 400_000
FINE_BLOCK_ROWS = 16_384  # rows sampled and differenced at a time
FINE_RATE_SLACK = 1e-9      # absolute, per sample, as in the step check
FINE_ACCEL_TOLERANCE = 1e-6  # relative


def forward_kinematics(module: str, base_s: np.ndarray, first: np.ndarray, second: np.ndarray,
                       link_length: float, base_rest: np.ndarray) -> np.ndarray:
    """Joints (T, n + 1, 3) from base rise (T,) and module angles (T, n) in radians."""
    first, second = np.atleast_2d(first), np.atleast_2d(second)
    steps, n = first.shape
    frame = np.broadcast_to(RAIL_FRAME, (steps, 3, 3)).copy()
    joints = np.empty((steps, n + 1, 3))
    joints[:, 0] = base_rest + np.outer(base_s, [0.0, 0.0, 1.0])
    first_axis = 2 if module == "roll-bend" else 0
    for i in range(n):
        frame = frame @ axis_rotation(first_axis, first[:, i]) @ axis_rotation(1, second[:, i])
        joints[:, i + 1] = joints[:, i] + link_length * frame[:, :, 2]
    return joints


def rate_ratio(values: np.ndarray, time: np.ndarray, limit: float, slack: float = 1e-9) -> tuple[float, int]:
    """Largest |Δq| / (limit Δt + slack) over consecutive samples, and where."""
    values = np.asarray(values, dtype=float).reshape(len(time), -1)
    with np.errstate(over="ignore"):  # a limit too large to multiply (1e308) bounds nothing: ratio 0
        allowance = limit * np.diff(time) + slack
    ratio = np.abs(np.diff(values, axis=0)).max(axis=1) / allowance
    k = int(np.argmax(ratio))
    return float(ratio[k]), k


def accel_ratio(values: np.ndarray, time: np.ndarray, limit: float) -> tuple[float, int]:
    """Largest |second difference| / limit over consecutive triples, and where."""
    values = np.asarray(values, dtype=float).reshape(len(time), -1)
    dt = np.diff(time)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # repeated step times (which fail the
        velocity = np.diff(values, axis=0) / dt[:, None]                 # "step times" check) or a subnormal
        accel = np.diff(velocity, axis=0) / (0.5 * (dt[:-1] + dt[1:]))[:, None]  # limit: inf or NaN ratios,
        ratio = np.abs(accel).max(axis=1) / limit                        # which fail this check too
    k = int(np.argmax(ratio)) + 1
    return float(ratio[k - 1]), k


def largest_step(values: np.ndarray) -> float:
    """Largest |Δ| between consecutive rows (a wrap at +-180 deg shows as ~360)."""
    values = np.asarray(values, dtype=float)
    return float(np.abs(np.diff(values, axis=0)).max()) if len(values) > 1 else 0.0


def limits_table(limits: MotionLimits, module: str) -> Sequence[tuple[str, str, float, float]]:
    """(column group, label, rate, accel) for the feed, the first and the second angles."""
    first, second = limits.angle_limits(module)
    labels = ("roll", "bend") if module == "roll-bend" else ("pitch", "yaw")
    return (("s", "feed", limits.feed_speed, limits.feed_accel), ("first", labels[0], *first),
            ("second", labels[1], *second))


Worst = tuple[float, int, str]  # (ratio to the limit, where, which limit)


def worst_ratios(values: dict, time: np.ndarray, limits: MotionLimits, module: str,
                 slack: float = 1e-9) -> tuple[Worst, Worst]:
    """The largest rate and acceleration ratios over the feed ("s"), first and second angles."""
    rates, accels = [], []
    for group, label, rate, accel in limits_table(limits, module):
        worst, where = rate_ratio(values[group], time, rate, slack)
        rates.append((worst, where, label))
        worst_a, where_a = accel_ratio(values[group], time, accel)
        accels.append((worst_a, where_a, label))
    return max(rates), max(accels)


def timed_command_checks(plan: Plan) -> list[tuple[str, bool, str]]:
    """(name, passed, detail) checks of the plan's timing table: step times, FK of the commands back to
    the plan's joints (1e-9), roll continuity, rates (finite differences over the step times, which
    the mean-value theorem bounds by the largest rate) and accelerations (second differences,
    within ACCEL_TOLERANCE)."""
    table = plan.timing
    if not table:
        return [("timed commands", True, "no timing table in this plan (written before timing existed): not checked")]
    module = table["module"]
    first_name, second_name = angle_names(module)
    time = np.asarray(table["time_s"], dtype=float)
    first = np.asarray(table[f"{first_name}_deg"], dtype=float)
    second = np.asarray(table[f"{second_name}_deg"], dtype=float)
    base_s, joints = plan.base_s, plan.joints
    checks: list[tuple[str, bool, str]] = []

    increasing = bool(time[0] == 0.0 and (np.diff(time) > 0).all())
    checks.append(("step times", increasing, f"{len(time)} steps from 0 to {time[-1]:.3f} s, strictly increasing"
                   if increasing else "step times must start at 0 and increase"))

    on_rail = base_s <= plan.feed_limit + 1e-9
    fk = forward_kinematics(module, base_s[on_rail], np.radians(first[on_rail]), np.radians(second[on_rail]),
                            plan.link_length, plan.base_rest)
    error = float(np.linalg.norm(fk - joints[on_rail], axis=-1).max()) if on_rail.any() else 0.0
    checks.append(("commands reproduce the joints", error <= 1e-9,
                   f"largest |FK(commands) - joint| = {error:.3g} over {int(on_rail.sum())} steps (tolerance 1e-9)"))

    bound = 180.0 if (module, table["bend_sign"]) == ("roll-bend", "positive") else 90.0
    step = largest_step(first)
    checks.append((f"{first_name} continuity", step <= bound + 1e-9,
                   f"largest step between plan steps {step:.3f} deg (<= {bound:g}: unwrapped, no +-180 wrap)"))

    values = {"s": base_s, "first": first, "second": second}
    (worst, where, label), accel_worst = worst_ratios(values, time, MotionLimits.from_dict(table["limits"]), module)
    checks.append(("command rates", worst <= 1.0 + 1e-9,
                   f"largest mean rate / limit {worst:.4f} ({label}, step {where}); tolerance 1e-9"))
    worst, where, label = accel_worst
    checks.append(("command accelerations", worst <= 1.0 + ACCEL_TOLERANCE,
                   f"largest second difference / limit {worst:.4f} ({label}, step {where}); "
                   f"tolerance {ACCEL_TOLERANCE:.0%}"))
    return checks


def _fine_worst_ratios(timed, times: np.ndarray, limits: MotionLimits,
                      module: str) -> tuple[tuple[float, float, str], tuple[float, float, str]]:
    """``worst_ratios`` of the motion sampled at ``times``, taken in blocks of FINE_BLOCK_ROWS rows
    (overlapping by the two rows a second difference spans) so each block stays in cache; the
    worst (ratio, time, limit) of the rates and of the accelerations."""
    rate_best: tuple[float, float, str] = (-np.inf, 0.0, "")
    accel_best: tuple[float, float, str] = (-np.inf, 0.0, "")
    for start in range(0, max(len(times) - 2, 1), FINE_BLOCK_ROWS):
        sample = timed.sample(times[start:start + FINE_BLOCK_ROWS + 2])
        values = {"s": sample["base_s"], "first": np.degrees(sample["first"]),
                  "second": np.degrees(sample["second"])}
        (worst, where, label), (accel, accel_where, accel_label) = worst_ratios(
            values, sample["time"], limits, module, FINE_RATE_SLACK)
        if not worst <= rate_best[0]:  # NaN ratios win: they fail the check
            rate_best = (worst, float(sample["time"][where]), label)
        if not accel <= accel_best[0]:
            accel_best = (accel, float(sample["time"][accel_where]), accel_label)
    return rate_best, accel_best


def fine_period_checks(plan: Plan, period: float = FINE_PERIOD) -> list[tuple[str, bool, str]]:
    """(name, passed, detail): the engine re-times the plan (it must give plan.json's step times
    when the table records its grid), then its commands sampled every ``period`` s are checked
    here against every rate and acceleration limit by finite differences, between the grid
    points as well as at them."""
    table = plan.timing
    if not table:
        return [("fine-period limits", True, "no timing table in this plan: not checked")]
    module = table["module"]
    limits = MotionLimits.from_dict(table["limits"])
    substeps = table.get("substeps")
    try:
        timed = timing.timed_motion(plan, limits=limits, module=module, bend_sign=table["bend_sign"],
                                    substeps=int(substeps) if substeps else timing.TIMING_SUBSTEPS)
    except SnakeplanError as problem:  # e.g. a subnormal limit: no admissible speed, so no such timing
        return [("fine-period limits", False, f"the engine cannot time this plan under its limits: {problem}")]
    checks: list[tuple[str, bool, str]] = []
    stored = np.asarray(table["time_s"], dtype=float)
    if substeps and len(stored) == timed.num_steps:
        error = float(np.abs(stored - timed.time).max())
        checks.append(("timing reproduces the step times", error <= 1e-9 * max(1.0, timed.total_time),
                       f"largest |stored time - engine's time| = {error:.3g} s over {len(stored)} steps"))
    elif substeps:
        checks.append(("timing reproduces the step times", False,
                       f"{len(stored)} stored step times for {timed.num_steps} steps"))
    total = float(timed.total_time)
    period = max(period, total / FINE_MAX_ROWS)
    times = np.arange(int(np.floor(total / period)) + 1) * period
    if total - times[-1] > 1e-12:
        times = np.append(times, total)
    (worst, at, label), (accel, accel_at, accel_label) = _fine_worst_ratios(timed, times, limits, module)
    checks.append(("fine-period rates", worst <= 1.0 + 1e-9,
                   f"largest |difference| / (limit x span) {worst:.6f} ({label}, t = {at:.3f} s; "
                   f"{len(times)} samples every {period * 1e3:g} ms); tolerance {FINE_RATE_SLACK:g} per sample"))
    checks.append(("fine-period accelerations", accel <= 1.0 + FINE_ACCEL_TOLERANCE,
                   f"largest second difference / limit {accel:.6f} ({accel_label}, t = {accel_at:.3f} s); "
                   f"tolerance {FINE_ACCEL_TOLERANCE:g} relative"))
    return checks
