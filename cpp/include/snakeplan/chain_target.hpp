#pragma once
// An inspection target of a chain: a point, optionally with the direction the tip must travel
// when it arrives (the approach), an angular tolerance on it and a stand-off (the tip stops that
// far before the point, on the approach line). Also the approach as a constraint on a chain's
// control points, measured on the exact Bezier end tangent.
#include <vector>

#include "snakeplan/bezier.hpp"
#include "snakeplan/status.hpp"

namespace snakeplan {

/// How the tip must arrive at a target: along `direction` (zero = free), within `tolerance`,
/// stopping `standoff` before the point (ChainSpec::approaches).
struct TargetApproach {
  Vec3 direction = Vec3::Zero();  ///< Direction the tip travels when it arrives; zero = free.
  double tolerance = 0.0;         ///< Allowed angle (rad, [0, pi/2]); 0 = exactly along it.
  double standoff = 0.0;          ///< >= 0; needs a direction.

  bool has_direction() const { return direction.squaredNorm() > 0.0; }
  /// The unit direction a (zero when there is none).
  Vec3 unit() const { return has_direction() ? Vec3(direction.normalized()) : Vec3(Vec3::Zero()); }
  /// Where the tip stops for the point `at`: at - standoff * a.
  Vec3 tip_point(const Vec3& at) const { return at - standoff * unit(); }
};

/// Checks finiteness, the tolerance range and that a stand-off has a direction; the message
/// starts with `name` (e.g. "targets[2]") and names the field (".approach", ".tolerance", ".standoff").
Outcome validate(const TargetApproach& approach, const std::string& name = "target");

/// A target point with its approach, as one value (target_chain_map).
struct ChainTarget {
  Vec3 at = Vec3::Zero();        ///< The point inspected.
  Vec3 approach = Vec3::Zero();  ///< Direction the tip travels when it arrives; zero = free.
  double tolerance = 0.0;        ///< Allowed angle (rad, [0, pi/2]) between the arrival and `approach`.
  double standoff = 0.0;         ///< >= 0; needs an approach. The tip stops at at - standoff * a.

  TargetApproach how() const { return TargetApproach{approach, tolerance, standoff}; }
  bool has_approach() const { return how().has_direction(); }
  Vec3 direction() const { return how().unit(); }
  Vec3 tip_point() const { return how().tip_point(at); }
};

/// validate(TargetApproach) and a finite `at`.
Outcome validate(const ChainTarget& target, const std::string& name = "target");

/// The angle constraint of an approach with a tolerance: the end tangent of chain segment
/// `segment` must make an angle <= tolerance with `direction` (unit).
struct ApproachConstraint {
  int segment = 0;
  Vec3 direction = Vec3::UnitZ();
  double tolerance = 0.0;  ///< rad
};

/// Checks the segment index against `num_segments`, a unit finite direction and the tolerance.
Outcome validate(const ApproachConstraint& constraint, int num_segments);

/// Direction of travel at the end of `curve` (unit): the first non-zero P_m - P_{m-j}, which is
/// the direction of B'(1) or, where it vanishes, of the first non-zero higher derivative.
/// Zero if every control point coincides.
Vec3 end_direction(const BezierCurve& curve);

/// Worst approach of a chain: the largest excess max(0, angle - tolerance) (rad) over the
/// constraints, the segment (target) of the constraint with the largest excess (or the largest
/// angle when none is exceeded; -1 when there are none) and that angle.
struct ApproachExcess {
  double excess = 0.0;
  double angle = 0.0;
  int segment = -1;
};
ApproachExcess approach_excess(const BezierChain& chain, const std::vector<ApproachConstraint>& constraints);

}  // namespace snakeplan
