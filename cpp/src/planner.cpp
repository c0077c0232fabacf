// The planner: swarm search on the stops, dense re-check of every would-be global best.
#include "snakeplan/planner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>

#include "last_rung.hpp"
#include "snakeplan/multi_start.hpp"
#include "snakeplan/route_search.hpp"
#include "validation.hpp"

namespace snakeplan {
namespace {

Fitness to_fitness(const PathEvaluation& e, Objective objective) {
  if (e.status != Status::Ok) return Fitness{};
  if (objective == Objective::MaxClearance) return Fitness{-std::min(e.min_clearance, 1e9), e.violation};  // +inf: no obstacles
  return Fitness{e.max_theta, e.violation};
}

}  // namespace

PsoOptions default_planner_pso() {
  // Constriction converges to a lower J than the paper's constant inertia on both of the
  // paper's cases at a similar cost to the first feasible path (benchmarks/bench_planner.py).
  PsoOptions o;
  o.variant = PsoVariant::Constriction;
  o.c1 = o.c2 = 2.05;
  return o;
}

Outcome validate(const PlannerOptions& o) {
  using detail::str;
  if (Outcome ok = validate(o.pso); !ok.ok()) return ok;
  const int init = static_cast<int>(o.initializer);
  if (init < 0 || init > 1)
    return Outcome::error(Status::ErrorInvalidParameter, "initializer is not a known Initializer (got " + str(init) + ")");
  if (!(o.seeded_fraction >= 0.0 && o.seeded_fraction <= 1.0))
    return Outcome::error(Status::ErrorInvalidParameter, "seeded_fraction must be in [0, 1] (got " + str(o.seeded_fraction) + ")");
  if (const int objective = static_cast<int>(o.objective); objective < 0 || objective > 1)
    return Outcome::error(Status::ErrorInvalidParameter, "objective is not a known Objective (got " + str(objective) + ")");
  if (o.route_seeds < 0)
    return Outcome::error(Status::ErrorInvalidParameter, "route_seeds must be >= 0 (got " + str(o.route_seeds) + ")");
  if (o.dense_substeps < 1)
    return Outcome::error(Status::ErrorInvalidParameter, "dense_substeps must be >= 1 (got " + str(o.dense_substeps) + ")");
  if (!std::isfinite(o.search_margin) || o.search_margin < 0.0)
    return Outcome::error(Status::ErrorInvalidParameter, "search_margin must be finite and >= 0 (got " + str(o.search_margin) + ")");
  if (o.max_dense_per_iteration < 0)
    return Outcome::error(Status::ErrorInvalidParameter, "max_dense_per_iteration must be >= 0 (got " +
                                                             str(o.max_dense_per_iteration) + ")");
  if (!std::isfinite(o.refine_min_improvement) || o.refine_min_improvement < 0.0)
    return Outcome::error(Status::ErrorInvalidParameter, "refine_min_improvement must be finite and >= 0 (got " +
                                                             str(o.refine_min_improvement) + ")");
  if (o.max_attempts < 1)
    return Outcome::error(Status::ErrorInvalidParameter, "max_attempts must be >= 1 (got " + str(o.max_attempts) + ")");
  if (!(o.gathered_fraction >= 0.0 && o.gathered_fraction <= 1.0))
    return Outcome::error(Status::ErrorInvalidParameter, "gathered_fraction must be in [0, 1] (got " + str(o.gathered_fraction) + ")");
  if (!(o.gathered_spread > 0.0 && o.gathered_spread <= 1.0))
    return Outcome::error(Status::ErrorInvalidParameter, "gathered_spread must be in (0, 1] (got " + str(o.gathered_spread) + ")");
  if (!std::isfinite(o.time_limit_s) || o.time_limit_s < 0.0)
    return Outcome::error(Status::ErrorInvalidParameter, "time_limit_s must be finite and >= 0 (got " + str(o.time_limit_s) + ")");
  if (!std::isfinite(o.period) || o.period <= 0.0)
    return Outcome::error(Status::ErrorInvalidParameter, "period must be finite and > 0 (got " + str(o.period) + ")");
  return Outcome::success();
}

Outcome validate(const PlanProblem& p) {
  if (Outcome ok = validate(p.manipulator); !ok.ok()) return ok;
  if (Outcome ok = validate(p.tank); !ok.ok()) return ok;
  for (const Obstacle& obstacle : p.obstacles)
    if (Outcome ok = validate(obstacle); !ok.ok()) return ok;
  if (!std::isfinite(p.safety_margin) || p.safety_margin < 0.0)
    return Outcome::error(Status::ErrorInvalidParameter,
                          "safety_margin must be finite and >= 0 (got " + detail::str(p.safety_margin) + ")");
  if (Outcome ok = validate(p.map); !ok.ok()) return ok;
  if (p.guide.portions_per_segment < 1)
    return Outcome::error(Status::ErrorInvalidPortions, "guide.portions_per_segment must be >= 1 (got " +
                                                            detail::str(p.guide.portions_per_segment) + ")");
  return Outcome::success();
}

Outcome plan(const Manipulator& arm, const CollisionWorld& world, const AffineMap& map, const GuideOptions& guide,
             const PlannerOptions& options, const PsoProgressCallback& progress, PlanResult* out) {
  using detail::str;
  if (out == nullptr) return Outcome::error(Status::ErrorInvalidParameter, "out must not be null");
  if (Outcome ok = validate(arm); !ok.ok()) return ok;
  if (Outcome ok = validate(options); !ok.ok()) return ok;
  if (Outcome ok = validate(map); !ok.ok()) return ok;
  for (size_t g = 0; g < options.initial_guesses.size(); ++g) {
    const std::vector<double>& x = options.initial_guesses[g];
    if (static_cast<int>(x.size()) != map.dimension())
      return Outcome::error(Status::ErrorDimensionMismatch, "initial_guesses[" + str(g) + "] has " + str(x.size()) +
                                                                " values; the map has " + str(map.dimension()) + " variables");
    for (double v : x)
      if (!std::isfinite(v))
        return Outcome::error(Status::ErrorInvalidParameter, "initial_guesses[" + str(g) + "] has a non-finite value");
  }
  if (std::abs(world.link_radius() - 0.5 * arm.diameter) > 1e-12 * arm.diameter)
    return Outcome::error(Status::ErrorInvalidParameter, "world.link_radius " + str(world.link_radius()) +
                                                             " does not match manipulator.diameter / 2 = " +
                                                             str(0.5 * arm.diameter));

  // The search may demand extra clearance; the dense re-check always uses the true world.
  CollisionWorld inflated;
  const CollisionWorld* search_world = &world;
  if (options.search_margin > 0.0) {
    if (Outcome ok = CollisionWorld::build(world.tank(), world.obstacles(), world.link_radius(),
                                           world.safety_margin() + options.search_margin, &inflated);
        !ok.ok())
      return ok;
    search_world = &inflated;
  }
  const int threads = options.pso.threads;
  const EvaluationOptions at_stops{1, map.approaches}, densely{options.dense_substeps, map.approaches};
  std::vector<PathEvaluator> search(threads, PathEvaluator(arm, *search_world, guide, at_stops));
  // The dense re-check is split into pose ranges; a lone re-check runs them on all threads.
  std::vector<SplitEvaluator> dense(threads, SplitEvaluator(arm, world, guide, densely));
  if (!search.front().setup().ok()) return search.front().setup();
  if (!dense.front().setup().ok()) return dense.front().setup();
  std::vector<BezierChain> scratch(threads);

  // While the route search's last rung runs beside the swarm, the swarm has one thread less.
  std::atomic<int> team{threads};
  PsoProblem problem;
  problem.lower = map.lower;
  problem.upper = map.upper;
  problem.objective = [&](const double* x, int worker) {
    apply(map, x, &scratch[worker]);
    return to_fitness(search[worker].evaluate(scratch[worker]), options.objective);
  };
  problem.refine = [&](const double* x, int worker) {
    apply(map, x, &scratch[worker]);
    return to_fitness(dense[worker].evaluate(scratch[worker], team.load()), options.objective);
  };
  problem.refine_min_improvement = options.refine_min_improvement;
  problem.max_refinements_per_iteration = options.max_dense_per_iteration;
  problem.refine_splits = true;  // a split re-check at a time balances better than whole ones side by side
  problem.thread_limit = &team;
  const std::vector<std::vector<double>> arches = arch_guesses(map, world.tank(), guide.rail_direction, 15);
  // The route seeds. With threads to spare the ladder's last rung (the costliest, an exhaustive
  // search when no route exists) runs on a thread of its own while the swarm starts from the
  // other rungs' routes, as if it found none; if it does find one the search starts over from
  // the full set, so the plan is the one a single thread makes.
  std::vector<Route> routes;
  std::unique_ptr<detail::LastRung> last;
  const int route_count = options.initializer == Initializer::Arches ? options.route_seeds : 0;
  if (route_count > 0) {
    const std::vector<Vec3> targets = map_targets(map);
    const bool overlap = threads > 1;
    routes = search_routes(arm, world, targets, guide.rail_direction, route_count, nullptr, threads,
                           overlap ? kRouteRungs - 1 : kRouteRungs);
    if (overlap && static_cast<int>(routes.size()) < route_count && !targets.empty()) {
      last = std::make_unique<detail::LastRung>(arm, world, targets, guide.rail_direction);
      team.store(threads - 1);
    }
  }
  // Warm starts first (in the first run and as the first centres of later runs).
  const int warm = std::min(static_cast<int>(options.initial_guesses.size()), options.pso.swarm_size);
  std::vector<std::vector<double>> guesses;  // later runs: warm, routes, arches
  auto seed_swarm = [&] {
    problem.initial_positions.assign(options.initial_guesses.begin(), options.initial_guesses.begin() + warm);
    guesses = problem.initial_positions;
    if (options.initializer != Initializer::Arches) return;
    std::vector<std::vector<double>> found_routes;
    for (const Route& route : routes) found_routes.push_back(fit_route(map, route));
    const int seeded = std::max(warm, static_cast<int>(std::lround(options.seeded_fraction * options.pso.swarm_size)));
    for (size_t g = 0; g < found_routes.size() && static_cast<int>(problem.initial_positions.size()) < seeded; ++g)
      problem.initial_positions.push_back(found_routes[g]);
    for (size_t g = 0; g < arches.size() && static_cast<int>(problem.initial_positions.size()) < seeded; ++g)
      problem.initial_positions.push_back(arches[g]);
    guesses.insert(guesses.end(), found_routes.begin(), found_routes.end());
    guesses.insert(guesses.end(), arches.begin(), arches.end());
  };

  // Runs until one finds a feasible path, the attempts are spent, the caller stops or time is up.
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  auto elapsed = [&start] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  bool time_limited = false, start_over = false;
  // The last rung's route changes the seeds: stop this search (its progress was a guess).
  auto last_rung_changes_seeds = [&] {
    if (!last || !last->pending()) return false;
    const bool changed = last->take(&routes, route_count);
    team.store(threads);
    return changed;
  };
  const PsoProgressCallback hook = [&](const PsoProgress& info) {
    if (last && last->pending() && last->finished() && last_rung_changes_seeds()) {
      start_over = true;
      return false;
    }
    if (progress && !progress(info)) return false;
    if (options.time_limit_s > 0.0 && elapsed() > options.time_limit_s) {
      time_limited = true;
      return false;
    }
    return true;
  };
  PsoResult found;
  std::vector<Fitness> history;
  long evaluations = 0, refinements = 0;
  int attempts = 0, restarts = 0, iterations = 0;
  double time_to_first_feasible = -1.0;
  long evaluations_to_first_feasible = -1;
  auto run_attempts = [&]() -> Outcome {
    found = PsoResult{};
    history.clear();
    evaluations = refinements = 0;
    attempts = restarts = iterations = 0;
    time_to_first_feasible = -1.0;
    evaluations_to_first_feasible = -1;
    time_limited = false;
    seed_swarm();
    size_t next_guess = 0;
    for (int attempt = 0; attempt < options.max_attempts; ++attempt) {
      PsoOptions pso = options.pso;
      pso.seed = attempt_seed(options.pso.seed, attempt);
      if (attempt > 0) {
        problem.initial_positions.clear();
        // Odd runs explore round the next guess; even runs look closer round the best so far.
        const bool closer = attempt % 2 == 0 && !found.best_position.empty();
        if (closer || !guesses.empty()) {
          const int gathered = static_cast<int>(std::lround(options.gathered_fraction * pso.swarm_size));
          const std::vector<double>& centre = closer ? found.best_position : guesses[next_guess++ % guesses.size()];
          problem.initial_positions = gathered_swarm(centre, map.lower, map.upper, gathered,
                                                     (closer ? 0.5 : 1.0) * options.gathered_spread, options.pso.seed, attempt);
        }
      }
      const double before = elapsed();
      const long evaluations_before = evaluations + refinements;
      PsoResult run;
      if (Outcome ok = minimize_pso(problem, pso, hook, &run); !ok.ok()) return ok;
      ++attempts;
      evaluations += run.evaluations;
      refinements += run.refinements;
      restarts += run.restarts;
      iterations += run.iterations;
      for (const Fitness& f : run.history) history.push_back(history.empty() || better(f, history.back()) ? f : history.back());
      if (run.found_feasible && time_to_first_feasible < 0.0) {
        time_to_first_feasible = before + run.time_to_first_feasible_s;
        evaluations_to_first_feasible = evaluations_before + run.evaluations_to_first_feasible;
      }
      const bool stopped = run.stop_reason == PsoStopReason::Requested;
      if (attempt == 0 || better(run.best, found.best)) {
        found = std::move(run);
      } else {
        found.stop_reason = run.stop_reason;
      }
      if (found.found_feasible || stopped) break;
    }
    return Outcome::success();
  };
  Outcome searched = run_attempts();
  // A search that ended before the last rung did starts over, unless the caller stopped it or
  // time ran out: then the best path so far is the answer, as with one thread.
  const bool cut_short = time_limited || (found.stop_reason == PsoStopReason::Requested && !start_over);
  if (last_rung_changes_seeds() && !cut_short) start_over = true;
  if (start_over) searched = run_attempts();
  if (!searched.ok()) return searched;
  found.history = std::move(history);
  found.evaluations = evaluations;
  found.refinements = refinements;
  found.restarts = restarts;
  found.iterations = iterations;
  found.time_to_first_feasible_s = time_to_first_feasible;
  found.evaluations_to_first_feasible = evaluations_to_first_feasible;
  found.total_time_s = elapsed();
  const int routes_found = static_cast<int>(routes.size());

  PlanResult r;
  r.decision = found.best_position;
  apply(map, r.decision.data(), &r.chain);
  r.evaluation = dense.front().evaluate(r.chain, threads);
  r.feasible = r.evaluation.feasible;
  r.reason = infeasibility_reason(r.evaluation, arm, options.dense_substeps);
  r.blockers = find_blockers(r.evaluation, arm);
  if (Outcome ok = compute_motion(r.chain, arm, guide, options.period, &r.path, &r.motion); !ok.ok() && r.reason.empty()) {
    r.feasible = false;
    r.reason = "no motion: " + ok.message;
  }
  if (!r.feasible && found.stop_reason == PsoStopReason::Requested)
    r.reason = (time_limited ? "the time limit of " + str(options.time_limit_s) + " s ran out"
                             : std::string("stopped by the caller")) +
               " before a feasible path was found; best attempt: " + r.reason;
  r.attempts = attempts;
  r.route_seeds = routes_found;
  r.time_limited = time_limited;

  if (!arches.empty()) {
    apply(map, arches.front().data(), &r.initial_chain);
    r.initial_evaluation = dense.front().evaluate(r.initial_chain, threads);
    GuidePath initial_path;
    if (!compute_motion(r.initial_chain, arm, guide, options.period, &initial_path, &r.initial_motion).ok())
      r.initial_motion = Motion{};
  }

  r.history_objective.reserve(found.history.size());
  r.history_violation.reserve(found.history.size());
  for (const Fitness& f : found.history) {
    r.history_objective.push_back(f.objective);
    r.history_violation.push_back(f.violation);
  }
  r.evaluations = found.evaluations;
  r.dense_evaluations = found.refinements;
  r.evaluations_to_first_feasible = found.evaluations_to_first_feasible;
  r.iterations = found.iterations;
  r.restarts = found.restarts;
  r.time_to_first_feasible_s = found.time_to_first_feasible_s;
  r.total_time_s = found.total_time_s;
  r.seed = options.pso.seed;
  r.threads = threads;
  r.stop_reason = found.stop_reason;
  *out = std::move(r);
  return Outcome::success();
}

Outcome plan(const PlanProblem& problem, const PlannerOptions& options, const PsoProgressCallback& progress,
             PlanResult* out) {
  if (Outcome ok = validate(problem); !ok.ok()) return ok;
  CollisionWorld world;
  if (Outcome ok = CollisionWorld::build(problem.tank, problem.obstacles, 0.5 * problem.manipulator.diameter,
                                         problem.safety_margin, &world);
      !ok.ok())
    return ok;
  return plan(problem.manipulator, world, problem.map, problem.guide, options, progress, out);
}

}  // namespace snakeplan
