// Targets with an approach direction and stand-off: the chain map (line / cone layouts, C1 at
// inner targets, stand-off), the approach constraint in the evaluation, and a plan that arrives
// straight down at a floor target.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "chain_maps.hpp"
#include "expect_outcome.hpp"
#include "snakeplan/evaluation.hpp"
#include "snakeplan/joint_commands.hpp"
#include "snakeplan/planner.hpp"
#include "snakeplan/target_chain_map.hpp"

namespace snakeplan {
namespace {

using test_support::expect_error;

const Vec3 kBoxMin(-60, -40, 0), kBoxMax(60, 40, 30);

TargetChainOptions box_options(int order = 4) {
  TargetChainOptions o;
  o.order = order;
  o.box_min = kBoxMin;
  o.box_max = kBoxMax;
  return o;
}

ChainTarget point(const Vec3& at) { return ChainTarget{at}; }
ChainTarget approached(const Vec3& at, const Vec3& approach, double tolerance_deg = 0.0, double standoff = 0.0) {
  return ChainTarget{at, approach, deg_to_rad(tolerance_deg), standoff};
}

std::vector<double> random_x(const AffineMap& map, std::mt19937_64& rng) {
  std::vector<double> x(map.dimension());
  for (int j = 0; j < map.dimension(); ++j) x[j] = std::uniform_real_distribution<double>(map.lower[j], map.upper[j])(rng);
  return x;
}

void expect_same_map(const AffineMap& a, const AffineMap& b) {
  ASSERT_EQ(a.A.rows(), b.A.rows());
  ASSERT_EQ(a.A.cols(), b.A.cols());
  EXPECT_EQ((a.A - b.A).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((a.b - b.b).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(a.lower, b.lower);
  EXPECT_EQ(a.upper, b.upper);
  EXPECT_TRUE(b.approaches.empty());
}

TEST(TargetChainMap, WithoutApproachesItIsThePlainChain) {
  AffineMap single, reference;
  ASSERT_TRUE(target_chain_map(Vec3::Zero(), {point(Vec3(50, 30, 0))}, box_options(), &single).ok());
  ASSERT_TRUE(single_target_map(Vec3::Zero(), Vec3(50, 30, 0), kBoxMin, kBoxMax, 4, false, Vec3::UnitZ(), &reference).ok());
  expect_same_map(reference, single);

  TargetChainOptions tangent = box_options();
  tangent.tangent_entry = true;
  ASSERT_TRUE(target_chain_map(Vec3::Zero(), {point(Vec3(50, 30, 0))}, tangent, &single).ok());
  ASSERT_TRUE(single_target_map(Vec3::Zero(), Vec3(50, 30, 0), kBoxMin, kBoxMax, 4, true, Vec3::UnitZ(), &reference).ok());
  expect_same_map(reference, single);

  AffineMap two;
  const Vec3 t1(-50, 30, 0), t2(50, -30, 0);
  ASSERT_TRUE(target_chain_map(Vec3::Zero(), {point(t1), point(t2)}, box_options(), &two).ok());
  expect_same_map(test_support::two_segment_c1(Vec3::Zero(), t1, t2, kBoxMin, kBoxMax), two);
}

TEST(TargetChainMap, ExactApproachFixesTheEndTangentAndTheStandoff) {
  const Vec3 at(40, 30, 0), down(0, 0, -2);  // not unit on purpose
  AffineMap map;
  TargetChainOptions o = box_options();
  o.min_approach_length = 9.0;
  ASSERT_TRUE(target_chain_map(Vec3::Zero(), {approached(at, down, 0.0, 5.0)}, o, &map).ok());
  ASSERT_TRUE(validate(map).ok());
  EXPECT_EQ(map.dimension(), 3 + 3 + 1);  // P1, P2 free, P3 = T' - h a
  EXPECT_TRUE(map.approaches.empty());    // exact: no constraint needed
  // h in [9, reach], reach = from T' = (40, 30, 5) up to the ceiling at 30.
  EXPECT_EQ(map.lower.back(), 9.0);
  EXPECT_DOUBLE_EQ(map.upper.back(), 25.0);
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const std::vector<double> x = random_x(map, rng);
    BezierChain chain;
    apply(map, x.data(), &chain);
    const Points& p = chain.segments[0].control_points;
    EXPECT_EQ(p.back(), Vec3(40, 30, 5));
    EXPECT_DOUBLE_EQ((p.back() - at).norm(), 5.0);  // the stand-off, exactly, on the approach line
    const Vec3 tangent = bezier_derivative(chain.segments[0], 1.0);
    EXPECT_NEAR(tangent.normalized().dot(Vec3(0, 0, -1)), 1.0, 1e-15);
    EXPECT_NEAR(tangent.norm(), 4.0 * x.back(), 1e-12);  // B'(1) = m (P_m - P_{m-1}) = m h a
    EXPECT_NEAR(rad_to_deg(angle_between(end_direction(chain.segments[0]), Vec3(0, 0, -1))), 0.0, 1e-6);
  }
}

TEST(TargetChainMap, InnerTargetJunctionFollowsTheApproach) {
  const Vec3 a = Vec3(1, -1, -0.5).normalized();
  AffineMap map;
  ASSERT_TRUE(target_chain_map(Vec3::Zero(), {approached(Vec3(-30, 10, 15), a, 0.0, 2.0), point(Vec3(50, -30, 0))},
                               box_options(), &map).ok());
  ASSERT_TRUE(validate(map).ok());
  EXPECT_EQ(map.dimension(), 3 + 3 + 1 + 3 + 3);
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 50; ++trial) {
    const std::vector<double> x = random_x(map, rng);
    BezierChain chain;
    apply(map, x.data(), &chain);
    const Vec3 tip = Vec3(-30, 10, 15) - 2.0 * a;
    EXPECT_LT((chain.segments[0].control_points.back() - tip).norm(), 1e-12);
    EXPECT_EQ(chain.segments[1].control_points.front(), chain.segments[0].control_points.back());
    const Vec3 in = bezier_derivative(chain.segments[0], 1.0), out = bezier_derivative(chain.segments[1], 0.0);
    EXPECT_LT((in - out).norm(), 1e-9 * (1.0 + in.norm()));  // C1
    EXPECT_NEAR(in.normalized().dot(a), 1.0, 1e-12);          // along the approach on both sides
  }
}

TEST(TargetChainMap, ToleranceAddsSidewaysFreedomAndAGradedAngle) {
  const Vec3 at(40, 30, 0), down(0, 0, -1);
  AffineMap map;
  ASSERT_TRUE(target_chain_map(Vec3::Zero(), {approached(at, down, 5.0)}, box_options(), &map).ok());
  ASSERT_TRUE(validate(map).ok());
  EXPECT_EQ(map.dimension(), 3 + 3 + 3);
  ASSERT_EQ(map.approaches.size(), 1u);
  EXPECT_EQ(map.approaches[0].segment, 0);
  EXPECT_NEAR(rad_to_deg(map.approaches[0].tolerance), 5.0, 1e-12);
  const int h = 6, u = 7, v = 8;
  EXPECT_DOUBLE_EQ(map.upper[u], 30.0 * std::tan(deg_to_rad(5.0)));
  std::vector<double> x = {0, 0, 20, 40, 30, 25, 20, 0, 0};
  BezierChain chain;
  for (double side : {0.0, 1.0, 2.0, 2.6}) {
    x[h] = 20.0;
    x[u] = side;
    x[v] = -0.5 * side;
    apply(map, x.data(), &chain);
    // Closed form: the end tangent leans atan(|(u, v)| / h) away from the approach.
    const double expected = std::atan(std::hypot(side, 0.5 * side) / 20.0);
    const ApproachExcess e = approach_excess(chain, map.approaches);
    EXPECT_NEAR(e.angle, expected, 1e-12);
    EXPECT_NEAR(e.excess, std::max(0.0, expected - deg_to_rad(5.0)), 1e-12);
    EXPECT_EQ(e.segment, 0);
  }
}

TEST(TargetChainMap, EvaluationChargesTheApproachExcess) {
  // A straight vertical climb to (0, 0, 20) must arrive along +z; ask for +x instead.
  CollisionWorld world;
  ASSERT_TRUE(CollisionWorld::build(Tank{}, {}, 2.0, 1.0, &world).ok());
  BezierChain chain;
  chain.segments.push_back({{Vec3(0, 0, 0), Vec3(0, 0, 10), Vec3(0, 0, 20)}});
  EvaluationOptions options;
  options.approaches = {ApproachConstraint{0, Vec3::UnitZ(), deg_to_rad(5.0)}};
  PathEvaluator good(Manipulator{}, world, GuideOptions{}, options);
  const PathEvaluation ok = good.evaluate(chain);
  EXPECT_TRUE(ok.feasible);
  EXPECT_EQ(ok.violation, 0.0);
  EXPECT_NEAR(ok.approach_angle, 0.0, 1e-12);
  options.approaches = {ApproachConstraint{0, Vec3::UnitX(), deg_to_rad(5.0)}};
  PathEvaluator bad(Manipulator{}, world, GuideOptions{}, options);
  const PathEvaluation e = bad.evaluate(chain);
  EXPECT_FALSE(e.feasible);
  EXPECT_EQ(e.approach_target, 0);
  EXPECT_NEAR(e.approach_angle, 0.5 * kPi, 1e-12);
  EXPECT_NEAR(e.approach_excess, deg_to_rad(85.0), 1e-12);
  EXPECT_NEAR(e.violation, Manipulator{}.link_length * deg_to_rad(85.0), 1e-9);
  EXPECT_NE(infeasibility_reason(e, Manipulator{}).find("target 0"), std::string::npos);
}

TEST(TargetChainMap, BadTargetsAreNamed) {
  AffineMap map;
  const double nan = std::nan("");
  expect_error(target_chain_map(Vec3::Zero(), {point(Vec3(1, 1, 1)), approached(Vec3(1, 2, 3), Vec3(nan, 0, 1))},
                                box_options(), &map),
               Status::ErrorNonFinite, "targets[1].approach");
  expect_error(target_chain_map(Vec3::Zero(), {approached(Vec3(1, 2, 3), Vec3(0, 0, -1), 91.0)}, box_options(), &map),
               Status::ErrorInvalidParameter, "targets[0].tolerance must be in [0, 90]");
  expect_error(target_chain_map(Vec3::Zero(), {approached(Vec3(1, 2, 3), Vec3(0, 0, -1), -1.0)}, box_options(), &map),
               Status::ErrorInvalidParameter, "targets[0].tolerance");
  ChainTarget standoff_only = point(Vec3(1, 2, 3));
  standoff_only.standoff = 2.0;
  expect_error(target_chain_map(Vec3::Zero(), {standoff_only}, box_options(), &map), Status::ErrorInvalidParameter,
               "targets[0].standoff needs an approach");
  expect_error(target_chain_map(Vec3::Zero(), {point(Vec3(1, 1, 1)), approached(Vec3(1, 2, 3), Vec3(0, 0, -1))},
                                box_options(2), &map),
               Status::ErrorInvalidParameter, "targets[1]: an approach direction needs order >= 3");
  // Approaching the ceiling from above: nothing of the box lies behind the tip point.
  expect_error(target_chain_map(Vec3::Zero(), {approached(Vec3(0, 0, 30), Vec3(0, 0, -1))}, box_options(), &map),
               Status::ErrorInvalidWorkspace, "targets[0]: the box does not extend behind");
  expect_error(target_chain_map(Vec3::Zero(), {}, box_options(), &map), Status::ErrorInvalidParameter, "at least one");
  AffineMap bad_constraint;
  ASSERT_TRUE(target_chain_map(Vec3::Zero(), {approached(Vec3(40, 30, 0), Vec3(0, 0, -1), 5.0)}, box_options(),
                               &bad_constraint).ok());
  bad_constraint.approaches[0].segment = 3;
  expect_error(validate(bad_constraint), Status::ErrorInvalidParameter, "approach constraint segment 3");
}

// The floor case: the paper's tank and obstacles, target (40, 30, 0) approached straight
// down within 5 deg at theta_max 30 deg.
TEST(InspectionPlanner, FloorTargetApproachedStraightDown) {
  PlanProblem problem;
  problem.obstacles = paper_obstacles();
  TargetChainOptions o = box_options();
  o.min_approach_length = problem.manipulator.link_length;
  ASSERT_TRUE(target_chain_map(problem.tank.entrance, {approached(Vec3(40, 30, 0), Vec3(0, 0, -1), 5.0)}, o,
                               &problem.map).ok());
  PlannerOptions options;
  PlanResult r;
  ASSERT_TRUE(plan(problem, options, nullptr, &r).ok());
  ASSERT_TRUE(r.feasible) << r.reason;
  EXPECT_LT(rad_to_deg(r.evaluation.max_theta), 26.0);
  EXPECT_LE(r.evaluation.approach_angle, deg_to_rad(5.0));
  // The evaluated angle is the larger of the end tangent's and the tip link's.
  const double tangent = angle_between(end_direction(r.chain.segments[0]), Vec3(0, 0, -1));
  const double tip_link = angle_between(r.motion.joint(60, 12) - r.motion.joint(60, 11), Vec3(0, 0, -1));
  EXPECT_NEAR(std::max(tangent, tip_link), r.evaluation.approach_angle, 1e-12);
  EXPECT_LE(tip_link, deg_to_rad(5.0));
  EXPECT_LT((r.motion.joint(60, 12) - Vec3(40, 30, 0)).norm(), 1e-9);
}

}  // namespace
}  // namespace snakeplan
