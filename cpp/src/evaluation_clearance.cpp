// Smallest link-obstacle clearance over the whole motion, exact, with conservative pruning.
//
// Why the pruning is exact. In follow-the-leader every link at every pose is a chord A-B of the
// one guide polyline, |AB| = l, whose ends sit at arc positions s0 < s1, L = s1 - s0 >= l.
// (1) Every point P of the chord is within delta = sqrt(L^2 - l^2) / 2 of the polyline piece
//     between s0 and s1: the plane through P normal to AB separates A from B, so the piece
//     crosses it at some X with |XA| + |XB| <= L; with rho = |XP| and P at a, b = l - a along
//     AB, |XA| + |XB| = sqrt(a^2 + rho^2) + sqrt(b^2 + rho^2) >= 2 sqrt(l^2 / 4 + rho^2)
//     (convexity), hence rho <= delta. delta_max is the largest delta over the motion.
// (2) A pass with a slack s uses the reach r = inflation + delta_max + s. For each polyline
//     segment j the broadphase returns (a superset of) the obstacles whose AABB meets segment j's
//     AABB grown by r, kept if dist(segment j, bounding-sphere centre) - bounding radius <= r.
//     Every obstacle NOT kept for segment j is farther than r from every point of segment j.
//     The broadphase (CollisionWorld::overlapping_boxes_each, all chunks of segments in one call)
//     is a flat scan of the obstacles' FCL boxes in small worlds and FCL's tree in large ones: the
//     same closed overlap test on the same boxes, so the same set either way, and the same pairs
//     as one overlapping_boxes call per chunk (tests: FlatBroadphaseScanFindsTheTreesSet,
//     BroadphaseForManyQueriesGivesTheOneByOnePairs).
// (3) Each obstacle's kept segments form arc intervals; a link is checked against an obstacle
//     when its arc span [s0, s1] meets one of them (closed intervals). A link not checked has
//     its whole polyline piece in segments not kept, so by (1) and (2) its axis is farther than
//     r - delta_max = inflation + s from the obstacle: its clearance exceeds s.
// (4) Hence if the smallest checked clearance m satisfies m <= s, m is the global minimum. If
//     m > s, one more pass with s = m checks every pair with clearance <= m and is exact; if
//     nothing was checked the slack grows until a pair is found or the reach covers the scene.
//     A later pass starts from that m: it measures only pairs that could lower it.
// (7) Meshes, many links at once: by (1) every point of link (p, i) is within delta of the
//     polyline segments its joints lie on and between them, and the signed distance is
//     1-Lipschitz, so the link's axis has a signed distance >= min over those segments of a lower
//     bound on the segment, minus delta (delta from the link's own span, the arcs' rounding
//     added). A polyline segment is shared by the links of most poses: its bound is computed once
//     per evaluation (cheap: the box and the distance field; exact: the triangle tree). When that
//     bound exceeds the inflation the capsule is apart from the surface, its clearance is the
//     axis distance minus the inflation, so a link whose bound is >= max(best so far, 0) cannot
//     lower the minimum and is not measured. (Not below 0: an overlapping capsule's EPA depth is
//     no such bound.)
// (8) What only changes the cost, never a value: the order the broadphase lists an obstacle in
//     (the intervals are sorted by bound, ties by obstacle and arc, so their order and which of
//     them run at an equal bound never depend on it); which links are measured first (per mesh the
//     kSeedsPerMesh links of smallest cheap bound, in every pass); whether a segment's exact
//     search runs (skipped when the field's interpolated estimate of its distance is already
//     below the target: the links it would settle are measured instead); the cheap bound of a link
//     kept from the seeds' scan (segment bounds only rise, so it stays a lower bound); a mesh link
//     settled by its bound in one pass is neither scanned nor asked in a later one (its bound only
//     rises and the best so far only falls, so it would be settled again; it is no seed either, a
//     seed's bound being below the best so far). Ties: a mesh
//     link is asked below the best so far plus 1e-9 (1 + |best| + inflation), far above the rounding
//     of the proofs that answer "not below" (those answers are then above the best), so every link
//     at the best is measured exactly, and equal clearances name the first link in (obstacle,
//     pose, link) order, as the brute force does.
// (9) Spheres, what only changes the cost: all links of an interval are measured (and counted in
//     clearance_checks) four at a time with segment_point_distance's bits (sphere_link_distance.hpp),
//     and only the first of smallest clearance among them is passed to record: record keeps the
//     smallest value and, on equal values, the first in (obstacle, pose, link) order, and the
//     interval's links come in increasing (pose, link) order of one obstacle, so none of the
//     others could have changed the result, the best so far or a tie's winner.
#include <algorithm>
#include <cmath>
#include <tuple>

#include "snakeplan/distance.hpp"
#include "snakeplan/evaluation.hpp"
#include "snakeplan/placement.hpp"
#include "sphere_link_distance.hpp"

namespace snakeplan {
namespace {

// The first pass looks this far (in link radii) beyond the envelopes: most evaluated paths
// either touch an envelope or pass within this of one, so one pass usually suffices.
constexpr double kInitialSlackInLinkRadii = 0.25;

// Links per mesh measured first (those of smallest cheap bound, see (6)): the nearest of them
// usually gives a best-so-far close to the minimum, which then settles most other links by bound.
constexpr int kSeedsPerMesh = 4;

// Calls f(pose, link, that pose's joints) for every link whose arc span [arc[i], arc[i + 1]] meets
// [lo, hi], poses in order, links base first (arcs and joints: poses x (n + 1), pose-major; the
// arcs increase along each pose).
template <class F>
void for_each_link_meeting(const double* arcs, const Vec3* joints, int poses, int n, double lo, double hi, F&& f) {
  const size_t stride = static_cast<size_t>(n) + 1;
  int first = 0;  // from the previous pose's: consecutive poses move little along the path
  for (int p = 0; p < poses; ++p) {
    const double* arc = &arcs[p * stride];
    if (arc[n] < lo || arc[0] > hi) continue;
    const Vec3* joint = &joints[p * stride];
    // The first link whose tip arc is >= lo (std::lower_bound over arc[1..n]): after the two
    // walks first == 0 or arc[first] < lo, and first == n or arc[first + 1] >= lo.
    while (first > 0 && !(arc[first] < lo)) --first;
    while (first < n && arc[first + 1] < lo) ++first;
    if (arc[n] <= hi) {
      for (int i = first; i < n; ++i) f(p, i, joint);
    } else {  // some arc[i] > hi with i <= n stops the loop
      for (int i = first; arc[i] <= hi; ++i) f(p, i, joint);
    }
  }
}

}  // namespace

void PathEvaluator::measure_clearance(const GuidePath& path, PathEvaluation* out) {
  if (world_->num_obstacles() == 0) return;
  if (num_meshes_ > 0) {
    const int segments = static_cast<int>(path.points.size()) - 1;
    segment_bounds_.assign(static_cast<size_t>(num_meshes_) * segments, SegmentBound{0.0, 0.0, 0.0, 0});
    measured_.assign(static_cast<size_t>(num_meshes_) * out->num_poses * arm_.num_links, 0);
    link_bounds_.resize(measured_.size());
    // Not yet sampled (NaN): a polyline point's field values, shared by its two segments.
    point_samples_.assign(static_cast<size_t>(num_meshes_) * path.points.size(),
                          CollisionWorld::MeshFieldSample{std::numeric_limits<double>::quiet_NaN(), 0.0});
    // Far above the rounding of the cumulative arcs (a link's span is a difference of two).
    arc_tolerance_ = 1e-9 * (1.0 + path.arc.back());
  }
  double slack = kInitialSlackInLinkRadii * world_->link_radius();
  double found = std::numeric_limits<double>::infinity();
  for (int pass = 0;; ++pass) {
    found = clearance_pass(path, slack, found, out);
    if (found <= slack) return;
    if (std::isfinite(found)) {
      slack = found;  // the next pass is exact
      continue;
    }
    // Nothing within reach: is the whole scene already covered? (The distance beyond which a
    // pass has certainly examined every obstacle at every link.)
    Vec3 lo = path.points.front(), hi = lo;
    for (const Vec3& p : path.points) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
    double scene = 0.0;
    for (int o = 0; o < world_->num_obstacles(); ++o) {
      const BoundingSphere& b = world_->bound(o);
      scene = std::max(scene, (b.center - lo.cwiseMax(b.center.cwiseMin(hi))).norm() + b.radius);
    }
    if (slack > scene + (hi - lo).norm()) return;
    slack = std::max(8.0 * slack, scene);
  }
}

void PathEvaluator::fill_segment_bound(const GuidePath& path, int obstacle, int segment) {
  // Segment j's cheap bound (mesh_clearance_lower_bound and an estimate, see
  // CollisionWorld::mesh_segment_cheap_bounds: the field sampled once per polyline point, if at all).
  const int slot = mesh_slot_[obstacle];
  SegmentBound& bound = segment_bounds_[static_cast<size_t>(slot) * (path.points.size() - 1) + segment];
  CollisionWorld::MeshFieldSample* samples = &point_samples_[static_cast<size_t>(slot) * path.points.size()];
  double lower = 0.0;
  world_->mesh_segment_cheap_bounds(path.points[segment], path.points[segment + 1], obstacle, &samples[segment],
                                    &samples[segment + 1], &lower, &bound.estimate);
  bound.value = lower + world_->inflation();
  bound.level = 1;
}

inline PathEvaluator::LinkPiece PathEvaluator::link_piece(int pose, int link, int segments) const {
  const size_t stride = static_cast<size_t>(arm_.num_links) + 1, at = pose * stride + link;
  const double span = arcs_[at + 1] - arcs_[at] + arc_tolerance_;
  const double delta = 0.5 * std::sqrt(std::max(0.0, span * span - (joints_[at + 1] - joints_[at]).squaredNorm()));
  return {delta, std::clamp(std::min(segments_[at], segments_[at + 1]), 0, segments - 1),
          std::clamp(std::max(segments_[at], segments_[at + 1]), 0, segments - 1)};
}

double PathEvaluator::mesh_link_bound(const GuidePath& path, int obstacle, int pose, int link, double need) {
  const int segments = static_cast<int>(path.points.size()) - 1;
  const auto [delta, first, last] = link_piece(pose, link, segments);
  const double inflation = world_->inflation();
  const double target = need + inflation + delta;  // every segment at least this settles the link
  SegmentBound* bounds = &segment_bounds_[static_cast<size_t>(mesh_slot_[obstacle]) * segments];
  double least = std::numeric_limits<double>::infinity();
  for (int j = first; j <= last; ++j) {
    SegmentBound& bound = bounds[j];  // at least the cheap bound
    if (bound.level == 0) fill_segment_bound(path, obstacle, j);
    // The exact bound, when the cheap one does not settle it (or an earlier exact search stopped
    // at a cutoff below this target). The cutoff covers the targets of the later links (the best
    // so far only decreases; delta is at most about the largest over the motion).
    // Not when the field's estimate of the exact value is already below the target (the search
    // could not settle the link: it is measured instead).
    if (bound.value < target && bound.estimate >= target && (bound.level == 1 || bound.value >= bound.cutoff)) {
      bound.cutoff = target + std::max(0.0, max_chord_deviation_ - delta) + arc_tolerance_;
      bound.value = std::max(bound.value, world_->mesh_segment_lower_bound(path.points[j], path.points[j + 1], obstacle, bound.cutoff));
      bound.level = 2;
    }
    least = std::min(least, bound.value);
    if (least < target) break;  // not settled: the caller measures it
  }
  return least - delta - inflation;
}

double PathEvaluator::clearance_pass(const GuidePath& path, double slack, double found, PathEvaluation* out) {
  const int n = arm_.num_links, poses = out->num_poses;
  const size_t stride = static_cast<size_t>(n) + 1;
  const double inflation = world_->inflation();
  const double reach = inflation + max_chord_deviation_ + slack;
  const std::vector<Obstacle>& obstacles = world_->obstacles();

  // (2) + (3): arc intervals of the polyline near each obstacle. One broadphase query per chunk
  // of consecutive segments (the chunk's AABB grown by the reach contains every segment's), all
  // chunks at once, then the exact segment test per candidate; an obstacle's chunks, and so its
  // segments, arrive in increasing order.
  const int first_segment = locate_arc(path, min_base_arc_).segment;
  const int last_segment = locate_arc(path, max_tip_arc_).segment;
  const double chunk_length = std::max(reach, arm_.link_length);
  // At most one chunk per segment (sized once, written in place).
  const size_t most = static_cast<size_t>(std::max(0, last_segment - first_segment + 1));
  if (chunk_begin_.size() < most + 1) {
    chunk_begin_.resize(most + 1);
    chunk_lo_.resize(most);
    chunk_hi_.resize(most);
  }
  int chunks = 0;
  for (int begin = first_segment; begin <= last_segment;) {
    int end = begin + 1;  // segments [begin, end)
    while (end <= last_segment && path.arc[end + 1] - path.arc[begin] <= chunk_length) ++end;
    Vec3 lo = path.points[begin], hi = lo;
    for (int k = begin + 1; k <= end; ++k) {
      lo = lo.cwiseMin(path.points[k]);
      hi = hi.cwiseMax(path.points[k]);
    }
    chunk_begin_[chunks] = begin;
    chunk_lo_[chunks] = lo.array() - reach;
    chunk_hi_[chunks] = hi.array() + reach;
    ++chunks;
    begin = end;
  }
  chunk_begin_[chunks] = last_segment + 1;
  near_.clear();
  world_->overlapping_boxes_each(chunk_lo_.data(), chunk_hi_.data(), chunks, &near_, &candidates_);
  intervals_.clear();
  for (const auto& [o, chunk] : near_) {
    const BoundingSphere& bound = world_->bound(o);
    for (int j = chunk_begin_[chunk]; j < chunk_begin_[chunk + 1]; ++j) {
      const double gap = segment_point_distance(path.points[j], path.points[j + 1], bound.center) - bound.radius;
      if (gap > reach) continue;
      const int open = last_interval_[o];
      if (open >= 0 && last_segment_[o] == j - 1) {
        intervals_[open].arc_hi = path.arc[j + 1];
        intervals_[open].lower_bound = std::min(intervals_[open].lower_bound, gap);
      } else {
        last_interval_[o] = static_cast<int>(intervals_.size());
        intervals_.push_back({o, path.arc[j], path.arc[j + 1], gap});
      }
      last_segment_[o] = j;
    }
  }
  // (5) Nearest first: an interval's lower bound is min over its segments of dist(segment,
  // bounding centre) - bounding radius - delta_max - inflation; by (1) and the 1-Lipschitz signed
  // distance every link checked for it has at least that clearance or more than the slack. Once
  // the bound reaches the smallest clearance found, no remaining interval can lower it. (Mesh
  // penetration depths come from FCL's EPA and are not bounded this way: meshes always run.)
  for (Interval& interval : intervals_) {
    last_interval_[interval.obstacle] = -1;
    interval.lower_bound = obstacles[interval.obstacle].type == ObstacleType::Mesh
                               ? -std::numeric_limits<double>::infinity()
                               : interval.lower_bound - max_chord_deviation_ - inflation;
  }
  // Ties by obstacle and arcs: the order, and so which intervals at the same bound run, never
  // depends on the order the broadphase found the obstacles in.
  std::sort(intervals_.begin(), intervals_.end(), [](const Interval& a, const Interval& b) {
    return std::tie(a.lower_bound, a.obstacle, a.arc_lo, a.arc_hi) <
           std::tie(b.lower_bound, b.obstacle, b.arc_lo, b.arc_hi);
  });

  // (6) Meshes, in the first pass: for each mesh, the link with the smallest cheap bound (7) is
  // measured first, so that every other link is settled by its bound or asked only whether it
  // clears its mesh below the best clearance so far (mostly answered by the distance field). Only
  // the order changes: the minimum is the same value (ties may name another link of equal
  // clearance). A later pass starts from the best so far.
  // Equal clearances name the first link in (obstacle, pose, link) order, as the brute force does
  // (a mesh link is measured exactly at the best so far too: its threshold is above it by far more
  // than the rounding of the proofs that answer "not below the threshold", so a value returned for
  // such a link is never taken for a tie).
  const auto record = [&](double clearance, int pose, int link, int obstacle) {
    if (clearance < found) found = clearance;
    const auto first = [&] {
      const int best = world_->index_of_id(out->clearance_obstacle_id);
      return obstacle != best ? obstacle < best
                              : (pose != out->clearance_step ? pose < out->clearance_step : link < out->clearance_link);
    };
    if (clearance < out->min_clearance || (clearance == out->min_clearance && std::isfinite(clearance) && first())) {
      out->min_clearance = clearance;
      out->clearance_step = pose;
      out->clearance_link = link;
      out->clearance_obstacle_id = obstacles[obstacle].id;
    }
  };
  const auto above = [&] { return found + 1e-9 * (1.0 + std::abs(found) + inflation); };
  // Whether mesh pair (obstacle, pose, link) was measured in this evaluation (and mark it so):
  // once measured its clearance is >= the best so far, so it is never measured again.
  const auto measured = [&](int obstacle, int pose, int link) {
    unsigned char& m = measured_[(static_cast<size_t>(mesh_slot_[obstacle]) * poses + pose) * n + link];
    const bool was = m != 0;
    m = 1;
    return was;
  };
  // Per mesh the kSeedsPerMesh links of smallest cheap bound not yet measured and below the best
  // so far (each mesh's list sorted by bound).
  seeds_.assign(static_cast<size_t>(num_meshes_) * kSeedsPerMesh, Seed{-1, -1, -1, found});
  for (const Interval& interval : intervals_) {
    if (obstacles[interval.obstacle].type != ObstacleType::Mesh) continue;
    const int slot = mesh_slot_[interval.obstacle];
    Seed* seed = &seeds_[static_cast<size_t>(slot) * kSeedsPerMesh];
    const unsigned char* done = &measured_[static_cast<size_t>(slot) * poses * n];
    const int segments = static_cast<int>(path.points.size()) - 1;
    const SegmentBound* bounds = &segment_bounds_[static_cast<size_t>(slot) * segments];
    for_each_link_meeting(arcs_.data(), joints_.data(), poses, n, interval.arc_lo, interval.arc_hi,
                          [&](int p, int i, const Vec3*) {
                            if (done[p * n + i] != 0) return;
                            // The least known bound over the link's piece minus its delta (7), as
                            // mesh_link_bound has it but with no target: no exact search, no early stop.
                            const auto [delta, first, last] = link_piece(p, i, segments);
                            double least = std::numeric_limits<double>::infinity();
                            for (int j = first; j <= last; ++j) {
                              if (bounds[j].level == 0) fill_segment_bound(path, interval.obstacle, j);
                              least = std::min(least, bounds[j].value);
                            }
                            const double bound = least - delta - inflation;
                            link_bounds_[(static_cast<size_t>(slot) * poses + p) * n + i] = bound;
                            if (!(bound < seed[kSeedsPerMesh - 1].bound)) return;
                            int k = kSeedsPerMesh - 1;
                            for (; k > 0 && bound < seed[k - 1].bound; --k) seed[k] = seed[k - 1];
                            seed[k] = Seed{interval.obstacle, p, i, bound};
                          });
  }
  // Smallest bound first over all meshes (ties by mesh and rank, so the order is fixed).
  std::sort(seeds_.begin(), seeds_.end(), [](const Seed& a, const Seed& b) { return a.bound < b.bound; });
  for (const Seed& seed : seeds_) {
    // (A bound at or above the best so far settles it, see (7).)
    if (seed.pose < 0 || seed.bound > std::max(found, 0.0) || measured(seed.obstacle, seed.pose, seed.link)) continue;
    const Vec3* joint = &joints_[seed.pose * stride];
    // Asked first below a guess a little above its bound (the field and the tree's cutoff then
    // apply), exactly when it is not below the guess; either way the value recorded is exact
    // (or, once a seed was measured, at least the best so far: it cannot lower the minimum).
    const double guess = std::max(seed.bound, 0.0) + inflation + 2.0 * max_chord_deviation_;
    double clearance = world_->link_clearance_below(joint[seed.link], joint[seed.link + 1], seed.obstacle, std::min(guess, above()));
    if (!(clearance < std::min(guess, above())) && guess < above())
      clearance = world_->link_clearance_below(joint[seed.link], joint[seed.link + 1], seed.obstacle, above());
    ++out->clearance_checks;
    record(clearance, seed.pose, seed.link, seed.obstacle);
  }

  // Exact clearance of every link whose arc span meets an interval of the obstacle.
  for (const Interval& interval : intervals_) {
    if (interval.lower_bound >= found) break;
    const Obstacle& obstacle = obstacles[interval.obstacle];
    if (obstacle.type == ObstacleType::Sphere) {
      // Only the first link of smallest clearance is recorded: record keeps the smallest clearance
      // and, among equal ones, the first in (obstacle, pose, link) order, and within one interval
      // later links come later in that order, so the others could change nothing (NaN: record
      // ignores it). detail::nearest_link: segment_point_distance's very bits, four at a time.
      if (sphere_links_.size() < static_cast<size_t>(poses) * n) sphere_links_.resize(static_cast<size_t>(poses) * n);
      int* const links = sphere_links_.data();
      int* write = links;
      for_each_link_meeting(arcs_.data(), joints_.data(), poses, n, interval.arc_lo, interval.arc_hi,
                            [&](int p, int i, const Vec3*) { *write++ = p * static_cast<int>(stride) + i; });
      const int count = static_cast<int>(write - links);
      const detail::NearestLink nearest = detail::nearest_link(joints_.data()->data(), links, count, obstacle.center.data(),
                                                               obstacle.radius, inflation);
      if (nearest.index >= 0) {
        const int at = links[nearest.index];
        record(nearest.clearance, at / static_cast<int>(stride), at % static_cast<int>(stride), interval.obstacle);
      }
      out->clearance_checks += count;
      continue;
    }
    const bool mesh = obstacle.type == ObstacleType::Mesh;
    for_each_link_meeting(arcs_.data(), joints_.data(), poses, n, interval.arc_lo, interval.arc_hi,
                          [&](int p, int i, const Vec3* joint) {
      double clearance;
      if (mesh) {
        // (7): settled by the bound of its polyline piece, else measured only as far as it
        // matters: at or below the best clearance so far it is exact (ties name the first link,
        // see record); above it (which cannot change the minimum) the distance field or the
        // triangle tree stops early. (Capping this at the pass's slack as well reported a wrong minimum:
        // random_invariants --seed 1 --only 2063.)
        const size_t at = (static_cast<size_t>(mesh_slot_[interval.obstacle]) * poses + p) * n + i;
        if (measured_[at] != 0) return;  // measured, or settled by its bound in this or an earlier pass
        // The cheap bound from the seeds' scan first (segment bounds only ever rise since). A link
        // so settled stays settled in later passes (its bound only rises, the best so far only
        // falls): marked, it is neither scanned nor asked again.
        if (std::isfinite(found)) {
          const double need = std::max(found, 0.0);
          if (link_bounds_[at] > need || mesh_link_bound(path, interval.obstacle, p, i, need) > need) {
            measured_[at] = 2;
            return;
          }
        }
        measured_[at] = 1;
        clearance = world_->link_clearance_below(joint[i], joint[i + 1], interval.obstacle, above());
      } else {
        clearance = world_->link_clearance(joint[i], joint[i + 1], interval.obstacle);
      }
      ++out->clearance_checks;
      record(clearance, p, i, interval.obstacle);
                          });
  }
  return found;
}

void PathEvaluator::measure_clearance_brute_force(PathEvaluation* out) const {
  const int n = arm_.num_links, poses = out->num_poses;
  const size_t stride = static_cast<size_t>(n) + 1;
  for (int o = 0; o < world_->num_obstacles(); ++o)
    for (int p = 0; p < poses; ++p)
      for (int i = 0; i < n; ++i) {
        const double clearance = world_->link_clearance(joints_[p * stride + i], joints_[p * stride + i + 1], o);
        ++out->clearance_checks;
        if (clearance < out->min_clearance) {
          out->min_clearance = clearance;
          out->clearance_step = p;
          out->clearance_link = i;
          out->clearance_obstacle_id = world_->obstacles()[o].id;
        }
      }
}

}  // namespace snakeplan
