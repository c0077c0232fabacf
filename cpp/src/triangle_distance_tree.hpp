#pragma once
// A bounding-volume tree over a mesh's triangles for the exact distance from a segment (a link
// axis) to the mesh surface, with a cutoff: subtrees whose box is farther than the best distance
// so far (or the cutoff) are skipped, so a link far from the mesh costs a few box tests.
#include <array>
#include <utility>
#include <vector>

#include "snakeplan/types.hpp"
#include "triangle_tree.hpp"

namespace snakeplan::detail {

class TriangleDistanceTree {
 public:
  TriangleDistanceTree() = default;
  TriangleDistanceTree(const Points& vertices, const std::vector<std::array<int, 3>>& triangles);

  /// min over the triangles of segment_triangle_distance(a, b, triangle) when that is below
  /// `cutoff`; otherwise some value >= cutoff (the cutoff itself). +inf without triangles.
  double distance(const Points& vertices, const std::vector<std::array<int, 3>>& triangles, const Vec3& a,
                  const Vec3& b, double cutoff) const;
  /// The same search pruned with the piece pa-pb of the segment a-b, for when the rest of a-b is
  /// known to be at least `cutoff` from every triangle: subtrees and triangles are skipped by their
  /// distance to pa-pb, each triangle reached is measured against the whole a-b (so a value below
  /// the cutoff is the very one distance() returns).
  double distance(const Points& vertices, const std::vector<std::array<int, 3>>& triangles, const Vec3& a,
                  const Vec3& b, const Vec3& pa, const Vec3& pb, double cutoff) const;


 private:
  struct Sphere {
    Vec3 centre;
    double radius;
  };
  TriangleTree tree_;
  std::vector<Sphere> spheres_;  // per position in tree_.order: the triangle's bounding sphere
  // Per position in tree_.order: the triangle's corners (a copy, so that a leaf's triangles are
  // read from one place rather than through the index and vertex arrays: fewer cache misses).
  std::vector<std::array<Vec3, 3>> corners_;
  std::vector<std::pair<Vec3, Vec3>> boxes_;  // per position in tree_.order: the triangle's box, grown by the margin
};

}  // namespace snakeplan::detail
