#pragma once
// Exact distances between a segment (a link axis) and simple shapes. "Signed" functions are
// negative inside the shape (minus the depth); shapes are given in their local frame.
#include "snakeplan/types.hpp"

namespace snakeplan {

/// Parameter k in [0, 1] of the point of segment a-b nearest to p (Eq. 9 with k clamped).
inline double segment_nearest_parameter(const Vec3& a, const Vec3& b, const Vec3& p) noexcept {
  const Vec3 d = b - a;
  const double dd = d.squaredNorm();
  if (!(dd > 0.0)) return 0.0;
  const double k = (p - a).dot(d) / dd;
  return k < 0.0 ? 0.0 : (k > 1.0 ? 1.0 : k);
}

/// Distance from p to the segment a-b.
inline double segment_point_distance(const Vec3& a, const Vec3& b, const Vec3& p) noexcept {
  return (a + segment_nearest_parameter(a, b, p) * (b - a) - p).norm();
}

/// Distance between segments p0-p1 and q0-q1 (closed form, robust for parallel and
/// degenerate segments; Ericson, Real-Time Collision Detection, 5.1.9).
double segment_segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) noexcept;

/// Signed distance from p to the box [-half, half].
double point_box_signed_distance(const Vec3& p, const Vec3& half) noexcept;
/// Signed distance from p to the cylinder of `radius` around the z axis, |z| <= half_length.
double point_cylinder_signed_distance(const Vec3& p, double radius, double half_length) noexcept;

/// min over the segment a-b of the signed distance to the box / cylinder. Both signed distance
/// functions are convex (the shapes are convex), so their restriction to the segment is a convex
/// function of k; it is minimised by golden-section search to the resolution of k in double.
double segment_box_signed_distance(const Vec3& a, const Vec3& b, const Vec3& half) noexcept;
double segment_cylinder_signed_distance(const Vec3& a, const Vec3& b, double radius,
                                        double half_length) noexcept;
/// Distance from the segment a-b to the axis-aligned box [lo, hi] (0 when they meet), in closed
/// form (the squared distance is one quadratic per piece of the segment between the slab planes).
double segment_aabb_distance(const Vec3& a, const Vec3& b, const Vec3& lo, const Vec3& hi) noexcept;

/// Distance from p to the triangle (t0, t1, t2) (Ericson, Real-Time Collision Detection, 5.1.5).
double point_triangle_distance(const Vec3& p, const Vec3& t0, const Vec3& t1, const Vec3& t2) noexcept;

/// Distance between the segment a-b and the triangle (t0, t1, t2): 0 if the segment crosses it,
/// else the smallest of the ends' distances to the triangle and the segment's to its edges
/// (for disjoint convex sets the nearest pair has one point on a boundary feature).
double segment_triangle_distance(const Vec3& a, const Vec3& b, const Vec3& t0, const Vec3& t1, const Vec3& t2) noexcept;

/// Whether the ray origin + t dir, t > 0, crosses the triangle (t0, t1, t2) (Moller-Trumbore).
bool ray_hits_triangle(const Vec3& origin, const Vec3& dir, const Vec3& t0, const Vec3& t1,
                       const Vec3& t2) noexcept;

}  // namespace snakeplan
