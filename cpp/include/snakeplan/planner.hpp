#pragma once
// The obstacle-avoiding path planner (Sec. 4.2-4.3): a particle swarm over the free control
// points of a Bezier chain (an affine map of the decision vector), each candidate judged by the
// whole follow-the-leader motion (Eq. 12); the winner is re-checked at a dense sampling before it
// is called feasible.
#include <cstdint>
#include <string>
#include <vector>

#include "snakeplan/affine_map.hpp"
#include "snakeplan/blockers.hpp"
#include "snakeplan/evaluation.hpp"
#include "snakeplan/evaluation_split.hpp"
#include "snakeplan/motion.hpp"
#include "snakeplan/planner_seeds.hpp"
#include "snakeplan/pso.hpp"
#include "snakeplan/collision_world.hpp"

namespace snakeplan {

/// Everything that defines one planning task, as plain values.
struct PlanProblem {
  Manipulator manipulator;
  Tank tank;
  std::vector<Obstacle> obstacles;
  double safety_margin = 1.0;  ///< Between link surface and obstacle surface (paper: 1 cm).
  AffineMap map;               ///< Decision vector -> control points (see single_target_map).
  GuideOptions guide;          ///< Portions per segment (paper: 60), sampling, rail direction.
};

enum class Initializer : int {
  Uniform = 0,  ///< Every particle uniform in the bounds (the paper).
  Arches = 1,   ///< A share of the swarm seeded with arch-shaped paths up, over and down to each
                ///< segment's end; the rest uniform.
};
inline constexpr std::array<EnumName<Initializer>, 2> kInitializerNames = {
    {{Initializer::Arches, "arches"}, {Initializer::Uniform, "uniform"}}};

/// What the swarm minimises, subject to every constraint (theta < theta_max, clearance > 0, ...).
enum class Objective : int {
  MinTheta = 0,      ///< The largest bending angle J (Eq. 12; the paper).
  MaxClearance = 1,  ///< Minus the smallest clearance: the most distance to the envelopes.
};
inline constexpr std::array<EnumName<Objective>, 2> kObjectiveNames = {
    {{Objective::MinTheta, "min_theta"}, {Objective::MaxClearance, "max_clearance"}}};

/// The swarm settings the planner uses unless told otherwise (chosen by benchmarks/bench_planner.py).
PsoOptions default_planner_pso();

struct PlannerOptions {
  PsoOptions pso = default_planner_pso();
  Initializer initializer = Initializer::Arches;
  /// MaxClearance maximises the smallest clearance instead of minimising theta (both are
  /// reported either way); the search's J (history_objective) is then minus the clearance.
  Objective objective = Objective::MinTheta;
  double seeded_fraction = 0.25;  ///< Share of the swarm seeded by Arches, in [0, 1].
  /// Arches also seeds the swarm with up to this many routes from the global route search
  /// (route_search.hpp), fitted to the map, before the arches; 0 = none. They count towards
  /// seeded_fraction.
  int route_seeds = 4;
  /// Poses per portion of the dense re-check (>= 1). A global best is feasible only if the
  /// motion sampled this densely is; the search evaluates only the stops, and re-checks (in
  /// parallel) the candidates that are feasible there and beat the global best.
  int dense_substeps = 10;
  /// Extra clearance (length units, >= 0) demanded during the search, so that candidates that
  /// pass at the stops also pass between them; the dense re-check uses the true margin.
  double search_margin = 0.0;
  /// Candidates that lower a feasible best's J by less than this (rad) are not re-checked and
  /// do not replace it: saves dense re-checks of negligible gains.
  double refine_min_improvement = deg_to_rad(0.01);
  /// Dense re-checks per iteration at most (the most promising candidates); 0 = no limit.
  int max_dense_per_iteration = 2;
  double period = 1.0;  ///< Sample period tau of the returned motion (> 0).

  /// Swarm runs at most while no feasible path is found (>= 1; the deterministic budget, each
  /// run with pso.max_iterations and pso.restarts). Run 0 is the plain planner; run a >= 1
  /// starts from attempt_seed(seed, a) with `gathered_fraction` of the swarm gathered round one
  /// point and the rest uniform: odd runs round the next guess (the route seeds first, then
  /// the arches, in turn), even runs round the best attempt so far at half the spread.
  int max_attempts = 6;
  /// Share of a later run's swarm gathered round its guess, in [0, 1].
  double gathered_fraction = 0.5;
  /// Half-width of the gathering box per coordinate, as a fraction of the bounds' width, in (0, 1].
  double gathered_spread = 0.08;
  /// Wall-clock limit (s) over all runs; 0 = none. It only cuts a run short (the result then
  /// says time_limited): the same seed and threads give the same result whenever no limit hits.
  double time_limit_s = 10.0;
  /// Warm starts: decision vectors (map dimension each, clamped into the bounds) placed first in
  /// the initial swarm, before the route seeds and arches (a coverage run passes the solutions
  /// of solved neighbouring targets fitted to this target's map). They count towards
  /// seeded_fraction only in that the route seeds and arches fill what is left of it; at most
  /// swarm_size are used. Later runs gather round them first. Empty by default (cold start).
  std::vector<std::vector<double>> initial_guesses;
};

/// Checks every field (and the swarm options); the message names the first bad one.
Outcome validate(const PlannerOptions& options);
/// Checks the arm, tank, obstacles, map and guide options; builds nothing.
Outcome validate(const PlanProblem& problem);

struct PlanResult {
  bool feasible = false;  ///< From the dense re-check, never from the search's own flag.
  std::string reason;     ///< Why not feasible (empty when feasible).
  std::vector<Blocker> blockers;  ///< What blocks the best attempt (find_blockers of evaluation; empty when feasible).
  std::vector<double> decision;  ///< Best x.
  BezierChain chain;      ///< Best control points.
  GuidePath path;
  Motion motion;          ///< Joints, theta, phi (relative, azimuth), s, s-dot per step.
  PathEvaluation evaluation;  ///< Dense evaluation of the best path.

  BezierChain initial_chain;          ///< The first initial guess (before optimisation).
  PathEvaluation initial_evaluation;  ///< Its dense evaluation.
  Motion initial_motion;              ///< Its motion (theta before optimisation).

  std::vector<double> history_objective;  ///< Best J (rad) after the initial swarm and each iteration.
  std::vector<double> history_violation;  ///< Its violation.
  long evaluations = 0;         ///< Search evaluations (stops only).
  long dense_evaluations = 0;   ///< Dense re-checks.
  long evaluations_to_first_feasible = -1;  ///< Search + dense evaluations; -1 if never.
  int iterations = 0;
  int restarts = 0;
  int attempts = 0;             ///< Swarm runs made (see PlannerOptions::max_attempts).
  int route_seeds = 0;          ///< Routes found by the global route search (seeds used).
  bool time_limited = false;    ///< The wall-clock limit cut the search short.
  double time_to_first_feasible_s = -1.0;
  double total_time_s = 0.0;
  std::uint64_t seed = 0;
  int threads = 1;
  PsoStopReason stop_reason = PsoStopReason::Budget;
};

/// Plans in a prebuilt world (reuse it across plans). `world` must be built with the arm's link
/// radius. Errors are for bad input only; an unreachable target is a result with
/// feasible == false, a reason and the best attempt. With pso.threads > 1 the route search's
/// last rung runs beside the swarm on a thread of its own; if it adds a route seed the search
/// starts over from the full seeds (the result is the one-thread plan), so `progress` may then
/// see the iterations start again from 0.
Outcome plan(const Manipulator& arm, const CollisionWorld& world, const AffineMap& map, const GuideOptions& guide,
             const PlannerOptions& options, const PsoProgressCallback& progress, PlanResult* out);

/// Builds the world (link radius = diameter / 2) and plans.
Outcome plan(const PlanProblem& problem, const PlannerOptions& options, const PsoProgressCallback& progress,
             PlanResult* out);

}  // namespace snakeplan
