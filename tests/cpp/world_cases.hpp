#pragma once
// Seeded random links and obstacles for the world tests, printable so a failing case can be
// reproduced, plus independent brute-force references (no code shared with the engine).
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include "snakeplan/world.hpp"

namespace snakeplan::test_support {

inline std::string str(const Vec3& p) {
  std::ostringstream out;
  out.precision(17);
  out << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return out.str();
}

inline std::string describe_link(const Vec3& a, const Vec3& b) { return "link a=" + str(a) + " b=" + str(b); }

inline std::string describe(const Obstacle& o) {
  std::ostringstream out;
  out.precision(17);
  out << obstacle_type_name(o.type) << " id=" << o.id << " center=" << str(o.center) << " radius=" << o.radius
      << " half_extents=" << str(o.half_extents) << " length=" << o.length << " rotation=[" << o.rotation.row(0)
      << "; " << o.rotation.row(1) << "; " << o.rotation.row(2) << "]";
  return out.str();
}

inline Vec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Vec3 v(g(rng), g(rng), g(rng));
  return v.norm() > 1e-9 ? Vec3(v.normalized()) : Vec3::UnitZ();
}

inline Mat3 random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
  return q.normalized().toRotationMatrix();
}

/// Golden-section minimum of f on [0, 1] (f convex), an implementation independent of the engine.
template <class F>
double reference_min_01(F f, int iterations = 200) {
  double lo = 0.0, hi = 1.0;
  for (int it = 0; it < iterations; ++it) {
    const double m1 = lo + (hi - lo) / 3.0, m2 = hi - (hi - lo) / 3.0;
    if (f(m1) <= f(m2)) hi = m2; else lo = m1;
  }
  return std::min({f(0.5 * (lo + hi)), f(0.0), f(1.0)});
}

/// Paper Fig. 5 / Eq. 11: roots k of |(1-k) a + k b - c|^2 = R^2.
enum class Fig5Case { NoRoot, RootsOutside, RootInside };
inline Fig5Case classify_eq11(const Vec3& a, const Vec3& b, const Vec3& c, double envelope) {
  const Vec3 d = b - a, f = a - c;
  const double qa = d.dot(d), qb = 2.0 * f.dot(d), qc = f.dot(f) - envelope * envelope;
  const double disc = qb * qb - 4.0 * qa * qc;
  if (disc < 0.0) return Fig5Case::NoRoot;
  const double k1 = (-qb - std::sqrt(disc)) / (2.0 * qa), k2 = (-qb + std::sqrt(disc)) / (2.0 * qa);
  const bool inside = (k1 >= 0.0 && k1 <= 1.0) || (k2 >= 0.0 && k2 <= 1.0);
  return inside ? Fig5Case::RootInside : Fig5Case::RootsOutside;
}

}  // namespace snakeplan::test_support
