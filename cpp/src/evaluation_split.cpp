#include "snakeplan/evaluation_split.hpp"

#include <omp.h>

#include <algorithm>

#include "work_team.hpp"

namespace snakeplan {

PathEvaluation combine_ranges(const std::vector<PathEvaluation>& ranges, const std::vector<double>& bends,
                              const Manipulator& arm) {
  PathEvaluation out;
  // One pass stops at its first failing pose: the first failing range is the answer.
  for (const PathEvaluation& r : ranges)
    if (r.status != Status::Ok) return r;
  double worst_bend = -1.0;
  out.num_poses = 0;
  for (size_t c = 0; c < ranges.size(); ++c) {
    const PathEvaluation& r = ranges[c];
    if (r.num_poses == 0) continue;
    if (bends[c] > worst_bend) {  // strict, as one pass in pose order
      worst_bend = bends[c];
      out.max_theta = r.max_theta;
      out.max_theta_step = r.max_theta_step;
      out.max_theta_joint = r.max_theta_joint;
    }
    if (r.min_clearance < out.min_clearance) {
      out.min_clearance = r.min_clearance;
      out.clearance_step = r.clearance_step;
      out.clearance_link = r.clearance_link;
      out.clearance_obstacle_id = r.clearance_obstacle_id;
    }
    if (r.workspace_violation > out.workspace_violation) {
      out.workspace_violation = r.workspace_violation;
      out.workspace_step = r.workspace_step;
      out.workspace_link = r.workspace_link;
    }
    if (r.entrance_violation > out.entrance_violation) {
      out.entrance_violation = r.entrance_violation;
      out.entrance_step = r.entrance_step;
      out.entrance_link = r.entrance_link;
    }
    out.max_base_s = std::max(out.max_base_s, r.max_base_s);
    out.num_poses += r.num_poses;
    out.clearance_checks += r.clearance_checks;
  }
  finish_evaluation(arm, &out);
  return out;
}

SplitEvaluator::SplitEvaluator(const Manipulator& arm, const CollisionWorld& world, const GuideOptions& guide,
                               const EvaluationOptions& options, int chunks)
    : parts_(std::max(1, chunks), PathEvaluator(arm, world, guide, options)),
      results_(parts_.size()),
      bends_(parts_.size(), -1.0) {}

PathEvaluation SplitEvaluator::evaluate(const BezierChain& chain, int threads) {
  const PathEvaluator& first = parts_.front();
  if (!first.setup().ok()) return parts_.front().evaluate(chain);  // reports the setup error
  if (Outcome ok = build_guide_path(chain, first.manipulator(), first.guide_options(), &path_); !ok.ok()) {
    PathEvaluation out;
    out.status = ok.status;
    out.message = ok.message;
    return out;
  }
  PathEvaluation out = evaluate(path_, threads);
  const std::vector<ApproachConstraint>& approaches = first.options().approaches;
  if (!approaches.empty() && out.status == Status::Ok) {
    // Each target's tip link from the range holding its pose (as one pass reads it).
    const int n = first.manipulator().num_links;
    const size_t stride = static_cast<size_t>(n) + 1;
    const long total = static_cast<long>(path_.num_steps() - 1) * first.options().substeps + 1;
    const int chunks = static_cast<int>(parts_.size());
    measure_approaches(chain, approaches, n, static_cast<long>(first.guide_options().portions_per_segment) * first.options().substeps,
                       [&](long pose) -> const Vec3* {
                         if (pose < 0 || pose >= total) return nullptr;
                         for (int c = 0; c < chunks; ++c) {
                           const long begin = total * c / chunks, end = total * (c + 1) / chunks;
                           if (pose >= begin && pose < end) return &parts_[c].last_joints()[(pose - begin) * stride];
                         }
                         return nullptr;
                       },
                       &out);
    finish_evaluation(first.manipulator(), &out);
  }
  return out;
}

PathEvaluation SplitEvaluator::evaluate(const GuidePath& path, int threads) {
  if (path.points.size() < 2 || path.stops.empty()) return parts_.front().evaluate(path);  // the error
  const int chunks = static_cast<int>(parts_.size());
  const int total = (path.num_steps() - 1) * parts_.front().options().substeps + 1;
  auto range = [&](int c) {
    const int begin = static_cast<int>(static_cast<long long>(total) * c / chunks);
    const int end = static_cast<int>(static_cast<long long>(total) * (c + 1) / chunks);
    results_[c] = parts_[c].evaluate_poses(path, begin, end);
    bends_[c] = parts_[c].last_worst_bend();
  };
  const bool parallel = threads > 1 && !omp_in_parallel() && !detail::WorkTeam::in_task();
  if (detail::WorkTeam* team = detail::WorkTeam::current(); parallel && team != nullptr) {
    // A lone re-check inside the swarm: on its team (awake between steps), not OpenMP's.
    team->run(chunks, std::min(threads, chunks), [&](int c, int) { range(c); });
  } else {
#pragma omp parallel for num_threads(std::min(threads, chunks)) schedule(static, 1) if (parallel)
    for (int c = 0; c < chunks; ++c) range(c);
  }
  return combine_ranges(results_, bends_, parts_.front().manipulator());
}

}  // namespace snakeplan
