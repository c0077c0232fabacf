#pragma once
// Follow-the-leader placement (Sec. 3.2, Eq. 3-5): with the tip on the guide polyline, each
// previous joint is the nearest point behind the next one, along the polyline, at exactly one
// link length. One backward scan: O(n + segments spanned) per pose, no allocation.
#include "snakeplan/guide_path.hpp"

namespace snakeplan {

/// A point of the polyline: on segment `segment` (points[segment] -> points[segment + 1]) at
/// `fraction` in [0, 1].
struct PathLocation {
  int segment = 0;
  double fraction = 0.0;
};

/// Location of arc position s (clamped to the path).
PathLocation locate_arc(const GuidePath& path, double s) noexcept;
/// Location of guide point `index` (the end of the segment before it; the path's start for 0).
inline PathLocation locate_point(const GuidePath& /*path*/, int index) noexcept {
  if (index <= 0) return {0, 0.0};
  return {index - 1, 1.0};
}
/// out[q] = locate_point(path, path.stops[first + q]) for q < count (AVX2 four at a time where
/// the CPU has it): the tips of a motion that stops only at the stops.
void locate_stops(const GuidePath& path, int first, int count, PathLocation* out) noexcept;
/// Arc position of a location (inline: the placement kernels read every tip through it).
inline double arc_of(const GuidePath& path, const PathLocation& where) noexcept {
  const int j = where.segment;
  return path.arc[j] + where.fraction * (path.arc[j + 1] - path.arc[j]);
}
inline Vec3 point_of(const GuidePath& path, const PathLocation& where) noexcept {
  const Vec3& a = path.points[where.segment];
  return a + where.fraction * (path.points[where.segment + 1] - a);
}

/// Places joints 0 (base) .. n (tip) with the tip at `tip`. `joints` must hold n + 1 points;
/// `joint_arcs`, if not null, receives each joint's arc position (n + 1 values).
/// Returns ErrorPathTooShort if the polyline behind the tip cannot hold the arm.
Status place_arm(const GuidePath& path, const PathLocation& tip, int num_links,
                 double link_length, Vec3* joints, double* joint_arcs = nullptr) noexcept;

/// Places the arm at every tip of a motion (tips[p], p in [0, poses)): bit-identical to place_arm
/// pose by pose, and faster. Poses are placed in lockstep, joint by joint from the tip back, so
/// their dependency chains overlap; on a CPU with AVX2 (checked at run time; the build stays
/// baseline x86-64) four poses share each register, else a scalar kernel places four at a time.
/// Each joint's backward search starts from the segment that joint held in an earlier pose (found
/// by a short scan from there, not a walk back from the next joint). `joints` and `joint_arcs`
/// hold poses x (n + 1) values, pose-major, base first; `joint_segments` (same size) receives
/// each joint's segment. On ErrorPathTooShort `*failed_pose` (if not null) is the first pose that
/// could not be placed.
Status place_motion(const GuidePath& path, const PathLocation* tips, int poses, int num_links, double link_length,
                    Vec3* joints, double* joint_arcs, int* joint_segments, int* failed_pose = nullptr) noexcept;

}  // namespace snakeplan
