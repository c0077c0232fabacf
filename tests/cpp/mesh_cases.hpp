#pragma once
// Helpers shared by the mesh tests: the rib scenes' envelope, printing a point in full precision, random unit vectors, and
// a box mesh with coincident vertices merged (closed, so the inside test applies).
#include <array>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "snakeplan/obstacle.hpp"

namespace snakeplan::mesh_cases {

// The arm of the rib scenes: link radius 2 cm, safety margin 1 cm.
constexpr double kLinkRadius = 2.0, kMargin = 1.0, kInflation = kLinkRadius + kMargin;

inline std::string show(const Vec3& v) {
  std::ostringstream out;
  out.precision(17);
  out << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return out.str();
}

inline Vec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Vec3 v(g(rng), g(rng), g(rng));
  return v.normalized();
}

inline Obstacle welded(const Obstacle& box) {
  std::map<std::array<double, 3>, int> index;
  Points vertices;
  std::vector<std::array<int, 3>> triangles;
  for (const auto& t : box.triangles) {
    std::array<int, 3> merged{};
    for (int c = 0; c < 3; ++c) {
      const Vec3& v = box.vertices[t[c]];
      const auto [it, added] = index.emplace(std::array<double, 3>{v.x(), v.y(), v.z()}, static_cast<int>(vertices.size()));
      if (added) vertices.push_back(v);
      merged[c] = it->second;
    }
    triangles.push_back(merged);
  }
  return Obstacle::mesh(box.id, std::move(vertices), std::move(triangles));
}

}  // namespace snakeplan::mesh_cases
