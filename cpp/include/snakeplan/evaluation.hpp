#pragma once
// Evaluation of a candidate path (Eq. 12): run the whole follow-the-leader motion and measure
// the objective (largest bending angle) and every constraint, graded.
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "snakeplan/chain_target.hpp"
#include "snakeplan/guide_path.hpp"
#include "snakeplan/manipulator.hpp"
#include "snakeplan/placement.hpp"
#include "snakeplan/collision_world.hpp"

namespace snakeplan {

namespace detail {
struct BendScan;  // the joint scan of an evaluation (src/evaluation_scan.hpp)
}  // namespace detail

struct EvaluationOptions {
  /// Poses per portion: 1 = only the stops; k > 1 also places the tip at k - 1 evenly spaced arc
  /// positions between consecutive stops on the SAME guide polyline (the dense re-check).
  int substeps = 1;
  /// Approach directions with a tolerance (AffineMap::approaches), judged by
  /// evaluate(const BezierChain&) only: the larger of the angles of the segment's end tangent
  /// and of the tip link (when the tip stops at the segment's end) to the approach counts.
  std::vector<ApproachConstraint> approaches;
};

/// Result of one evaluation. "Pose" p is time step p / substeps (p itself when substeps = 1);
/// links and joints are numbered base first (link i joins joints i and i + 1; joint 0 bends
/// link 0 against the rail). Indices are -1 where nothing applies.
struct PathEvaluation {
  Status status = Status::Ok;  ///< Not Ok only for invalid input (then feasible = false).
  std::string message;         ///< Why, when status is not Ok.
  bool feasible = false;       ///< theta < theta_max, clearance > 0, inside W, entrance ok, feed ok.

  double max_theta = 0.0;  ///< J of Eq. 12: the largest bending angle over all joints and poses (rad).
  int max_theta_step = -1, max_theta_joint = -1;

  /// Smallest signed clearance between a link axis and an obstacle envelope over the motion
  /// (negative = penetration depth); +inf without obstacles. Exact, not sampled per link.
  double min_clearance = std::numeric_limits<double>::infinity();
  int clearance_step = -1, clearance_link = -1, clearance_obstacle_id = -1;

  double workspace_violation = 0.0;  ///< Largest distance of a link axis outside W (>= 0).
  int workspace_step = -1, workspace_link = -1;
  double entrance_violation = 0.0;   ///< Largest excess over the hole radius minus d/2 (>= 0).
  int entrance_step = -1, entrance_link = -1;
  double max_base_s = 0.0;           ///< Largest base rise over the motion.
  double feed_excess = 0.0;          ///< max(0, max_base_s - feed limit).
  /// Largest excess (rad) of an arrival angle (end tangent or tip link, see
  /// EvaluationOptions::approaches) to its approach over the tolerance (>= 0),
  /// the target (chain segment) it belongs to (-1: none) and that angle (rad).
  double approach_excess = 0.0;
  int approach_target = -1;
  double approach_angle = 0.0;

  /// Graded total >= 0, in length units: link_length * max(0, max_theta - theta_max)
  /// + penetration + workspace + entrance + feed excess + link_length * approach_excess; exactly 0 iff feasible (a constraint
  /// met with equality counts as kBoundaryViolation * link_length).
  double violation = std::numeric_limits<double>::infinity();

  int num_poses = 0;
  long long clearance_checks = 0;  ///< Exact link-obstacle distances computed (diagnostic).
};

/// Violation charged for a constraint met exactly with equality (theta == theta_max, clearance 0).
constexpr double kBoundaryViolation = 1e-12;

/// Sets feed_excess, feasible and violation from the measured fields (the last step of every
/// evaluation).
void finish_evaluation(const Manipulator& arm, PathEvaluation* out);

/// The approach fields of `out` (approach_excess, _target, _angle) for a chain's approaches:
/// target k's tip link is read at pose (k + 1) * poses_per_segment from `joints_at` (that pose's
/// n + 1 joints, or null if the motion has no such pose: then the angle counts as pi). One pass
/// and the pose ranges of a split evaluation share it.
void measure_approaches(const BezierChain& chain, const std::vector<ApproachConstraint>& approaches, int num_links,
                        long poses_per_segment, const std::function<const Vec3*(long pose)>& joints_at,
                        PathEvaluation* out);

/// A human-readable reason why an evaluation is not feasible (empty if it is); `substeps` is the
/// evaluation's, to turn pose indices into time steps.
std::string infeasibility_reason(const PathEvaluation& evaluation, const Manipulator& arm, int substeps = 1);

/// Evaluates paths for one arm in one world. Holds scratch buffers: not thread-safe itself; use
/// one evaluator per thread (copies share the const world, which must outlive them). After the
/// first call at the largest path size, evaluate() does not allocate in the evaluator (the core's
/// build_guide_path still builds its GuidePath anew).
class PathEvaluator {
 public:
  PathEvaluator(const Manipulator& arm, const CollisionWorld& world, const GuideOptions& guide = {},
                const EvaluationOptions& options = {});

  /// Problems with the arm, world or options found at construction (every evaluate() reports it).
  const Outcome& setup() const { return setup_; }

  PathEvaluation evaluate(const BezierChain& chain);
  /// Evaluates a prebuilt guide path (from build_guide_path).
  PathEvaluation evaluate(const GuidePath& path);

  /// The same evaluation without any pruning: every link of every pose against every obstacle.
  /// O(poses * links * obstacles); the oracle for the pruned clearance in tests.
  PathEvaluation evaluate_brute_force(const GuidePath& path);

  /// The evaluation restricted to poses [first_pose, end_pose) of the motion (clamped), with
  /// pose indices of the whole motion; num_poses counts the range. Combining the ranges of a
  /// partition (combine_ranges in evaluation_split.hpp) gives evaluate()'s result.
  PathEvaluation evaluate_poses(const GuidePath& path, int first_pose, int end_pose);
  /// |u - v|^2 of the worst joint of the last evaluation (-1 if it had no poses): the exact
  /// quantity the largest angle is chosen by, to combine ranges as one pass would.
  double last_worst_bend() const { return worst_bend_; }

  const Manipulator& manipulator() const { return arm_; }
  const CollisionWorld& world() const { return *world_; }
  const GuideOptions& guide_options() const { return guide_; }
  const EvaluationOptions& options() const { return options_; }
  /// Joints of the last evaluated motion: num_poses x (n + 1), pose-major, base first.
  const Points& last_joints() const { return joints_; }

 private:
  struct Interval {
    int obstacle;
    double arc_lo, arc_hi;
    double lower_bound;  // no link checked for it has a smaller clearance (below the slack)
  };

  struct Seed {  // per mesh: the link measured first (smallest cheap lower bound)
    int obstacle, pose, link;
    double bound;
  };

  PathEvaluation run(const GuidePath& path, bool brute_force);
  PathEvaluation run_range(const GuidePath& path, int first_pose, int end_pose, bool brute_force);
  int total_poses(const GuidePath& path) const;
  // Places the poses and scans their joints (bends, chord deviations, unsettled_ against `limits`).
  bool place_poses(const GuidePath& path, int first_pose, int end_pose, const ContainmentLimits& limits,
                   detail::BendScan* scan, PathEvaluation* out);
  void measure_angles_and_containment(const GuidePath& path, const ContainmentLimits& limits,
                                      const detail::BendScan& scan, PathEvaluation* out);
  void measure_clearance(const GuidePath& path, PathEvaluation* out);
  void measure_clearance_brute_force(PathEvaluation* out) const;
  double clearance_pass(const GuidePath& path, double slack, double found, PathEvaluation* out);
  double mesh_link_bound(const GuidePath& path, int obstacle, int pose, int link, double need);
  // Link (pose, link)'s polyline piece: how far its axis may stray from the piece (see (1) in
  // evaluation_clearance.cpp, the arcs' rounding added) and the segments its joints lie on.
  struct LinkPiece {
    double delta;
    int first, last;
  };
  LinkPiece link_piece(int pose, int link, int segments) const;
  void fill_segment_bound(const GuidePath& path, int obstacle, int segment);
  void measure_approach(const BezierChain& chain, PathEvaluation* out) const;
  void finish(PathEvaluation* out) const;

  Manipulator arm_;
  const CollisionWorld* world_;
  GuideOptions guide_;
  EvaluationOptions options_;
  Outcome setup_;

  GuidePath path_;
  Points joints_;
  std::vector<double> arcs_;
  std::vector<int> segments_;     // polyline segment of each joint (pose-major, like joints_)
  std::vector<PathLocation> tips_;
  std::vector<uint64_t> unsettled_;  // links the joints' places do not settle (detail::unsettled_words)
  double max_chord_deviation_ = 0.0;
  double worst_bend_ = -1.0;
  double min_base_arc_ = 0.0, max_tip_arc_ = 0.0;
  std::vector<int> candidates_;
  std::vector<int> chunk_begin_;           // the clearance pass's chunks of polyline segments, then the end
  Points chunk_lo_, chunk_hi_;             // each chunk's box grown by the reach
  std::vector<std::pair<int, int>> near_;  // (obstacle, chunk) pairs of the broadphase
  std::vector<Interval> intervals_;
  std::vector<int> last_interval_;  // per obstacle: index into intervals_ of its open interval
  std::vector<int> last_segment_;   // per obstacle: last polyline segment marked
  std::vector<Seed> seeds_;
  std::vector<int> sphere_links_;  // a sphere interval's links to measure (pose * (n + 1) + link)
  // Meshes (see mesh_link_bound): each mesh obstacle's slot (-1: not a mesh), per slot and
  // polyline segment a lower bound of the mesh's signed distance over the segment (level 0: not
  // yet known, 1: the cheap bound, 2: the exact one below its cutoff), and per slot, pose and link whether that
  // pair was measured in this evaluation (1) or settled by its bound in some pass (2).
  struct SegmentBound {
    double value, cutoff;  // exact (level 2) when below the cutoff of its search
    double estimate;       // level >= 1: the field's estimate of the exact value (+inf: none)
    unsigned char level;
  };
  std::vector<int> mesh_slot_;
  int num_meshes_ = 0;
  std::vector<SegmentBound> segment_bounds_;
  std::vector<unsigned char> measured_;
  std::vector<double> link_bounds_;  // per slot, pose and link: its cheap bound in this pass's seed scan
  std::vector<CollisionWorld::MeshFieldSample> point_samples_;  // per slot and polyline point (NaN: not yet)
  double arc_tolerance_ = 0.0;
};

}  // namespace snakeplan
