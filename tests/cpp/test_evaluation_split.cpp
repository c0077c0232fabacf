// The split evaluation (pose ranges on threads) against the one-pass evaluator.
#include <gtest/gtest.h>

#include <random>

#include "random_paths.hpp"
#include "snakeplan/evaluation_split.hpp"

namespace snakeplan {
namespace {

CollisionWorld cluttered_world(std::mt19937_64& rng) {
  std::vector<Obstacle> obstacles = paper_obstacles();
  std::uniform_real_distribution<double> x(-60, 60), y(-40, 40), z(0, 30), r(0.5, 4.0);
  for (int i = 0; i < 30; ++i) obstacles.push_back(Obstacle::sphere(100 + i, Vec3(x(rng), y(rng), z(rng)), r(rng)));
  obstacles.push_back(Obstacle::box(200, Vec3(x(rng), y(rng), 5), Vec3(3, 4, 5)));
  CollisionWorld world;
  EXPECT_TRUE(CollisionWorld::build(Tank{}, obstacles, 2.0, 1.0, &world).ok());
  return world;
}

// Every field but clearance_checks (a diagnostic: each range prunes on its own) and the
// clearance's attribution on exact ties.
void expect_same(const PathEvaluation& a, const PathEvaluation& b, const std::string& what) {
  EXPECT_EQ(a.status, b.status) << what;
  EXPECT_EQ(a.message, b.message) << what;
  EXPECT_EQ(a.feasible, b.feasible) << what;
  EXPECT_EQ(a.max_theta, b.max_theta) << what;
  EXPECT_EQ(a.max_theta_step, b.max_theta_step) << what;
  EXPECT_EQ(a.max_theta_joint, b.max_theta_joint) << what;
  EXPECT_EQ(a.min_clearance, b.min_clearance) << what;
  EXPECT_EQ(a.workspace_violation, b.workspace_violation) << what;
  EXPECT_EQ(a.workspace_step, b.workspace_step) << what;
  EXPECT_EQ(a.entrance_violation, b.entrance_violation) << what;
  EXPECT_EQ(a.entrance_step, b.entrance_step) << what;
  EXPECT_EQ(a.max_base_s, b.max_base_s) << what;
  EXPECT_EQ(a.feed_excess, b.feed_excess) << what;
  EXPECT_EQ(a.violation, b.violation) << what;
  EXPECT_EQ(a.num_poses, b.num_poses) << what;
}

TEST(SplitEvaluation, EqualsOnePassForAnyChunkingAndThreadCount) {
  std::mt19937_64 rng(77);
  const CollisionWorld world = cluttered_world(rng);
  Manipulator arm;
  for (int trial = 0; trial < 6; ++trial) {
    const BezierChain chain{{test_support::random_tank_curve(rng)}};
    const std::string what = test_support::describe(chain.segments[0]);
    for (int substeps : {1, 10}) {
      PathEvaluator one_pass(arm, world, GuideOptions{}, EvaluationOptions{substeps});
      const PathEvaluation expected = one_pass.evaluate(chain);
      for (int chunks : {1, 3, 64}) {
        SplitEvaluator split(arm, world, GuideOptions{}, EvaluationOptions{substeps}, chunks);
        const PathEvaluation serial = split.evaluate(chain, 1), threaded = split.evaluate(chain, 2);
        expect_same(serial, expected, what + " chunks " + std::to_string(chunks));
        expect_same(threaded, serial, what + " 2 threads");
        EXPECT_EQ(threaded.clearance_step, serial.clearance_step);
        EXPECT_EQ(threaded.clearance_link, serial.clearance_link);
        EXPECT_EQ(threaded.clearance_obstacle_id, serial.clearance_obstacle_id);
        EXPECT_EQ(threaded.clearance_checks, serial.clearance_checks);
      }
    }
  }
}

// Approach checks read each target's tip link from the range that holds its pose: the same
// approach fields as one pass, for chains of two segments (targets at the middle and the end).
TEST(SplitEvaluation, ApproachesEqualOnePass) {
  std::mt19937_64 rng(91);
  const CollisionWorld world = cluttered_world(rng);
  Manipulator arm;
  std::uniform_real_distribution<double> tolerance(0.05, 1.2);
  for (int trial = 0; trial < 4; ++trial) {
    BezierCurve first = test_support::random_tank_curve(rng), second = test_support::random_tank_curve(rng);
    const Vec3 shift = first.control_points.back() - second.control_points.front();
    for (Vec3& p : second.control_points) p += shift;
    const BezierChain chain{{first, second}};
    const std::string what = test_support::describe(first) + " then " + test_support::describe(second);
    for (int substeps : {1, 4}) {
      EvaluationOptions options{substeps};
      options.approaches = {{0, Vec3(0, 0, -1), tolerance(rng)}, {1, Vec3(1, 0, 0).normalized(), tolerance(rng)}};
      PathEvaluator one_pass(arm, world, GuideOptions{}, options);
      const PathEvaluation expected = one_pass.evaluate(chain);
      for (int chunks : {1, 3, 7}) {
        SplitEvaluator split(arm, world, GuideOptions{}, options, chunks);
        for (int threads : {1, 2}) {
          const PathEvaluation got = split.evaluate(chain, threads);
          const std::string where = what + " substeps " + std::to_string(substeps) + " chunks " + std::to_string(chunks) +
                                    " threads " + std::to_string(threads);
          expect_same(got, expected, where);
          EXPECT_EQ(got.approach_excess, expected.approach_excess) << where;
          EXPECT_EQ(got.approach_target, expected.approach_target) << where;
          EXPECT_EQ(got.approach_angle, expected.approach_angle) << where;
        }
      }
    }
  }
}

TEST(SplitEvaluation, ReportsTheFirstFailingPoseLikeOnePass) {
  GuidePath path;
  ASSERT_TRUE(guide_path_from_polyline({Vec3(0, 0, 0), Vec3(0, 0, 10), Vec3(5, 0, 15), Vec3(5, 0, 80)}, &path).ok());
  CollisionWorld world;
  ASSERT_TRUE(CollisionWorld::build(Tank{}, {}, 2.0, 1.0, &world).ok());
  Manipulator arm;
  PathEvaluator one_pass(arm, world);
  SplitEvaluator split(arm, world, GuideOptions{}, EvaluationOptions{}, 3);
  const PathEvaluation expected = one_pass.evaluate(path), got = split.evaluate(path, 2);
  EXPECT_NE(expected.status, Status::Ok);
  expect_same(got, expected, "too short");
}

}  // namespace
}  // namespace snakeplan
