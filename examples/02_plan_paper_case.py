"""02: plan the paper's case 5.1: a 12-link arm enters the tank through the 10 cm hole and reaches
(50, 30, 0) past the 42 spherical obstacles, no joint bending more than 30 degrees. The result is
re-checked at a dense sampling before it is called feasible; an unreachable target would be a
result with a reason, not an error."""
import numpy as np

import snakeplan

result = snakeplan.plan("paper-5.1", seed=1, threads=2)
print(f"feasible: {'yes' if result.feasible else 'no - ' + result.reason}")
print(f"largest bend {result.max_theta_deg:.2f} deg (limit 30), smallest clearance "
      f"{result.metrics['min_clearance']:.3f} cm, {result.metrics['evaluations']} evaluations, "
      f"{result.metrics['total_time_s']:.2f} s")
print("control points:", np.array2string(result.segments[0], precision=2, separator=", ").replace("\n", ""))
print(f"motion: {len(result.base_s)} steps; at the end the base has risen {result.base_s[-1]:.2f} cm")
