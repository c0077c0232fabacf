#include "triangle_distance_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "segment_box_gap.hpp"
#include "snakeplan/distance.hpp"

namespace snakeplan::detail {
namespace {

// A lower bound of the squared distance from the segment a-b to anything in the box [lo, hi]
// (boxes are grown far beyond rounding), for a node worth visiting, else +inf (the node is
// skipped): the gap between the box and the segment's own box when it is not below `best`
// (compared squared, best > 0), else the exact segment-box distance (the sort-free closed form of
// segment_box_gap.hpp, equal to segment_aabb_distance to rounding). Squares, not distances: the
// pruning compares them with best^2 (rounding far below the boxes' margin), no square root.
// (smin, smax: the segment's own box, a.cwiseMin(b) and a.cwiseMax(b), formed once per search.)
double node_gap2(const Vec3& smin, const Vec3& smax, const SegmentBoxGap& exact, const Vec3& lo, const Vec3& hi,
                 double best2) {
  const double gap2 = (lo - smax).cwiseMax(smin - hi).cwiseMax(0.0).squaredNorm();
  return gap2 < best2 ? exact.squared(lo, hi) : std::numeric_limits<double>::infinity();
}

}  // namespace

// Boxes grown far beyond rounding (1e-9 of the mesh's size and position): a box's gap is then a
// true lower bound of every computed triangle distance inside it.
TriangleDistanceTree::TriangleDistanceTree(const Points& vertices, const std::vector<std::array<int, 3>>& triangles)
    : tree_(build_triangle_tree(vertices, triangles, 1e-9)) {
  spheres_.resize(tree_.order.size());
  corners_.resize(tree_.order.size());
  boxes_.resize(tree_.order.size());
  for (size_t i = 0; i < tree_.order.size(); ++i) {
    const auto& t = triangles[tree_.order[i]];
    corners_[i] = {vertices[t[0]], vertices[t[1]], vertices[t[2]]};
    const Vec3 centre = (vertices[t[0]] + vertices[t[1]] + vertices[t[2]]) / 3.0;
    double radius = 0.0;
    for (int k : t) radius = std::max(radius, (vertices[k] - centre).norm());
    spheres_[i] = {centre, radius + tree_.margin};
    const Vec3 lo = vertices[t[0]].cwiseMin(vertices[t[1]]).cwiseMin(vertices[t[2]]);
    const Vec3 hi = vertices[t[0]].cwiseMax(vertices[t[1]]).cwiseMax(vertices[t[2]]);
    boxes_[i] = {lo.array() - tree_.margin, hi.array() + tree_.margin};
  }
}

double TriangleDistanceTree::distance(const Points& vertices, const std::vector<std::array<int, 3>>& triangles,
                                      const Vec3& a, const Vec3& b, double cutoff) const {
  return distance(vertices, triangles, a, b, a, b, cutoff);
}

// The mesh the tree was built from (vertices, triangles) is read from the tree's own copy.
double TriangleDistanceTree::distance(const Points& /*vertices*/, const std::vector<std::array<int, 3>>& /*triangles*/,
                                      const Vec3& a, const Vec3& b, const Vec3& pa, const Vec3& pb,
                                      double cutoff) const {
  if (tree_.nodes.empty()) return std::numeric_limits<double>::infinity();
  double best = cutoff;
  // Every triangle distance is >= 0: below a cutoff <= 0 nothing is found (as every box's gap is
  // >= 0); beyond, the squared gaps are compared with best^2 (best > 0 from here on, or 0 once a
  // triangle touches: then nothing is nearer).
  if (!(best > 0.0)) return best;
  const SegmentBoxGap exact(pa, pb);
  const Vec3 smin = pa.cwiseMin(pb), smax = pa.cwiseMax(pb);
  // Nearest child first, the farther one kept with its squared gap so it is skipped once best drops.
  struct Entry {
    int node;
    double gap2;
  };
  Entry stack[128];
  int top = 0;
  double best2 = best * best;
  stack[top++] = {0, node_gap2(smin, smax, exact, tree_.nodes[0].lo, tree_.nodes[0].hi, best2)};
  while (top > 0) {
    const Entry entry = stack[--top];
    if (!(entry.gap2 < best2)) continue;
    const TriangleTree::Node& node = tree_.nodes[entry.node];
    if (node.left < 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        // The triangle's circumscribed sphere (grown by the margin) first: most are skipped so
        // (|segment - centre| < best + radius, compared squared: both sides are >= 0).
        const Sphere& bound = spheres_[i];
        const double reach = best + bound.radius;
        if (!((pa + segment_nearest_parameter(pa, pb, bound.centre) * (pb - pa) - bound.centre).squaredNorm() <
              reach * reach))
          continue;
        // Then its box (grown by the margin; tight for the flat, axis-aligned faces of CAD meshes).
        if (!(exact.squared(boxes_[i].first, boxes_[i].second) < best2)) continue;
        const auto& t = corners_[i];
        const double d = segment_triangle_distance(a, b, t[0], t[1], t[2]);
        if (d < best) {
          best = d;
          best2 = d * d;
        }
      }
      continue;
    }
    // Median splits: depth <= log2(triangles) + 1, far below the stack size.
    const double gl = node_gap2(smin, smax, exact, tree_.nodes[node.left].lo, tree_.nodes[node.left].hi, best2);
    const double gr = node_gap2(smin, smax, exact, tree_.nodes[node.right].lo, tree_.nodes[node.right].hi, best2);
    // A skipped child (+inf) is not stacked.
    if (gl <= gr) {
      if (gr < best2) stack[top++] = {node.right, gr};
      if (gl < best2) stack[top++] = {node.left, gl};
    } else {
      if (gl < best2) stack[top++] = {node.left, gl};
      if (gr < best2) stack[top++] = {node.right, gr};
    }
  }
  return best;
}

}  // namespace snakeplan::detail
