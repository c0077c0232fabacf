#pragma once
#include "snakeplan/status.hpp"
#include "snakeplan/types.hpp"

namespace snakeplan {

/// The modular arm: n identical links joined by 2-DOF (roll, bend) modules, fed by a base on
/// a rail. Lengths in the caller's unit (the paper uses cm); angles in radians.
struct Manipulator {
  int num_links = 12;             ///< n modules/links (paper: 12-16).
  double link_length = 9.0;       ///< l, joint-to-joint (paper: 5-9 cm).
  double diameter = 4.0;          ///< d, link body diameter (paper: 4 cm).
  double theta_max = deg_to_rad(30.0);  ///< Largest bending angle per joint, in (0, pi).
  double feed_limit = 0.0;        ///< Largest base rise s; <= 0 means the arm length n*l (Table 1).

  double arm_length() const { return num_links * link_length; }
  double effective_feed_limit() const { return feed_limit > 0.0 ? feed_limit : arm_length(); }
};

/// Checks every field; the message names the first bad one.
Outcome validate(const Manipulator& arm);

}  // namespace snakeplan
