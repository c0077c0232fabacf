#pragma once
// Random inputs for random_invariants.cpp: smooth paths, arms, guide options and obstacle sets,
// each from its own seeded generator so that sample k can be reproduced alone, and printable
// with full precision. A share of the samples is deliberately invalid, with the Status the
// library's validation must answer.
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "snakeplan/bezier.hpp"
#include "snakeplan/guide_path.hpp"
#include "snakeplan/manipulator.hpp"
#include "snakeplan/world.hpp"

namespace snakeplan::test_support {

/// Generator of sample `index` in stream `stream` of run `seed` (SplitMix64 of the three).
inline std::mt19937_64 sample_rng(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ull ^ (stream + 1) * 0xBF58476D1CE4E5B9ull ^ (index + 1) * 0x94D049BB133111EBull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return std::mt19937_64(z ^ (z >> 31));
}

inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
inline int uniform_int(std::mt19937_64& rng, int lo, int hi) {  // inclusive
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}
inline Vec3 uniform_box(std::mt19937_64& rng, const Vec3& lo, const Vec3& hi) {
  return Vec3(uniform(rng, lo.x(), hi.x()), uniform(rng, lo.y(), hi.y()), uniform(rng, lo.z(), hi.z()));
}
inline Vec3 unit_vector(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Vec3 v(g(rng), g(rng), g(rng));
  while (v.norm() < 1e-3) v = Vec3(g(rng), g(rng), g(rng));
  return v.normalized();
}
inline Mat3 random_rotation(std::mt19937_64& rng) {
  const Vec3 a = unit_vector(rng);
  Vec3 b = unit_vector(rng);
  b = (b - b.dot(a) * a);
  while (b.norm() < 1e-3) b = unit_vector(rng) - a.dot(b) * a;
  b.normalize();
  Mat3 r;
  r.col(0) = a;
  r.col(1) = b;
  r.col(2) = a.cross(b);
  return r;
}

/// One path-placement sample: arm, chain, guide options; `expected` is Ok for valid samples and
/// the status validation must return for the deliberately invalid ones (`corruption` says how).
struct PathSample {
  Manipulator arm;
  BezierChain chain;
  GuideOptions guide;
  Status expected = Status::Ok;
  std::string corruption;
};

inline std::string str(const Vec3& p) {
  std::ostringstream out;
  out.precision(17);
  out << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return out.str();
}

inline std::string describe(const Manipulator& arm) {
  std::ostringstream out;
  out.precision(17);
  out << "Manipulator{num_links=" << arm.num_links << ", link_length=" << arm.link_length
      << ", diameter=" << arm.diameter << ", theta_max=" << arm.theta_max << ", feed_limit=" << arm.feed_limit << "}";
  return out.str();
}

inline std::string describe(const BezierChain& chain) {
  std::string text;
  for (size_t k = 0; k < chain.segments.size(); ++k) {
    text += "  segment " + std::to_string(k) + ":";
    for (const Vec3& p : chain.segments[k].control_points) text += " " + str(p);
    text += "\n";
  }
  return text;
}

inline std::string describe(const GuideOptions& g) {
  std::ostringstream out;
  out.precision(17);
  out << "GuideOptions{portions_per_segment=" << g.portions_per_segment << ", sampling="
      << static_cast<int>(g.sampling) << ", max_spacing=" << g.max_spacing << ", rail_direction="
      << str(g.rail_direction) << "}";
  return out.str();
}

inline std::string describe(const PathSample& s) {
  return describe(s.arm) + "\n" + describe(s.guide) + "\n" + describe(s.chain) +
         (s.corruption.empty() ? "" : "  corruption: " + s.corruption + "\n");
}

/// n log-uniform in [2, 200], l uniform in [1, 20].
inline Manipulator random_arm(std::mt19937_64& rng, int max_links = 200) {
  Manipulator arm;
  arm.num_links = static_cast<int>(std::lround(std::exp(uniform(rng, std::log(2.0), std::log(max_links + 0.49)))));
  arm.link_length = uniform(rng, 1.0, 20.0);
  arm.diameter = uniform(rng, 0.5, 8.0);
  arm.theta_max = deg_to_rad(uniform(rng, 1.0, 179.0));
  arm.feed_limit = 0.0;
  return arm;
}

/// A C0 chain of 1-3 segments of order 1-6 in (a box around) the paper's tank, from `start`.
inline BezierChain random_chain(std::mt19937_64& rng, const Vec3& start) {
  BezierChain chain;
  const int segments = uniform_int(rng, 1, 3);
  Vec3 from = start;
  const Vec3 lo(-70, -50, -5), hi(70, 50, 40);
  for (int s = 0; s < segments; ++s) {
    BezierCurve curve;
    curve.control_points.push_back(from);
    const int order = uniform_int(rng, 1, 6);
    for (int i = 0; i < order; ++i) curve.control_points.push_back(uniform_box(rng, lo, hi));
    from = curve.control_points.back();
    chain.segments.push_back(std::move(curve));
  }
  return chain;
}

inline GuideOptions random_guide(std::mt19937_64& rng) {
  GuideOptions g;
  g.portions_per_segment = uniform_int(rng, 1, 80);
  g.sampling = uniform_int(rng, 0, 1) ? Sampling::UniformArcLength : Sampling::UniformT;
  g.max_spacing = uniform_int(rng, 0, 2) == 0 ? uniform(rng, 0.3, 5.0) : 0.0;
  g.rail_direction = uniform_int(rng, 0, 4) == 0 ? unit_vector(rng) : Vec3(0, 0, 1);
  return g;
}

/// Corrupts a valid sample in one of many ways, recording the status validation must return.
inline void corrupt(std::mt19937_64& rng, PathSample* s) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  BezierCurve& first = s->chain.segments.front();
  switch (uniform_int(rng, 0, 13)) {
    case 0: first.control_points.back().y() = nan; s->expected = Status::ErrorNonFinite; s->corruption = "NaN control point"; break;
    case 1: first.control_points.back().z() = -inf; s->expected = Status::ErrorNonFinite; s->corruption = "-inf control point"; break;
    case 2: {
      s->chain.segments.resize(1);
      for (Vec3& p : first.control_points) p = first.control_points.front();
      s->expected = Status::ErrorDegeneratePath;
      s->corruption = "all control points coincide";
      break;
    }
    case 3: s->arm.num_links = -uniform_int(rng, 0, 5); s->expected = Status::ErrorInvalidLinkCount; s->corruption = "num_links <= 0"; break;
    case 4: s->arm.link_length = -uniform(rng, 0, 5); s->expected = Status::ErrorInvalidLinkLength; s->corruption = "link_length <= 0"; break;
    case 5: s->arm.diameter = 0.0; s->expected = Status::ErrorInvalidDiameter; s->corruption = "diameter 0"; break;
    case 6: s->arm.theta_max = 0.0; s->expected = Status::ErrorInvalidThetaMax; s->corruption = "theta_max 0"; break;
    case 7: s->arm.theta_max = kPi; s->expected = Status::ErrorInvalidThetaMax; s->corruption = "theta_max 180 deg"; break;
    case 8: first.control_points.resize(1); s->expected = Status::ErrorTooFewControlPoints; s->corruption = "order 0 (one control point)"; break;
    case 9: s->guide.portions_per_segment = -uniform_int(rng, 0, 3); s->expected = Status::ErrorInvalidPortions; s->corruption = "portions <= 0"; break;
    case 10: s->guide.max_spacing = -1.0; s->expected = Status::ErrorInvalidParameter; s->corruption = "max_spacing < 0"; break;
    case 11: {
      BezierCurve gap{{first.control_points.back() + Vec3(1, 0, 0), Vec3(0, 0, 5)}};
      s->chain.segments.insert(s->chain.segments.begin() + 1, gap);
      s->expected = Status::ErrorDiscontinuousChain;
      s->corruption = "segment 1 does not start where segment 0 ends";
      break;
    }
    case 12: s->arm.link_length = nan; s->expected = Status::ErrorNonFinite; s->corruption = "link_length NaN"; break;
    default: s->guide.rail_direction = Vec3::Zero(); s->expected = Status::ErrorInvalidParameter; s->corruption = "rail_direction 0"; break;
  }
}

/// A random path sample; about 1 in 20 is deliberately invalid.
inline PathSample random_path_sample(std::mt19937_64& rng) {
  PathSample s;
  s.arm = random_arm(rng);
  s.guide = random_guide(rng);
  s.chain = random_chain(rng, uniform_box(rng, Vec3(-20, -20, 0), Vec3(20, 20, 10)));
  if (uniform_int(rng, 0, 19) == 0) corrupt(rng, &s);
  return s;
}

/// A closed tetrahedron mesh around the origin of its local frame.
inline Obstacle random_tetrahedron(std::mt19937_64& rng, int id, const Vec3& center, double size) {
  Points v = {Vec3(size, 0, -size / std::sqrt(2.0)), Vec3(-size, 0, -size / std::sqrt(2.0)),
              Vec3(0, size, size / std::sqrt(2.0)), Vec3(0, -size, size / std::sqrt(2.0))};
  return Obstacle::mesh(id, v, {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}}, center, random_rotation(rng));
}

/// 0 to max_count obstacles of every type inside the paper's tank, unique ids.
inline std::vector<Obstacle> random_obstacles(std::mt19937_64& rng, bool spheres_only, int max_count = 20) {
  std::vector<Obstacle> out;
  const int count = uniform_int(rng, 0, max_count);
  const Vec3 lo(-55, -35, 2), hi(55, 35, 28);
  for (int k = 0; k < count; ++k) {
    const int id = 3 * k + uniform_int(rng, 0, 2);
    const Vec3 c = uniform_box(rng, lo, hi);
    switch (spheres_only ? 0 : uniform_int(rng, 0, 4)) {
      case 0: out.push_back(Obstacle::sphere(id, c, uniform(rng, 0.0, 6.0))); break;
      case 1: out.push_back(Obstacle::box(id, c, uniform_box(rng, Vec3(0.2, 0.2, 0.2), Vec3(8, 8, 8)), random_rotation(rng))); break;
      case 2: out.push_back(Obstacle::cylinder(id, c, uniform(rng, 0.2, 5), uniform(rng, 0.5, 15), random_rotation(rng))); break;
      case 3: out.push_back(Obstacle::capsule(id, c, uniform(rng, 0.2, 5), uniform(rng, 0.0, 15), random_rotation(rng))); break;
      default: out.push_back(random_tetrahedron(rng, id, c, uniform(rng, 1.0, 8.0))); break;
    }
  }
  return out;
}

inline std::string describe(const Obstacle& o) {
  std::ostringstream out;
  out.precision(17);
  out << "  obstacle id=" << o.id << " " << obstacle_type_name(o.type) << " center=" << str(o.center)
      << " radius=" << o.radius << " half_extents=" << str(o.half_extents) << " length=" << o.length
      << " rotation cols=" << str(o.rotation.col(0)) << str(o.rotation.col(1)) << str(o.rotation.col(2))
      << " vertices=" << o.vertices.size() << "\n";
  return out.str();
}

}  // namespace snakeplan::test_support
