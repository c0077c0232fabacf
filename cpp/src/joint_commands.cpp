#include "snakeplan/joint_commands.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace snakeplan {

Mat3 rail_frame(const Vec3& rail_direction) noexcept {
  const Vec3 z = rail_direction.normalized();
  Vec3 x = Vec3::UnitX() - z.x() * z;
  if (x.norm() < 1e-6) x = Vec3::UnitY() - z.y() * z;
  x.normalize();
  Mat3 frame;
  frame.col(0) = x;
  frame.col(1) = z.cross(x);
  frame.col(2) = z;
  return frame;
}

double angle_between(const Vec3& u, const Vec3& v) noexcept {
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

void compute_joint_angles(const Vec3* joints, int num_links, const Vec3& rail_direction,
                          double* theta, double* phi_relative, double* phi_azimuth) noexcept {
  Mat3 frame = rail_frame(rail_direction);  // z axis = incoming link direction
  for (int i = 0; i < num_links; ++i) {
    const Vec3 u = (joints[i + 1] - joints[i]).normalized();
    const Vec3 local = frame.transpose() * u;
    const double lateral = std::hypot(local.x(), local.y());
    const double bend = std::atan2(lateral, local.z());
    const double roll = lateral > 1e-14 ? std::atan2(local.y(), local.x()) : 0.0;
    if (theta) theta[i] = angle_between(frame.col(2), u);
    if (phi_relative) phi_relative[i] = roll;
    if (phi_azimuth) phi_azimuth[i] = std::atan2(u.y(), u.x());
    frame = frame * Eigen::AngleAxisd(roll, Vec3::UnitZ()).toRotationMatrix() *
            Eigen::AngleAxisd(bend, Vec3::UnitY()).toRotationMatrix();
  }
}

}  // namespace snakeplan
