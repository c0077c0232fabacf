#pragma once
// The bounding-box tree over a mesh's triangles that the ray-parity and the distance trees share:
// median splits along the longest axis of the centroids, leaves of a few triangles, every box
// grown by a margin far beyond rounding.
#include <array>
#include <vector>

#include "snakeplan/types.hpp"

namespace snakeplan::detail {

struct TriangleTree {
  struct Node {
    Vec3 lo, hi;
    int first = 0, count = 0;  // leaf: triangles order[first, first + count)
    int left = -1, right = -1;
  };
  std::vector<Node> nodes;  // nodes[0] is the root (empty without triangles)
  std::vector<int> order;   // triangle indices, leaf by leaf
  double margin = 0.0;      // relative_margin * (the mesh's size + its largest coordinate) + 1e-12
};

TriangleTree build_triangle_tree(const Points& vertices, const std::vector<std::array<int, 3>>& triangles,
                                 double relative_margin);

}  // namespace snakeplan::detail
