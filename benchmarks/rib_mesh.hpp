#pragma once
// The rib scene of issue 14: the paper's tank with its spheres replaced by one plate, 2 cm thick
// across x = 24..26, with a 16 x 16 cm opening (y 7..23, z 12..28), as 4 closed box meshes whose
// faces are split into k x k quads: 48 k^2 triangles in all (k = 1: 48, k = 10: 4,800,
// k = 46: 101,568).
#include <array>
#include <vector>

#include "snakeplan/obstacle.hpp"

namespace snakeplan::bench {

// A closed box mesh over [lo, hi] with each face split into k x k quads (outward winding).
inline Obstacle tessellated_box(int id, const Vec3& lo, const Vec3& hi, int k) {
  Points vertices;
  std::vector<std::array<int, 3>> triangles;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      const int base = static_cast<int>(vertices.size());
      for (int i = 0; i <= k; ++i)
        for (int j = 0; j <= k; ++j) {
          Vec3 p;
          p[axis] = side ? hi[axis] : lo[axis];
          p[u] = lo[u] + (hi[u] - lo[u]) * i / k;
          p[v] = lo[v] + (hi[v] - lo[v]) * j / k;
          vertices.push_back(p);
        }
      auto at = [&](int i, int j) { return base + i * (k + 1) + j; };
      for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j) {
          if (side)
            triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)}), triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
          else
            triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)}), triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
        }
    }
  }
  return Obstacle::mesh(id, std::move(vertices), std::move(triangles));
}

inline std::vector<Obstacle> rib_obstacles(int k) {
  return {tessellated_box(0, Vec3(24, -40, 0), Vec3(26, 7, 30), k), tessellated_box(1, Vec3(24, 23, 0), Vec3(26, 40, 30), k),
          tessellated_box(2, Vec3(24, 7, 0), Vec3(26, 23, 12), k), tessellated_box(3, Vec3(24, 7, 28), Vec3(26, 23, 30), k)};
}

inline size_t triangle_count(const std::vector<Obstacle>& obstacles) {
  size_t n = 0;
  for (const Obstacle& o : obstacles) n += o.triangles.size();
  return n;
}

}  // namespace snakeplan::bench
