// Follow-the-leader placement of a whole motion: place_arm's arithmetic, scheduled for speed.
#include <algorithm>

#include "placement_motion_kernels.hpp"
#include "placement_step.hpp"
#include "snakeplan/placement.hpp"

namespace snakeplan {
namespace {
// Poses placed in lockstep. Each joint's placement is a chain of dependent square roots and
// divisions; independent poses interleaved keep the core busy while one chain waits.
constexpr int kLanes = detail::kMotionLanes;

// One lane's search state, kept in registers: the next joint, its arc, and where the search for
// the joint behind it starts (segment, at fraction <= limit).
struct Lane {
  Vec3 next;
  double next_arc;
  int segment;
  double limit;
};

// The first try of solve_joint (its loop body for j = segment), inlined: nearly every joint's
// root lies on the segment the window search lands on. The arithmetic is solve_joint's,
// expression for expression, so the result is bit for bit the same.
inline bool solve_on_segment(const GuidePath& path, double l2, Lane* c) {
  const int j = c->segment;
  const Vec3& a = path.points[j];
  const Vec3 w = path.points[j + 1] - a;
  const double ww = w.squaredNorm();
  if (!(ww > 0.0)) return false;
  const Vec3 d = a - c->next;
  const double half_b = w.dot(d), cc = d.squaredNorm() - l2;
  const double disc = half_b * half_b - ww * cc;
  if (!(disc >= 0.0)) return false;
  const double root_disc = std::sqrt(disc);
  const double denom = -half_b + root_disc;
  double f = (half_b <= 0.0) ? (denom > 0.0 ? cc / denom : 0.0) : (-half_b - root_disc) / ww;
  if (!(f >= -detail::kNodeTolerance && f <= c->limit + detail::kNodeTolerance)) return false;
  f = std::clamp(f, 0.0, c->limit);
  c->next = a + f * w;
  c->next_arc = path.arc[j] + f * (path.arc[j + 1] - path.arc[j]);
  c->limit = f;
  return true;
}

// solve_joint from the segment after a failed first try (its loop continued at j = segment - 1).
inline bool solve_behind(const GuidePath& path, double l2, Lane* c) {
  if (c->segment == 0) return false;
  detail::PlacementCursor cursor{c->segment - 1, 1.0, c->next, c->next_arc};
  if (!detail::solve_joint(path, l2, &cursor)) return false;
  *c = {cursor.next, cursor.next_arc, cursor.segment, cursor.limit};
  return true;
}

// Poses [p0, p0 + lanes) in lockstep; returns the first lane that ran out of polyline (lanes if
// none did). Each joint's search starts from the segment that joint held kMotionLanes poses earlier.
int place_group_scalar(const GuidePath& path, const PathLocation* tips, int p0, int lanes, int n, double link_length,
                       Vec3* joints, double* joint_arcs, int* joint_segments) noexcept {
  const size_t stride = static_cast<size_t>(n) + 1;
  const double l2 = link_length * link_length;
  const double* arc = path.arc.data();
  Lane lane[kLanes];
  int failed = lanes;  // first lane that ran out of polyline
  for (int k = 0; k < lanes; ++k) {
    const PathLocation& tip = tips[p0 + k];
    lane[k] = {point_of(path, tip), arc_of(path, tip), tip.segment, tip.fraction};
    const size_t at = (p0 + k) * stride + n;
    joints[at] = lane[k].next;
    joint_arcs[at] = lane[k].next_arc;
    joint_segments[at] = tip.segment;
  }
  for (int i = n - 1; i >= 0; --i) {
    for (int k = 0; k < lanes && k < failed; ++k) {
      const int p = p0 + k;
      Lane& c = lane[k];
      // skip_to_window(_from): the last segment starting at or before the window, at most the
      // current one (keeping its limit only if it does not move).
      const double window = detail::placement_window(c.next_arc, link_length);
      if (c.segment > 0 && arc[c.segment] > window) {
        int h = c.segment - 1;
        if (p >= kLanes) h = std::clamp(joint_segments[(p - kLanes) * stride + i], 0, c.segment - 1);
        if (arc[h] <= window) {
          while (h + 1 < c.segment && arc[h + 1] <= window) ++h;
        } else {
          while (h > 0 && arc[h] > window) --h;
        }
        c.segment = h;
        c.limit = 1.0;
      }
      if (!solve_on_segment(path, l2, &c) && !solve_behind(path, l2, &c)) {
        failed = k;
        break;
      }
      const size_t at = p * stride + i;
      joints[at] = c.next;
      joint_arcs[at] = c.next_arc;
      joint_segments[at] = c.segment;
    }
  }
  return failed;
}

}  // namespace

namespace detail {

Status place_motion_with(PlacementKernel kernel, const GuidePath& path, const PathLocation* tips, int poses, int num_links,
                         double link_length, Vec3* joints, double* joint_arcs, int* joint_segments,
                         int* failed_pose) noexcept {
  if (kernel != PlacementKernel::Scalar && avx2_placement_available() &&
      place_motion_avx2(path, tips, poses, num_links, link_length, joints, joint_arcs, joint_segments))
    return Status::Ok;
  for (int p0 = 0; p0 < poses; p0 += kLanes) {
    const int lanes = std::min(kLanes, poses - p0);
    const int failed = place_group_scalar(path, tips, p0, lanes, num_links, link_length, joints, joint_arcs, joint_segments);
    if (failed < lanes) {
      if (failed_pose) *failed_pose = p0 + failed;
      return Status::ErrorPathTooShort;
    }
  }
  return Status::Ok;
}

Status place_and_scan_motion(PlacementKernel kernel, const GuidePath& path, const PathLocation* tips, int poses,
                             int num_links, double link_length, Vec3* joints, double* joint_arcs, int* joint_segments,
                             const JointPlaceTest& test, uint64_t* unsettled, BendScan* out,
                             int* failed_pose) noexcept {
  *out = BendScan{};
  if (kernel != PlacementKernel::Scalar && avx2_placement_available()) {
    if (place_and_scan_motion_avx2(path, tips, poses, num_links, link_length, joints, joint_arcs, joint_segments, test,
                                   unsettled, out))
      return Status::Ok;
    *out = BendScan{};
  }
  const Status placed = place_motion_with(PlacementKernel::Scalar, path, tips, poses, num_links, link_length, joints,
                                          joint_arcs, joint_segments, failed_pose);
  if (placed != Status::Ok) return placed;
  *out = scan_joints(joints, joint_arcs, poses, num_links, link_length, path.rail_direction, test, unsettled);
  return Status::Ok;
}

}  // namespace detail

Status place_motion(const GuidePath& path, const PathLocation* tips, int poses, int num_links, double link_length,
                    Vec3* joints, double* joint_arcs, int* joint_segments, int* failed_pose) noexcept {
  return detail::place_motion_with(detail::PlacementKernel::Automatic, path, tips, poses, num_links, link_length, joints,
                                   joint_arcs, joint_segments, failed_pose);
}

}  // namespace snakeplan
