#include "snakeplan/evaluation.hpp"

#include <algorithm>
#include <cmath>

#include "snakeplan/joint_commands.hpp"
#include "containment_avx2.hpp"
#include "evaluation_scan.hpp"
#include "placement_motion_kernels.hpp"
#include "snakeplan/placement.hpp"
#include "validation.hpp"

namespace snakeplan {
namespace {

using detail::str;

Outcome check_setup(const Manipulator& arm, const CollisionWorld& world, const EvaluationOptions& options) {
  if (Outcome ok = validate(arm); !ok.ok()) return ok;
  if (options.substeps < 1)
    return Outcome::error(Status::ErrorInvalidParameter, "substeps must be >= 1 (got " + str(options.substeps) + ")");
  if (std::abs(world.link_radius() - 0.5 * arm.diameter) > 1e-12 * arm.diameter)
    return Outcome::error(Status::ErrorInvalidParameter, "the world's link_radius " + str(world.link_radius()) +
                                                             " is not half the manipulator diameter " + str(arm.diameter));
  return Outcome::success();
}

// Where each joint lies (kInside: in the shrunk box above the floor; kOnRail: below the floor,
// near the rail axis): a link with both ends inside, or both on the rail, is contained
// (convexity). The others are measured after the bends, against the same limits.
detail::JointPlaceTest joint_place_test(const ContainmentLimits& limits) {
  return {limits.lo, limits.hi, limits.floor, limits.entrance, limits.rail, limits.allowed * limits.allowed};
}

PathEvaluation failed(const Outcome& why) {
  PathEvaluation out;
  out.status = why.status;
  out.message = why.message;
  return out;
}

}  // namespace

PathEvaluator::PathEvaluator(const Manipulator& arm, const CollisionWorld& world, const GuideOptions& guide,
                             const EvaluationOptions& options)
    : arm_(arm), world_(&world), guide_(guide), options_(options), setup_(check_setup(arm, world, options)) {
  last_interval_.assign(world.num_obstacles(), -1);
  last_segment_.assign(world.num_obstacles(), -1);
  mesh_slot_.assign(world.num_obstacles(), -1);
  for (int o = 0; o < world.num_obstacles(); ++o)
    if (world.obstacles()[o].type == ObstacleType::Mesh) mesh_slot_[o] = num_meshes_++;
}

PathEvaluation PathEvaluator::evaluate(const BezierChain& chain) {
  if (!setup_.ok()) return failed(setup_);
  if (Outcome ok = build_guide_path(chain, arm_, guide_, &path_); !ok.ok()) return failed(ok);
  PathEvaluation out = run(path_, false);
  if (!options_.approaches.empty() && out.status == Status::Ok) {
    measure_approach(chain, &out);
    finish(&out);
  }
  return out;
}

void PathEvaluator::measure_approach(const BezierChain& chain, PathEvaluation* out) const {
  const size_t stride = static_cast<size_t>(arm_.num_links) + 1;
  const long poses = out->num_poses;
  measure_approaches(chain, options_.approaches, arm_.num_links,
                     static_cast<long>(guide_.portions_per_segment) * options_.substeps,
                     [&](long pose) { return pose < poses ? &joints_[pose * stride] : nullptr; }, out);
}

void measure_approaches(const BezierChain& chain, const std::vector<ApproachConstraint>& approaches, int num_links,
                        long poses_per_segment, const std::function<const Vec3*(long pose)>& joints_at,
                        PathEvaluation* out) {
  // Both the path's end tangent and the tip link (the last link when the tip stops at the end
  // of the segment) must point along the approach: the tangent alone could turn onto it within
  // the last link, leaving the tip link across it.
  const int n = num_links;
  for (const ApproachConstraint& c : approaches) {
    const ApproachExcess tangent = approach_excess(chain, {c});
    const long pose = static_cast<long>(c.segment + 1) * poses_per_segment;
    double angle = tangent.angle;
    if (const Vec3* joint = joints_at(pose)) {
      angle = std::max(angle, angle_between(joint[n] - joint[n - 1], c.direction));
    } else {
      angle = kPi;
    }
    const double excess = std::max(0.0, angle - c.tolerance);
    if (out->approach_target < 0 || excess > out->approach_excess ||
        (out->approach_excess == 0.0 && excess == 0.0 && angle > out->approach_angle)) {
      out->approach_excess = excess;
      out->approach_target = c.segment;
      out->approach_angle = angle;
    }
  }
}

PathEvaluation PathEvaluator::evaluate(const GuidePath& path) {
  if (!setup_.ok()) return failed(setup_);
  return run(path, false);
}

PathEvaluation PathEvaluator::evaluate_brute_force(const GuidePath& path) {
  if (!setup_.ok()) return failed(setup_);
  return run(path, true);
}

PathEvaluation PathEvaluator::run(const GuidePath& path, bool brute_force) {
  if (path.points.size() < 2 || path.stops.empty())
    return failed(Outcome::error(Status::ErrorDegeneratePath, "the guide path is empty"));
  return run_range(path, 0, total_poses(path), brute_force);
}

int PathEvaluator::total_poses(const GuidePath& path) const { return (path.num_steps() - 1) * options_.substeps + 1; }

PathEvaluation PathEvaluator::run_range(const GuidePath& path, int first_pose, int end_pose, bool brute_force) {
  PathEvaluation out;
  detail::BendScan scan;
  // world_->containment_excess's limits, for the joints' places and the links they leave unsettled.
  const ContainmentLimits limits(world_->tank(), world_->link_radius(), path.rail_direction);
  if (!place_poses(path, first_pose, end_pose, limits, &scan, &out)) return out;
  measure_angles_and_containment(path, limits, scan, &out);
  if (brute_force)
    measure_clearance_brute_force(&out);
  else
    measure_clearance(path, &out);
  // Pose indices of the range -> of the whole motion.
  for (int* step : {&out.max_theta_step, &out.clearance_step, &out.workspace_step, &out.entrance_step})
    if (*step >= 0) *step += first_pose;
  finish(&out);
  return out;
}

PathEvaluation PathEvaluator::evaluate_poses(const GuidePath& path, int first_pose, int end_pose) {
  if (!setup_.ok()) return failed(setup_);
  if (path.points.size() < 2 || path.stops.empty())
    return failed(Outcome::error(Status::ErrorDegeneratePath, "the guide path is empty"));
  const int total = total_poses(path);
  first_pose = std::clamp(first_pose, 0, total);
  end_pose = std::clamp(end_pose, first_pose, total);
  if (first_pose == end_pose) {
    PathEvaluation none;
    worst_bend_ = -1.0;
    finish(&none);
    return none;
  }
  return run_range(path, first_pose, end_pose, false);
}

bool PathEvaluator::place_poses(const GuidePath& path, int first_pose, int end_pose, const ContainmentLimits& limits,
                                detail::BendScan* scan, PathEvaluation* out) {
  const int n = arm_.num_links, sub = options_.substeps;
  const int poses = end_pose - first_pose;
  const size_t stride = static_cast<size_t>(n) + 1;
  joints_.resize(poses * stride);
  arcs_.resize(poses * stride);
  segments_.resize(poses * stride);
  tips_.resize(poses);
  out->num_poses = poses;
  if (sub == 1) {  // every pose a stop: the locations the loop below finds, four at a time
    locate_stops(path, first_pose, poses, tips_.data());
  } else {
    for (int p = first_pose; p < end_pose; ++p) {
      const int k = (p + sub - 1) / sub, q = p - (k - 1) * sub;  // pose p lies q/sub of the way into portion k
      PathLocation& tip = tips_[p - first_pose];
      if (p == 0 || q == sub) {
        tip = locate_point(path, path.stops[k]);
      } else {
        const double from = path.arc[path.stops[k - 1]], to = path.arc[path.stops[k]];
        tip = locate_arc(path, from + (to - from) * q / sub);
      }
    }
  }
  int failed_pose = -1;
  unsettled_.resize(detail::unsettled_words(poses, n));
  const Status placed = detail::place_and_scan_motion(
      detail::PlacementKernel::Automatic, path, tips_.data(), poses, n, arm_.link_length, joints_.data(), arcs_.data(),
      segments_.data(), joint_place_test(limits), unsettled_.data(), scan, &failed_pose);
  if (placed != Status::Ok) {
    *out = failed(Outcome::error(placed, "pose " + str(first_pose + failed_pose) + ": the path behind the tip is shorter than the arm"));
    return false;
  }
  return true;
}

void PathEvaluator::measure_angles_and_containment(const GuidePath& path, const ContainmentLimits& limits,
                                                   const detail::BendScan& scan, PathEvaluation* out) {
  const int n = arm_.num_links, poses = out->num_poses;
  const size_t stride = static_cast<size_t>(n) + 1;
  const Vec3 rail = path.rail_direction;
  // The bends were scanned as |u - v|^2 = 2 (1 - cos theta) for unit u, v: monotone in theta and
  // free of cancellation near 0; the exact angle is taken once, for the worst joint.
  const double worst_bend = scan.worst_bend, deviation = scan.deviation;
  out->max_theta_step = scan.pose;
  out->max_theta_joint = scan.joint;
  min_base_arc_ = arcs_[0];
  max_tip_arc_ = arcs_[n];
  // The links the places do not settle, four at a time: the plainly contained floor crossings
  // (one per pose, mostly) settled together, the others measured. They come link by link within
  // each block of poses; a tie goes to the first link in (pose, link) order, as in a pose-major
  // scan with strict >.
  const auto keep = [](double excess, int p, int i, double* worst, int* step, int* link) {
    const bool first = p != *step ? p < *step : i < *link;
    if (excess > *worst || (excess == *worst && excess > 0.0 && first)) *worst = excess, *step = p, *link = i;
  };
  const auto record = [&](int p, int i) {
    const ContainmentExcess excess = link_containment_excess(limits, joints_[p * stride + i], joints_[p * stride + i + 1]);
    keep(excess.workspace, p, i, &out->workspace_violation, &out->workspace_step, &out->workspace_link);
    keep(excess.entrance, p, i, &out->entrance_violation, &out->entrance_step, &out->entrance_link);
  };
  int pending = 0, pending_pose[4], pending_link[4];
  const Vec3* from[4];
  const Vec3* to[4];
  const auto flush = [&] {
    const int settled = pending == 4 ? detail::plainly_contained_crossings4(limits, from, to) : 0;
    for (int k = 0; k < pending; ++k)
      if (!(settled >> k & 1)) record(pending_pose[k], pending_link[k]);
    pending = 0;
  };
  const uint64_t* unsettled = unsettled_.data();
  for (int block = 0; block * detail::kMaskPoses < poses; ++block)
    for (int i = 0; i < n; ++i)
      for (uint64_t todo = *unsettled++; todo != 0; todo &= todo - 1) {
        const int p = block * detail::kMaskPoses + __builtin_ctzll(todo);
        pending_pose[pending] = p, pending_link[pending] = i;
        from[pending] = &joints_[p * stride + i], to[pending] = &joints_[p * stride + i + 1];
        if (++pending == 4) flush();
      }
  flush();
  for (int p = 0; p < poses; ++p) {
    const double* arc = &arcs_[p * stride];
    out->max_base_s = std::max(out->max_base_s, arc[0] - path.rest_base_arc);
    min_base_arc_ = std::min(min_base_arc_, arc[0]);
    max_tip_arc_ = std::max(max_tip_arc_, arc[n]);
  }
  // Every chord of length l spanning arc length L lies within sqrt(L^2 - l^2) / 2 of the
  // polyline between its ends (see measure_clearance).
  max_chord_deviation_ = 0.5 * std::sqrt(std::max(0.0, deviation));
  worst_bend_ = worst_bend;
  const Vec3* joint = &joints_[out->max_theta_step * stride];
  const int i = out->max_theta_joint;
  const Vec3 incoming = i == 0 ? rail : Vec3(joint[i] - joint[i - 1]);
  out->max_theta = angle_between(incoming, joint[i + 1] - joint[i]);
  out->feed_excess = std::max(0.0, out->max_base_s - arm_.effective_feed_limit());
}

void PathEvaluator::finish(PathEvaluation* out) const { finish_evaluation(arm_, out); }

void finish_evaluation(const Manipulator& arm, PathEvaluation* out) {
  const double l = arm.link_length;
  out->feed_excess = std::max(0.0, out->max_base_s - arm.effective_feed_limit());
  out->feasible = out->status == Status::Ok && out->max_theta < arm.theta_max && out->min_clearance > 0.0 &&
                  out->workspace_violation == 0.0 && out->entrance_violation == 0.0 && out->feed_excess == 0.0 &&
                  out->approach_excess == 0.0;
  double violation = l * std::max(0.0, out->max_theta - arm.theta_max) + std::max(0.0, -out->min_clearance) +
                     out->workspace_violation + out->entrance_violation + out->feed_excess + l * out->approach_excess;
  if (!out->feasible && !(violation > 0.0)) violation = kBoundaryViolation * l;
  out->violation = out->feasible ? 0.0 : violation;
}

}  // namespace snakeplan
