// The planner on the paper's cases, checked by an independent brute-force evaluation of the
// returned motion (tests/cpp/plan_check.hpp), not by the planner's own flag.
#include <gtest/gtest.h>

#include <cstring>

#include "chain_maps.hpp"
#include "plan_check.hpp"
#include "snakeplan/motion.hpp"
#include "snakeplan/planner.hpp"

namespace snakeplan {
namespace {

PlanProblem paper_problem(const Vec3& target, bool tangent_entry = false) {
  PlanProblem p;
  p.obstacles = paper_obstacles();
  EXPECT_TRUE(single_target_map(p.tank.entrance, target, p.tank.min_corner, p.tank.max_corner, 4, tangent_entry,
                                Vec3::UnitZ(), &p.map)
                  .ok());
  return p;
}

testing::BruteForceVerdict independent_check(const PlanProblem& problem, const PlanResult& r, int substeps = 10) {
  return testing::brute_force_check(r.path, problem.manipulator.num_links, problem.manipulator.link_length,
                                    problem.manipulator.diameter, problem.tank, problem.obstacles,
                                    problem.safety_margin, substeps);
}

TEST(Planner, PaperCase51IsFeasibleByAnIndependentCheck) {
  const PlanProblem problem = paper_problem(Vec3(50, 30, 0));
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    PlannerOptions options;
    options.pso.seed = seed;
    PlanResult r;
    ASSERT_TRUE(plan(problem, options, nullptr, &r).ok());
    ASSERT_TRUE(r.feasible) << "seed " << seed << ": " << r.reason;
    EXPECT_TRUE(r.reason.empty());
    const testing::BruteForceVerdict v = independent_check(problem, r);
    EXPECT_TRUE(v.feasible(problem.manipulator.theta_max))
        << "seed " << seed << " theta " << rad_to_deg(v.max_theta) << " clearance " << v.min_clearance << " box "
        << v.worst_box_excess << " hole " << v.worst_hole_excess;
    EXPECT_EQ(v.poses, 60 * 10 + 1);
    // The planner's own dense numbers agree with the brute force.
    EXPECT_NEAR(r.evaluation.max_theta, v.max_theta, 1e-9);
    EXPECT_NEAR(r.evaluation.min_clearance, v.min_clearance, 1e-9);
    // The sphere above the hole alone forces about 23.6 deg.
    EXPECT_GT(rad_to_deg(v.max_theta), 23.0);
    // The motion and the result's bookkeeping.
    EXPECT_EQ(r.motion.num_steps, 61);
    EXPECT_EQ(r.motion.num_links, 12);
    EXPECT_LT((r.motion.joint(60, 12) - Vec3(50, 30, 0)).norm(), 1e-9);  // the tip reaches the target
    EXPECT_EQ(r.chain.segments[0].control_points.front(), Vec3(0, 0, 0));
    EXPECT_EQ(r.chain.segments[0].control_points.back(), Vec3(50, 30, 0));
    EXPECT_EQ(r.history_objective.size(), static_cast<size_t>(r.iterations + 1));
    EXPECT_EQ(r.history_violation.back(), 0.0);
    EXPECT_GT(r.time_to_first_feasible_s, 0.0);
    EXPECT_LE(r.time_to_first_feasible_s, r.total_time_s);
    EXPECT_GT(r.evaluations_to_first_feasible, 0);
    EXPECT_EQ(r.seed, seed);
  }
}

TEST(Planner, InitialGuessIsReportedForTheBeforeFigure) {
  const PlanProblem problem = paper_problem(Vec3(50, 30, 0));
  PlannerOptions options;
  options.pso.max_iterations = 0;
  PlanResult r;
  ASSERT_TRUE(plan(problem, options, nullptr, &r).ok());
  ASSERT_EQ(r.initial_chain.segments.size(), 1u);
  EXPECT_EQ(r.initial_motion.num_steps, 61);
  EXPECT_EQ(r.initial_motion.theta.size(), 61u * 12);
  EXPECT_GT(r.initial_evaluation.num_poses, 600);
}

// The paper's 5.2 problem: two C1 segments, the 42 spheres.
PlanProblem paper_case_52_problem() {
  PlanProblem problem;
  problem.obstacles = paper_obstacles();
  problem.map = test_support::paper_case_52_map(problem.tank);
  return problem;
}

// Plans with 1 and 2 threads and expects the same plan, bit for bit.
void expect_same_plan_with_one_or_two_threads(const PlanProblem& problem, PlannerOptions options) {
  PlanResult one, two;
  options.pso.threads = 1;
  ASSERT_TRUE(plan(problem, options, nullptr, &one).ok());
  options.pso.threads = 2;
  ASSERT_TRUE(plan(problem, options, nullptr, &two).ok());
  ASSERT_EQ(one.decision.size(), two.decision.size());
  EXPECT_EQ(std::memcmp(one.decision.data(), two.decision.data(), one.decision.size() * sizeof(double)), 0);
  EXPECT_EQ(one.history_objective, two.history_objective);
  EXPECT_EQ(one.history_violation, two.history_violation);
  EXPECT_EQ(one.evaluations, two.evaluations);
  EXPECT_EQ(one.dense_evaluations, two.dense_evaluations);
  EXPECT_EQ(one.feasible, two.feasible);
  EXPECT_EQ(one.evaluation.max_theta, two.evaluation.max_theta);
  EXPECT_EQ(one.evaluation.min_clearance, two.evaluation.min_clearance);
  EXPECT_EQ(one.evaluation.clearance_step, two.evaluation.clearance_step);
  EXPECT_EQ(one.evaluation.clearance_checks, two.evaluation.clearance_checks);
  EXPECT_EQ(one.reason, two.reason);
  EXPECT_EQ(one.route_seeds, two.route_seeds);
  EXPECT_EQ(two.threads, 2);
}

TEST(Planner, SameSeedSamePlanWithOneOrTwoThreads) {
  PlannerOptions options;
  options.pso.seed = 11;
  options.pso.max_iterations = 60;
  expect_same_plan_with_one_or_two_threads(paper_problem(Vec3(50, 30, 0)), options);
}

// Paper 5.2 (two segments): its dense re-checks run split across the threads; every field of
// the plan must still match the one-thread plan exactly.
TEST(Planner, PaperCase52SameWithOneOrTwoThreads) {
  const PlanProblem problem = paper_case_52_problem();
  ASSERT_EQ(problem.map.num_segments, 2);
  PlannerOptions options;
  options.pso.seed = 3;
  options.pso.max_iterations = 40;
  expect_same_plan_with_one_or_two_threads(problem, options);
}

// With two threads the route ladder's last rung runs beside the swarm, which starts from the
// other rungs' routes; at these targets the last rung adds a route (quickly at (60, 30, 0),
// after ~8,000 expansions at (60, 10, 20)), so the two-thread search starts over from the full
// set of seeds: the plan must still be the one-thread plan.
TEST(Planner, SamePlanWhenTheLastRouteRungAddsASeed) {
  for (const Vec3& target : {Vec3(60, 30, 0), Vec3(60, 10, 20)}) {
    const PlanProblem problem = paper_problem(target);
    PlannerOptions options;
    options.pso.seed = 5;
    options.pso.max_iterations = 30;
    options.time_limit_s = 0.0;
    expect_same_plan_with_one_or_two_threads(problem, options);
    PlanResult one;
    options.pso.threads = 1;
    ASSERT_TRUE(plan(problem, options, nullptr, &one).ok());
    EXPECT_EQ(one.route_seeds, 2) << target.transpose();  // one from the early rungs, one from the last
  }
}

TEST(Planner, RestartsFromGuessesAreBitIdenticalWithOneOrTwoThreads) {
  // Blocked target: every run fails, so all the attempts run (gathered round the guesses).
  PlanProblem problem = paper_problem(Vec3(50, 30, 0));
  problem.obstacles.push_back(Obstacle::sphere(100, Vec3(50, 30, 0), 3.0));
  PlannerOptions options;
  options.pso.seed = 3;
  options.pso.max_iterations = 15;
  options.pso.stagnation_iterations = 5;
  options.max_attempts = 3;
  options.time_limit_s = 0.0;  // no wall clock in the result
  PlanResult one, two;
  options.pso.threads = 1;
  ASSERT_TRUE(plan(problem, options, nullptr, &one).ok());
  options.pso.threads = 2;
  ASSERT_TRUE(plan(problem, options, nullptr, &two).ok());
  EXPECT_FALSE(one.feasible);
  EXPECT_EQ(one.attempts, 3);
  EXPECT_EQ(two.attempts, 3);
  EXPECT_FALSE(one.time_limited);
  ASSERT_EQ(one.decision.size(), two.decision.size());
  EXPECT_EQ(std::memcmp(one.decision.data(), two.decision.data(), one.decision.size() * sizeof(double)), 0);
  EXPECT_EQ(one.history_objective, two.history_objective);
  EXPECT_EQ(one.history_violation, two.history_violation);
  EXPECT_EQ(one.evaluations, two.evaluations);
  // The history is the best so far over all runs: never worse from one entry to the next.
  for (size_t i = 1; i < one.history_violation.size(); ++i) EXPECT_LE(one.history_violation[i], one.history_violation[i - 1]);
}

TEST(Planner, TimeLimitCutsTheSearchShortAndSaysSo) {
  PlanProblem problem = paper_problem(Vec3(50, 30, 0));
  problem.obstacles.push_back(Obstacle::sphere(100, Vec3(50, 30, 0), 3.0));
  PlannerOptions options;
  options.time_limit_s = 1e-6;
  PlanResult r;
  ASSERT_TRUE(plan(problem, options, nullptr, &r).ok());
  EXPECT_FALSE(r.feasible);
  EXPECT_TRUE(r.time_limited);
  EXPECT_EQ(r.attempts, 1);
  EXPECT_NE(r.reason.find("time limit"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("obstacle 100"), std::string::npos) << r.reason;
}

TEST(Planner, PaperCase52WithATwoSegmentC1Chain) {
  // Built from C++ alone: the chain map of the two targets in the tank's interior.
  const PlanProblem problem = paper_case_52_problem();
  ASSERT_EQ(problem.map.num_segments, 2);
  PlannerOptions options;
  options.pso.seed = 5;
  PlanResult r;
  ASSERT_TRUE(plan(problem, options, nullptr, &r).ok());
  ASSERT_TRUE(r.feasible) << r.reason;
  const testing::BruteForceVerdict v = independent_check(problem, r);
  EXPECT_TRUE(v.feasible(problem.manipulator.theta_max)) << rad_to_deg(v.max_theta) << " " << v.min_clearance;
  EXPECT_EQ(r.motion.num_steps, 121);
  EXPECT_LT((r.path.points[r.path.stops[60]] - Vec3(20, 15, 15)).norm(), 1e-9);  // passes the first target
  const Vec3 d_end = bezier_derivative(r.chain.segments[0], 1.0), d_start = bezier_derivative(r.chain.segments[1], 0.0);
  EXPECT_LT((d_end - d_start).norm(), 1e-9);
}

TEST(Planner, UnreachableTargetIsAResultWithAReason) {
  PlanProblem problem = paper_problem(Vec3(50, 30, 0));
  problem.obstacles.push_back(Obstacle::sphere(100, Vec3(50, 30, 0), 3.0));  // sits on the target
  PlannerOptions options;
  options.pso.max_iterations = 40;
  PlanResult r;
  ASSERT_TRUE(plan(problem, options, nullptr, &r).ok());
  EXPECT_FALSE(r.feasible);
  EXPECT_NE(r.reason.find("obstacle 100"), std::string::npos) << r.reason;
  EXPECT_EQ(r.decision.size(), 9u);  // the best attempt is still there
  EXPECT_EQ(r.motion.num_steps, 61);
  EXPECT_FALSE(independent_check(problem, r).feasible(problem.manipulator.theta_max));
}

TEST(Planner, TooLongPathIsReportedAsFeedExcess) {
  PlanProblem problem = paper_problem(Vec3(50, 30, 0));
  problem.manipulator.num_links = 6;  // 54 cm of arm cannot reach 58 cm away
  PlannerOptions options;
  options.pso.max_iterations = 20;
  PlanResult r;
  ASSERT_TRUE(plan(problem, options, nullptr, &r).ok());
  EXPECT_FALSE(r.feasible);
  EXPECT_NE(r.reason.find("feed limit"), std::string::npos) << r.reason;
}

TEST(Planner, ProgressCanStopThePlan) {
  const PlanProblem problem = paper_problem(Vec3(50, 30, 0));
  PlannerOptions options;
  options.initializer = Initializer::Uniform;
  int calls = 0;
  PlanResult r;
  ASSERT_TRUE(plan(problem, options, [&](const PsoProgress&) { return ++calls < 1; }, &r).ok());
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(r.stop_reason, PsoStopReason::Requested);
  EXPECT_EQ(r.iterations, 0);
  if (!r.feasible) {
    EXPECT_NE(r.reason.find("stopped by the caller"), std::string::npos) << r.reason;
  }
}

TEST(Planner, FirstFeasibleStopRuleStopsEarly) {
  const PlanProblem problem = paper_problem(Vec3(50, 30, 0));
  PlannerOptions options;
  options.pso.stop_rule = StopRule::FirstFeasible;
  PlanResult first;
  ASSERT_TRUE(plan(problem, options, nullptr, &first).ok());
  ASSERT_TRUE(first.feasible) << first.reason;
  options.pso.stop_rule = StopRule::Converged;
  PlanResult converged;
  ASSERT_TRUE(plan(problem, options, nullptr, &converged).ok());
  EXPECT_EQ(first.stop_reason, PsoStopReason::FirstFeasible);
  EXPECT_LE(first.iterations, converged.iterations);
  EXPECT_LE(converged.evaluation.max_theta, first.evaluation.max_theta);
  EXPECT_EQ(converged.evaluations_to_first_feasible, first.evaluations_to_first_feasible);
}

// Plans and checks the plan ran and is feasible (the caller asserts nothing more about it).
void plan_feasibly(const PlanProblem& problem, const PlannerOptions& options, PlanResult* r) {
  ASSERT_TRUE(plan(problem, options, nullptr, r).ok());
  ASSERT_TRUE(r->feasible) << r->reason;
}

TEST(Planner, WarmStartFromANeighboursPathIsNoSlowerThanCold) {
  const PlanProblem problem = paper_problem(Vec3(50, 30, 0));
  PlannerOptions options;
  options.pso.stop_rule = StopRule::FirstFeasible;
  PlanResult cold, near;
  ASSERT_NO_FATAL_FAILURE(plan_feasibly(problem, options, &cold));
  // The solution of a neighbouring target (2 cm away), moved to this target by the same
  // end-weighted shift the coverage runs use, then fitted to this target's map.
  ASSERT_NO_FATAL_FAILURE(plan_feasibly(paper_problem(Vec3(48, 30, 0)), options, &near));
  BezierChain moved = near.chain;
  const int m = moved.segments[0].order();
  for (int i = 0; i <= m; ++i) moved.segments[0].control_points[i] += Vec3(2, 0, 0) * (double(i) / m);
  options.initial_guesses = {fit_decision_vector(problem.map, moved)};
  options.pso.seed = 99;  // a seed whose cold run is not the one above
  PlanResult warm;
  ASSERT_NO_FATAL_FAILURE(plan_feasibly(problem, options, &warm));
  EXPECT_TRUE(independent_check(problem, warm).feasible(problem.manipulator.theta_max));
  EXPECT_LE(warm.iterations, cold.iterations);
  EXPECT_LE(warm.evaluations_to_first_feasible, cold.evaluations_to_first_feasible);
  // Without warm starts the result is the plain planner's, bit for bit.
  options.initial_guesses.clear();
  options.pso.seed = 1;
  PlanResult again;
  ASSERT_TRUE(plan(problem, options, nullptr, &again).ok());
  EXPECT_EQ(again.decision, cold.decision);
}

TEST(Planner, TangentEntryLeavesTheHoleAlongTheRail) {
  const PlanProblem problem = paper_problem(Vec3(50, 30, 0), /*tangent_entry=*/true);
  EXPECT_EQ(problem.map.dimension(), 7);
  PlannerOptions options;
  options.pso.max_iterations = 30;
  PlanResult r;
  ASSERT_TRUE(plan(problem, options, nullptr, &r).ok());
  const Vec3 d0 = bezier_derivative(r.chain.segments[0], 0.0);
  EXPECT_NEAR(d0.normalized().z(), 1.0, 1e-12);
}

TEST(Planner, ArchGuessesStayInTheBoundsAndDiffer) {
  const PlanProblem problem = paper_problem(Vec3(50, 30, 0));
  const auto guesses = arch_guesses(problem.map, problem.tank, Vec3::UnitZ(), 40);
  ASSERT_EQ(guesses.size(), 15u);
  for (size_t g = 0; g < guesses.size(); ++g) {
    for (int j = 0; j < problem.map.dimension(); ++j) {
      EXPECT_GE(guesses[g][j], problem.map.lower[j]);
      EXPECT_LE(guesses[g][j], problem.map.upper[j]);
    }
    for (size_t h = 0; h < g; ++h) EXPECT_NE(guesses[g], guesses[h]);
    // Interior control points are lifted off the floor.
    EXPECT_GT(guesses[g][2], 5.0);
    EXPECT_GT(guesses[g][8], 5.0);
  }
}

void expect_error(const PlanProblem& problem, const PlannerOptions& options, const char* field) {
  PlanResult r;
  const Outcome out = plan(problem, options, nullptr, &r);
  EXPECT_FALSE(out.ok()) << field;
  EXPECT_NE(out.message.find(field), std::string::npos) << out.message;
}

TEST(Planner, BadInputNamesTheField) {
  const PlanProblem good = paper_problem(Vec3(50, 30, 0));
  auto options_with = [](auto edit) { PlannerOptions o; edit(o); return o; };
  expect_error(good, options_with([](PlannerOptions& o) { o.dense_substeps = 0; }), "dense_substeps");
  expect_error(good, options_with([](PlannerOptions& o) { o.seeded_fraction = 1.5; }), "seeded_fraction");
  expect_error(good, options_with([](PlannerOptions& o) { o.search_margin = -1; }), "search_margin");
  expect_error(good, options_with([](PlannerOptions& o) { o.period = 0; }), "period");
  expect_error(good, options_with([](PlannerOptions& o) { o.initial_guesses = {{1.0, 2.0}}; }), "initial_guesses[0]");
  expect_error(good, options_with([](PlannerOptions& o) { o.pso.swarm_size = 0; }), "swarm_size");
  expect_error(good, options_with([](PlannerOptions& o) { o.pso.threads = 0; }), "threads");
  PlannerOptions o;
  PlanProblem p = good;
  p.map.lower.pop_back();
  expect_error(p, o, "map.lower");
  p = good;
  p.manipulator.link_length = -1;
  expect_error(p, o, "link_length");
  p = good;
  p.safety_margin = std::nan("");
  expect_error(p, o, "safety_margin");
  p = good;
  p.guide.portions_per_segment = 0;
  expect_error(p, o, "portions_per_segment");
  p = good;
  p.tank.max_corner.z() = -1;
  expect_error(p, o, "tank");

  // A world built for another arm diameter.
  CollisionWorld world;
  ASSERT_TRUE(CollisionWorld::build(good.tank, good.obstacles, 1.0, 1.0, &world).ok());
  PlanResult r;
  const Outcome out = plan(good.manipulator, world, good.map, good.guide, o, nullptr, &r);
  EXPECT_NE(out.message.find("link_radius"), std::string::npos) << out.message;
}

}  // namespace
}  // namespace snakeplan
