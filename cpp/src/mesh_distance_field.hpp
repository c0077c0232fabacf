#pragma once
// A distance field of one static mesh on a regular grid of its local frame, for cheap conservative
// clearance tests. Every node n holds a LOWER BOUND v(n) of the signed distance sd from n to the
// surface (negative inside a closed mesh; unsigned for an open one), rounded down to float and
// reduced by a tolerance far above rounding. The signed distance is 1-Lipschitz, so for every
// point p and every node n: sd(p) >= v(n) - |p - n|; outside the mesh's bounding box also
// sd(p) >= the distance to the box. Nothing is sampled: every answer is a proven bound.
#include <array>
#include <vector>

#include "snakeplan/types.hpp"
#include "triangle_distance_tree.hpp"
#include "triangle_ray_tree.hpp"

namespace snakeplan::detail {

class MeshDistanceField {
 public:
  MeshDistanceField() = default;
  /// The grid covers the mesh's box grown by `reach`; node values are capped at `reach` (a cap is
  /// still a lower bound). `spacing` grows until the grid has at most `max_nodes` nodes.
  /// `inside`: the ray-parity tree of a closed mesh (signed values), or null for an open mesh.
  MeshDistanceField(const Points& vertices, const std::vector<std::array<int, 3>>& triangles,
                    const TriangleDistanceTree& tree, const TriangleRayTree* inside, double spacing, double reach,
                    long max_nodes);

  bool empty() const { return values_.empty(); }
  double spacing() const { return h_; }
  /// Node values are capped at this (so lower_bound(p) < max(reach(), distance from p to the box)).
  double reach() const { return reach_; }
  long num_nodes() const { return static_cast<long>(values_.size()); }

  /// A lower bound of the signed distance from p (local frame) to the surface: the best of the
  /// bounds from the 8 corners of p's cell (and the box).
  double lower_bound(const Vec3& p) const;
  /// A cheaper, looser one: from the node nearest p only (p clamped into the grid).
  double quick_bound(const Vec3& p) const;
  /// An estimate of the UNSIGNED distance from p to the surface, not a bound (it only decides
  /// whether an exact search is worth running): the trilinear interpolation of |v| in p's cell,
  /// where |v(n)| below the reach is the distance at n to float rounding (every node search below
  /// the reach is exact, see the constructor); +inf next to a capped node. Exact for a plane.
  double upper_estimate(const Vec3& p) const;

  /// Sphere tracing from both ends of the segment a-b with the bound above: true when every point
  /// of it is proven outside the mesh and farther than t > 0 from the surface. Otherwise false, and
  /// [*s0, *s1] (distances from a along the segment) holds every point not proven so; the pieces
  /// [0, *s0) and (*s1, |ab|] are proven (so when either is non-empty, the segment is outside a
  /// closed mesh unless it crosses the surface).
  bool clears(const Vec3& a, const Vec3& b, double t, double* s0, double* s1) const;

 private:
  Vec3 origin_ = Vec3::Zero();          // node (0, 0, 0)
  Vec3 box_lo_ = Vec3::Zero(), box_hi_ = Vec3::Zero();  // the mesh's bounding box
  double h_ = 0.0, inv_h_ = 0.0, tolerance_ = 0.0, reach_ = 0.0;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<float> values_;  // x fastest
};

}  // namespace snakeplan::detail
