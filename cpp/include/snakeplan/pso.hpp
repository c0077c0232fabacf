#pragma once
// Generic particle swarm optimiser (Sec. 4.2, Eq. 13) with feasibility-rule constraint handling,
// OpenMP over particles and counter-based random streams: the same seed gives bit-identical
// results whatever the thread count.
#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "snakeplan/enum_names.hpp"
#include "snakeplan/status.hpp"

namespace snakeplan {

/// What an objective returns: J to minimise and a total constraint violation (>= 0, 0 = feasible).
struct Fitness {
  double objective = std::numeric_limits<double>::infinity();
  double violation = std::numeric_limits<double>::infinity();

  bool feasible() const { return violation <= 0.0; }
};

/// Feasibility rules (Deb 2000): feasible beats infeasible; among infeasible the smaller violation
/// wins; among feasible the smaller objective wins. NaN counts as the worst. Strict: ties are false.
bool better(const Fitness& a, const Fitness& b);

/// How the velocity update of Eq. 13 is weighted.
enum class PsoVariant : int {
  ConstantInertia = 0,    ///< Eq. 13 as in the paper: v = w v + c1 r1 (p - x) + c2 r2 (g - x).
  LinearInertia = 1,      ///< w decreases linearly from `inertia` to `inertia_final` over the budget.
  Constriction = 2,       ///< Clerc-Kennedy: v = chi (v + ...), chi from phi = c1 + c2 > 4; ignores w.
};
inline constexpr std::array<EnumName<PsoVariant>, 3> kPsoVariantNames = {{{PsoVariant::ConstantInertia, "constant_inertia"},
                                                                           {PsoVariant::LinearInertia, "linear_inertia"},
                                                                           {PsoVariant::Constriction, "constriction"}}};

/// What happens to a coordinate that leaves [lower, upper].
enum class BoundHandling : int {
  Reflect = 0,      ///< Mirror back inside and reverse that velocity component (random if still out).
  RandomReinit = 1, ///< Re-draw that coordinate uniformly inside and zero its velocity component.
  Absorb = 2,       ///< Clamp onto the wall and zero the velocity (piles particles on walls; for comparison).
};
inline constexpr std::array<EnumName<BoundHandling>, 3> kBoundHandlingNames = {
    {{BoundHandling::Reflect, "reflect"}, {BoundHandling::RandomReinit, "random"}, {BoundHandling::Absorb, "absorb"}}};

enum class StopRule : int {
  FirstFeasible = 0,  ///< Stop as soon as the global best is feasible (the paper's Steps 2 and 6).
  Converged = 1,      ///< Run until the best stagnates (after feasibility) or the budget is spent.
};
inline constexpr std::array<EnumName<StopRule>, 2> kStopRuleNames = {
    {{StopRule::Converged, "converged"}, {StopRule::FirstFeasible, "first_feasible"}}};

enum class PsoStopReason : int {
  FirstFeasible = 0,  ///< StopRule::FirstFeasible and a feasible best was found.
  Stagnated = 1,      ///< The feasible best did not improve for `stagnation_iterations`.
  Budget = 2,         ///< max_iterations or max_evaluations reached.
  Requested = 3,      ///< The progress callback asked to stop.
};
inline constexpr std::array<EnumName<PsoStopReason>, 4> kPsoStopReasonNames = {
    {{PsoStopReason::FirstFeasible, "first_feasible"}, {PsoStopReason::Stagnated, "stagnated"},
     {PsoStopReason::Budget, "budget"}, {PsoStopReason::Requested, "requested"}}};

inline const char* stop_reason_name(PsoStopReason reason) noexcept { return name_of(kPsoStopReasonNames, reason); }

struct PsoOptions {
  int swarm_size = 40;           ///< N particles.
  int max_iterations = 300;      ///< Iteration budget (over all restarts); 0 = evaluate the initial swarm only.
  long max_evaluations = 0;      ///< Objective-evaluation budget; 0 = no limit besides iterations.
  PsoVariant variant = PsoVariant::ConstantInertia;
  double inertia = 0.8;          ///< w (paper: 0.8); the starting value for LinearInertia.
  double inertia_final = 0.4;    ///< w at the end of the budget (LinearInertia only).
  double c1 = 2.0;               ///< Cognitive coefficient (paper: 2).
  double c2 = 2.0;               ///< Social coefficient (paper: 2). Constriction needs c1 + c2 > 4.
  double velocity_clamp = 0.25;  ///< |v_j| <= clamp * (upper_j - lower_j); 0 = no clamp.
  BoundHandling bound_handling = BoundHandling::Reflect;
  StopRule stop_rule = StopRule::Converged;
  int stagnation_iterations = 40;      ///< Converged: iterations without improvement that end a run.
  double stagnation_tolerance = 1e-9;  ///< An improvement must exceed this (absolute, on J or violation).
  int restarts = 3;              ///< Re-seed the swarm this often if a run stagnates while infeasible.
  std::uint64_t seed = 1;        ///< Same seed -> same result at any thread count.
  int threads = 1;               ///< Threads evaluating particles (>= 1).
  /// Run each parallel step as an OpenMP region (the code before the swarm's own persistent
  /// team, whose threads stay awake between steps); same results. For comparisons
  /// (`bench_threads --compare`).
  bool openmp_steps = false;
};

/// Checks every field; the message names the first bad one.
Outcome validate(const PsoOptions& options);

/// A thread-safe objective on a decision vector of the problem's dimension. `worker` is in
/// [0, options.threads) and distinct between concurrent calls: use it to pick per-thread scratch.
/// It must not throw (an exception is caught and reported as an error).
using PsoObjective = std::function<Fitness(const double* x, int worker)>;

/// Optional higher-fidelity re-check of candidates that are feasible and beat the global best of
/// the previous iteration by more than `refine_min_improvement` (the best
/// `max_refinements_per_iteration` of them); its result replaces the candidate's fitness. Only
/// refined candidates can become a feasible global best. Called from the worker threads like
/// the objective (same `worker` contract).
using PsoRefine = std::function<Fitness(const double* x, int worker)>;

struct PsoProblem {
  std::vector<double> lower;  ///< Per-dimension bounds, lower < upper, finite.
  std::vector<double> upper;
  PsoObjective objective;
  PsoRefine refine;           ///< May be empty.
  /// A feasible candidate is refined only if it lowers J of a feasible global best by more than
  /// this (saves re-checks of negligible gains); >= 0.
  double refine_min_improvement = 0.0;
  /// At most this many re-checks per iteration (the best candidates first); 0 = no limit.
  int max_refinements_per_iteration = 0;
  /// The refine callback spreads one re-check over the threads itself (the planner's split
  /// dense re-check): the candidates are then re-checked one after another from the swarm's
  /// thread (worker 0) instead of side by side, one per thread (not with
  /// PsoOptions::openmp_steps, the code before). Same results either way.
  bool refine_splits = false;
  /// Positions for the first particles (clamped into the bounds); the rest start uniformly.
  std::vector<std::vector<double>> initial_positions;
  /// Optional: how many of options.threads each parallel step may use now (read as the step
  /// starts, clamped to [1, options.threads]). The result does not depend on it: the planner
  /// lowers it while the route search's last rung runs beside the swarm.
  const std::atomic<int>* thread_limit = nullptr;

  int dimension() const { return static_cast<int>(lower.size()); }
};

/// Checks bounds (sizes, finiteness, order), the objective and the initial positions.
Outcome validate(const PsoProblem& problem);

struct PsoProgress {
  int iteration = 0;       ///< Iterations done (0 = the initial swarm).
  int restart = 0;         ///< How many restarts so far.
  long evaluations = 0;    ///< Objective plus refine calls so far.
  Fitness best;            ///< Best fitness so far (over all restarts).
  bool found_feasible = false;
  double elapsed_s = 0.0;
};

/// Called from the calling thread after the initial swarm and after every iteration; return
/// false to stop (the result is then the best so far, stop reason Requested).
using PsoProgressCallback = std::function<bool(const PsoProgress&)>;

struct PsoResult {
  std::vector<double> best_position;
  Fitness best;
  PsoStopReason stop_reason = PsoStopReason::Budget;
  int iterations = 0;
  int restarts = 0;
  long evaluations = 0;         ///< Objective calls.
  long refinements = 0;         ///< Refine calls.
  bool found_feasible = false;
  std::vector<double> first_feasible_position;
  Fitness first_feasible;
  long evaluations_to_first_feasible = -1;  ///< Objective plus refine calls; -1 if never.
  int iterations_to_first_feasible = -1;
  double time_to_first_feasible_s = -1.0;
  double total_time_s = 0.0;
  std::vector<Fitness> history;  ///< Best so far after the initial swarm and after each iteration.
};

/// Minimises `problem.objective` under the feasibility rules. Errors (bad options or problem, an
/// objective that threw) are returned; running out of budget while infeasible is a normal result
/// with found_feasible == false.
Outcome minimize_pso(const PsoProblem& problem, const PsoOptions& options,
                     const PsoProgressCallback& progress, PsoResult* out);

}  // namespace snakeplan
