#pragma once
// A bounding-volume tree over a mesh's triangles for the inside test's ray parity count: the
// same count as testing the ray against every triangle, in O(log n) for a typical ray.
#include <array>
#include <vector>

#include "snakeplan/types.hpp"
#include "triangle_tree.hpp"

namespace snakeplan::detail {

class TriangleRayTree {
 public:
  TriangleRayTree() = default;
  TriangleRayTree(const Points& vertices, const std::vector<std::array<int, 3>>& triangles);

  /// How many triangles ray_hits_triangle(origin, dir, ...) reports hit. A subtree is skipped only
  /// when the ray misses its box grown by the tree's margin (far beyond rounding), so the count equals
  /// the loop over all triangles.
  int count_hits(const Points& vertices, const std::vector<std::array<int, 3>>& triangles, const Vec3& origin,
                 const Vec3& dir) const;

 private:
  TriangleTree tree_;
};

/// Whether the point (mesh frame) is inside the closed mesh: ray parity along a direction not
/// aligned with anything a user would model.
bool inside_by_parity(const TriangleRayTree& tree, const Points& vertices,
                      const std::vector<std::array<int, 3>>& triangles, const Vec3& point);

}  // namespace snakeplan::detail
