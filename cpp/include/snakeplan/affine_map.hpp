#pragma once
// The planner's decision space: control points = A x + b with lower <= x <= upper. Any chain of
// Bezier segments with any linear continuity constraints (fixed ends, C1 junctions, a
// tangent entry) is an affine map, so the optimiser never needs to know the chain's structure.
#include <Eigen/Core>
#include <vector>

#include "snakeplan/bezier.hpp"
#include "snakeplan/chain_target.hpp"
#include "snakeplan/status.hpp"

namespace snakeplan {

struct AffineMap {
  int num_segments = 1;
  int order = 4;          ///< Each segment has order + 1 control points.
  /// Rows: control points flattened segment-major, row ((k * (order + 1) + i) * 3 + axis).
  /// The end of segment k and the start of k + 1 are separate rows that must agree.
  Eigen::MatrixXd A;      ///< (num_segments * (order + 1) * 3) x dimension
  Eigen::VectorXd b;      ///< num_segments * (order + 1) * 3
  std::vector<double> lower;  ///< Bounds of each decision variable.
  std::vector<double> upper;
  /// Angle constraints the linear map cannot express (approach directions with a tolerance,
  /// see target_chain_map): judged by the evaluation as a graded violation. Empty by default.
  std::vector<ApproachConstraint> approaches;

  int dimension() const { return static_cast<int>(A.cols()); }
  int num_points() const { return num_segments * (order + 1); }
};

/// Checks sizes, finiteness, bounds (lower < upper) and that consecutive segments share their
/// junction point for every x (identical rows), and the approach constraints.
Outcome validate(const AffineMap& map);

/// Writes the chain for decision vector x (dimension() values). `chain` is resized on first
/// use and then reused without allocation.
void apply(const AffineMap& map, const double* x, BezierChain* chain);

/// The x in the bounds whose chain best matches `segments` in least squares (exact when the
/// chain satisfies the map's constraints and lies in the bounds). Used to seed the swarm.
std::vector<double> fit_decision_vector(const AffineMap& map, const BezierChain& segments);

/// The default single-target map (Sec. 4.2): one Bezier segment of `order` from `entrance`
/// (fixed) to `target` (fixed), the order - 1 interior points free within the box
/// [box_min, box_max]. With `tangent_entry`, P1 = entrance + h * rail_direction, h in
/// [0, box height along the rail]: one free number instead of three, and a path that leaves the
/// hole tangent to the rail (C1 with it).
Outcome single_target_map(const Vec3& entrance, const Vec3& target, const Vec3& box_min,
                          const Vec3& box_max, int order, bool tangent_entry,
                          const Vec3& rail_direction, AffineMap* out);

}  // namespace snakeplan
