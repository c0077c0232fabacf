#pragma once
// A bounding-volume tree over a mesh's triangles for the inside test's ray parity count: the
// same count as testing the ray against every triangle, in O(log n) for a typical ray.
#include <array>
#include <vector>

#include "snakeplan/types.hpp"

namespace snakeplan::detail {

class TriangleRayTree {
 public:
  TriangleRayTree() = default;
  TriangleRayTree(const Points& vertices, const std::vector<std::array<int, 3>>& triangles);

  /// How many triangles ray_hits_triangle(origin, dir, ...) reports hit. A subtree is skipped only
  /// when the ray misses its box grown by `margin_` (far beyond rounding), so the count equals
  /// the loop over all triangles.
  int count_hits(const Points& vertices, const std::vector<std::array<int, 3>>& triangles, const Vec3& origin,
                 const Vec3& dir) const;

 private:
  struct Node {
    Vec3 lo, hi;
    int first = 0, count = 0;  // leaf: triangles order_[first, first + count)
    int left = -1, right = -1;
  };
  int build(const Points& vertices, const std::vector<std::array<int, 3>>& triangles, std::vector<Vec3>& centroids,
            int first, int count);

  std::vector<Node> nodes_;
  std::vector<int> order_;
  double margin_ = 0.0;
};

}  // namespace snakeplan::detail
