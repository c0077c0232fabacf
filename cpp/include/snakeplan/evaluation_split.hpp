#pragma once
// One evaluation split into pose ranges that threads evaluate side by side (the planner's dense
// re-check). The ranges are fixed by the path and the chunk count, never by the thread count,
// and are combined in pose order: the result is the same with any number of threads.
#include <vector>

#include "snakeplan/evaluation.hpp"

namespace snakeplan {

/// The evaluation of a whole motion from evaluations of consecutive pose ranges [b_0, b_1),
/// [b_1, b_2), ... (in order; `bends` from PathEvaluator::last_worst_bend of each). Every
/// measured value equals the one-pass evaluate(): maxima and minima over the ranges, ties to the
/// earlier range as in one pass (the clearance's attribution on an exact tie between ranges may
/// name another equally close link); clearance_checks is the sum.
PathEvaluation combine_ranges(const std::vector<PathEvaluation>& ranges, const std::vector<double>& bends,
                              const Manipulator& arm);

/// Evaluates one motion as `chunks` pose ranges of (nearly) equal size.
class SplitEvaluator {
 public:
  SplitEvaluator(const Manipulator& arm, const CollisionWorld& world, const GuideOptions& guide,
                 const EvaluationOptions& options, int chunks = 4);

  const Outcome& setup() const { return parts_.front().setup(); }

  /// Splits across up to `threads` threads: the swarm's team when called from the thread running
  /// a swarm (a lone re-check), OpenMP's otherwise; in the calling thread if 1, or when called
  /// from inside a parallel region or a team's task.
  PathEvaluation evaluate(const BezierChain& chain, int threads = 1);
  PathEvaluation evaluate(const GuidePath& path, int threads = 1);

 private:
  std::vector<PathEvaluator> parts_;
  std::vector<PathEvaluation> results_;
  std::vector<double> bends_;
  GuidePath path_;
};

}  // namespace snakeplan
