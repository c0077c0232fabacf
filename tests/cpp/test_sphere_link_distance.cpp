// The clearance pass's sphere kernel (sphere_link_distance.hpp): bit for bit the distances of
// segment_point_distance, the first smallest as a one-by-one scan finds it (AVX2 and scalar), and
// the pruned evaluation naming the brute force's link on scenes with exact ties.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "../../cpp/src/sphere_link_distance.hpp"
#include "random_paths.hpp"
#include "snakeplan/collision_world.hpp"
#include "snakeplan/distance.hpp"
#include "snakeplan/evaluation.hpp"

namespace snakeplan {
namespace {

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// Joints of random links near `p`: long and short ones, degenerate ones (both ends equal or a
// hair apart), nearest points before, on and past the link, large and signed-zero coordinates.
Points random_joints(std::mt19937_64& rng, const Vec3& p, int count) {
  std::uniform_real_distribution<double> u(-1, 1), kind(0, 1);
  Points joints;
  joints.push_back(p + 20.0 * Vec3(u(rng), u(rng), u(rng)));
  for (int k = 0; k < count; ++k) {
    const Vec3& a = joints.back();
    const double t = kind(rng);
    Vec3 b;
    if (t < 0.05) b = a;
    else if (t < 0.1) b = a + 1e-300 * Vec3(u(rng), u(rng), u(rng));
    else if (t < 0.15) b = a + 1e-9 * Vec3(u(rng), u(rng), u(rng));
    else if (t < 0.2) b = 1e6 * Vec3(u(rng), u(rng), u(rng));
    else if (t < 0.25) b = Vec3(-0.0, 0.0, -0.0);
    else if (t < 0.3) b = p;  // the point itself: distance 0
    else b = a + 9.0 * Vec3(u(rng), u(rng), u(rng));
    joints.push_back(b);
  }
  return joints;
}

TEST(SphereLinkDistance, LinkPointDistanceHasSegmentPointDistancesBits) {
  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> u(-30, 30);
  long compared = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec3 p(u(rng), u(rng), u(rng));
    const Points joints = random_joints(rng, p, 50);
    for (size_t k = 0; k + 1 < joints.size(); ++k, ++compared)
      ASSERT_EQ(bits(detail::link_point_distance(joints[k].data(), p.data())),
                bits(segment_point_distance(joints[k], joints[k + 1], p)))
          << "trial " << trial << " link " << k;
  }
  EXPECT_EQ(compared, 100000);
}

// The reference: one by one, each value only when strictly below the best so far.
detail::NearestLink sequential(const Points& joints, const std::vector<int>& links, const Vec3& p, double radius,
                               double inflation) {
  detail::NearestLink best;
  for (size_t k = 0; k < links.size(); ++k) {
    const double c = segment_point_distance(joints[links[k]], joints[links[k] + 1], p) - radius - inflation;
    if (c < best.clearance) best = detail::NearestLink{c, static_cast<int>(k)};
  }
  return best;
}

TEST(SphereLinkDistance, NearestLinkIsTheFirstSmallestBothWays) {
  std::mt19937_64 rng(777);
  std::uniform_real_distribution<double> u(-30, 30), r(0.0, 3.0);
  std::uniform_int_distribution<int> count_of(0, 23);
  const bool avx2 = detail::cpu_has_avx2();
  int ties = 0, nans = 0, none = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Vec3 p(u(rng), u(rng), u(rng));
    Points joints = random_joints(rng, p, 30);
    if (trial % 50 == 0) joints[3].x() = std::numeric_limits<double>::quiet_NaN();
    std::uniform_int_distribution<int> link_of(0, 29);
    std::vector<int> links(count_of(rng));
    for (int& l : links) l = link_of(rng);  // repeats: exact ties at different positions
    const double radius = r(rng), inflation = 3.0;
    const detail::NearestLink expected = sequential(joints, links, p, radius, inflation);
    const detail::NearestLink scalar = detail::nearest_link_scalar(joints.data()->data(), links.data(),
                                                                   static_cast<int>(links.size()), p.data(), radius, inflation);
    ASSERT_EQ(scalar.index, expected.index) << "trial " << trial;
    ASSERT_EQ(bits(scalar.clearance), bits(expected.clearance)) << "trial " << trial;
#if defined(__x86_64__) && defined(__GNUC__)
    if (avx2) {
      const detail::NearestLink wide = detail::nearest_link_avx2(joints.data()->data(), links.data(),
                                                                 static_cast<int>(links.size()), p.data(), radius, inflation);
      ASSERT_EQ(wide.index, expected.index) << "trial " << trial;
      ASSERT_EQ(bits(wide.clearance), bits(expected.clearance)) << "trial " << trial;
    }
#endif
    if (expected.index < 0) ++none;
    for (size_t k = 0; k < links.size(); ++k)
      if (expected.index >= 0 && static_cast<int>(k) > expected.index && links[k] == links[expected.index]) {
        ++ties;
        break;
      }
    for (int l : links) nans += l == 2 || l == 3 ? trial % 50 == 0 : 0;
  }
  // The cases the tie and NaN rules are about did occur.
  EXPECT_GT(ties, 1000);
  EXPECT_GT(nans, 10);
  EXPECT_GT(none, 100);
  if (!avx2) GTEST_SKIP() << "no AVX2 on this CPU: only the scalar path was checked";
}

// Spheres only, each given twice (same centre and radius, the second with a later index): every
// clearance has an exact tie on another obstacle, and the pruned evaluation must name the brute
// force's pose, link and obstacle (the first in (obstacle, pose, link) order).
TEST(SphereLinkDistance, PrunedEvaluationNamesTheBruteForcesLinkUnderTies) {
  std::mt19937_64 rng(90210);
  std::uniform_real_distribution<double> x(-60, 60), y(-40, 40), z(0, 30), size(0.2, 3.0);
  int compared = 0, touching = 0;
  for (int scene = 0; scene < 30; ++scene) {
    std::vector<Obstacle> obstacles;
    for (int k = 0; k < 40; ++k) {
      const Vec3 c(x(rng), y(rng), z(rng));
      const double radius = size(rng);
      obstacles.push_back(Obstacle::sphere(2 * k, c, radius));
      obstacles.push_back(Obstacle::sphere(2 * k + 1, c, radius));
    }
    CollisionWorld world;
    ASSERT_TRUE(CollisionWorld::build(Tank{}, obstacles, 2.0, 1.0, &world).ok());
    PathEvaluator evaluator(Manipulator{}, world);
    for (int trial = 0; trial < 4; ++trial) {
      GuidePath path;
      ASSERT_TRUE(build_guide_path(BezierChain{{test_support::random_tank_curve(rng)}}, Manipulator{}, GuideOptions{}, &path).ok());
      const PathEvaluation pruned = evaluator.evaluate(path), brute = evaluator.evaluate_brute_force(path);
      ASSERT_EQ(bits(pruned.min_clearance), bits(brute.min_clearance)) << "scene " << scene << " trial " << trial;
      ASSERT_EQ(pruned.clearance_obstacle_id, brute.clearance_obstacle_id) << "scene " << scene << " trial " << trial;
      ASSERT_EQ(pruned.clearance_step, brute.clearance_step) << "scene " << scene << " trial " << trial;
      ASSERT_EQ(pruned.clearance_link, brute.clearance_link) << "scene " << scene << " trial " << trial;
      EXPECT_EQ(pruned.clearance_obstacle_id % 2, 0);  // the first of the pair
      ++compared;
      touching += pruned.min_clearance < 0.0;
    }
  }
  EXPECT_EQ(compared, 120);
  EXPECT_GT(touching, 10);  // penetrations as well as clear passes
}

}  // namespace
}  // namespace snakeplan
