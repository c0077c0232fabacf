#include "snakeplan/placement.hpp"

#include <algorithm>
#include <cmath>

#include "placement_step.hpp"

namespace snakeplan {

PathLocation locate_arc(const GuidePath& path, double s) noexcept {
  int j = 0;
  point_at_arc(path, s, &j);
  const double length = path.arc[j + 1] - path.arc[j];
  const double f = length > 0.0 ? std::clamp((s - path.arc[j]) / length, 0.0, 1.0) : 1.0;
  return {j, f};
}

Status place_arm(const GuidePath& path, const PathLocation& tip, int num_links,
                 double link_length, Vec3* joints, double* joint_arcs) noexcept {
  const double l2 = link_length * link_length;
  detail::PlacementCursor c{tip.segment, tip.fraction, point_of(path, tip), arc_of(path, tip)};
  joints[num_links] = c.next;
  if (joint_arcs) joint_arcs[num_links] = c.next_arc;
  for (int i = num_links - 1; i >= 0; --i) {
    detail::skip_to_window(path, detail::placement_window(c.next_arc, link_length), &c);
    if (!detail::solve_joint(path, l2, &c)) return Status::ErrorPathTooShort;
    joints[i] = c.next;
    if (joint_arcs) joint_arcs[i] = c.next_arc;
  }
  return Status::Ok;
}

}  // namespace snakeplan
