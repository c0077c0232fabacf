// find_blockers: one entry per violated constraint, with the evaluation's indices, and the
// blockers of a real evaluation agree with its measured fields.
#include <gtest/gtest.h>

#include "snakeplan/blockers.hpp"

namespace snakeplan {
namespace {

PathEvaluation feasible_evaluation() {
  PathEvaluation e;
  e.feasible = true;
  e.max_theta = 0.1;
  e.min_clearance = 2.0;
  e.violation = 0.0;
  return e;
}

TEST(Blockers, NoneWhenFeasibleOrInvalid) {
  const Manipulator arm;
  EXPECT_TRUE(find_blockers(feasible_evaluation(), arm).empty());
  PathEvaluation invalid;
  invalid.status = Status::ErrorInvalidParameter;
  EXPECT_TRUE(find_blockers(invalid, arm).empty());
}

TEST(Blockers, EveryViolatedConstraintInOrderWithItsIndices) {
  Manipulator arm;
  arm.theta_max = deg_to_rad(30.0);
  PathEvaluation e = feasible_evaluation();
  e.feasible = false;
  e.max_theta = deg_to_rad(33.0);
  e.max_theta_joint = 7;
  e.max_theta_step = 323;
  e.min_clearance = -0.25;
  e.clearance_link = 11;
  e.clearance_obstacle_id = 17;
  e.clearance_step = 52;
  e.workspace_violation = 0.5;
  e.workspace_link = 3;
  e.workspace_step = 9;
  e.max_base_s = 120.0;
  e.feed_excess = 12.0;
  const std::vector<Blocker> b = find_blockers(e, arm);
  ASSERT_EQ(b.size(), 4u);
  EXPECT_EQ(b[0].kind, BlockerKind::BendLimit);
  EXPECT_EQ(b[0].joint, 7);
  EXPECT_EQ(b[0].pose, 323);
  EXPECT_NEAR(b[0].excess, deg_to_rad(3.0), 1e-12);
  EXPECT_EQ(b[1].kind, BlockerKind::Obstacle);
  EXPECT_EQ(b[1].obstacle_id, 17);
  EXPECT_EQ(b[1].link, 11);
  EXPECT_EQ(b[1].pose, 52);
  EXPECT_DOUBLE_EQ(b[1].excess, 0.25);
  EXPECT_EQ(b[2].kind, BlockerKind::Tank);
  EXPECT_EQ(b[2].link, 3);
  EXPECT_EQ(b[3].kind, BlockerKind::Feed);
  EXPECT_DOUBLE_EQ(b[3].excess, 12.0);
  EXPECT_DOUBLE_EQ(b[3].value, 120.0);
  EXPECT_EQ(b[3].pose, -1);
  EXPECT_STREQ(name_of(kBlockerKindNames, b[3].kind), "feed");
}

TEST(Blockers, BoundaryAngleCountsWithZeroExcess) {
  Manipulator arm;
  PathEvaluation e = feasible_evaluation();
  e.feasible = false;
  e.max_theta = arm.theta_max;  // met with equality: infeasible, nothing beyond
  const std::vector<Blocker> b = find_blockers(e, arm);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].kind, BlockerKind::BendLimit);
  EXPECT_EQ(b[0].excess, 0.0);
}

}  // namespace
}  // namespace snakeplan
