#pragma once
// The C1 chain through any number of targets, each optionally with an approach direction, as an
// affine map: chain_map (affine_map.hpp) with ChainSpec::approaches, from one list of
// ChainTarget values (extends the chain of paper Sec. 5.2, Eq. 14-18).
//
// One Bezier segment of order m per target; segment k starts where segment k - 1 ends (the first
// at the entrance) and ends at target k's tip point T'_k = at_k - standoff_k * a_k. C1 at each
// junction: P_{k+1,1} = 2 P_{k,m} - P_{k,m-1}. A target with an approach fixes the last inner
// point of its segment to the approach line, P_{k,m-1} = T'_k - h a_k with h in
// [min(min_approach_length, reach / 2), reach] (one free number instead of three), so the tip
// arrives travelling along a_k and, at an inner target, leaves along it too (the C1 junction
// follows). With a tolerance > 0 the point may also move sideways, P_{k,m-1} = T'_k - h a_k +
// u e1 + v e2 with |u|, |v| <= reach * tan(tolerance), and the angle between the end tangent and
// a_k becomes an ApproachConstraint of the map (a graded violation in the evaluation).
//
// Columns, in order: per segment, its first inner point (segment 0: three numbers, or h along
// the rail with tangent_entry; later segments: fixed by C1), then P_{k,2..m-2} (three numbers
// each), then P_{k,m-1} (three numbers, or h [, u, v] with an approach). Without approaches the
// layout is the plain chain's: free inner points bounded by the box.
#include <vector>

#include "snakeplan/affine_map.hpp"
#include "snakeplan/chain_target.hpp"

namespace snakeplan {

struct TargetChainOptions {
  int order = 4;                                ///< Bezier order m of every segment (>= 2).
  Vec3 box_min = Vec3(-60, -40, 0);             ///< Bounds of the free inner points.
  Vec3 box_max = Vec3(60, 40, 30);
  bool tangent_entry = false;                   ///< P_{0,1} = entrance + h * rail_direction.
  Vec3 rail_direction = Vec3::UnitZ();
  /// Lower bound of the approach length h (clipped to half the reach), so the tip runs along the
  /// approach for a while instead of turning onto it at the last instant. Typically a link length.
  double min_approach_length = 0.0;
};

/// Builds the map; errors name the target (e.g. "targets[1]") or option at fault.
Outcome target_chain_map(const Vec3& entrance, const std::vector<ChainTarget>& targets,
                         const TargetChainOptions& options, AffineMap* out);

}  // namespace snakeplan
