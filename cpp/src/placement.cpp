#include "snakeplan/placement.hpp"

#include <algorithm>
#include <cmath>

namespace snakeplan {
namespace {
constexpr double kNodeTolerance = 1e-12;
}  // namespace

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
  int j = tip.segment;
  double limit = tip.fraction;  // the next joint lies on segment j at fraction <= limit
  Vec3 next = point_of(path, tip);
  double next_arc = arc_of(path, tip);
  joints[num_links] = next;
  if (joint_arcs) joint_arcs[num_links] = next_arc;

  for (int i = num_links - 1; i >= 0; --i) {
    // A chord is never longer than its arc: polyline points less than one link length of arc
    // behind `next` are closer than l to it and cannot hold the joint. Skip their segments.
    const double window = next_arc - link_length * (1.0 - 1e-9);
    while (j > 0 && path.arc[j] > window) {
      --j;
      limit = 1.0;
    }
    // Nearest point behind `next` at distance l: the smaller root of |a + f w - next|^2 = l^2
    // on segment j (restricted to f <= limit), else on the segments before it.
    bool found = false;
    while (j >= 0) {
      const Vec3& a = path.points[j];
      const Vec3 w = path.points[j + 1] - a;
      const double ww = w.squaredNorm();
      if (ww > 0.0) {
        const Vec3 d = a - next;
        const double half_b = w.dot(d), c = d.squaredNorm() - l2;
        const double disc = half_b * half_b - ww * c;
        if (disc >= 0.0) {
          // Stable smaller root: (-b - sqrt(disc)) / a written to avoid cancellation.
          const double root_disc = std::sqrt(disc);
          const double denom = -half_b + root_disc;
          double f = (half_b <= 0.0) ? (denom > 0.0 ? c / denom : 0.0) : (-half_b - root_disc) / ww;
          // A crossing exactly at a polyline node may round to either side of it.
          if (f >= -kNodeTolerance && f <= limit + kNodeTolerance) {
            f = std::clamp(f, 0.0, limit);
            next = a + f * w;
            joints[i] = next;
            next_arc = path.arc[j] + f * (path.arc[j + 1] - path.arc[j]);
            if (joint_arcs) joint_arcs[i] = next_arc;
            limit = f;
            found = true;
            break;
          }
        }
      }
      --j;
      limit = 1.0;
    }
    if (!found) return Status::ErrorPathTooShort;
  }
  return Status::Ok;
}

}  // namespace snakeplan
