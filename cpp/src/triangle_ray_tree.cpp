#include "triangle_ray_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "snakeplan/distance.hpp"

namespace snakeplan::detail {
// Rounding in the hit test moves a hit by ~1e-16 of the coordinates; the boxes are grown by 1e-7
// of the mesh's size and position.
TriangleRayTree::TriangleRayTree(const Points& vertices, const std::vector<std::array<int, 3>>& triangles)
    : tree_(build_triangle_tree(vertices, triangles, 1e-7)) {}

int TriangleRayTree::count_hits(const Points& vertices, const std::vector<std::array<int, 3>>& triangles,
                                const Vec3& origin, const Vec3& dir) const {
  if (tree_.nodes.empty()) return 0;
  const Vec3 inv(1.0 / dir.x(), 1.0 / dir.y(), 1.0 / dir.z());
  int hits = 0;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const TriangleTree::Node& node = tree_.nodes[stack[--top]];
    // Slab test of the ray (t >= 0) against the grown box; a zero direction component gives
    // +-inf slabs, which the comparisons handle.
    double t_enter = 0.0, t_exit = std::numeric_limits<double>::infinity();
    bool miss = false;
    for (int k = 0; k < 3 && !miss; ++k) {
      if (dir[k] == 0.0) {
        miss = origin[k] < node.lo[k] || origin[k] > node.hi[k];
        continue;
      }
      double t0 = (node.lo[k] - origin[k]) * inv[k], t1 = (node.hi[k] - origin[k]) * inv[k];
      if (t0 > t1) std::swap(t0, t1);
      t_enter = std::max(t_enter, t0);
      t_exit = std::min(t_exit, t1);
      miss = t_enter > t_exit;
    }
    if (miss) continue;
    if (node.left < 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const auto& t = triangles[tree_.order[i]];
        hits += ray_hits_triangle(origin, dir, vertices[t[0]], vertices[t[1]], vertices[t[2]]) ? 1 : 0;
      }
    } else {  // median splits: depth <= log2(triangles) + 1, far below the stack size
      stack[top++] = node.left;
      stack[top++] = node.right;
    }
  }
  return hits;
}

bool inside_by_parity(const TriangleRayTree& tree, const Points& vertices,
                      const std::vector<std::array<int, 3>>& triangles, const Vec3& point) {
  const Vec3 dir = Vec3(0.5773502691896258, 0.5773502691896257, 0.577350269189626).normalized() +
                   Vec3(1.3e-3, -0.7e-3, 0.29e-3);
  return tree.count_hits(vertices, triangles, point, dir) % 2 == 1;
}

}  // namespace snakeplan::detail
