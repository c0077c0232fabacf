#pragma once
// Hand-made motions for the joint trajectory tests: the joints of every step come from
// forward kinematics of given angles, so the expected commands are known in closed form.
#include <functional>

#include "snakeplan/joint_trajectory.hpp"

namespace snakeplan::test_support {

struct AngleMotion {
  Manipulator arm;
  GuidePath path;
  Motion motion;
};

/// `angles(step, module, &first, &second)` gives module angles for `model`; the tip arc advances
/// by one unit per step, the base stays at s = 0.
inline AngleMotion motion_from_angles(ModuleModel model, int steps, int num_links,
                                      const std::function<void(int, int, double*, double*)>& angles) {
  AngleMotion out;
  out.arm.num_links = num_links;
  out.arm.link_length = 5.0;
  out.arm.theta_max = 3.0;
  const Vec3 rail(0, 0, 1);
  out.path.points = {Vec3(0, 0, -num_links * 5.0), Vec3(0, 0, 0)};
  out.path.arc = {0.0, num_links * 5.0};
  out.path.entrance_index = 1;
  out.path.rail_direction = rail;
  Motion& m = out.motion;
  m.num_steps = steps;
  m.num_links = num_links;
  m.joints.resize(static_cast<size_t>(steps) * (num_links + 1));
  m.joint_arcs.assign(m.joints.size(), 0.0);
  m.base_s.assign(steps, 0.0);
  std::vector<double> first(num_links), second(num_links);
  for (int k = 0; k < steps; ++k) {
    for (int i = 0; i < num_links; ++i) angles(k, i, &first[i], &second[i]);
    forward_kinematics(model, 0.0, first.data(), second.data(), num_links, 5.0, Vec3(0, 0, -num_links * 5.0), rail,
                       &m.joints[static_cast<size_t>(k) * (num_links + 1)]);
    m.joint_arcs[static_cast<size_t>(k) * (num_links + 1) + num_links] = num_links * 5.0 + k;
  }
  return out;
}

inline JointTrajectory trajectory_of(const AngleMotion& m, ModuleModel model, BendSign sign) {
  JointTrajectoryOptions options;
  options.model = model;
  options.bend_sign = sign;
  JointTrajectory out;
  const Outcome ok = compute_joint_trajectory(m.motion, m.path, m.arm, options, &out);
  if (!ok.ok()) throw std::runtime_error(ok.message);
  return out;
}

}  // namespace snakeplan::test_support
