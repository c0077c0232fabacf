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

PathLocation locate_point(const GuidePath& /*path*/, int index) noexcept {
  if (index <= 0) return {0, 0.0};
  return {index - 1, 1.0};
}

double arc_of(const GuidePath& path, const PathLocation& where) noexcept {
  const int j = where.segment;
  return path.arc[j] + where.fraction * (path.arc[j + 1] - path.arc[j]);
}

Vec3 point_of(const GuidePath& path, const PathLocation& where) noexcept {
  const Vec3& a = path.points[where.segment];
  return a + where.fraction * (path.points[where.segment + 1] - a);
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
