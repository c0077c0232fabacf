"""04: the executable motion of a plan: continuous joint commands and the fastest timing under
the modules' rate limits (the C++ engine), sampled like a 1 kHz controller would."""
import numpy as np

from snakeplan import planning, timing

segments = [[[0, 0, 0], [0, 0, 20], [20, 10, 25], [40, 25, 20], [50, 30, 0]]]
plan = planning.plan_from_segments("paper-5.1", segments).to_dict()
timed = timing.timed_motion(plan)
print(f"{timed.num_steps} steps, fastest motion under the default limits: {timed.total_time:.2f} s")
print("limits active:", {name: entry["steps"] for name, entry in plan["metrics"]["active_limits"].items()})

ticks = np.arange(0.0, timed.total_time, 0.001)  # a 1 kHz controller's clock
commands = timed.sample(ticks)
roll_rate = np.degrees(np.abs(commands["first_rate"])).max()
print(f"{len(ticks)} ticks; fastest roll {roll_rate:.2f} deg/s (limit {timing.MotionLimits().roll_rate_deg:g})")
assert roll_rate <= timing.MotionLimits().roll_rate_deg * (1 + 1e-9)
