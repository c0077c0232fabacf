// Mesh clearance through the triangle distance tree (issue 14): segment-triangle distance against
// dense sampling, link_clearance on the rib meshes against FCL's distance on random links, the
// early-stopping query against the exact value, and whole evaluations against brute force.
// Every failure prints the whole case.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <sstream>

#include "../../benchmarks/rib_mesh.hpp"
#include "mesh_cases.hpp"
#include "snakeplan/distance.hpp"
#include "snakeplan/evaluation.hpp"
#include "snakeplan/world.hpp"

namespace snakeplan {
namespace {

using namespace mesh_cases;  // NOLINT: the shared helpers and the rib's link radius and margin

// Reference: the segment and the triangle sampled on fine grids (an upper bound, within the
// grid's spacing of the true distance), and 0 when a sampled segment piece crosses the plane
// inside the triangle.
double sampled_distance(const Vec3& a, const Vec3& b, const Vec3& t0, const Vec3& t1, const Vec3& t2) {
  double best = 1e300;
  constexpr int kSeg = 120, kTri = 60;
  for (int i = 0; i <= kSeg; ++i) {
    const Vec3 p = a + (b - a) * (static_cast<double>(i) / kSeg);
    for (int u = 0; u <= kTri; ++u)
      for (int v = 0; u + v <= kTri; ++v) {
        const Vec3 q = t0 + (t1 - t0) * (static_cast<double>(u) / kTri) + (t2 - t0) * (static_cast<double>(v) / kTri);
        best = std::min(best, (p - q).norm());
      }
  }
  return best;
}

TEST(MeshClearance, SegmentTriangleDistanceAgainstSampling) {
  std::mt19937_64 rng(1414);
  std::uniform_real_distribution<double> coord(-3, 3);
  for (int c = 0; c < 60; ++c) {
    const Vec3 t0(coord(rng), coord(rng), coord(rng)), t1(coord(rng), coord(rng), coord(rng)),
        t2(coord(rng), coord(rng), coord(rng));
    const Vec3 a(coord(rng), coord(rng), coord(rng)), b(coord(rng), coord(rng), coord(rng));
    const double exact = segment_triangle_distance(a, b, t0, t1, t2);
    const double sampled = sampled_distance(a, b, t0, t1, t2);
    // The grids are within (|ab| / 120 + edge / 60) of every point: sampled - exact is in [0, that].
    const double spacing = (b - a).norm() / 120 + std::max({(t1 - t0).norm(), (t2 - t0).norm()}) / 60 * 1.5;
    const std::string what = "case " + std::to_string(c) + ": segment " + show(a) + "-" + show(b) + " triangle " +
                             show(t0) + " " + show(t1) + " " + show(t2);
    EXPECT_LE(exact, sampled + 1e-12) << what;
    EXPECT_GE(exact, sampled - spacing) << what;
  }
}

CollisionWorld rib_world(int k) {
  CollisionWorld world;
  const Outcome ok = CollisionWorld::build(Tank{}, bench::rib_obstacles(k), kLinkRadius, kMargin, &world);
  EXPECT_TRUE(ok.ok()) << ok.message;
  return world;
}

bool inside_box(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  return (p - lo).minCoeff() > 0.0 && (hi - p).minCoeff() > 0.0;
}

// Random 9 cm links around closed box meshes: the tree's clearance equals FCL's distance when
// apart, minus the axis's distance to the surface twice... i.e. -(distance) - inflation when the
// link lies inside (the boxes' closed form says which), has FCL's sign when overlapping, and the
// early-stopping query agrees with it.
void expect_links_match_fcl(const std::vector<Obstacle>& boxes, const std::vector<std::pair<Vec3, Vec3>>& extents,
                            const Vec3& lo, const Vec3& hi, int cases, std::uint64_t seed, int counts[3]) {
  CollisionWorld world;
  ASSERT_TRUE(CollisionWorld::build(Tank{}, boxes, kLinkRadius, kMargin, &world).ok());
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(lo.x(), hi.x()), y(lo.y(), hi.y()), z(lo.z(), hi.z()), threshold(-3, 8);
  for (int c = 0; c < cases; ++c) {
    const Vec3 a(x(rng), y(rng), z(rng));
    const Vec3 b = a + 9.0 * random_unit(rng);
    for (int o = 0; o < world.num_obstacles(); ++o) {
      const double ours = world.link_clearance(a, b, o);
      const double fcl = world.link_clearance_fcl(a, b, o);
      const bool in = inside_box(a, extents[o].first, extents[o].second) && inside_box(b, extents[o].first, extents[o].second);
      const std::string what = "case " + std::to_string(c) + " obstacle " + std::to_string(o) + ": link " + show(a) +
                               "-" + show(b) + " ours " + std::to_string(ours) + " fcl " + std::to_string(fcl);
      if (fcl > 1e-6 && !in) {
        ++counts[0];
        ASSERT_NEAR(ours, fcl, 1e-6) << what;
      } else if (fcl > 1e-6 && in) {
        ++counts[1];
        ASSERT_NEAR(ours, -fcl - 2.0 * kInflation, 1e-6) << what;  // minus (axis distance) minus inflation
      } else {
        ++counts[2];
        ASSERT_LE(ours, 1e-6) << what;
      }
      const double t = threshold(rng);
      const double below = world.link_clearance_below(a, b, o, t);
      if (ours < t)
        ASSERT_EQ(below, ours) << what << " threshold " << t;
      else
        ASSERT_GE(below, t) << what << " threshold " << t;
    }
  }
}

// Beyond the threshold link_clearance_below answers "some value >= threshold": never below it by
// rounding (distance - inflation with distance = threshold + inflation can round below the
// threshold; recorded as a clearance it gave a wrong minimum: random_invariants --seed 1 --only
// 364, on a 4-vertex mesh).
TEST(MeshClearance, BelowThresholdNeverRoundsBelowIt) {
  const CollisionWorld world = rib_world(1);
  std::mt19937_64 rng(365);
  std::uniform_real_distribution<double> threshold(0.0, 40.0);
  const Vec3 a(-50, 0, 15), b(-41, 0, 15);  // 65 cm from the plate
  for (int o = 0; o < world.num_obstacles(); ++o) {
    const double exact = world.link_clearance(a, b, o);
    for (int c = 0; c < 2000; ++c) {
      const double t = threshold(rng);
      const double below = world.link_clearance_below(a, b, o, t);
      ASSERT_GE(below, t) << "obstacle " << o << " threshold " << t << " exact " << exact;
    }
  }
}

TEST(MeshClearance, RibAndCubeLinksAgainstFclDistance) {
  int counts[3] = {0, 0, 0};  // apart, inside, overlapping
  const std::vector<std::pair<Vec3, Vec3>> rib = {
      {{24, -40, 0}, {26, 7, 30}}, {{24, 23, 0}, {26, 40, 30}}, {{24, 7, 0}, {26, 23, 12}}, {{24, 7, 28}, {26, 23, 30}}};
  expect_links_match_fcl(bench::rib_obstacles(3), rib, Vec3(14, -10, -2), Vec3(36, 40, 32), 150, 2026, counts);
  const Vec3 lo(-20, -20, 2), hi(20, 20, 28);
  expect_links_match_fcl({welded(bench::tessellated_box(0, lo, hi, 3))}, {{lo, hi}}, Vec3(-25, -25, 0), Vec3(25, 25, 30), 150,
                         2027, counts);
  EXPECT_GT(counts[0], 100);
  EXPECT_GT(counts[1], 10);
  EXPECT_GT(counts[2], 10);
}

// Whole evaluations through the rib (k x k quads per face): the pruned pass (links settled in
// groups by their polyline segments, the distance field when k >= 7) gives the brute-force result
// (every link of every pose against every mesh, exact) field for field, and FCL's distance at
// the pair it names agrees (to FCL's tolerance; on overlap both say so).
void expect_evaluations_match_brute_force(int k, unsigned seed, int cases) {
  const CollisionWorld world = rib_world(k);
  const Manipulator arm;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> wiggle(-6, 6);
  PathEvaluator evaluator(arm, world);
  int feasible = 0;
  for (int c = 0; c < cases; ++c) {
    const BezierChain chain{{BezierCurve{{Vec3(0, 0, 0), Vec3(3 + wiggle(rng), 5 + wiggle(rng), 20),
                                          Vec3(25 + wiggle(rng), 15 + wiggle(rng), 20 + wiggle(rng)),
                                          Vec3(42, 26 + wiggle(rng), 20 + wiggle(rng)), Vec3(50, 30, 0)}}}};
    GuidePath path;
    ASSERT_TRUE(build_guide_path(chain, arm, GuideOptions{}, &path).ok());
    const PathEvaluation fast = evaluator.evaluate(path);
    const PathEvaluation brute = evaluator.evaluate_brute_force(path);
    const std::string what = "k " + std::to_string(k) + " case " + std::to_string(c) + ": control points " +
                             show(chain.segments[0].control_points[1]) + " " +
                             show(chain.segments[0].control_points[2]) + " " + show(chain.segments[0].control_points[3]);
    ASSERT_EQ(fast.feasible, brute.feasible) << what;
    ASSERT_EQ(fast.min_clearance, brute.min_clearance) << what;
    ASSERT_EQ(fast.clearance_step, brute.clearance_step) << what;
    ASSERT_EQ(fast.clearance_link, brute.clearance_link) << what;
    ASSERT_EQ(fast.clearance_obstacle_id, brute.clearance_obstacle_id) << what;
    ASSERT_LT(fast.clearance_checks, brute.clearance_checks) << what;
    // FCL's own distance at the pair named (every pair is against FCL in RibAndCubeLinks...).
    const Points& joints = evaluator.last_joints();  // the brute force's motion: the same poses
    const size_t at = static_cast<size_t>(fast.clearance_step) * (arm.num_links + 1) + fast.clearance_link;
    const double by_fcl = world.link_clearance_fcl(joints[at], joints[at + 1], world.index_of_id(fast.clearance_obstacle_id));
    if (fast.min_clearance > 0.0)
      EXPECT_NEAR(fast.min_clearance, by_fcl, 1e-6) << what;
    else
      EXPECT_LE(by_fcl, 1e-6) << what;
    feasible += fast.min_clearance > 0.0;
  }
  EXPECT_GT(feasible, 0);
  EXPECT_LT(feasible, cases);
}

TEST(MeshClearance, EvaluationsMatchBruteForce) { expect_evaluations_match_brute_force(2, 77, 12); }

TEST(MeshClearance, EvaluationsWithDistanceFieldMatchBruteForce) {
  expect_evaluations_match_brute_force(10, 80, 6);  // 4,800 triangles: with a field
}

}  // namespace
}  // namespace snakeplan
