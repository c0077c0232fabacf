#include "snakeplan/motion.hpp"

#include <cmath>

#include "snakeplan/joint_commands.hpp"
#include "snakeplan/placement.hpp"
#include "validation.hpp"

namespace snakeplan {

Outcome compute_motion(const GuidePath& path, const Manipulator& arm, double period, Motion* out) {
  using detail::str;
  if (Outcome ok = validate(arm); !ok.ok()) return ok;
  if (!std::isfinite(period) || period <= 0.0)
    return Outcome::error(Status::ErrorInvalidParameter, "period must be finite and > 0 (got " + str(period) + ")");
  if (path.points.size() < 2 || path.stops.empty())
    return Outcome::error(Status::ErrorDegeneratePath, "the guide path is empty");

  const int n = arm.num_links, steps = path.num_steps();
  Motion motion;
  motion.num_steps = steps;
  motion.num_links = n;
  motion.period = period;
  motion.joints.resize(static_cast<size_t>(steps) * (n + 1));
  motion.joint_arcs.resize(motion.joints.size());
  motion.theta.resize(static_cast<size_t>(steps) * n);
  motion.phi_relative.resize(motion.theta.size());
  motion.phi_azimuth.resize(motion.theta.size());
  motion.base_s.resize(steps);
  motion.base_speed.resize(steps);

  for (int k = 0; k < steps; ++k) {
    Vec3* joints = &motion.joints[static_cast<size_t>(k) * (n + 1)];
    double* arcs = &motion.joint_arcs[static_cast<size_t>(k) * (n + 1)];
    const Status placed = place_arm(path, locate_point(path, path.stops[k]), n, arm.link_length, joints, arcs);
    if (placed != Status::Ok)
      return Outcome::error(placed, "step " + str(k) + ": the path behind the tip is shorter than the arm (" +
                                        str(path.arc[path.stops[k]]) + " < " + str(arm.arm_length()) + ")");
    const size_t offset = static_cast<size_t>(k) * n;
    compute_joint_angles(joints, n, path.rail_direction, &motion.theta[offset],
                         &motion.phi_relative[offset], &motion.phi_azimuth[offset]);
    motion.base_s[k] = arcs[0] - path.rest_base_arc;
    motion.base_speed[k] = k == 0 ? 0.0 : (motion.base_s[k] - motion.base_s[k - 1]) / period;
  }
  *out = std::move(motion);
  return Outcome::success();
}

Outcome compute_motion(const BezierChain& chain, const Manipulator& arm, const GuideOptions& options,
                       double period, GuidePath* path, Motion* out) {
  GuidePath built;
  if (Outcome ok = build_guide_path(chain, arm, options, &built); !ok.ok()) return ok;
  Outcome ok = compute_motion(built, arm, period, out);
  if (ok.ok() && path) *path = std::move(built);
  return ok;
}

}  // namespace snakeplan
