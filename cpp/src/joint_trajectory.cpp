#include "snakeplan/joint_trajectory.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "snakeplan/joint_commands.hpp"
#include "validation.hpp"

namespace snakeplan {
namespace {

constexpr double kTwoPi = 2.0 * kPi;

// The value of `angle` + m * period nearest `reference`.
double nearest_turn(double angle, double reference, double period) {
  return angle + period * std::round((reference - angle) / period);
}

// 0 at x <= 0, 1 at x >= 1, zero slope at both ends.
double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

// Module i's raw angles in its incoming frame; returns false where a roll-bend module is straight.
bool local_angles(ModuleModel model, const Vec3& d, double tolerance, double* first, double* second) {
  if (model == ModuleModel::PitchYaw) {
    *second = std::atan2(d.x(), std::hypot(d.y(), d.z()));
    *first = std::atan2(-d.y(), d.z());
    return true;
  }
  const double lateral = std::hypot(d.x(), d.y());
  *second = std::atan2(lateral, d.z());
  *first = std::atan2(d.y(), d.x());
  return *second > tolerance;
}

// Chooses the branch and turn of each defined step (nearest the previous defined value) and
// fills the free steps by holding or smoothly blending between their neighbours.
void choose_continuous(const JointTrajectoryOptions& options, const std::vector<double>& arc,
                       const std::vector<char>& defined, std::vector<double>& first, std::vector<double>& second) {
  const int steps = static_cast<int>(first.size());
  int previous = -1;
  for (int k = 0; k < steps; ++k) {
    if (!defined[k]) continue;
    if (previous >= 0) {
      const double reference = first[previous];
      const double same = nearest_turn(first[k], reference, kTwoPi);
      if (options.model == ModuleModel::RollBend && options.bend_sign == BendSign::Signed) {
        const double flipped = nearest_turn(first[k] + kPi, reference, kTwoPi);
        if (std::abs(flipped - reference) < std::abs(same - reference)) {
          first[k] = flipped;
          second[k] = -second[k];
        } else {
          first[k] = same;
        }
      } else {
        first[k] = same;
      }
    }
    // Free steps since the previous defined one: hold (at the start) or blend in arc.
    for (int j = previous + 1; j < k; ++j) {
      if (previous < 0) {
        first[j] = first[k];
      } else {
        const double w = smoothstep((arc[j] - arc[previous]) / (arc[k] - arc[previous]));
        first[j] = first[previous] + w * (first[k] - first[previous]);
      }
    }
    previous = k;
  }
  const double hold = previous >= 0 ? first[previous] : 0.0;
  for (int j = previous + 1; j < steps; ++j) first[j] = hold;
}

}  // namespace

Mat3 module_rotation(ModuleModel model, double first, double second) noexcept {
  const Vec3 first_axis = model == ModuleModel::PitchYaw ? Vec3::UnitX() : Vec3::UnitZ();
  return Eigen::AngleAxisd(first, first_axis).toRotationMatrix() *
         Eigen::AngleAxisd(second, Vec3::UnitY()).toRotationMatrix();
}

void forward_kinematics(ModuleModel model, double base_s, const double* first, const double* second, int num_links,
                        double link_length, const Vec3& base_rest, const Vec3& rail_direction, Vec3* joints) noexcept {
  const Vec3 axis = rail_direction.normalized();
  Mat3 frame = rail_frame(axis);
  joints[0] = base_rest + base_s * axis;
  for (int i = 0; i < num_links; ++i) {
    frame = frame * module_rotation(model, first[i], second[i]);
    joints[i + 1] = joints[i] + link_length * frame.col(2);
  }
}

Outcome compute_joint_trajectory(const Motion& motion, const GuidePath& path, const Manipulator& arm,
                                 const JointTrajectoryOptions& options, JointTrajectory* out) {
  using detail::str;
  if (Outcome ok = validate(arm); !ok.ok()) return ok;
  if (motion.num_links != arm.num_links)
    return Outcome::error(Status::ErrorDimensionMismatch, "the motion has " + str(motion.num_links) +
                                                              " links, the manipulator " + str(arm.num_links));
  ArmMount mount;
  mount.rail_direction = path.rail_direction.normalized();
  mount.base_rest = path.points[path.entrance_index] - arm.arm_length() * mount.rail_direction;
  mount.link_length = arm.link_length;
  mount.entrance_arc = path.entrance_arc();
  return compute_joint_trajectory(motion, mount, options, out);
}

Outcome compute_joint_trajectory(const Motion& motion, const ArmMount& mount, const JointTrajectoryOptions& options,
                                 JointTrajectory* out) {
  using detail::str;
  if (options.model != ModuleModel::RollBend && options.model != ModuleModel::PitchYaw)
    return Outcome::error(Status::ErrorInvalidParameter, "module model must be RollBend or PitchYaw");
  if (options.bend_sign != BendSign::Positive && options.bend_sign != BendSign::Signed)
    return Outcome::error(Status::ErrorInvalidParameter, "bend_sign must be Positive or Signed");
  if (!(options.straight_tolerance >= 0.0 && options.straight_tolerance <= 1e-6))
    return Outcome::error(Status::ErrorInvalidParameter,
                          "straight_tolerance must be in [0, 1e-6] (got " + str(options.straight_tolerance) + ")");
  if (!(mount.link_length > 0.0) || !detail::finite(mount.base_rest) || !(mount.rail_direction.norm() > 0.0))
    return Outcome::error(Status::ErrorInvalidParameter, "the arm mount needs link_length > 0, a finite base and a rail direction");
  const int n = motion.num_links, steps = motion.num_steps;
  const size_t poses = static_cast<size_t>(std::max(steps, 0)) * (n + 1);
  if (n < 1 || steps < 1 || motion.joints.size() != poses || motion.joint_arcs.size() != poses ||
      motion.base_s.size() != static_cast<size_t>(steps))
    return Outcome::error(Status::ErrorDimensionMismatch, "the motion arrays do not match num_steps " + str(steps) +
                                                              " x num_links " + str(n));

  JointTrajectory result;
  result.num_steps = steps;
  result.num_links = n;
  result.model = options.model;
  result.bend_sign = options.bend_sign;
  result.link_length = mount.link_length;
  result.rail_direction = mount.rail_direction.normalized();
  result.base_rest = mount.base_rest;
  result.base_s = motion.base_s;
  result.arc.resize(steps);
  for (int k = 0; k < steps; ++k)
    result.arc[k] = motion.joint_arcs[static_cast<size_t>(k) * (n + 1) + n] - mount.entrance_arc;
  result.first.resize(static_cast<size_t>(steps) * n);
  result.second.resize(result.first.size());

  std::vector<Mat3> frames(steps, rail_frame(result.rail_direction));  // incoming frame of module i
  std::vector<double> first(steps), second(steps);
  std::vector<char> defined(steps);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < steps; ++k) {
      const Vec3 u = (motion.joint(k, i + 1) - motion.joint(k, i)).normalized();
      defined[k] = local_angles(options.model, frames[k].transpose() * u, options.straight_tolerance, &first[k],
                                &second[k]);
    }
    choose_continuous(options, result.arc, defined, first, second);
    for (int k = 0; k < steps; ++k) {
      result.first[static_cast<size_t>(k) * n + i] = first[k];
      result.second[static_cast<size_t>(k) * n + i] = second[k];
      frames[k] = frames[k] * module_rotation(options.model, first[k], second[k]);
    }
  }
  *out = std::move(result);
  return Outcome::success();
}

double forward_kinematics_error(const JointTrajectory& trajectory, const Motion& motion, double feed_limit) {
  const int n = trajectory.num_links;
  std::vector<Vec3> joints(n + 1);
  double worst = 0.0;
  for (int k = 0; k < trajectory.num_steps; ++k) {
    if (trajectory.base_s[k] > feed_limit) continue;
    forward_kinematics(trajectory.model, trajectory.base_s[k], &trajectory.first[static_cast<size_t>(k) * n],
                       &trajectory.second[static_cast<size_t>(k) * n], n, trajectory.link_length, trajectory.base_rest,
                       trajectory.rail_direction, joints.data());
    for (int j = 0; j <= n; ++j) worst = std::max(worst, (joints[j] - motion.joint(k, j)).norm());
  }
  return worst;
}

const char* module_model_name(ModuleModel model) noexcept {
  return model == ModuleModel::PitchYaw ? "pitch-yaw" : model == ModuleModel::RollBend ? "roll-bend" : "unknown";
}

const char* bend_sign_name(BendSign sign) noexcept {
  return sign == BendSign::Signed ? "signed" : sign == BendSign::Positive ? "positive" : "unknown";
}

}  // namespace snakeplan
