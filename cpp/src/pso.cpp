// The particle swarm loop: parallel move-and-evaluate, then pbest/gbest updates in particle order.
// The parallel steps run on the swarm's own persistent team (detail::WorkTeam), whose threads
// stay awake between the steps of a run.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "counter_rng.hpp"
#include "snakeplan/pso.hpp"
#include "validation.hpp"
#include "work_team.hpp"

namespace snakeplan {
namespace {

using Clock = std::chrono::steady_clock;
// Stream keys: moves use (seed, iteration, particle); initialisations use a disjoint range of `a`.
constexpr std::uint64_t kInitStream = 0x8000000000000000ULL;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// NaN anywhere makes a fitness the worst possible; negative violation counts as feasible.
Fitness sanitized(Fitness f) {
  if (std::isnan(f.objective) || std::isnan(f.violation)) return Fitness{};
  if (f.violation < 0.0) f.violation = 0.0;
  return f;
}

// Better by more than `tol`: the stagnation test.
bool improved(const Fitness& now, const Fitness& before, double tol) {
  if (!better(now, before)) return false;
  if (now.feasible() != before.feasible()) return true;
  if (!now.feasible()) return std::isinf(before.violation) || before.violation - now.violation > tol;
  return std::isinf(before.objective) || before.objective - now.objective > tol;
}

class Swarm {
 public:
  Swarm(const PsoProblem& problem, const PsoOptions& options)
      : p_(problem), o_(options), n_(options.swarm_size), d_(problem.dimension()),
        x_(n_ * d_), v_(n_ * d_), pbest_(n_ * d_), vmax_(d_), fit_(n_), pbest_fit_(n_), failed_(n_, 0),
        refined_(n_, 0), team_(options.openmp_steps ? 1 : options.threads),
        scope_(options.openmp_steps ? nullptr : &team_) {
    for (int j = 0; j < d_; ++j) vmax_[j] = o_.velocity_clamp * (p_.upper[j] - p_.lower[j]);
    if (o_.variant == PsoVariant::Constriction) {
      const double phi = o_.c1 + o_.c2;
      chi_ = 2.0 / std::abs(2.0 - phi - std::sqrt(phi * phi - 4.0 * phi));
    }
  }

  // New positions for every particle (seeds first on the first run) and their evaluation.
  void initialise(int restart) {
    const int threads = team();
    parallel_for(n_, threads, [&](int i, int worker) {
      detail::CounterRng rng(o_.seed, kInitStream + static_cast<std::uint64_t>(restart), static_cast<std::uint64_t>(i));
      double* x = position(i);
      double* v = velocity(i);
      const bool seeded = restart == 0 && i < static_cast<int>(p_.initial_positions.size());
      for (int j = 0; j < d_; ++j) {
        if (seeded) {
          x[j] = std::clamp(p_.initial_positions[i][j], p_.lower[j], p_.upper[j]);
          v[j] = 0.0;
        } else {
          x[j] = rng.uniform(p_.lower[j], p_.upper[j]);
          v[j] = clamp_velocity(0.5 * (rng.uniform(p_.lower[j], p_.upper[j]) - x[j]), j);
        }
      }
      evaluate(i, worker);
    });
    refine_best_candidates(/*fresh=*/true);
  }

  // Eq. 13 for every particle, bound handling, evaluation.
  void move(int iteration) {
    const double w = inertia(iteration);
    const double* g = run_best_.data();
    const int threads = team();
    parallel_for(n_, threads, [&](int i, int worker) {
      detail::CounterRng rng(o_.seed, static_cast<std::uint64_t>(iteration), static_cast<std::uint64_t>(i));
      double* x = position(i);
      double* v = velocity(i);
      const double* pb = pbest_.data() + i * d_;
      for (int j = 0; j < d_; ++j) {
        const double r1 = rng.uniform(), r2 = rng.uniform();
        const double pull = o_.c1 * r1 * (pb[j] - x[j]) + o_.c2 * r2 * (g[j] - x[j]);
        const double vj = o_.variant == PsoVariant::Constriction ? chi_ * (v[j] + pull) : w * v[j] + pull;
        v[j] = clamp_velocity(vj, j);
        x[j] += v[j];
        keep_inside(x[j], v[j], j, rng);
      }
      evaluate(i, worker);
    });
    refine_best_candidates(/*fresh=*/false);
  }

  int first_failure() const {
    for (int i = 0; i < n_; ++i)
      if (failed_[i]) return i;
    return -1;
  }

  // Serial, in particle order: update pbests and the run's best. With a refine function only
  // refined candidates may become a feasible run best.
  void absorb(bool fresh, PsoResult& r) {
    if (fresh) {  // a new run: any candidate allowed to lead beats "nothing yet"
      run_best_fit_ = Fitness{};
      run_best_.assign(position(0), position(0) + d_);
    }
    for (int i = 0; i < n_; ++i) {
      const Fitness cand = sanitized(fit_[i]);
      r.refinements += refined_[i];
      const bool may_lead = !p_.refine || !cand.feasible() || refined_[i];
      if (fresh || better(cand, pbest_fit_[i])) {
        pbest_fit_[i] = cand;
        std::copy_n(position(i), d_, pbest_.data() + i * d_);
      }
      if (may_lead && better(cand, run_best_fit_)) {
        run_best_fit_ = cand;
        run_best_.assign(position(i), position(i) + d_);
      }
    }
  }

  const std::vector<double>& run_best() const { return run_best_; }
  const Fitness& run_best_fitness() const { return run_best_fit_; }

 private:
  double* position(int i) { return x_.data() + i * d_; }

  // fn(i, worker) for i in [0, count) on up to `threads` threads, one item at a time in order.
  template <class Fn>
  void parallel_for(int count, int threads, const Fn& fn) {
    if (!o_.openmp_steps) {
      team_.run(count, threads, fn);
      return;
    }
#pragma omp parallel for num_threads(std::max(1, std::min(threads, count))) schedule(dynamic, 1)
    for (int i = 0; i < count; ++i) fn(i, omp_get_thread_num());
  }

  int team() const { return p_.thread_limit ? std::clamp(p_.thread_limit->load(), 1, o_.threads) : o_.threads; }
  double* velocity(int i) { return v_.data() + i * d_; }

  double inertia(int iteration) const {
    if (o_.variant != PsoVariant::LinearInertia) return o_.inertia;
    const double progress = std::min(1.0, static_cast<double>(iteration) / std::max(1, o_.max_iterations));
    return o_.inertia + (o_.inertia_final - o_.inertia) * progress;
  }

  double clamp_velocity(double v, int j) const {
    return vmax_[j] > 0.0 ? std::clamp(v, -vmax_[j], vmax_[j]) : v;
  }

  void keep_inside(double& x, double& v, int j, detail::CounterRng& rng) const {
    const double lo = p_.lower[j], hi = p_.upper[j];
    if (x >= lo && x <= hi) return;
    switch (o_.bound_handling) {
      case BoundHandling::Reflect:
        x = x > hi ? 2.0 * hi - x : 2.0 * lo - x;
        v = -v;
        if (x < lo || x > hi) x = rng.uniform(lo, hi);  // overshot by more than the box width
        break;
      case BoundHandling::RandomReinit:
        x = rng.uniform(lo, hi);
        v = 0.0;
        break;
      case BoundHandling::Absorb:
        x = std::clamp(x, lo, hi);
        v = 0.0;
        break;
    }
    x = std::clamp(x, lo, hi);  // rounding guard
  }

  // Worth a re-check: feasible and (when the run already has a feasible best, as it stood at the
  // start of this iteration) better than it by more than the minimum improvement.
  bool worth_refining(const Fitness& f, bool fresh) const {
    if (!f.feasible()) return false;
    if (fresh || !run_best_fit_.feasible()) return true;
    return f.objective < run_best_fit_.objective - p_.refine_min_improvement;
  }

  // Re-checks the best few candidates worth it, side by side on the team (or one after another
  // when each splits itself, PsoProblem::refine_splits); the choice depends only on the fitness
  // values and particle order, never on the threads.
  void refine_best_candidates(bool fresh) {
    std::fill(refined_.begin(), refined_.end(), 0);
    if (!p_.refine) return;
    candidates_.clear();
    for (int i = 0; i < n_; ++i)
      if (!failed_[i] && worth_refining(fit_[i], fresh)) candidates_.push_back(i);
    std::stable_sort(candidates_.begin(), candidates_.end(), [&](int a, int b) { return better(fit_[a], fit_[b]); });
    if (p_.max_refinements_per_iteration > 0 && static_cast<int>(candidates_.size()) > p_.max_refinements_per_iteration)
      candidates_.resize(p_.max_refinements_per_iteration);
    const int count = static_cast<int>(candidates_.size());
    if (count == 1 || (p_.refine_splits && !o_.openmp_steps)) {  // each splits across the team by itself
      for (int c = 0; c < count; ++c) refine_one(candidates_[c], 0);
      return;
    }
    parallel_for(count, team(), [&](int c, int worker) { refine_one(candidates_[c], worker); });
  }

  void refine_one(int i, int worker) {
    try {
      fit_[i] = sanitized(p_.refine(position(i), worker));
      refined_[i] = 1;
    } catch (...) {
      failed_[i] = 1;
      fit_[i] = Fitness{};
    }
  }

  void evaluate(int i, int worker) {
    try {
      fit_[i] = sanitized(p_.objective(position(i), worker));
    } catch (...) {
      failed_[i] = 1;
      fit_[i] = Fitness{};
    }
  }

  const PsoProblem& p_;
  const PsoOptions& o_;
  const int n_, d_;
  double chi_ = 1.0;
  std::vector<double> x_, v_, pbest_, vmax_, run_best_;
  std::vector<Fitness> fit_, pbest_fit_;
  Fitness run_best_fit_;
  std::vector<char> failed_, refined_;
  std::vector<int> candidates_;
  detail::WorkTeam team_;
  detail::WorkTeam::Scope scope_;  // a lone re-check splits across the team
};

Outcome callback_error(const char* which, int particle) {
  return Outcome::error(Status::ErrorCallbackFailed,
                        std::string("the PSO ") + which + " threw" +
                            (particle >= 0 ? " (particle " + detail::str(particle) + ")" : std::string()));
}

}  // namespace

Outcome minimize_pso(const PsoProblem& problem, const PsoOptions& options, const PsoProgressCallback& progress,
                     PsoResult* out) {
  if (Outcome ok = validate(options); !ok.ok()) return ok;
  if (Outcome ok = validate(problem); !ok.ok()) return ok;
  if (out == nullptr) return Outcome::error(Status::ErrorInvalidParameter, "out must not be null");

  const Clock::time_point start = Clock::now();
  const int n = options.swarm_size;
  PsoResult r;
  Swarm swarm(problem, options);
  Fitness overall;
  std::vector<double> overall_position;
  int iteration = 0, restart = 0, last_improvement = 0;
  bool fresh = true;
  swarm.initialise(0);

  while (true) {
    if (int bad = swarm.first_failure(); bad >= 0) return callback_error("objective or refine callback", bad);
    r.evaluations += n;
    const Fitness run_before = fresh ? Fitness{} : swarm.run_best_fitness();
    swarm.absorb(fresh, r);
    if (fresh || improved(swarm.run_best_fitness(), run_before, options.stagnation_tolerance))
      last_improvement = iteration;
    fresh = false;
    if (overall_position.empty() || better(swarm.run_best_fitness(), overall)) {
      overall = swarm.run_best_fitness();
      overall_position = swarm.run_best();
      if (overall.feasible() && !r.found_feasible) {
        r.found_feasible = true;
        r.first_feasible = overall;
        r.first_feasible_position = overall_position;
        r.evaluations_to_first_feasible = r.evaluations + r.refinements;
        r.iterations_to_first_feasible = iteration;
        r.time_to_first_feasible_s = seconds_since(start);
      }
    }
    r.history.push_back(overall);

    if (progress) {
      PsoProgress info{iteration, restart, r.evaluations + r.refinements, overall, r.found_feasible, seconds_since(start)};
      if (!progress(info)) { r.stop_reason = PsoStopReason::Requested; break; }
    }
    if (r.found_feasible && options.stop_rule == StopRule::FirstFeasible) {
      r.stop_reason = PsoStopReason::FirstFeasible;
      break;
    }
    if (iteration >= options.max_iterations ||
        (options.max_evaluations > 0 && r.evaluations >= options.max_evaluations)) {
      r.stop_reason = PsoStopReason::Budget;
      break;
    }
    const bool stagnated = iteration - last_improvement >= options.stagnation_iterations;
    ++iteration;
    if (stagnated && !r.found_feasible && restart < options.restarts) {
      swarm.initialise(++restart);
      fresh = true;
    } else if (stagnated) {
      --iteration;
      r.stop_reason = PsoStopReason::Stagnated;
      break;
    } else {
      swarm.move(iteration);
    }
  }

  r.best = overall;
  r.best_position = std::move(overall_position);
  r.iterations = iteration;
  r.restarts = restart;
  r.total_time_s = seconds_since(start);
  *out = std::move(r);
  return Outcome::success();
}

}  // namespace snakeplan
