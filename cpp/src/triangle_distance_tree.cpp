#include "triangle_distance_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "snakeplan/distance.hpp"

namespace snakeplan::detail {
namespace {

constexpr int kLeafSize = 4;

// Distance between the boxes [alo, ahi] and [blo, bhi] (0 if they overlap): a lower bound of
// the distance between any point of one and any point of the other.
double box_gap(const Vec3& alo, const Vec3& ahi, const Vec3& blo, const Vec3& bhi) {
  const Vec3 gap = (blo - ahi).cwiseMax(alo - bhi).cwiseMax(0.0);
  return gap.norm();
}

// A lower bound of the distance from the segment a-b (box [slo, shi]) to anything in the box
// [lo, hi]: the larger of the box-box gap and the gap to the box's circumscribed sphere.
double node_gap(const Vec3& a, const Vec3& b, const Vec3& slo, const Vec3& shi, const Vec3& lo, const Vec3& hi) {
  const Vec3 centre = 0.5 * (lo + hi);
  const double sphere = segment_point_distance(a, b, centre) - 0.5 * (hi - lo).norm();
  return std::max(box_gap(slo, shi, lo, hi), sphere);
}

}  // namespace

TriangleDistanceTree::TriangleDistanceTree(const Points& vertices, const std::vector<std::array<int, 3>>& triangles) {
  if (triangles.empty()) return;
  Vec3 lo = vertices[triangles[0][0]], hi = lo;
  std::vector<Vec3> centroids(triangles.size());
  for (size_t t = 0; t < triangles.size(); ++t) {
    centroids[t] = Vec3::Zero();
    for (int k : triangles[t]) {
      lo = lo.cwiseMin(vertices[k]);
      hi = hi.cwiseMax(vertices[k]);
      centroids[t] += vertices[k] / 3.0;
    }
  }
  // Boxes grown far beyond rounding (1e-9 of the mesh's size and position): a box's gap is then
  // a true lower bound of every computed triangle distance inside it.
  margin_ = 1e-9 * ((hi - lo).norm() + lo.cwiseAbs().maxCoeff() + hi.cwiseAbs().maxCoeff()) + 1e-12;
  order_.resize(triangles.size());
  for (size_t t = 0; t < order_.size(); ++t) order_[t] = static_cast<int>(t);
  nodes_.reserve(2 * triangles.size() / kLeafSize + 2);
  build(vertices, triangles, centroids, 0, static_cast<int>(triangles.size()));
  spheres_.resize(order_.size());
  for (size_t i = 0; i < order_.size(); ++i) {
    const auto& t = triangles[order_[i]];
    const Vec3 centre = (vertices[t[0]] + vertices[t[1]] + vertices[t[2]]) / 3.0;
    double radius = 0.0;
    for (int k : t) radius = std::max(radius, (vertices[k] - centre).norm());
    spheres_[i] = {centre, radius + margin_};
  }
}

int TriangleDistanceTree::build(const Points& vertices, const std::vector<std::array<int, 3>>& triangles,
                                std::vector<Vec3>& centroids, int first, int count) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back({});
  Vec3 lo = vertices[triangles[order_[first]][0]], hi = lo, clo = centroids[order_[first]], chi = clo;
  for (int i = first; i < first + count; ++i) {
    for (int k : triangles[order_[i]]) {
      lo = lo.cwiseMin(vertices[k]);
      hi = hi.cwiseMax(vertices[k]);
    }
    clo = clo.cwiseMin(centroids[order_[i]]);
    chi = chi.cwiseMax(centroids[order_[i]]);
  }
  nodes_[index].lo = lo.array() - margin_;
  nodes_[index].hi = hi.array() + margin_;
  if (count <= kLeafSize) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  int axis = 0;
  (chi - clo).maxCoeff(&axis);
  const int half = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + half, order_.begin() + first + count,
                   [&](int a, int b) { return centroids[a][axis] < centroids[b][axis]; });
  const int left = build(vertices, triangles, centroids, first, half);
  const int right = build(vertices, triangles, centroids, first + half, count - half);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

double TriangleDistanceTree::distance(const Points& vertices, const std::vector<std::array<int, 3>>& triangles,
                                      const Vec3& a, const Vec3& b, double cutoff) const {
  if (nodes_.empty()) return std::numeric_limits<double>::infinity();
  const Vec3 slo = a.cwiseMin(b), shi = a.cwiseMax(b);
  double best = cutoff;
  // Nearest child first, the farther one kept with its gap so it is skipped once best drops.
  struct Entry {
    int node;
    double gap;
  };
  Entry stack[128];
  int top = 0;
  stack[top++] = {0, node_gap(a, b, slo, shi, nodes_[0].lo, nodes_[0].hi)};
  while (top > 0) {
    const Entry entry = stack[--top];
    if (!(entry.gap < best)) continue;
    const Node& node = nodes_[entry.node];
    if (node.left < 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        // The triangle's circumscribed sphere (grown by the margin) first: most are skipped so.
        const Sphere& bound = spheres_[i];
        if (!(segment_point_distance(a, b, bound.centre) - bound.radius < best)) continue;
        const auto& t = triangles[order_[i]];
        best = std::min(best, segment_triangle_distance(a, b, vertices[t[0]], vertices[t[1]], vertices[t[2]]));
      }
      continue;
    }
    // Median splits: depth <= log2(triangles) + 1, far below the stack size.
    const double gl = node_gap(a, b, slo, shi, nodes_[node.left].lo, nodes_[node.left].hi);
    const double gr = node_gap(a, b, slo, shi, nodes_[node.right].lo, nodes_[node.right].hi);
    if (gl <= gr) {
      stack[top++] = {node.right, gr};
      stack[top++] = {node.left, gl};
    } else {
      stack[top++] = {node.left, gl};
      stack[top++] = {node.right, gr};
    }
  }
  return best;
}

}  // namespace snakeplan::detail
