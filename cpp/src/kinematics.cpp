#include "snakeplan/kinematics.hpp"

#include <Eigen/Geometry>

#include "snakeplan/joint_commands.hpp"

namespace snakeplan {

void forward_kinematics(double base_s, const double* theta, const double* phi_relative,
                        int num_links, double link_length, const Vec3& base_rest,
                        const Vec3& rail_direction, Vec3* joints) noexcept {
  const Vec3 axis = rail_direction.normalized();
  Mat3 frame = rail_frame(axis);
  joints[0] = base_rest + base_s * axis;
  for (int i = 0; i < num_links; ++i) {
    frame = frame * Eigen::AngleAxisd(phi_relative[i], Vec3::UnitZ()).toRotationMatrix() *
            Eigen::AngleAxisd(theta[i], Vec3::UnitY()).toRotationMatrix();
    joints[i + 1] = joints[i] + link_length * frame.col(2);
  }
}

}  // namespace snakeplan
