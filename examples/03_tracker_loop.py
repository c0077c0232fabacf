"""03: a controller loop, simulated from Python. Every 1 ms tick advances the tip along the plan
at the commanded speed and returns the joint commands (the tick runs in the C++ tracker)."""
import numpy as np

import snakeplan

arm = snakeplan.Manipulator(num_links=12, link_length=9.0, diameter=4.0, theta_max_deg=30.0)
plan = np.array([[0, 0, 0], [0, 0, 20], [20, 10, 25], [40, 25, 20], [50, 30, 0]], float)
period = 0.001
tracker = snakeplan.Tracker(plan, arm, period)
print(f"plan: {tracker.total_travel:.2f} cm of path; feeding at up to 10 cm/s")

status, tick, max_theta = "ok", 0, 0.0
while status == "ok":
    tick += 1
    speed = min(10.0, 10.0 * tick * period)  # ramp up over the first second
    status = tracker.update(speed, unit="per_second")
    max_theta = max(max_theta, float(tracker.theta.max()))
    if tick % 2000 == 0 or status != "ok":
        print(f"t = {tick * period:6.3f} s  travelled {tracker.travelled:6.2f} cm  s = {tracker.base_s:6.2f} cm"
              f"  s-dot = {tracker.base_speed:5.2f} cm/s  theta_0 = {np.degrees(tracker.theta[0]):5.2f} deg  [{status}]")
print(f"{tracker.tick} ticks, largest bend {np.degrees(max_theta):.2f} deg")
assert status == "finished"
