#pragma once
// The whole follow-the-leader motion: the tip advances one guide stop per sample period,
// every joint is placed behind it, and the joint commands follow from the positions.
#include "snakeplan/guide_path.hpp"

namespace snakeplan {

struct Motion {
  int num_steps = 0;  ///< T = stops of the guide path (portions + 1 for one segment)
  int num_links = 0;  ///< n
  double period = 1.0;  ///< tau, the sample period between steps
  Points joints;        ///< T x (n+1), step-major, base first
  std::vector<double> joint_arcs;    ///< T x (n+1), arc position of each joint on the guide
  std::vector<double> theta;         ///< T x n bending angles (rad)
  std::vector<double> phi_relative;  ///< T x n relative roll angles (rad)
  std::vector<double> phi_azimuth;   ///< T x n inertial azimuths, Eq. 7 (rad)
  std::vector<double> base_s;        ///< T base rise above the rest position
  std::vector<double> base_speed;    ///< T, (s_k - s_{k-1}) / period, 0 at step 0

  const Vec3& joint(int step, int j) const { return joints[step * (num_links + 1) + j]; }
  double theta_at(int step, int i) const { return theta[step * num_links + i]; }
};

/// Places the arm at every stop of `path` and derives the joint commands.
Outcome compute_motion(const GuidePath& path, const Manipulator& arm, double period,
                       Motion* out);

/// Guide path and motion in one call.
Outcome compute_motion(const BezierChain& chain, const Manipulator& arm,
                       const GuideOptions& options, double period, GuidePath* path,
                       Motion* out);

}  // namespace snakeplan
