#pragma once
// The two steps of placing one joint behind the next (shared by place_arm and place_motion so the
// arithmetic is literally the same): skip the segments that cannot hold it, then solve the
// quadratic on the first segment (going backward) where it has a root.
#include <algorithm>
#include <cmath>

#include "snakeplan/guide_path.hpp"

namespace snakeplan::detail {

constexpr double kNodeTolerance = 1e-12;

/// Search state of one arm while its joints are placed from the tip back: the next joint's point
/// and arc, and the segment (at fraction <= limit) where the search for the joint behind it starts.
struct PlacementCursor {
  int segment = 0;
  double limit = 0.0;
  Vec3 next = Vec3::Zero();
  double next_arc = 0.0;
};

/// Arc position below which the joint behind `next_arc` lies: a chord is never longer than its
/// arc, so points less than one link length of arc behind it are closer than l.
inline double placement_window(double next_arc, double link_length) { return next_arc - link_length * (1.0 - 1e-9); }

/// Moves the cursor back to the last segment starting at or before the window (the segment
/// itself if it does; 0 if none does), resetting the limit if it moved. Linear scan.
inline void skip_to_window(const GuidePath& path, double window, PlacementCursor* c) {
  while (c->segment > 0 && path.arc[c->segment] > window) {
    --c->segment;
    c->limit = 1.0;
  }
}

/// The same result as skip_to_window, searched from `hint` (any segment; a good guess is where
/// this joint was in a nearby pose): arc is nondecreasing, so the segments starting at or before
/// the window are a prefix and the answer is min(segment, last of that prefix), or 0.
inline void skip_to_window_from(const GuidePath& path, double window, int hint, PlacementCursor* c) {
  if (c->segment <= 0 || !(path.arc[c->segment] > window)) return;
  int h = std::clamp(hint, 0, c->segment - 1);
  if (path.arc[h] <= window) {
    while (h + 1 < c->segment && path.arc[h + 1] <= window) ++h;
  } else {
    while (h > 0 && path.arc[h] > window) --h;
  }
  c->segment = h;
  c->limit = 1.0;
}

/// Nearest point behind the cursor's `next` at distance l: the smaller root of
/// |a + f w - next|^2 = l^2 on the cursor's segment (f <= limit), else on the segments before
/// it. On success the cursor holds the new joint; false if the polyline ran out.
inline bool solve_joint(const GuidePath& path, double l2, PlacementCursor* c) {
  for (int j = c->segment; j >= 0; --j) {
    const double limit = j == c->segment ? c->limit : 1.0;
    const Vec3& a = path.points[j];
    const Vec3 w = path.points[j + 1] - a;
    const double ww = w.squaredNorm();
    if (!(ww > 0.0)) continue;
    const Vec3 d = a - c->next;
    const double half_b = w.dot(d), cc = d.squaredNorm() - l2;
    const double disc = half_b * half_b - ww * cc;
    if (!(disc >= 0.0)) continue;
    // Stable smaller root: (-b - sqrt(disc)) / a written to avoid cancellation.
    const double root_disc = std::sqrt(disc);
    const double denom = -half_b + root_disc;
    double f = (half_b <= 0.0) ? (denom > 0.0 ? cc / denom : 0.0) : (-half_b - root_disc) / ww;
    // A crossing exactly at a polyline node may round to either side of it.
    if (f >= -kNodeTolerance && f <= limit + kNodeTolerance) {
      f = std::clamp(f, 0.0, limit);
      c->next = a + f * w;
      c->next_arc = path.arc[j] + f * (path.arc[j + 1] - path.arc[j]);
      c->segment = j;
      c->limit = f;
      return true;
    }
  }
  c->segment = -1;
  return false;
}

}  // namespace snakeplan::detail
