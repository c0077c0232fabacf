// Follow-the-leader placement of a whole motion: place_arm's arithmetic, scheduled for speed.
#include <algorithm>

#include "placement_step.hpp"
#include "snakeplan/placement.hpp"

namespace snakeplan {
namespace {
// Poses placed in lockstep. Each joint's placement is a chain of dependent square roots and
// divisions; independent poses interleaved keep the core busy while one chain waits.
constexpr int kLanes = 4;
}  // namespace

Status place_motion(const GuidePath& path, const PathLocation* tips, int poses, int num_links, double link_length,
                    Vec3* joints, double* joint_arcs, int* joint_segments, int* failed_pose) noexcept {
  const int n = num_links;
  const size_t stride = static_cast<size_t>(n) + 1;
  const double l2 = link_length * link_length;
  for (int p0 = 0; p0 < poses; p0 += kLanes) {
    const int lanes = std::min(kLanes, poses - p0);
    detail::PlacementCursor cursor[kLanes];
    bool placed[kLanes];
    for (int k = 0; k < lanes; ++k) {
      const PathLocation& tip = tips[p0 + k];
      cursor[k] = {tip.segment, tip.fraction, point_of(path, tip), arc_of(path, tip)};
      const size_t at = (p0 + k) * stride + n;
      joints[at] = cursor[k].next;
      joint_arcs[at] = cursor[k].next_arc;
      joint_segments[at] = tip.segment;
      placed[k] = true;
    }
    for (int i = n - 1; i >= 0; --i) {
      for (int k = 0; k < lanes; ++k) {
        if (!placed[k]) continue;
        const int p = p0 + k;
        detail::PlacementCursor& c = cursor[k];
        const double window = detail::placement_window(c.next_arc, link_length);
        if (p >= kLanes)
          detail::skip_to_window_from(path, window, joint_segments[(p - kLanes) * stride + i], &c);
        else
          detail::skip_to_window(path, window, &c);
        if (!detail::solve_joint(path, l2, &c)) {
          placed[k] = false;
          continue;
        }
        const size_t at = p * stride + i;
        joints[at] = c.next;
        joint_arcs[at] = c.next_arc;
        joint_segments[at] = c.segment;
      }
    }
    for (int k = 0; k < lanes; ++k)
      if (!placed[k]) {
        if (failed_pose) *failed_pose = p0 + k;
        return Status::ErrorPathTooShort;
      }
  }
  return Status::Ok;
}

}  // namespace snakeplan
