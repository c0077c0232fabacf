#include "snakeplan/distance.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace snakeplan {
namespace {

double clamp01(double x) { return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x); }

// Minimum of a convex function on [0, 1]. 80 golden-section steps shrink the bracket by
// 0.618^80 < 2e-17, below the resolution of k; the ends are checked explicitly.
template <class F>
double minimize_convex_01(F f) {
  constexpr double kInvPhi = 0.6180339887498949;
  double lo = 0.0, hi = 1.0;
  double x1 = hi - kInvPhi * (hi - lo), x2 = lo + kInvPhi * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 80; ++it) {
    if (f1 <= f2) {  // by convexity a minimiser lies in [lo, x2]
      hi = x2; x2 = x1; f2 = f1;
      x1 = hi - kInvPhi * (hi - lo); f1 = f(x1);
    } else {
      lo = x1; x1 = x2; f1 = f2;
      x2 = lo + kInvPhi * (hi - lo); f2 = f(x2);
    }
  }
  return std::min({f1, f2, f(0.0), f(1.0)});
}

// Smallest squared distance from the segment a + k d (k in [0, 1]) to the box |x_i| <= half_i,
// 0 when they meet. Between the (at most 6) values of k where a coordinate crosses a face
// plane, the set of coordinates outside the slab is fixed, so the squared distance is one
// quadratic sum (c_i + k d_i)^2 there: minimised in closed form piece by piece.
double segment_box_outside_squared(const Vec3& a, const Vec3& d, const Vec3& half) noexcept {
  double ks[8];
  int n = 0;
  ks[n++] = 0.0;
  ks[n++] = 1.0;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) continue;
    for (double side : {-1.0, 1.0}) {
      const double k = (side * half[i] - a[i]) / d[i];
      if (k > 0.0 && k < 1.0) ks[n++] = k;
    }
  }
  for (int i = 1; i < n; ++i)  // insertion sort of at most 8 values
    for (int j = i; j > 0 && ks[j] < ks[j - 1]; --j) std::swap(ks[j], ks[j - 1]);
  double best = std::numeric_limits<double>::infinity();
  for (int piece = 0; piece + 1 < n; ++piece) {
    const double k0 = ks[piece], k1 = ks[piece + 1];
    const double mid = 0.5 * (k0 + k1);
    double c[3], A = 0.0, B = 0.0;
    bool out[3];
    for (int i = 0; i < 3; ++i) {
      const double x = a[i] + mid * d[i];
      out[i] = std::abs(x) > half[i];
      c[i] = a[i] - (x > 0.0 ? half[i] : -half[i]);
      if (out[i]) { A += d[i] * d[i]; B += c[i] * d[i]; }
    }
    const double k = A > 0.0 ? std::clamp(-B / A, k0, k1) : k0;
    double g = 0.0;
    for (int i = 0; i < 3; ++i)
      if (out[i]) g += (c[i] + k * d[i]) * (c[i] + k * d[i]);
    best = std::min(best, g);
  }
  return best;
}

}  // namespace

double segment_segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) noexcept {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double kTiny = 1e-300;
  double s = 0.0, t = 0.0;
  if (a <= kTiny && e <= kTiny) return r.norm();
  if (a <= kTiny) {
    t = clamp01(f / e);
  } else {
    const double c = d1.dot(r);
    if (e <= kTiny) {
      s = clamp01(-c / a);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      // Parallel segments (denom ~ 0): any s works; s = 0 and the clamps below find the nearest pair.
      s = denom > 1e-14 * a * e ? clamp01((b * f - c * e) / denom) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = clamp01(-c / a);
      } else if (t > 1.0) {
        t = 1.0;
        s = clamp01((b - c) / a);
      }
    }
  }
  return ((p0 + s * d1) - (q0 + t * d2)).norm();
}

double point_box_signed_distance(const Vec3& p, const Vec3& half) noexcept {
  const Vec3 q = p.cwiseAbs() - half;
  const double outside = q.cwiseMax(0.0).norm();
  const double inside = std::min(q.maxCoeff(), 0.0);
  return outside + inside;
}

double point_cylinder_signed_distance(const Vec3& p, double radius, double half_length) noexcept {
  const double r = std::hypot(p.x(), p.y()) - radius;
  const double z = std::abs(p.z()) - half_length;
  const double outside = std::hypot(std::max(r, 0.0), std::max(z, 0.0));
  const double inside = std::min(std::max(r, z), 0.0);
  return outside + inside;
}

double segment_box_signed_distance(const Vec3& a, const Vec3& b, const Vec3& half) noexcept {
  const Vec3 d = b - a;
  // Outside the box (the common case) the distance is exact in closed form; a segment that
  // meets the box gets its (negative) depth from the convex search.
  if (const double outside = segment_box_outside_squared(a, d, half); outside > 0.0) return std::sqrt(outside);
  return minimize_convex_01([&](double k) { return point_box_signed_distance(a + k * d, half); });
}

double segment_aabb_distance(const Vec3& a, const Vec3& b, const Vec3& lo, const Vec3& hi) noexcept {
  const Vec3 centre = 0.5 * (lo + hi);
  return std::sqrt(segment_box_outside_squared(a - centre, b - a, 0.5 * (hi - lo)));
}

double segment_cylinder_signed_distance(const Vec3& a, const Vec3& b, double radius,
                                        double half_length) noexcept {
  const Vec3 d = b - a;
  return minimize_convex_01(
      [&](double k) { return point_cylinder_signed_distance(a + k * d, radius, half_length); });
}

bool ray_hits_triangle(const Vec3& origin, const Vec3& dir, const Vec3& t0, const Vec3& t1,
                       const Vec3& t2) noexcept {
  const Vec3 e1 = t1 - t0, e2 = t2 - t0;
  const Vec3 p = dir.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-300) return false;
  const double inv = 1.0 / det;
  const Vec3 s = origin - t0;
  const double u = s.dot(p) * inv;
  if (u < 0.0 || u > 1.0) return false;
  const Vec3 q = s.cross(e1);
  const double v = dir.dot(q) * inv;
  if (v < 0.0 || u + v > 1.0) return false;
  return e2.dot(q) * inv > 0.0;
}

double point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) noexcept {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return ap.norm();
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return bp.norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return (ap - v * ab).norm();
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return cp.norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return (ap - w * ac).norm();
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return (bp - w * (c - b)).norm();
  }
  const double sum = va + vb + vc;
  if (!(std::abs(sum) > 0.0)) {  // degenerate triangle: its edges
    return std::min({segment_point_distance(a, b, p), segment_point_distance(b, c, p), segment_point_distance(c, a, p)});
  }
  const double denom = 1.0 / sum;
  const double v = vb * denom, w = vc * denom;
  return (ap - v * ab - w * ac).norm();
}

double segment_triangle_distance(const Vec3& a, const Vec3& b, const Vec3& t0, const Vec3& t1, const Vec3& t2) noexcept {
  // Crossing: Moller-Trumbore with the segment's parameter in [0, 1].
  const Vec3 dir = b - a, e1 = t1 - t0, e2 = t2 - t0;
  const Vec3 p = dir.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) > 0.0) {
    const double inv = 1.0 / det;
    const Vec3 s = a - t0;
    const double u = s.dot(p) * inv;
    if (u >= 0.0 && u <= 1.0) {
      const Vec3 q = s.cross(e1);
      const double v = dir.dot(q) * inv, t = e2.dot(q) * inv;
      if (v >= 0.0 && u + v <= 1.0 && t >= 0.0 && t <= 1.0) return 0.0;
    }
  }
  return std::min({point_triangle_distance(a, t0, t1, t2), point_triangle_distance(b, t0, t1, t2),
                   segment_segment_distance(a, b, t0, t1), segment_segment_distance(a, b, t1, t2),
                   segment_segment_distance(a, b, t2, t0)});
}

}  // namespace snakeplan
