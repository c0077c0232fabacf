"""01: follow-the-leader placement. A 4th-order Bezier path from the entrance hole to a point in
the paper's tank; the 12-link arm is placed at several time steps, its joint commands computed
and checked by forward kinematics."""
import numpy as np

import snakeplan

arm = snakeplan.Manipulator(num_links=12, link_length=9.0, diameter=4.0, theta_max_deg=30.0)
control_points = np.array([[0, 0, 0], [0, 0, 20], [20, 10, 25], [40, 25, 20], [50, 30, 0]], float)
path = snakeplan.build_guide_path(control_points, arm)
motion = snakeplan.compute_motion(path, arm)
print(f"guide path: {len(path.points)} points, {path.num_steps} time steps")

base_rest = path.points[0] + path.rest_base_arc * path.rail_direction
for step in (0, 20, 40, path.num_steps - 1):
    joints = motion.joints[step]
    rebuilt = snakeplan.forward_kinematics(motion.base_s[step], motion.theta_rad[step], motion.phi_relative[step],
                                           arm.link_length, base_rest, path.rail_direction)
    error = float(np.abs(rebuilt - joints).max())
    tip = joints[-1]
    print(f"step {step:2d}: tip ({tip[0]:6.2f}, {tip[1]:6.2f}, {tip[2]:6.2f})  base rise s = {motion.base_s[step]:6.2f} cm"
          f"  max theta = {np.degrees(motion.theta_rad[step].max()):5.2f} deg  FK round trip error = {error:.1e} cm")
    assert error < 1e-9
