#pragma once
// An independent brute-force check of a planned path, for the planner tests: place the arm at
// `substeps` poses per portion on the guide polyline, and test every link against every sphere
// (closed form written here), the tank box, the entrance hole and the bending limit.
#include <algorithm>
#include <cmath>
#include <vector>

#include "snakeplan/joint_commands.hpp"
#include "snakeplan/placement.hpp"
#include "snakeplan/world.hpp"

namespace snakeplan::testing {

struct BruteForceVerdict {
  bool placed = true;
  double max_theta = 0.0;
  double min_clearance = 1e300;  ///< Axis distance to a sphere centre minus (r + d/2 + margin).
  double worst_box_excess = 0.0;
  double worst_hole_excess = 0.0;
  int poses = 0;

  bool feasible(double theta_max) const {
    return placed && max_theta < theta_max && min_clearance > 0.0 && worst_box_excess <= 0.0 && worst_hole_excess <= 0.0;
  }
};

inline double point_segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  double k = d.squaredNorm() > 0 ? (p - a).dot(d) / d.squaredNorm() : 0.0;
  k = std::clamp(k, 0.0, 1.0);
  return (a + k * d - p).norm();
}

inline double box_excess(const Tank& tank, const Vec3& p) {
  double e = 0.0;
  for (int a = 0; a < 3; ++a) e = std::max({e, tank.min_corner[a] - p[a], p[a] - tank.max_corner[a]});
  return e;
}

/// Rail along +z through the entrance; spheres only.
inline BruteForceVerdict brute_force_check(const GuidePath& path, int num_links, double link_length, double diameter,
                                           const Tank& tank, const std::vector<Obstacle>& spheres,
                                           double safety_margin, int substeps) {
  BruteForceVerdict v;
  std::vector<Vec3> joints(num_links + 1);
  std::vector<double> theta(num_links);
  const double hole = tank.entrance_radius() - 0.5 * diameter;
  const double floor_z = tank.min_corner.z();
  const int steps = path.num_steps();
  for (int k = 0; k < steps; ++k) {
    for (int q = 0; q < (k + 1 < steps ? substeps : 1); ++q) {
      const double a0 = path.arc[path.stops[k]];
      const double tip = k + 1 < steps ? a0 + (path.arc[path.stops[k + 1]] - a0) * q / substeps : a0;
      if (place_arm(path, locate_arc(path, tip), num_links, link_length, joints.data()) != Status::Ok) {
        v.placed = false;
        return v;
      }
      ++v.poses;
      compute_joint_angles(joints.data(), num_links, Vec3::UnitZ(), theta.data(), nullptr, nullptr);
      for (double t : theta) v.max_theta = std::max(v.max_theta, t);
      for (int i = 0; i < num_links; ++i) {
        const Vec3 &a = joints[i], &b = joints[i + 1];
        for (const Obstacle& s : spheres)
          v.min_clearance = std::min(v.min_clearance,
                                     point_segment_distance(s.center, a, b) - (s.radius + 0.5 * diameter + safety_margin));
        for (const Vec3* p : {&a, &b}) {
          const Vec3 radial = *p - tank.entrance;
          if (p->z() >= floor_z) v.worst_box_excess = std::max(v.worst_box_excess, box_excess(tank, *p));
          else v.worst_hole_excess = std::max(v.worst_hole_excess, std::hypot(radial.x(), radial.y()) - hole);
        }
        if ((a.z() - floor_z) * (b.z() - floor_z) < 0.0) {  // crosses the floor: the crossing point is in the hole
          const Vec3 c = a + (floor_z - a.z()) / (b.z() - a.z()) * (b - a) - tank.entrance;
          v.worst_hole_excess = std::max(v.worst_hole_excess, std::hypot(c.x(), c.y()) - hole);
        }
      }
    }
  }
  return v;
}

}  // namespace snakeplan::testing
