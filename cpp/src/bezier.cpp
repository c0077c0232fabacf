#include "snakeplan/bezier.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "validation.hpp"

namespace snakeplan {
namespace {

// Five-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr std::array<double, 5> kGaussNodes = {0.0, -0.5384693101056831, 0.5384693101056831,
                                               -0.9061798459386640, 0.9061798459386640};
constexpr std::array<double, 5> kGaussWeights = {0.5688888888888889, 0.4786286704993665,
                                                 0.4786286704993665, 0.2369268850561891,
                                                 0.2369268850561891};
constexpr int kArcPanels = 64;  // panels over [0, 1]; error ~1e-12 for smooth curves

// De Casteljau for `Count` points (at most `Capacity`): the loops are fully unrolled when Count
// is a constant, with the same operations in the same order as for a run-time count.
template <int Capacity>
Vec3 de_casteljau_of(const Vec3* points, int count, double t) {
  std::array<Vec3, Capacity> work;
  std::copy(points, points + count, work.begin());
  const double u = 1.0 - t;
  for (int level = count - 1; level > 0; --level)
    for (int i = 0; i < level; ++i) work[i] = u * work[i] + t * work[i + 1];
  return work[0];
}

Vec3 de_casteljau(const Vec3* points, int count, double t) {
  switch (count) {  // the common orders (cubic, quartic and their derivatives), unrolled
    case 3: return de_casteljau_of<3>(points, 3, t);
    case 4: return de_casteljau_of<4>(points, 4, t);
    case 5: return de_casteljau_of<5>(points, 5, t);
    default: return de_casteljau_of<kMaxBezierOrder + 1>(points, count, t);
  }
}

double gauss_arc(const BezierCurve& curve, double a, double b) {
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  double sum = 0.0;
  for (int k = 0; k < 5; ++k) sum += kGaussWeights[k] * bezier_derivative(curve, mid + half * kGaussNodes[k]).norm();
  return sum * half;
}

}  // namespace

Outcome validate(const BezierCurve& curve) {
  const int count = static_cast<int>(curve.control_points.size());
  if (count < 2)
    return Outcome::error(Status::ErrorTooFewControlPoints,
                          "a Bezier curve needs at least 2 control points (got " + detail::str(count) + ")");
  if (count > kMaxBezierOrder + 1)
    return Outcome::error(Status::ErrorInvalidParameter,
                          "Bezier order " + detail::str(count - 1) + " exceeds the maximum " +
                              detail::str(kMaxBezierOrder));
  for (int i = 0; i < count; ++i)
    if (!detail::finite(curve.control_points[i]))
      return Outcome::error(Status::ErrorNonFinite,
                            "control point " + detail::str(i) + " is not finite " + detail::str(curve.control_points[i]));
  return Outcome::success();
}

Outcome validate(const BezierChain& chain) {
  if (chain.segments.empty())
    return Outcome::error(Status::ErrorTooFewControlPoints, "the chain has no segments");
  for (size_t k = 0; k < chain.segments.size(); ++k) {
    Outcome one = validate(chain.segments[k]);
    if (!one.ok()) return Outcome::error(one.status, "segment " + detail::str(k) + ": " + one.message);
    if (k > 0) {
      const Vec3& end = chain.segments[k - 1].control_points.back();
      const Vec3& start = chain.segments[k].control_points.front();
      const double gap = (end - start).norm();
      if (gap > 1e-9 * (1.0 + end.norm()))
        return Outcome::error(Status::ErrorDiscontinuousChain,
                              "segment " + detail::str(k) + " starts " + detail::str(gap) +
                                  " away from the end of segment " + detail::str(k - 1));
    }
  }
  return Outcome::success();
}

Vec3 bezier_point(const BezierCurve& curve, double t) {
  return de_casteljau(curve.control_points.data(), static_cast<int>(curve.control_points.size()), t);
}

Vec3 bezier_derivative(const BezierCurve& curve, double t) {
  const int m = curve.order();
  if (m < 1) return Vec3::Zero();
  std::array<Vec3, kMaxBezierOrder> diff;
  for (int i = 0; i < m; ++i) diff[i] = m * (curve.control_points[i + 1] - curve.control_points[i]);
  return de_casteljau(diff.data(), m, t);
}

double bezier_arc_length(const BezierCurve& curve, double t0, double t1) {
  if (t1 <= t0) return 0.0;
  // Panels aligned to the global grid so that lengths of adjacent intervals add up exactly.
  const double h = 1.0 / kArcPanels;
  double sum = 0.0;
  int first = static_cast<int>(std::floor(t0 / h)), last = static_cast<int>(std::ceil(t1 / h));
  for (int p = first; p < last; ++p) {
    const double a = std::max(t0, p * h), b = std::min(t1, (p + 1) * h);
    if (b > a) sum += gauss_arc(curve, a, b);
  }
  return sum;
}

std::vector<double> sample_parameters(const BezierCurve& curve, int portions, Sampling sampling) {
  std::vector<double> t(portions + 1);
  for (int k = 0; k <= portions; ++k) t[k] = static_cast<double>(k) / portions;
  if (sampling == Sampling::UniformT || portions < 2) return t;

  const double total = bezier_arc_length(curve);
  if (!(total > 0.0)) return t;
  // Invert s(t) at each target arc length: Newton steps safeguarded by bisection.
  double lo_t = 0.0, lo_s = 0.0;
  for (int k = 1; k < portions; ++k) {
    const double target = total * k / portions;
    double a = lo_t, b = 1.0, x = t[k];
    x = std::clamp(x, a, b);
    for (int iter = 0; iter < 100; ++iter) {
      const double f = lo_s + bezier_arc_length(curve, lo_t, x) - target;
      if (std::abs(f) < 1e-13 * (1.0 + total)) break;
      if (f > 0) b = x; else a = x;
      const double speed = bezier_derivative(curve, x).norm();
      double next = speed > 0.0 ? x - f / speed : 0.5 * (a + b);
      if (!(next > a && next < b)) next = 0.5 * (a + b);
      if (b - a < 1e-16) break;
      x = next;
    }
    lo_s += bezier_arc_length(curve, lo_t, x);
    lo_t = x;
    t[k] = x;
  }
  return t;
}

Points sample_curve(const BezierCurve& curve, int portions, Sampling sampling) {
  const std::vector<double> t = sample_parameters(curve, portions, sampling);
  Points out(t.size());
  for (size_t k = 0; k < t.size(); ++k) out[k] = bezier_point(curve, t[k]);
  return out;
}

}  // namespace snakeplan
