#pragma once
// A bounding-volume tree over a mesh's triangles for the exact distance from a segment (a link
// axis) to the mesh surface, with a cutoff: subtrees whose box is farther than the best distance
// so far (or the cutoff) are skipped, so a link far from the mesh costs a few box tests.
#include <array>
#include <vector>

#include "snakeplan/types.hpp"

namespace snakeplan::detail {

class TriangleDistanceTree {
 public:
  TriangleDistanceTree() = default;
  TriangleDistanceTree(const Points& vertices, const std::vector<std::array<int, 3>>& triangles);

  /// min over the triangles of segment_triangle_distance(a, b, triangle) when that is below
  /// `cutoff`; otherwise some value >= cutoff (the cutoff itself). +inf without triangles.
  double distance(const Points& vertices, const std::vector<std::array<int, 3>>& triangles, const Vec3& a,
                  const Vec3& b, double cutoff) const;

  bool empty() const { return nodes_.empty(); }

 private:
  struct Node {
    Vec3 lo, hi;
    int first = 0, count = 0;  // leaf: triangles order_[first, first + count)
    int left = -1, right = -1;
  };
  int build(const Points& vertices, const std::vector<std::array<int, 3>>& triangles, std::vector<Vec3>& centroids,
            int first, int count);

  struct Sphere {
    Vec3 centre;
    double radius;
  };
  std::vector<Node> nodes_;
  std::vector<int> order_;
  std::vector<Sphere> spheres_;  // per position in order_: the triangle's bounding sphere
  double margin_ = 0.0;
};

}  // namespace snakeplan::detail
