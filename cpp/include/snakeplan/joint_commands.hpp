#pragma once
// Joint commands from joint positions (Sec. 3.3). Module i (i = 0 .. n-1) sits at joint i and
// turns link i+1 relative to the incoming axis (the rail for i = 0): first a roll phi_i about
// the incoming axis, then a bend theta_i. No inverse kinematics: angles come from positions.
#include "snakeplan/types.hpp"

namespace snakeplan {

/// Frame of the rail: z along the rail, x the world x axis made orthogonal (world y if the
/// rail is along x). Roll angles are measured from this frame's x axis at the base.
Mat3 rail_frame(const Vec3& rail_direction) noexcept;

/// Bending angles theta_i (Eq. 6; theta_0 is between the rail and link 1), relative roll
/// angles phi_i a roll-then-bend module executes (in (-pi, pi], 0 where theta_i = 0), and the
/// inertial azimuth of link i+1 (Eq. 7). Each output holds n values; any may be null.
void compute_joint_angles(const Vec3* joints, int num_links, const Vec3& rail_direction,
                          double* theta, double* phi_relative, double* phi_azimuth) noexcept;

/// Bending angle between consecutive directions u and v (numerically stable atan2 form).
double angle_between(const Vec3& u, const Vec3& v) noexcept;

}  // namespace snakeplan
