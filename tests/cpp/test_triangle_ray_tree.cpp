// The inside test's triangle tree against the loop over every triangle.
#include <gtest/gtest.h>

#include <random>

#include "../../benchmarks/rib_mesh.hpp"
#include "../../cpp/src/triangle_ray_tree.hpp"
#include "snakeplan/distance.hpp"

namespace snakeplan {
namespace {

int brute_force_hits(const Obstacle& mesh, const Vec3& origin, const Vec3& dir) {
  int hits = 0;
  for (const auto& t : mesh.triangles)
    hits += ray_hits_triangle(origin, dir, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]) ? 1 : 0;
  return hits;
}

TEST(TriangleRayTree, CountsTheSameHitsAsEveryTriangle) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> x(20, 30), y(-45, 45), z(-5, 35), d(-1, 1);
  for (int k : {1, 3, 7}) {
    for (const Obstacle& box : bench::rib_obstacles(k)) {
      const detail::TriangleRayTree tree(box.vertices, box.triangles);
      int inside = 0;
      for (int trial = 0; trial < 400; ++trial) {
        const Vec3 origin(x(rng), y(rng), z(rng));
        // The inside test's direction, random directions, and axis-parallel ones (zero components).
        Vec3 dir = trial % 3 == 0 ? Vec3(0.5797, 0.5766, 0.5776) : Vec3(d(rng), d(rng), d(rng));
        if (trial % 7 == 0) dir = Vec3(0, 0, trial % 2 ? 1.0 : -1.0);
        const int expected = brute_force_hits(box, origin, dir);
        ASSERT_EQ(tree.count_hits(box.vertices, box.triangles, origin, dir), expected) << "k " << k << " trial " << trial;
        inside += expected % 2;
      }
      EXPECT_GE(inside, 0);
    }
  }
}

TEST(TriangleRayTree, ParityMatchesTheBoxForPointsInsideAndOut) {
  const Obstacle box = bench::tessellated_box(0, Vec3(0, 0, 0), Vec3(2, 4, 6), 5);
  const detail::TriangleRayTree tree(box.vertices, box.triangles);
  const Vec3 dir = Vec3(0.5797, 0.5766, 0.5776);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 7);
  for (int trial = 0; trial < 500; ++trial) {
    const Vec3 p(u(rng), u(rng), u(rng));
    const bool inside = p.x() > 0 && p.x() < 2 && p.y() > 0 && p.y() < 4 && p.z() > 0 && p.z() < 6;
    EXPECT_EQ(tree.count_hits(box.vertices, box.triangles, p, dir) % 2 == 1, inside) << p.transpose();
  }
}

}  // namespace
}  // namespace snakeplan
