#include "triangle_tree.hpp"

#include <algorithm>

namespace snakeplan::detail {
namespace {

constexpr int kLeafSize = 4;

int build(const Points& vertices, const std::vector<std::array<int, 3>>& triangles, const std::vector<Vec3>& centroids,
          int first, int count, TriangleTree* tree) {
  std::vector<int>& order = tree->order;
  const int index = static_cast<int>(tree->nodes.size());
  tree->nodes.push_back({});
  Vec3 lo = vertices[triangles[order[first]][0]], hi = lo, clo = centroids[order[first]], chi = clo;
  for (int i = first; i < first + count; ++i) {
    for (int k : triangles[order[i]]) {
      lo = lo.cwiseMin(vertices[k]);
      hi = hi.cwiseMax(vertices[k]);
    }
    clo = clo.cwiseMin(centroids[order[i]]);
    chi = chi.cwiseMax(centroids[order[i]]);
  }
  tree->nodes[index].lo = lo.array() - tree->margin;
  tree->nodes[index].hi = hi.array() + tree->margin;
  if (count <= kLeafSize) {
    tree->nodes[index].first = first;
    tree->nodes[index].count = count;
    return index;
  }
  int axis = 0;
  (chi - clo).maxCoeff(&axis);
  const int half = count / 2;
  std::nth_element(order.begin() + first, order.begin() + first + half, order.begin() + first + count,
                   [&](int a, int b) { return centroids[a][axis] < centroids[b][axis]; });
  const int left = build(vertices, triangles, centroids, first, half, tree);
  const int right = build(vertices, triangles, centroids, first + half, count - half, tree);
  tree->nodes[index].left = left;
  tree->nodes[index].right = right;
  return index;
}

}  // namespace

TriangleTree build_triangle_tree(const Points& vertices, const std::vector<std::array<int, 3>>& triangles,
                                 double relative_margin) {
  TriangleTree tree;
  if (triangles.empty()) return tree;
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
  tree.margin = relative_margin * ((hi - lo).norm() + lo.cwiseAbs().maxCoeff() + hi.cwiseAbs().maxCoeff()) + 1e-12;
  tree.order.resize(triangles.size());
  for (size_t t = 0; t < tree.order.size(); ++t) tree.order[t] = static_cast<int>(t);
  tree.nodes.reserve(2 * triangles.size() / kLeafSize + 2);
  build(vertices, triangles, centroids, 0, static_cast<int>(triangles.size()), &tree);
  return tree;
}

}  // namespace snakeplan::detail
