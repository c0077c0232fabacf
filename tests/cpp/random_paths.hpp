#pragma once
// Seeded random smooth paths for tests, printable so a failing case can be reproduced.
#include <algorithm>
#include <random>
#include <sstream>
#include <string>

#include "snakeplan/bezier.hpp"

namespace snakeplan::test_support {

/// A 4th-order curve from the entrance (origin) rising first, then anywhere in the tank box.
inline BezierCurve random_tank_curve(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> x(-60, 60), y(-40, 40), z(0, 30), rise(5, 30);
  BezierCurve curve;
  curve.control_points = {Vec3(0, 0, 0), Vec3(0, 0, rise(rng)), Vec3(x(rng), y(rng), z(rng)),
                          Vec3(x(rng), y(rng), z(rng)), Vec3(x(rng), y(rng), z(rng))};
  return curve;
}

inline std::string describe(const BezierCurve& curve) {
  std::ostringstream out;
  out.precision(17);
  out << "control points:";
  for (const Vec3& p : curve.control_points) out << " (" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return out.str();
}

/// Distance from p to the polyline, by brute force over every segment.
inline double distance_to_polyline(const Points& polyline, const Vec3& p) {
  double best = 1e300;
  for (size_t j = 0; j + 1 < polyline.size(); ++j) {
    const Vec3 a = polyline[j], w = polyline[j + 1] - a;
    const double ww = w.squaredNorm();
    const double f = ww > 0 ? std::clamp((p - a).dot(w) / ww, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + f * w - p).norm());
  }
  return best;
}

}  // namespace snakeplan::test_support
