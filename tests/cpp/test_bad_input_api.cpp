// Malformed input across the whole C++ API, table-driven: every case must come back as the
// expected Status with a message naming the field - no crash, no exception, no silent result.
// Unreachable goals are not errors: they come back as an infeasible plan with a reason.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "snakeplan/evaluation.hpp"
#include "snakeplan/motion.hpp"
#include "snakeplan/planner.hpp"
#include "snakeplan/tracker.hpp"

using namespace snakeplan;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

const BezierChain kArch{{BezierCurve{{Vec3(0, 0, 0), Vec3(0, 0, 20), Vec3(25, 15, 25), Vec3(50, 30, 0)}}}};

struct BadCase {
  const char* name;
  std::function<Outcome()> run;
  Status expected;
  const char* field;  ///< The message must contain this.
};

std::ostream& operator<<(std::ostream& out, const BadCase& c) { return out << c.name; }

Manipulator arm_with(const std::function<void(Manipulator&)>& change) {
  Manipulator arm;
  change(arm);
  return arm;
}

Outcome guide_path_for(const BezierChain& chain, const Manipulator& arm = {}, const GuideOptions& guide = {}) {
  GuidePath path;
  return build_guide_path(chain, arm, guide, &path);
}

Outcome world_for(const Tank& tank, std::vector<Obstacle> obstacles, double link_radius = 2.0, double margin = 1.0) {
  CollisionWorld world;
  return CollisionWorld::build(tank, std::move(obstacles), link_radius, margin, &world);
}

Tank tank_with(const std::function<void(Tank&)>& change) {
  Tank tank;
  change(tank);
  return tank;
}

Outcome map_for(const Vec3& target, const Vec3& lo = Tank{}.min_corner, const Vec3& hi = Tank{}.max_corner, int order = 4) {
  AffineMap map;
  return single_target_map(Vec3::Zero(), target, lo, hi, order, false, Vec3::UnitZ(), &map);
}

PlanProblem paper_problem(const Vec3& target) {
  PlanProblem p;
  p.obstacles = paper_obstacles();
  p.guide.portions_per_segment = 20;
  single_target_map(p.tank.entrance, target, p.tank.min_corner, p.tank.max_corner, 4, false, Vec3::UnitZ(), &p.map);
  return p;
}

PlannerOptions quick_options(const std::function<void(PlannerOptions&)>& change = [](PlannerOptions&) {}) {
  PlannerOptions o;
  o.pso.swarm_size = 8;
  o.pso.max_iterations = 5;
  o.dense_substeps = 2;
  change(o);
  return o;
}

Outcome plan_with(const PlanProblem& problem, const PlannerOptions& options) {
  PlanResult result;
  return plan(problem, options, {}, &result);
}

Outcome evaluate_with(const EvaluationOptions& options) {
  CollisionWorld world;
  if (Outcome ok = CollisionWorld::build(Tank{}, {}, 2.0, 1.0, &world); !ok.ok()) return ok;
  PathEvaluator evaluator(Manipulator{}, world, GuideOptions{}, options);
  const PathEvaluation e = evaluator.evaluate(kArch);
  return Outcome{e.status, e.message};
}

Outcome tracker_load(const BezierChain& chain, const Manipulator& arm, double period, TrackerCapacity capacity = {}) {
  Tracker tracker(capacity);
  return tracker.load(chain, arm, GuideOptions{}, period);
}

Points cube_vertices() {
  return {Vec3(-1, -1, -1), Vec3(1, -1, -1), Vec3(1, 1, -1), Vec3(-1, 1, -1),
          Vec3(-1, -1, 1),  Vec3(1, -1, 1),  Vec3(1, 1, 1),  Vec3(-1, 1, 1)};
}

const std::vector<BadCase>& cases() {
  static const std::vector<BadCase> all = {
      // manipulator
      {"NaN link length", [] { return validate(arm_with([](Manipulator& a) { a.link_length = kNaN; })); }, Status::ErrorNonFinite, "link_length"},
      {"zero link length", [] { return validate(arm_with([](Manipulator& a) { a.link_length = 0; })); }, Status::ErrorInvalidLinkLength, "link_length"},
      {"negative link length", [] { return validate(arm_with([](Manipulator& a) { a.link_length = -9; })); }, Status::ErrorInvalidLinkLength, "link_length"},
      {"zero diameter", [] { return validate(arm_with([](Manipulator& a) { a.diameter = 0; })); }, Status::ErrorInvalidDiameter, "diameter"},
      {"negative diameter", [] { return validate(arm_with([](Manipulator& a) { a.diameter = -4; })); }, Status::ErrorInvalidDiameter, "diameter"},
      {"infinite diameter", [] { return validate(arm_with([](Manipulator& a) { a.diameter = kInf; })); }, Status::ErrorNonFinite, "diameter"},
      {"theta_max 0", [] { return validate(arm_with([](Manipulator& a) { a.theta_max = 0; })); }, Status::ErrorInvalidThetaMax, "theta_max"},
      {"theta_max negative", [] { return validate(arm_with([](Manipulator& a) { a.theta_max = -0.1; })); }, Status::ErrorInvalidThetaMax, "theta_max"},
      {"theta_max 180 deg", [] { return validate(arm_with([](Manipulator& a) { a.theta_max = kPi; })); }, Status::ErrorInvalidThetaMax, "theta_max"},
      {"theta_max 200 deg", [] { return validate(arm_with([](Manipulator& a) { a.theta_max = deg_to_rad(200); })); }, Status::ErrorInvalidThetaMax, "theta_max"},
      {"zero links", [] { return validate(arm_with([](Manipulator& a) { a.num_links = 0; })); }, Status::ErrorInvalidLinkCount, "num_links"},
      {"negative links", [] { return validate(arm_with([](Manipulator& a) { a.num_links = -3; })); }, Status::ErrorInvalidLinkCount, "num_links"},
      // Bezier curves and guide paths
      {"Bezier order 0", [] { return guide_path_for(BezierChain{{BezierCurve{{Vec3(0, 0, 0)}}}}); }, Status::ErrorTooFewControlPoints, "control points"},
      {"empty chain", [] { return guide_path_for(BezierChain{}); }, Status::ErrorTooFewControlPoints, "no segments"},
      {"NaN control point", [] { return guide_path_for(BezierChain{{BezierCurve{{Vec3(0, 0, 0), Vec3(kNaN, 0, 5)}}}}); }, Status::ErrorNonFinite, "control point 1"},
      {"infinite control point", [] { return guide_path_for(BezierChain{{BezierCurve{{Vec3(0, 0, 0), Vec3(0, 0, kInf)}}}}); }, Status::ErrorNonFinite, "control point 1"},
      {"coincident control points", [] { return guide_path_for(BezierChain{{BezierCurve{{Vec3(1, 2, 0), Vec3(1, 2, 0), Vec3(1, 2, 0)}}}}); }, Status::ErrorDegeneratePath, "zero length"},
      {"Bezier order above the maximum", [] { return guide_path_for(BezierChain{{BezierCurve{Points(kMaxBezierOrder + 2, Vec3(0, 0, 1))}}}); }, Status::ErrorInvalidParameter, "order"},
      {"discontinuous chain", [] { BezierChain c = kArch; c.segments.push_back(BezierCurve{{Vec3(60, 30, 0), Vec3(0, 0, 10)}}); return guide_path_for(c); }, Status::ErrorDiscontinuousChain, "segment 1"},
      {"zero portions", [] { GuideOptions g; g.portions_per_segment = 0; return guide_path_for(kArch, {}, g); }, Status::ErrorInvalidPortions, "portions_per_segment"},
      {"negative max spacing", [] { GuideOptions g; g.max_spacing = -1; return guide_path_for(kArch, {}, g); }, Status::ErrorInvalidParameter, "max_spacing"},
      {"zero rail direction", [] { GuideOptions g; g.rail_direction = Vec3::Zero(); return guide_path_for(kArch, {}, g); }, Status::ErrorInvalidParameter, "rail_direction"},
      {"motion period 0", [] { GuidePath p; Motion m; return compute_motion(kArch, Manipulator{}, GuideOptions{}, 0.0, &p, &m); }, Status::ErrorInvalidParameter, "period"},
      // tank
      {"inverted tank", [] { return world_for(tank_with([](Tank& t) { t.max_corner.x() = -70; }), {}); }, Status::ErrorInvalidWorkspace, "tank.max_corner.x"},
      {"NaN tank corner", [] { return world_for(tank_with([](Tank& t) { t.min_corner.y() = kNaN; }), {}); }, Status::ErrorNonFinite, "tank.min_corner"},
      {"entrance off the floor", [] { return world_for(tank_with([](Tank& t) { t.entrance.z() = 5; }), {}); }, Status::ErrorInvalidWorkspace, "tank.entrance"},
      {"entrance outside the floor", [] { return world_for(tank_with([](Tank& t) { t.entrance.x() = 58; }), {}); }, Status::ErrorInvalidWorkspace, "tank.entrance"},
      {"zero entrance diameter", [] { return world_for(tank_with([](Tank& t) { t.entrance_diameter = 0; }), {}); }, Status::ErrorInvalidWorkspace, "tank.entrance_diameter"},
      {"negative wall clearance", [] { return world_for(tank_with([](Tank& t) { t.wall_clearance = -1; }), {}); }, Status::ErrorInvalidWorkspace, "tank.wall_clearance"},
      {"arm thicker than the entrance", [] { return world_for(Tank{}, {}, 6.0); }, Status::ErrorInvalidWorkspace, "entrance_diameter"},
      {"negative safety margin", [] { return world_for(Tank{}, {}, 2.0, -1.0); }, Status::ErrorInvalidParameter, "safety_margin"},
      // obstacles
      {"negative sphere radius", [] { return world_for(Tank{}, {Obstacle::sphere(7, Vec3(0, 0, 10), -1)}); }, Status::ErrorInvalidObstacle, "obstacle 7"},
      {"NaN sphere centre", [] { return world_for(Tank{}, {Obstacle::sphere(3, Vec3(0, kNaN, 10), 1)}); }, Status::ErrorNonFinite, "obstacle 3"},
      {"infinite sphere radius", [] { return world_for(Tank{}, {Obstacle::sphere(3, Vec3(0, 0, 10), kInf)}); }, Status::ErrorNonFinite, "radius"},
      {"negative box half extent", [] { return world_for(Tank{}, {Obstacle::box(2, Vec3(0, 0, 10), Vec3(1, -1, 1))}); }, Status::ErrorInvalidObstacle, "half_extents"},
      {"inverted box corners", [] { return world_for(Tank{}, {Obstacle::box_from_corners(2, Vec3(5, 5, 5), Vec3(1, 1, 1))}); }, Status::ErrorInvalidObstacle, "obstacle 2"},
      {"negative cylinder length", [] { return world_for(Tank{}, {Obstacle::cylinder(4, Vec3(0, 0, 10), 1, -2)}); }, Status::ErrorInvalidObstacle, "length"},
      {"mesh without triangles", [] { return world_for(Tank{}, {Obstacle::mesh(5, cube_vertices(), {})}); }, Status::ErrorInvalidObstacle, "obstacle 5"},
      {"mesh triangle index out of range", [] { return world_for(Tank{}, {Obstacle::mesh(5, cube_vertices(), {{0, 1, 99}})}); }, Status::ErrorInvalidObstacle, "obstacle 5"},
      {"mesh NaN vertex", [] { Points v = cube_vertices(); v[2].x() = kNaN; return world_for(Tank{}, {Obstacle::mesh(5, v, {{0, 1, 2}})}); }, Status::ErrorNonFinite, "obstacle 5"},
      {"duplicate obstacle ids", [] { return world_for(Tank{}, {Obstacle::sphere(1, Vec3(10, 0, 10), 1), Obstacle::sphere(1, Vec3(-10, 0, 10), 1)}); }, Status::ErrorInvalidObstacle, "id 1"},
      // decision space
      {"NaN target", [] { return map_for(Vec3(50, kNaN, 0)); }, Status::ErrorNonFinite, "target"},
      {"inverted search box", [] { return map_for(Vec3(50, 30, 0), Vec3(60, -40, 0), Vec3(-60, 40, 30)); }, Status::ErrorInvalidWorkspace, "box"},
      {"map order 0", [] { return map_for(Vec3(50, 30, 0), Tank{}.min_corner, Tank{}.max_corner, 0); }, Status::ErrorInvalidParameter, "order"},
      // planner options
      {"swarm size 0", [] { return validate(quick_options([](PlannerOptions& o) { o.pso.swarm_size = 0; })); }, Status::ErrorInvalidParameter, "swarm_size"},
      {"iterations < 0", [] { return validate(quick_options([](PlannerOptions& o) { o.pso.max_iterations = -1; })); }, Status::ErrorInvalidParameter, "max_iterations"},
      {"threads 0", [] { return validate(quick_options([](PlannerOptions& o) { o.pso.threads = 0; })); }, Status::ErrorInvalidParameter, "threads"},
      {"NaN inertia", [] { return validate(quick_options([](PlannerOptions& o) { o.pso.inertia = kNaN; })); }, Status::ErrorNonFinite, "inertia"},
      {"dense substeps 0", [] { return validate(quick_options([](PlannerOptions& o) { o.dense_substeps = 0; })); }, Status::ErrorInvalidParameter, "dense_substeps"},
      {"planner period 0", [] { return validate(quick_options([](PlannerOptions& o) { o.period = 0; })); }, Status::ErrorInvalidParameter, "period"},
      {"plan() with swarm size 0", [] { return plan_with(paper_problem(Vec3(50, 30, 0)), quick_options([](PlannerOptions& o) { o.pso.swarm_size = 0; })); }, Status::ErrorInvalidParameter, "swarm_size"},
      {"plan() with NaN obstacle", [] { PlanProblem p = paper_problem(Vec3(50, 30, 0)); p.obstacles[4].radius = kNaN; return plan_with(p, quick_options()); }, Status::ErrorNonFinite, "obstacle 4"},
      {"plan() with a huge obstacle centre", [] { PlanProblem p = paper_problem(Vec3(50, 30, 0)); p.obstacles[2].center = Vec3(1e300, -1e300, 1e300); return plan_with(p, quick_options()); }, Status::ErrorInvalidObstacle, "center"},
      {"plan() with a huge radius", [] { PlanProblem p = paper_problem(Vec3(50, 30, 0)); p.obstacles[2].radius = 1e300; return plan_with(p, quick_options()); }, Status::ErrorInvalidObstacle, "radius"},
      {"plan() with a huge tank", [] { PlanProblem p = paper_problem(Vec3(50, 30, 0)); p.tank.max_corner.x() = 1e300; return plan_with(p, quick_options()); }, Status::ErrorInvalidWorkspace, "max_corner"},
      {"plan() with an empty map", [] { PlanProblem p = paper_problem(Vec3(50, 30, 0)); p.map = AffineMap{}; return plan_with(p, quick_options()); }, Status::ErrorDimensionMismatch, "map"},
      {"evaluation substeps 0", [] { return evaluate_with(EvaluationOptions{0}); }, Status::ErrorInvalidParameter, "substeps"},
      // tracker
      {"tracker period 0", [] { return tracker_load(kArch, Manipulator{}, 0.0); }, Status::ErrorInvalidParameter, "period"},
      {"tracker NaN period", [] { return tracker_load(kArch, Manipulator{}, kNaN); }, Status::ErrorInvalidParameter, "period"},
      {"tracker over capacity", [] { return tracker_load(kArch, Manipulator{}, 0.001, TrackerCapacity{8, 1024}); }, Status::ErrorCapacityExceeded, "max_links"},
      {"tracker zero links", [] { return tracker_load(kArch, arm_with([](Manipulator& a) { a.num_links = 0; }), 0.001); }, Status::ErrorInvalidLinkCount, "num_links"},
  };
  return all;
}

class BadInput : public ::testing::TestWithParam<BadCase> {};

std::string case_name(const ::testing::TestParamInfo<BadCase>& info) {
  std::string name;
  for (const char* c = info.param.name; *c; ++c) name += std::isalnum(static_cast<unsigned char>(*c)) ? *c : '_';
  return name;
}

}  // namespace

TEST_P(BadInput, IsRejectedWithTheExpectedStatusNamingTheField) {
  const BadCase& c = GetParam();
  Outcome outcome;
  ASSERT_NO_THROW(outcome = c.run());
  EXPECT_EQ(outcome.status, c.expected) << status_name(outcome.status) << ": " << outcome.message;
  EXPECT_NE(outcome.message.find(c.field), std::string::npos)
      << "message '" << outcome.message << "' does not name '" << c.field << "'";
}

INSTANTIATE_TEST_SUITE_P(CppApi, BadInput, ::testing::ValuesIn(cases()), case_name);

TEST(BadInputTable, HasAtLeast25DistinctCases) { EXPECT_GE(cases().size(), 25u); }

// Goals that cannot be reached are results, not errors.
namespace {
PlanResult plan_result(const PlanProblem& problem) {
  PlanResult result;
  const Outcome ok = plan(problem, quick_options(), {}, &result);
  EXPECT_TRUE(ok.ok()) << ok.message;
  return result;
}
}  // namespace

TEST(UnreachableGoals, TargetOutsideTheTankIsAnInfeasibleResult) {
  const PlanResult r = plan_result(paper_problem(Vec3(90, 30, 0)));
  EXPECT_FALSE(r.feasible);
  EXPECT_NE(r.reason.find("leaves the tank"), std::string::npos) << r.reason;
  EXPECT_GT(r.evaluation.workspace_violation, 0.0);
}

TEST(UnreachableGoals, TargetBeyondTheArmsReachIsAnInfeasibleResult) {
  PlanProblem p = paper_problem(Vec3(55, 35, 0));
  p.manipulator.num_links = 4;  // 36 cm of arm for a path of at least 65 cm
  const PlanResult r = plan_result(p);
  EXPECT_FALSE(r.feasible);
  EXPECT_NE(r.reason.find("feed limit"), std::string::npos) << r.reason;
}

TEST(UnreachableGoals, ObstacleBlockingTheEntranceIsAnInfeasibleResult) {
  PlanProblem p = paper_problem(Vec3(50, 30, 0));
  p.obstacles.push_back(Obstacle::box(100, Vec3(0, 0, 2), Vec3(20, 20, 1.5)));  // a slab right over the hole
  const PlanResult r = plan_result(p);
  EXPECT_FALSE(r.feasible);
  EXPECT_NE(r.reason.find("obstacle 100"), std::string::npos) << r.reason;
  EXPECT_LT(r.evaluation.min_clearance, 0.0);
}

TEST(UnreachableGoals, TrackerRejectsNonFiniteFeedAtRunTime) {
  Tracker tracker;
  ASSERT_TRUE(tracker.load(kArch, Manipulator{}, GuideOptions{}, 0.001).ok());
  EXPECT_EQ(tracker.update({kNaN, FeedUnit::PerTick}, nullptr), Status::ErrorNonFinite);
  EXPECT_EQ(tracker.update({kInf, FeedUnit::PerSecond}, nullptr), Status::ErrorNonFinite);
}
