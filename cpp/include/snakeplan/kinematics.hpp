#pragma once
// Forward kinematics: base rise s, bends theta_i and relative rolls phi_i back to joint
// positions, the inverse of compute_joint_angles + the base position.
#include "snakeplan/types.hpp"

namespace snakeplan {

/// `base_rest` is the base position at s = 0; the base moves to base_rest + s * rail_direction.
/// theta and phi_relative hold n values; `joints` receives n + 1 points.
void forward_kinematics(double base_s, const double* theta, const double* phi_relative,
                        int num_links, double link_length, const Vec3& base_rest,
                        const Vec3& rail_direction, Vec3* joints) noexcept;

}  // namespace snakeplan
