#include "triangle_ray_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "snakeplan/distance.hpp"

namespace snakeplan::detail {
namespace {
constexpr int kLeafSize = 4;
}  // namespace

TriangleRayTree::TriangleRayTree(const Points& vertices, const std::vector<std::array<int, 3>>& triangles) {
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
  // Rounding in the hit test moves a hit by ~1e-16 of the coordinates; this is 1e-7 of the
  // mesh's size and position.
  margin_ = 1e-7 * ((hi - lo).norm() + lo.cwiseAbs().maxCoeff() + hi.cwiseAbs().maxCoeff()) + 1e-12;
  order_.resize(triangles.size());
  for (size_t t = 0; t < order_.size(); ++t) order_[t] = static_cast<int>(t);
  nodes_.reserve(2 * triangles.size() / kLeafSize + 2);
  build(vertices, triangles, centroids, 0, static_cast<int>(triangles.size()));
}

int TriangleRayTree::build(const Points& vertices, const std::vector<std::array<int, 3>>& triangles,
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

int TriangleRayTree::count_hits(const Points& vertices, const std::vector<std::array<int, 3>>& triangles,
                                const Vec3& origin, const Vec3& dir) const {
  if (nodes_.empty()) return 0;
  const Vec3 inv(1.0 / dir.x(), 1.0 / dir.y(), 1.0 / dir.z());
  int hits = 0;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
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
        const auto& t = triangles[order_[i]];
        hits += ray_hits_triangle(origin, dir, vertices[t[0]], vertices[t[1]], vertices[t[2]]) ? 1 : 0;
      }
    } else {  // median splits: depth <= log2(triangles) + 1, far below the stack size
      stack[top++] = node.left;
      stack[top++] = node.right;
    }
  }
  return hits;
}

}  // namespace snakeplan::detail
