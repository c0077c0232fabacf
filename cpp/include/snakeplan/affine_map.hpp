#pragma once
// The planner's decision space: control points = A x + b with lower <= x <= upper. Any chain of
// Bezier segments with any linear continuity constraints (fixed ends, C1 junctions, a
// tangent entry) is an affine map, so the optimiser never needs to know the chain's structure.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "snakeplan/bezier.hpp"
#include "snakeplan/chain_target.hpp"
#include "snakeplan/status.hpp"

namespace snakeplan {

/// Via points per target at most (ChainSpec::via_points).
constexpr int kMaxViaPoints = 8;

struct AffineMap {
  int num_segments = 1;
  int order = 4;          ///< Each segment has order + 1 control points.
  /// Rows: control points flattened segment-major, row ((k * (order + 1) + i) * 3 + axis).
  /// The end of segment k and the start of k + 1 are separate rows that must agree.
  Eigen::MatrixXd A;      ///< (num_segments * (order + 1) * 3) x dimension
  Eigen::VectorXd b;      ///< num_segments * (order + 1) * 3
  std::vector<double> lower;  ///< Bounds of each decision variable.
  std::vector<double> upper;
  /// Optional names of the decision variables (empty, or one per column), e.g. "P2,3.x" for
  /// the x coordinate of control point 3 of segment 2, "P1,1.h" for a tangent-entry height.
  std::vector<std::string> variable_names;
  /// Angle constraints the linear map cannot express (approach directions with a tolerance,
  /// see ChainSpec::approaches): judged by the evaluation as a graded violation. Empty by default.
  std::vector<ApproachConstraint> approaches;
  /// Index of the segment that ends at each target, in order (empty: segment k ends at target
  /// k, one segment per target). A chain with via points (ChainSpec::via_points) has more
  /// segments than targets; the ends of the others are free via points.
  std::vector<int> target_segments;

  int dimension() const { return static_cast<int>(A.cols()); }
  int num_points() const { return num_segments * (order + 1); }
};

/// Checks sizes, finiteness, bounds (lower < upper) and that consecutive segments share their
/// junction point for every x (identical rows), and the approach constraints.
Outcome validate(const AffineMap& map);

/// The segment ending at each target: map.target_segments, or 0..num_segments-1 when empty.
std::vector<int> target_segments(const AffineMap& map);

/// Writes the chain for decision vector x (dimension() values). `chain` is resized on first
/// use and then reused without allocation.
void apply(const AffineMap& map, const double* x, BezierChain* chain);

/// The x in the bounds whose chain best matches `segments` in least squares (exact when the
/// chain satisfies the map's constraints and lies in the bounds). Used to seed the swarm.
std::vector<double> fit_decision_vector(const AffineMap& map, const BezierChain& segments);

/// A C1 chain of Bezier segments through targets (Sec. 5.2, Eq. 14-18), one segment of `order`
/// per target: segment k starts where segment k-1 ends (the first at `entrance`) and ends at
/// target k. C1 at each junction gives P_{k+1,1} = 2 P_{k,m} - P_{k,m-1} (Eq. 18). Free: P_{1,1..m-1}
/// and P_{k,2..m-1} for k >= 2, each coordinate in [lower, upper] of its axis: 3 (m - 1) +
/// 3 (m - 2) (S - 1) numbers (two 4th-order segments: 15, as in the paper). With
/// `tangent_entry`, P_{1,1} = entrance + h * rail_direction (unit), one number h in
/// [0, max_a (upper_a - entrance_a) |rail_a|]: the path leaves the hole tangent to the rail.
/// Plain values, so later fields (via points, per-target approach directions) default to "none".
///
/// Approach directions (issue 15): with `approaches` (empty, or one per target) target k with a
/// non-zero direction a ends its segment at the tip point T' = targets[k] - standoff * a, and
/// its last inner point lies on the approach line: P_{k,m-1} = T' - h a, h in
/// [min(min_approach_length, reach / 2), reach] (reach: how far the box extends behind T'
/// against a), named "Pk,m-1.h"; with a tolerance > 0 also + u e1 + v e2 sideways (|u|, |v| <=
/// reach * tan(tolerance), "Pk,m-1.u/.v") and the angle becomes an ApproachConstraint of the
/// map. The C1 junction after an inner target then leaves along a as well.
struct ChainSpec {
  Vec3 entrance = Vec3::Zero();
  Points targets;               ///< At least one; one segment per target, in order.
  int order = 4;                ///< Order of every segment, in [2, kMaxBezierOrder].
  Vec3 lower{-60, -40, 0};      ///< Box of the free control points (usually Tank::interior()).
  Vec3 upper{60, 40, 30};
  bool tangent_entry = false;
  Vec3 rail_direction = Vec3::UnitZ();  ///< Non-zero; normalised here. Used with tangent_entry.
  std::vector<TargetApproach> approaches;  ///< Empty (none) or one per target.
  /// Lower bound of each approach length h (clipped to half the reach), so the tip runs along
  /// the approach for a while instead of turning onto it at the last instant (a link length).
  double min_approach_length = 0.0;
  /// Free via points (issue 12): empty (none) or one count per target, each in [0, 8]: target k
  /// is then reached by via_points[k] + 1 segments, C1 at every junction, the ends before the
  /// target free points "Vk,j.x/y/z" (k, j from 1) in the box. The chain still passes every
  /// target exactly; the map's target_segments says which segment ends at which target.
  std::vector<int> via_points;
};

/// Builds the chain's map with named variables (layout: columns in the order the free points
/// are met, segment by segment). `out` is untouched on error; errors name the target at fault.
Outcome chain_map(const ChainSpec& spec, AffineMap* out);

/// The default single-target map (Sec. 4.2), chain_map with one target: one Bezier segment of
/// `order` from `entrance` (fixed) to `target` (fixed), the order - 1 interior points free
/// within the box [box_min, box_max]. With `tangent_entry`, P1 = entrance + h * rail_direction: one free number
/// instead of three, and a path that leaves the hole tangent to the rail (C1 with it).
Outcome single_target_map(const Vec3& entrance, const Vec3& target, const Vec3& box_min,
                          const Vec3& box_max, int order, bool tangent_entry,
                          const Vec3& rail_direction, AffineMap* out);

}  // namespace snakeplan
