// The generic particle swarm: known optima, feasibility rules, determinism across thread
// counts, bound handling, stop rules, callbacks and input errors.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <thread>

#include "snakeplan/pso.hpp"

namespace snakeplan {
namespace {

PsoProblem box_problem(int dim, double lo, double hi, PsoObjective objective) {
  PsoProblem p;
  p.lower.assign(dim, lo);
  p.upper.assign(dim, hi);
  p.objective = std::move(objective);
  return p;
}

Fitness sphere(const double* x, int dim) {
  double s = 0.0;
  for (int j = 0; j < dim; ++j) s += (x[j] - 1.5) * (x[j] - 1.5);  // optimum at (1.5, ...), J = 0
  return {s, 0.0};
}

Fitness rosenbrock(const double* x, int dim) {
  double s = 0.0;
  for (int j = 0; j + 1 < dim; ++j)
    s += 100.0 * (x[j + 1] - x[j] * x[j]) * (x[j + 1] - x[j] * x[j]) + (1.0 - x[j]) * (1.0 - x[j]);
  return {s, 0.0};
}

TEST(FeasibilityRules, OrderFeasibleThenViolationThenObjective) {
  const Fitness feasible_low{1.0, 0.0}, feasible_high{5.0, 0.0}, slightly_off{-100.0, 0.1}, far_off{-200.0, 3.0};
  EXPECT_TRUE(better(feasible_high, slightly_off));  // feasible beats infeasible whatever J
  EXPECT_FALSE(better(slightly_off, feasible_high));
  EXPECT_TRUE(better(slightly_off, far_off));        // less violation wins, J ignored
  EXPECT_FALSE(better(far_off, slightly_off));
  EXPECT_TRUE(better(feasible_low, feasible_high));  // among feasible, lower J
  EXPECT_FALSE(better(feasible_low, feasible_low));  // strict
  const Fitness nan_fit{std::nan(""), 0.0};
  EXPECT_TRUE(better(far_off, nan_fit));
  EXPECT_FALSE(better(nan_fit, far_off));
}

TEST(Pso, SphereReachesTheOptimumWithEveryVariant) {
  const int dim = 6;
  PsoProblem problem = box_problem(dim, -5.0, 5.0, [](const double* x, int) { return sphere(x, dim); });
  for (PsoVariant variant : {PsoVariant::ConstantInertia, PsoVariant::LinearInertia, PsoVariant::Constriction}) {
    PsoOptions o;
    o.variant = variant;
    o.max_iterations = 600;
    o.stagnation_iterations = 600;
    if (variant == PsoVariant::Constriction) o.c1 = o.c2 = 2.05;
    PsoResult r;
    ASSERT_TRUE(minimize_pso(problem, o, nullptr, &r).ok());
    const double tol = variant == PsoVariant::ConstantInertia ? 1e-2 : 1e-8;
    EXPECT_LT(r.best.objective, tol) << "variant " << static_cast<int>(variant);
    for (int j = 0; j < dim; ++j) EXPECT_NEAR(r.best_position[j], 1.5, std::sqrt(tol));
    EXPECT_TRUE(r.found_feasible);
  }
}

TEST(Pso, RosenbrockFindsTheValley) {
  const int dim = 4;
  PsoProblem problem = box_problem(dim, -2.0, 2.0, [](const double* x, int) { return rosenbrock(x, dim); });
  PsoOptions o;
  o.variant = PsoVariant::Constriction;
  o.c1 = o.c2 = 2.05;
  o.swarm_size = 40;
  o.max_iterations = 3000;
  o.stagnation_iterations = 400;
  o.seed = 7;
  PsoResult r;
  ASSERT_TRUE(minimize_pso(problem, o, nullptr, &r).ok());
  EXPECT_LT(r.best.objective, 1e-4);
  for (int j = 0; j < dim; ++j) EXPECT_NEAR(r.best_position[j], 1.0, 0.02);
}

// min (x-2)^2 + (y-1)^2 s.t. x + y <= 1: the unconstrained optimum (2, 1) is infeasible; the
// constrained one is its projection (1, 0) with J = 2.
Fitness constrained_toy(const double* x) {
  const double j = (x[0] - 2.0) * (x[0] - 2.0) + (x[1] - 1.0) * (x[1] - 1.0);
  return {j, std::max(0.0, x[0] + x[1] - 1.0)};
}

TEST(Pso, FeasibilityRulesFindTheConstrainedOptimum) {
  PsoProblem problem = box_problem(2, -3.0, 3.0, [](const double* x, int) { return constrained_toy(x); });
  PsoOptions o;
  o.variant = PsoVariant::LinearInertia;
  o.inertia = 0.9;
  o.max_iterations = 500;
  o.stagnation_iterations = 100;
  PsoResult r;
  ASSERT_TRUE(minimize_pso(problem, o, nullptr, &r).ok());
  ASSERT_TRUE(r.found_feasible);
  EXPECT_EQ(r.best.violation, 0.0);
  EXPECT_LE(r.best_position[0] + r.best_position[1], 1.0);
  EXPECT_NEAR(r.best.objective, 2.0, 1e-4);
  EXPECT_NEAR(r.best_position[0], 1.0, 1e-2);
  EXPECT_NEAR(r.best_position[1], 0.0, 1e-2);
}

TEST(Pso, InfeasibleStartIsGuidedByViolation) {
  // Feasible only in a small disc far from where J is low: J alone would never lead there.
  PsoProblem problem = box_problem(2, -10.0, 10.0, [](const double* x, int) {
    const double dist = std::hypot(x[0] - 8.0, x[1] - 8.0);
    return Fitness{x[0] * x[0] + x[1] * x[1], std::max(0.0, dist - 0.2)};
  });
  PsoOptions o;
  o.stop_rule = StopRule::FirstFeasible;
  o.max_iterations = 500;
  PsoResult r;
  ASSERT_TRUE(minimize_pso(problem, o, nullptr, &r).ok());
  ASSERT_TRUE(r.found_feasible);
  EXPECT_EQ(r.stop_reason, PsoStopReason::FirstFeasible);
  EXPECT_LE(std::hypot(r.best_position[0] - 8.0, r.best_position[1] - 8.0), 0.2);
  EXPECT_EQ(r.best_position, r.first_feasible_position);
  EXPECT_EQ(r.evaluations_to_first_feasible, r.evaluations);
  EXPECT_GE(r.time_to_first_feasible_s, 0.0);
  EXPECT_LE(r.time_to_first_feasible_s, r.total_time_s);
}

TEST(Pso, ConvergedRunImprovesOnTheFirstFeasible) {
  PsoProblem problem = box_problem(2, -3.0, 3.0, [](const double* x, int) { return constrained_toy(x); });
  PsoOptions o;
  o.seed = 3;
  o.stop_rule = StopRule::FirstFeasible;
  PsoResult first, converged;
  ASSERT_TRUE(minimize_pso(problem, o, nullptr, &first).ok());
  o.stop_rule = StopRule::Converged;
  ASSERT_TRUE(minimize_pso(problem, o, nullptr, &converged).ok());
  ASSERT_TRUE(first.found_feasible && converged.found_feasible);
  // Same seed: the converged run passes through the same first feasible point.
  EXPECT_EQ(converged.first_feasible_position, first.best_position);
  EXPECT_EQ(converged.evaluations_to_first_feasible, first.evaluations_to_first_feasible);
  EXPECT_LT(converged.best.objective, first.best.objective);
  EXPECT_GT(converged.evaluations, first.evaluations);
  // History is monotone under the feasibility rules.
  for (size_t k = 1; k < converged.history.size(); ++k)
    EXPECT_FALSE(better(converged.history[k - 1], converged.history[k])) << k;
  EXPECT_EQ(static_cast<int>(converged.history.size()), converged.iterations + 1);
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(Pso, SameSeedIsBitIdenticalWithOneOrTwoThreads) {
  std::atomic<int> max_worker{0};
  PsoProblem problem = box_problem(5, -2.0, 2.0, [&](const double* x, int worker) {
    int seen = max_worker.load();
    while (worker > seen && !max_worker.compare_exchange_weak(seen, worker)) {}
    Fitness f = rosenbrock(x, 5);
    f.violation = std::max(0.0, x[0] + x[1] - 1.0);  // a constraint too, so both rules are exercised
    return f;
  });
  for (PsoVariant variant : {PsoVariant::ConstantInertia, PsoVariant::LinearInertia}) {
    PsoOptions o;
    o.variant = variant;
    o.seed = 12345;
    o.max_iterations = 150;
    o.bound_handling = BoundHandling::Reflect;
    PsoResult one, two;
    o.threads = 1;
    ASSERT_TRUE(minimize_pso(problem, o, nullptr, &one).ok());
    o.threads = 2;
    ASSERT_TRUE(minimize_pso(problem, o, nullptr, &two).ok());
    // The steps as OpenMP regions (the code before the swarm's own team): the same run.
    PsoResult omp;
    o.openmp_steps = true;
    ASSERT_TRUE(minimize_pso(problem, o, nullptr, &omp).ok());
    o.openmp_steps = false;
    EXPECT_TRUE(same_bits(one.best_position, omp.best_position));
    EXPECT_EQ(one.iterations, omp.iterations);
    EXPECT_TRUE(same_bits(one.best_position, two.best_position));
    EXPECT_EQ(std::memcmp(&one.best, &two.best, sizeof(Fitness)), 0);
    EXPECT_EQ(one.evaluations, two.evaluations);
    EXPECT_EQ(one.iterations, two.iterations);
    ASSERT_EQ(one.history.size(), two.history.size());
    for (size_t k = 0; k < one.history.size(); ++k)
      EXPECT_EQ(std::memcmp(&one.history[k], &two.history[k], sizeof(Fitness)), 0) << k;
    // A different seed gives a different trajectory (the seed is actually used).
    o.seed = 54321;
    PsoResult other;
    ASSERT_TRUE(minimize_pso(problem, o, nullptr, &other).ok());
    EXPECT_FALSE(same_bits(one.best_position, other.best_position));
  }
  EXPECT_LE(max_worker.load(), 1);  // worker index within [0, threads)
}

struct WallCount {
  std::atomic<long> outside{0}, on_wall{0}, total{0};
};

// The optimum (x = 10) lies outside [0, 1]^3: the swarm keeps pushing against the upper wall.
PsoResult push_against_wall(BoundHandling handling, WallCount& count) {
  PsoProblem problem = box_problem(3, 0.0, 1.0, [&](const double* x, int) {
    double s = 0.0;
    for (int j = 0; j < 3; ++j) {
      if (x[j] < 0.0 || x[j] > 1.0) ++count.outside;
      if (x[j] == 0.0 || x[j] == 1.0) ++count.on_wall;
      ++count.total;
      s += (x[j] - 10.0) * (x[j] - 10.0);
    }
    return Fitness{s, 0.0};
  });
  PsoOptions o;
  o.bound_handling = handling;
  o.max_iterations = 100;
  o.stagnation_iterations = 1000;
  o.velocity_clamp = 0.0;  // no clamp: the largest overshoots
  o.threads = 2;
  PsoResult r;
  EXPECT_TRUE(minimize_pso(problem, o, nullptr, &r).ok());
  return r;
}

TEST(Pso, BoundHandlingKeepsParticlesInsideWithoutPilingOnWalls) {
  WallCount reflect, reinit, absorb;
  const PsoResult r_reflect = push_against_wall(BoundHandling::Reflect, reflect);
  push_against_wall(BoundHandling::RandomReinit, reinit);
  push_against_wall(BoundHandling::Absorb, absorb);
  for (const WallCount* c : {&reflect, &reinit, &absorb}) {
    EXPECT_EQ(c->outside.load(), 0);
    EXPECT_EQ(c->total.load(), 101L * 40 * 3);
  }
  // Absorb parks most coordinates exactly on the wall; reflect and re-init keep them spread.
  EXPECT_GT(absorb.on_wall.load(), absorb.total.load() / 2);
  EXPECT_LT(reflect.on_wall.load(), reflect.total.load() / 100);
  EXPECT_LT(reinit.on_wall.load(), reinit.total.load() / 100);
  for (double x : r_reflect.best_position) EXPECT_GT(x, 0.99);  // still finds the wall optimum
}

TEST(Pso, InitialPositionsAreUsedAndClamped) {
  std::vector<std::vector<double>> seen;
  PsoProblem problem = box_problem(2, -1.0, 1.0, [](const double* x, int) { return Fitness{std::hypot(x[0] - 0.3, x[1] + 0.4), 0.0}; });
  problem.initial_positions = {{0.3, -0.4}, {5.0, -5.0}};  // the optimum, and one out of bounds
  PsoOptions o;
  o.max_iterations = 0;  // evaluate the initial swarm only
  PsoResult r;
  ASSERT_TRUE(minimize_pso(problem, o, [&](const PsoProgress& p) {
    EXPECT_EQ(p.iteration, 0);
    return true;
  }, &r).ok());
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.evaluations, o.swarm_size);
  EXPECT_EQ(r.best.objective, 0.0);
  EXPECT_EQ(r.best_position, (std::vector<double>{0.3, -0.4}));
}

TEST(Pso, ProgressRunsOnTheCallingThreadAndCanStop) {
  const std::thread::id caller = std::this_thread::get_id();
  PsoProblem problem = box_problem(3, -5.0, 5.0, [](const double* x, int) { return sphere(x, 3); });
  PsoOptions o;
  o.threads = 2;
  int calls = 0;
  PsoResult r;
  ASSERT_TRUE(minimize_pso(problem, o, [&](const PsoProgress& p) {
    EXPECT_EQ(std::this_thread::get_id(), caller);
    EXPECT_EQ(p.iteration, calls);
    EXPECT_EQ(p.evaluations, (calls + 1) * 40L);
    ++calls;
    return p.iteration < 7;
  }, &r).ok());
  EXPECT_EQ(calls, 8);
  EXPECT_EQ(r.stop_reason, PsoStopReason::Requested);
  EXPECT_EQ(r.iterations, 7);
}

TEST(Pso, RefineReplacesTheFitnessOfWouldBeGlobalBests) {
  // The cheap objective thinks everything is feasible; the refined check forbids x0 > 0.
  PsoProblem problem = box_problem(2, -3.0, 3.0, [](const double* x, int) { return Fitness{std::hypot(x[0] - 1.0, x[1]), 0.0}; });
  std::atomic<int> refine_calls{0};
  problem.refine = [&](const double* x, int) {
    ++refine_calls;
    return Fitness{std::hypot(x[0] - 1.0, x[1]), std::max(0.0, x[0])};
  };
  PsoOptions o;
  o.variant = PsoVariant::LinearInertia;
  o.max_iterations = 300;
  PsoResult r;
  ASSERT_TRUE(minimize_pso(problem, o, nullptr, &r).ok());
  ASSERT_TRUE(r.found_feasible);
  EXPECT_LE(r.best_position[0], 0.0);
  EXPECT_NEAR(r.best.objective, 1.0, 1e-3);
  EXPECT_EQ(r.refinements, refine_calls.load());
  EXPECT_GT(r.refinements, 0);
}

TEST(Pso, RefineIsCalledOnlyForCandidatesBeatingTheGlobalBest) {
  PsoProblem problem = box_problem(3, -5.0, 5.0, [](const double* x, int) { return sphere(x, 3); });
  std::atomic<int> calls{0};
  problem.refine = [&](const double* x, int) {
    ++calls;
    return sphere(x, 3);
  };
  PsoOptions o;
  o.threads = 2;
  PsoResult r;
  ASSERT_TRUE(minimize_pso(problem, o, nullptr, &r).ok());
  EXPECT_EQ(r.refinements, calls.load());
  EXPECT_LT(r.refinements, r.evaluations / 4);
  // Each refined candidate beat the previous iteration's best: at most swarm_size per iteration,
  // and far fewer once the best is good; a minimum improvement cuts them further.
  problem.refine_min_improvement = 1e-3;
  PsoResult coarse;
  calls = 0;
  ASSERT_TRUE(minimize_pso(problem, o, nullptr, &coarse).ok());
  EXPECT_LT(coarse.refinements, r.refinements);
  EXPECT_LT(coarse.best.objective, 1e-2);
}

TEST(Pso, RefineThatSplitsItselfRunsOnTheCallingThreadWithTheSameResult) {
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<int> elsewhere{0}, other_worker{0}, calls{0};
  PsoProblem problem = box_problem(3, -5.0, 5.0, [](const double* x, int) { return sphere(x, 3); });
  problem.refine = [&](const double* x, int worker) {
    ++calls;
    if (std::this_thread::get_id() != caller) ++elsewhere;
    if (worker != 0) ++other_worker;
    Fitness f = sphere(x, 3);
    f.violation = std::max(0.0, x[1] - 0.5);  // the re-check forbids x1 > 0.5
    return f;
  };
  PsoOptions o;
  o.threads = 2;
  o.seed = 7;
  PsoResult side_by_side, one_at_a_time;
  ASSERT_TRUE(minimize_pso(problem, o, nullptr, &side_by_side).ok());
  const int before = calls.load();
  problem.refine_splits = true;
  elsewhere = other_worker = 0;
  ASSERT_TRUE(minimize_pso(problem, o, nullptr, &one_at_a_time).ok());
  EXPECT_EQ(elsewhere.load(), 0);
  EXPECT_EQ(other_worker.load(), 0);
  EXPECT_EQ(calls.load() - before, one_at_a_time.refinements);
  EXPECT_GT(one_at_a_time.refinements, 0);
  EXPECT_TRUE(same_bits(side_by_side.best_position, one_at_a_time.best_position));
  EXPECT_EQ(side_by_side.refinements, one_at_a_time.refinements);
  EXPECT_EQ(side_by_side.iterations, one_at_a_time.iterations);
}

TEST(Pso, UnrefinedCandidatesNeverBecomeAFeasibleBest) {
  // The cheap objective calls everything feasible; the re-check calls everything infeasible.
  // Only one re-check per iteration: the other "feasible" particles must not lead.
  PsoProblem problem = box_problem(2, -1.0, 1.0, [](const double* x, int) { return Fitness{x[0] * x[0], 0.0}; });
  problem.refine = [](const double* x, int) { return Fitness{x[0] * x[0], 1.0 + x[1] * x[1]}; };
  problem.max_refinements_per_iteration = 1;
  PsoOptions o;
  o.max_iterations = 30;
  o.restarts = 0;
  PsoResult r;
  ASSERT_TRUE(minimize_pso(problem, o, nullptr, &r).ok());
  EXPECT_FALSE(r.found_feasible);
  EXPECT_GE(r.best.violation, 1.0);
  EXPECT_EQ(r.refinements, r.iterations + 1);  // exactly one per iteration
  for (const Fitness& f : r.history) EXPECT_FALSE(f.feasible());
}

TEST(Pso, UnreachableConstraintRestartsThenReportsInfeasible) {
  PsoProblem problem = box_problem(2, -1.0, 1.0, [](const double* x, int) { return Fitness{0.0, 1.0 + x[0] * x[0]}; });
  PsoOptions o;
  o.restarts = 2;
  o.stagnation_iterations = 10;
  PsoResult r;
  ASSERT_TRUE(minimize_pso(problem, o, nullptr, &r).ok());
  EXPECT_FALSE(r.found_feasible);
  EXPECT_EQ(r.restarts, 2);
  EXPECT_EQ(r.stop_reason, PsoStopReason::Stagnated);
  EXPECT_EQ(r.evaluations_to_first_feasible, -1);
  EXPECT_LT(r.iterations, o.max_iterations);
  EXPECT_NEAR(r.best.violation, 1.0, 1e-3);  // still the best attempt
}

TEST(Pso, BudgetStopsTheRun) {
  PsoProblem problem = box_problem(3, -5.0, 5.0, [](const double* x, int) { return sphere(x, 3); });
  PsoOptions o;
  o.max_iterations = 1000;
  o.max_evaluations = 400;
  o.stagnation_iterations = 1000;
  PsoResult r;
  ASSERT_TRUE(minimize_pso(problem, o, nullptr, &r).ok());
  EXPECT_EQ(r.stop_reason, PsoStopReason::Budget);
  EXPECT_EQ(r.evaluations, 400);
  EXPECT_EQ(r.iterations, 9);
}

TEST(Pso, ThrowingObjectiveIsAnError) {
  PsoProblem problem = box_problem(2, -1.0, 1.0, [](const double* x, int) -> Fitness {
    if (x[0] > 0.5) throw std::runtime_error("boom");
    return {0.0, 0.0};
  });
  PsoOptions o;
  o.threads = 2;
  PsoResult r;
  const Outcome out = minimize_pso(problem, o, nullptr, &r);
  EXPECT_EQ(out.status, Status::ErrorCallbackFailed);
  EXPECT_NE(out.message.find("objective"), std::string::npos);
}

void expect_error(const PsoProblem& problem, const PsoOptions& options, const char* field) {
  PsoResult r;
  const Outcome out = minimize_pso(problem, options, nullptr, &r);
  EXPECT_FALSE(out.ok()) << field;
  EXPECT_NE(out.message.find(field), std::string::npos) << out.message;
}

TEST(Pso, BadOptionsNameTheField) {
  const PsoProblem good = box_problem(2, -1.0, 1.0, [](const double* x, int) { return sphere(x, 2); });
  auto with = [](auto edit) { PsoOptions o; edit(o); return o; };
  expect_error(good, with([](PsoOptions& o) { o.swarm_size = 0; }), "swarm_size");
  expect_error(good, with([](PsoOptions& o) { o.max_iterations = -1; }), "max_iterations");
  expect_error(good, with([](PsoOptions& o) { o.threads = 0; }), "threads");
  expect_error(good, with([](PsoOptions& o) { o.inertia = std::nan(""); }), "inertia");
  expect_error(good, with([](PsoOptions& o) { o.c1 = -1.0; }), "c1");
  expect_error(good, with([](PsoOptions& o) { o.variant = PsoVariant::Constriction; }), "constriction");
  expect_error(good, with([](PsoOptions& o) { o.velocity_clamp = -0.1; }), "velocity_clamp");
  expect_error(good, with([](PsoOptions& o) { o.stagnation_iterations = 0; }), "stagnation_iterations");
  expect_error(good, with([](PsoOptions& o) { o.restarts = -1; }), "restarts");
  expect_error(good, with([](PsoOptions& o) { o.max_evaluations = -5; }), "max_evaluations");

  PsoOptions o;
  PsoProblem inverted = good;
  inverted.lower[1] = 2.0;
  expect_error(inverted, o, "dimension 1");
  PsoProblem nan_bound = good;
  nan_bound.upper[0] = std::nan("");
  expect_error(nan_bound, o, "upper[0]");
  PsoProblem mismatch = good;
  mismatch.upper.push_back(3.0);
  expect_error(mismatch, o, "problem.upper");
  PsoProblem empty = good;
  empty.lower.clear();
  empty.upper.clear();
  expect_error(empty, o, "problem.lower");
  PsoProblem no_objective = good;
  no_objective.objective = nullptr;
  expect_error(no_objective, o, "objective");
  PsoProblem bad_seed = good;
  bad_seed.initial_positions = {{0.0}};
  expect_error(bad_seed, o, "initial_positions[0]");
}

}  // namespace
}  // namespace snakeplan
