// Input checks and comparison rules of the particle swarm.
#include <cmath>

#include "snakeplan/pso.hpp"
#include "validation.hpp"

namespace snakeplan {
namespace {

Outcome bad(const std::string& message) { return Outcome::error(Status::ErrorInvalidParameter, message); }

Outcome check_finite(double value, const char* field) {
  if (!std::isfinite(value)) return Outcome::error(Status::ErrorNonFinite, std::string(field) + " is not finite");
  return Outcome::success();
}

}  // namespace

bool better(const Fitness& a, const Fitness& b) {
  const bool a_nan = std::isnan(a.objective) || std::isnan(a.violation);
  const bool b_nan = std::isnan(b.objective) || std::isnan(b.violation);
  if (a_nan || b_nan) return !a_nan && b_nan;
  const bool a_ok = a.feasible(), b_ok = b.feasible();
  if (a_ok != b_ok) return a_ok;
  if (!a_ok) return a.violation < b.violation;
  return a.objective < b.objective;
}

Outcome validate(const PsoOptions& o) {
  using detail::str;
  if (o.swarm_size < 1) return bad("pso.swarm_size must be >= 1 (got " + str(o.swarm_size) + ")");
  if (o.max_iterations < 0) return bad("pso.max_iterations must be >= 0 (got " + str(o.max_iterations) + ")");
  if (o.max_evaluations < 0) return bad("pso.max_evaluations must be >= 0 (got " + str(o.max_evaluations) + ")");
  if (o.threads < 1) return bad("pso.threads must be >= 1 (got " + str(o.threads) + ")");
  for (auto [value, field] : {std::pair{o.inertia, "pso.inertia"}, {o.inertia_final, "pso.inertia_final"},
                              {o.c1, "pso.c1"}, {o.c2, "pso.c2"}, {o.velocity_clamp, "pso.velocity_clamp"},
                              {o.stagnation_tolerance, "pso.stagnation_tolerance"}})
    if (Outcome ok = check_finite(value, field); !ok.ok()) return ok;
  if (o.c1 < 0.0) return bad("pso.c1 must be >= 0 (got " + str(o.c1) + ")");
  if (o.c2 < 0.0) return bad("pso.c2 must be >= 0 (got " + str(o.c2) + ")");
  if (o.c1 + o.c2 <= 0.0) return bad("pso.c1 + pso.c2 must be > 0");
  if (o.inertia < 0.0) return bad("pso.inertia must be >= 0 (got " + str(o.inertia) + ")");
  if (o.inertia_final < 0.0) return bad("pso.inertia_final must be >= 0 (got " + str(o.inertia_final) + ")");
  if (o.variant == PsoVariant::Constriction && !(o.c1 + o.c2 > 4.0))
    return bad("pso.c1 + pso.c2 must be > 4 for the constriction variant (got " + str(o.c1 + o.c2) + "; try 2.05 each)");
  if (o.velocity_clamp < 0.0) return bad("pso.velocity_clamp must be >= 0 (got " + str(o.velocity_clamp) + ")");
  if (o.stagnation_iterations < 1)
    return bad("pso.stagnation_iterations must be >= 1 (got " + str(o.stagnation_iterations) + ")");
  if (o.stagnation_tolerance < 0.0)
    return bad("pso.stagnation_tolerance must be >= 0 (got " + str(o.stagnation_tolerance) + ")");
  if (o.restarts < 0) return bad("pso.restarts must be >= 0 (got " + str(o.restarts) + ")");
  const int variant = static_cast<int>(o.variant);
  if (variant < 0 || variant > 2) return bad("pso.variant is not a known PsoVariant (got " + str(variant) + ")");
  const int bounds = static_cast<int>(o.bound_handling);
  if (bounds < 0 || bounds > 2) return bad("pso.bound_handling is not a known BoundHandling (got " + str(bounds) + ")");
  const int stop = static_cast<int>(o.stop_rule);
  if (stop < 0 || stop > 1) return bad("pso.stop_rule is not a known StopRule (got " + str(stop) + ")");
  return Outcome::success();
}

Outcome validate(const PsoProblem& p) {
  using detail::str;
  if (p.lower.empty()) return Outcome::error(Status::ErrorDimensionMismatch, "problem.lower must not be empty");
  if (p.lower.size() != p.upper.size())
    return Outcome::error(Status::ErrorDimensionMismatch, "problem.lower has " + str(p.lower.size()) +
                                                              " entries but problem.upper has " + str(p.upper.size()));
  for (size_t j = 0; j < p.lower.size(); ++j) {
    if (!std::isfinite(p.lower[j]))
      return Outcome::error(Status::ErrorNonFinite, "problem.lower[" + str(j) + "] is not finite");
    if (!std::isfinite(p.upper[j]))
      return Outcome::error(Status::ErrorNonFinite, "problem.upper[" + str(j) + "] is not finite");
    if (!(p.lower[j] < p.upper[j]))
      return bad("problem bounds are empty or inverted in dimension " + str(j) + ": lower " + str(p.lower[j]) +
                 " must be < upper " + str(p.upper[j]));
  }
  if (!p.objective) return bad("problem.objective is empty");
  if (!std::isfinite(p.refine_min_improvement) || p.refine_min_improvement < 0.0)
    return bad("problem.refine_min_improvement must be finite and >= 0 (got " + str(p.refine_min_improvement) + ")");
  if (p.max_refinements_per_iteration < 0)
    return bad("problem.max_refinements_per_iteration must be >= 0 (got " + str(p.max_refinements_per_iteration) + ")");
  for (size_t k = 0; k < p.initial_positions.size(); ++k) {
    const std::vector<double>& x = p.initial_positions[k];
    if (x.size() != p.lower.size())
      return Outcome::error(Status::ErrorDimensionMismatch, "problem.initial_positions[" + str(k) + "] has " +
                                                                str(x.size()) + " entries, expected " + str(p.lower.size()));
    for (size_t j = 0; j < x.size(); ++j)
      if (!std::isfinite(x[j]))
        return Outcome::error(Status::ErrorNonFinite,
                              "problem.initial_positions[" + str(k) + "][" + str(j) + "] is not finite");
  }
  return Outcome::success();
}

}  // namespace snakeplan
