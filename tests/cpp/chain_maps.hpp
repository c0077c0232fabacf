#pragma once
// Hand-built affine maps for tests, independent of the Python chaining code.
#include "snakeplan/affine_map.hpp"
#include "snakeplan/tank.hpp"

namespace snakeplan::test_support {

/// Two 4th-order segments from `entrance` through t1 to t2, C1 at t1 (Eq. 16): P2,1 = 2 t1 - P1,3.
/// Free: P1,1..P1,3 and P2,2..P2,3 (15 numbers), bounded by the box [lo, hi].
inline AffineMap two_segment_c1(const Vec3& entrance, const Vec3& t1, const Vec3& t2, const Vec3& lo,
                                const Vec3& hi) {
  AffineMap map;
  map.num_segments = 2;
  map.order = 4;
  const int dim = 15;
  map.A = Eigen::MatrixXd::Zero(30, dim);
  map.b = Eigen::VectorXd::Zero(30);
  auto row = [](int k, int i) { return (k * 5 + i) * 3; };
  map.b.segment(row(0, 0), 3) = entrance;
  for (int i = 1; i <= 3; ++i) map.A.block(row(0, i), (i - 1) * 3, 3, 3).setIdentity();
  map.b.segment(row(0, 4), 3) = t1;
  map.b.segment(row(1, 0), 3) = t1;
  map.A.block(row(1, 1), 6, 3, 3) = -Eigen::Matrix3d::Identity();
  map.b.segment(row(1, 1), 3) = 2.0 * t1;
  map.A.block(row(1, 2), 9, 3, 3).setIdentity();
  map.A.block(row(1, 3), 12, 3, 3).setIdentity();
  map.b.segment(row(1, 4), 3) = t2;
  for (int j = 0; j < dim; ++j) {
    map.lower.push_back(lo[j % 3]);
    map.upper.push_back(hi[j % 3]);
  }
  return map;
}

/// The paper's case 5.2 from the engine's chain_map: two C1 segments through (20, 15, 15) to
/// (50, 40, 0), free points in the tank's interior.
inline AffineMap paper_case_52_map(const Tank& tank) {
  ChainSpec spec;
  spec.entrance = tank.entrance;
  spec.targets = {Vec3(20, 15, 15), Vec3(50, 40, 0)};
  spec.lower = tank.interior().min_corner;
  spec.upper = tank.interior().max_corner;
  AffineMap map;
  if (!chain_map(spec, &map).ok()) return AffineMap{};
  return map;
}

}  // namespace snakeplan::test_support
