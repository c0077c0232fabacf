// Particle swarm options and the planner. plan() releases the GIL for the whole search; the
// Python progress callback (and the Ctrl-C check) run only on the calling thread, between
// iterations, with the GIL re-acquired. Worker threads never touch Python.
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <optional>
#include <thread>

#include "common.hpp"
#include "snakeplan/planner.hpp"

namespace snakeplan::py_bind {
namespace {

// 0 threads means every core the machine has.
int resolve_threads(int threads) {
  if (threads != 0) return threads;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

Array chain_array(const BezierChain& chain, int order) {
  const py::ssize_t segments = static_cast<py::ssize_t>(chain.segments.size());
  Array out({segments, static_cast<py::ssize_t>(order + 1), py::ssize_t{3}});
  double* dst = out.mutable_data();
  for (const BezierCurve& curve : chain.segments)
    for (const Vec3& p : curve.control_points) { dst[0] = p.x(); dst[1] = p.y(); dst[2] = p.z(); dst += 3; }
  return out;
}

int chain_order(const BezierChain& chain) { return chain.segments.empty() ? 0 : chain.segments.front().order(); }

Array doubles(const std::vector<double>& values) { return from_vector(values, {static_cast<py::ssize_t>(values.size())}); }

AffineMap make_map(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const std::vector<double>& lower,
                   const std::vector<double>& upper, int num_segments, int order,
                   const std::vector<std::string>& variable_names) {
  AffineMap map{num_segments, order, A, b, lower, upper, variable_names};
  raise_if_error(validate(map));
  return map;
}

// Runs the planner with the GIL released; the hook re-acquires it on the calling thread.
PlanResult run_plan(const PlanProblem& problem, const PlannerOptions& options, const py::object& progress) {
  std::optional<py::error_already_set> error;
  const PsoProgressCallback hook = [&](const PsoProgress& info) -> bool {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {  // Ctrl-C: stop now, raise KeyboardInterrupt afterwards
      error.emplace();
      return false;
    }
    if (progress.is_none()) return true;
    try {
      const py::object answer = progress(info);
      if (answer.is_none()) return true;
      const int truth = PyObject_IsTrue(answer.ptr());
      if (truth < 0) throw py::error_already_set();
      return truth == 1;
    } catch (py::error_already_set& e) {
      error.emplace(std::move(e));
      return false;
    }
  };
  PlanResult result;
  Outcome outcome;
  {
    py::gil_scoped_release release;
    outcome = plan(problem, options, hook, &result);
  }
  if (error) throw std::move(*error);
  raise_if_error(outcome);
  return result;
}

// A C++ test function for the generic swarm (no Python in the loop).
PsoResult run_test_function(const std::string& name, const std::vector<double>& lower, const std::vector<double>& upper,
                            const PsoOptions& options) {
  PsoProblem problem;
  problem.lower = lower;
  problem.upper = upper;
  const int dim = static_cast<int>(lower.size());
  if (name == "sphere") {
    problem.objective = [dim](const double* x, int) {
      double s = 0.0;
      for (int j = 0; j < dim; ++j) s += x[j] * x[j];
      return Fitness{s, 0.0};
    };
  } else if (name == "rosenbrock") {
    problem.objective = [dim](const double* x, int) {
      double s = 0.0;
      for (int j = 0; j + 1 < dim; ++j)
        s += 100.0 * (x[j + 1] - x[j] * x[j]) * (x[j + 1] - x[j] * x[j]) + (1.0 - x[j]) * (1.0 - x[j]);
      return Fitness{s, 0.0};
    };
  } else {
    throw py::value_error("function must be 'sphere' or 'rosenbrock' (got '" + name + "')");
  }
  PsoResult result;
  Outcome outcome;
  {
    py::gil_scoped_release release;
    outcome = minimize_pso(problem, options, nullptr, &result);
  }
  raise_if_error(outcome);
  return result;
}

void bind_pso(py::module_& m) {
  py::class_<PsoOptions>(m, "PsoOptions", "Particle swarm settings (Eq. 13; paper: inertia 0.8, c1 = c2 = 2).")
      .def(py::init<>(), "The C++ defaults.")
      .def_readwrite("swarm_size", &PsoOptions::swarm_size)
      .def_readwrite("max_iterations", &PsoOptions::max_iterations, "Iteration budget over all restarts.")
      .def_readwrite("max_evaluations", &PsoOptions::max_evaluations, "Evaluation budget; 0 = none.")
      .def_property("variant", [](const PsoOptions& o) { return name_of(kPsoVariantNames, o.variant); },
                    [](PsoOptions& o, const std::string& v) { o.variant = from_name(kPsoVariantNames, v, "variant"); },
                    "'constant_inertia' (paper), 'linear_inertia' (inertia -> inertia_final) or 'constriction'.")
      .def_readwrite("inertia", &PsoOptions::inertia)
      .def_readwrite("inertia_final", &PsoOptions::inertia_final)
      .def_readwrite("c1", &PsoOptions::c1)
      .def_readwrite("c2", &PsoOptions::c2)
      .def_readwrite("velocity_clamp", &PsoOptions::velocity_clamp, "|v_j| <= clamp * bound width; 0 = none.")
      .def_property("bound_handling", [](const PsoOptions& o) { return name_of(kBoundHandlingNames, o.bound_handling); },
                    [](PsoOptions& o, const std::string& v) { o.bound_handling = from_name(kBoundHandlingNames, v, "bound_handling"); },
                    "'reflect', 'random' (re-draw inside) or 'absorb' (clamp; piles particles on walls).")
      .def_property("stop_rule", [](const PsoOptions& o) { return name_of(kStopRuleNames, o.stop_rule); },
                    [](PsoOptions& o, const std::string& v) { o.stop_rule = from_name(kStopRuleNames, v, "stop_rule"); },
                    "'converged' (stagnation or budget) or 'first_feasible' (the paper's Steps 2 and 6).")
      .def_readwrite("stagnation_iterations", &PsoOptions::stagnation_iterations)
      .def_readwrite("stagnation_tolerance", &PsoOptions::stagnation_tolerance)
      .def_readwrite("restarts", &PsoOptions::restarts, "Re-seeds of a swarm that stagnates while infeasible.")
      .def_readwrite("seed", &PsoOptions::seed)
      .def_property("threads", [](const PsoOptions& o) { return o.threads; },
                    [](PsoOptions& o, int t) { o.threads = resolve_threads(t); }, "OpenMP threads; 0 = all cores.")
      .def("validate", [](const PsoOptions& o) { raise_if_error(validate(o)); }, "Raises ValueError naming a bad field.")
      .def("__repr__", [](const PsoOptions& o) {
        return "PsoOptions(swarm_size=" + std::to_string(o.swarm_size) + ", max_iterations=" +
               std::to_string(o.max_iterations) + ", variant='" + name_of(kPsoVariantNames, o.variant) + "', seed=" +
               std::to_string(o.seed) + ", threads=" + std::to_string(o.threads) + ")";
      });

  py::class_<PsoProgress>(m, "PsoProgress", "Passed to the progress callback after the initial swarm and each iteration.")
      .def_readonly("iteration", &PsoProgress::iteration)
      .def_readonly("restart", &PsoProgress::restart)
      .def_readonly("evaluations", &PsoProgress::evaluations)
      .def_property_readonly("best_objective", [](const PsoProgress& p) { return p.best.objective; }, "Best J (rad).")
      .def_property_readonly("best_violation", [](const PsoProgress& p) { return p.best.violation; })
      .def_readonly("found_feasible", &PsoProgress::found_feasible)
      .def_readonly("elapsed_s", &PsoProgress::elapsed_s);

  py::class_<PsoResult>(m, "PsoResult", "Result of the generic swarm.")
      .def_property_readonly("best_position", [](const PsoResult& r) { return doubles(r.best_position); })
      .def_property_readonly("best_objective", [](const PsoResult& r) { return r.best.objective; })
      .def_property_readonly("best_violation", [](const PsoResult& r) { return r.best.violation; })
      .def_property_readonly("stop_reason", [](const PsoResult& r) { return std::string(stop_reason_name(r.stop_reason)); })
      .def_readonly("iterations", &PsoResult::iterations)
      .def_readonly("restarts", &PsoResult::restarts)
      .def_readonly("evaluations", &PsoResult::evaluations)
      .def_readonly("found_feasible", &PsoResult::found_feasible)
      .def_readonly("time_to_first_feasible_s", &PsoResult::time_to_first_feasible_s)
      .def_readonly("total_time_s", &PsoResult::total_time_s)
      .def_property_readonly("history_objective", [](const PsoResult& r) {
        std::vector<double> v;
        for (const Fitness& f : r.history) v.push_back(f.objective);
        return doubles(v);
      });

  py::module_ testing = m.def_submodule("_testing", "Test objectives for the generic swarm (not part of the API).");
  testing.def("minimize_test_function", &run_test_function, py::arg("function"), py::arg("lower"), py::arg("upper"),
        py::arg("options") = PsoOptions{},
        "Runs the C++ swarm on a built-in test function ('sphere', optimum 0 at the origin, or "
        "'rosenbrock', optimum 0 at (1, ..., 1)) within [lower, upper] (GIL released).");
}

void bind_plan(py::module_& m) {
  py::class_<AffineMap>(m, "AffineMap",
                        "Decision vector x -> control points: points = A @ x + b, lower <= x <= upper. Rows of A "
                        "are the chain's control points flattened segment-major: ((k * (order + 1) + i) * 3 + axis).")
      .def(py::init(&make_map), py::arg("A"), py::arg("b"), py::arg("lower"), py::arg("upper"),
           py::arg("num_segments") = 1, py::arg("order") = 4, py::arg("variable_names") = std::vector<std::string>{},
           "A map from its matrices and bounds (checked: sizes agree, bounds ordered).")
      .def_readonly("A", &AffineMap::A)
      .def_readonly("b", &AffineMap::b)
      .def_property_readonly("lower", [](const AffineMap& a) { return doubles(a.lower); })
      .def_property_readonly("upper", [](const AffineMap& a) { return doubles(a.upper); })
      .def_readonly("num_segments", &AffineMap::num_segments)
      .def_readonly("order", &AffineMap::order)
      .def_property_readonly("dimension", &AffineMap::dimension)
      .def_property_readonly("variable_names", [](const AffineMap& a) {
            py::tuple names(a.variable_names.size());
            for (size_t j = 0; j < a.variable_names.size(); ++j) names[j] = a.variable_names[j];
            return names;
          }, "Names of the decision variables, e.g. 'P2,3.x' ('P1,1.h': tangent-entry height); empty if unnamed.")
      .def("segments", [](const AffineMap& a, const Array& x) {
            const std::vector<double> v = to_vector(x, "x");
            if (static_cast<int>(v.size()) != a.dimension())
              throw py::value_error("x must have " + std::to_string(a.dimension()) + " entries");
            BezierChain chain;
            apply(a, v.data(), &chain);
            return chain_array(chain, a.order);
          }, py::arg("x"), "Control points (S, order + 1, 3) for decision vector x.")
      .def("fit", [](const AffineMap& a, const py::object& segments) { return doubles(fit_decision_vector(a, to_chain(segments))); },
           py::arg("segments"), "The x in the bounds whose chain best matches `segments` (least squares).");

  py::class_<ChainSpec>(m, "ChainSpec",
                        "A C1 chain of Bezier segments from the entrance through the targets (Sec. 5.2), one "
                        "segment of `order` per target; free control points in the box [lower, upper].")
      .def(py::init([](const Array& entrance, const Array& targets, int order, const Array& lower, const Array& upper,
                       bool tangent_entry, const Array& rail) {
             ChainSpec spec;
             spec.entrance = to_vec3(entrance, "entrance");
             spec.targets = to_points(targets, "targets");
             spec.order = order;
             spec.lower = to_vec3(lower, "lower");
             spec.upper = to_vec3(upper, "upper");
             spec.tangent_entry = tangent_entry;
             spec.rail_direction = to_vec3(rail, "rail_direction");
             return spec;
           }),
           py::arg("entrance"), py::arg("targets"), py::arg("order") = ChainSpec{}.order,
           py::arg("lower") = from_vec3(ChainSpec{}.lower), py::arg("upper") = from_vec3(ChainSpec{}.upper),
           py::arg("tangent_entry") = false, py::arg("rail_direction") = from_vec3(Vec3::UnitZ()),
           "A chain from `entrance` through `targets` (k, 3).")
      .def_property_readonly("entrance", [](const ChainSpec& s) { return from_vec3(s.entrance); })
      .def_property_readonly("targets", [](const ChainSpec& s) { return from_points(s.targets); })
      .def_readonly("order", &ChainSpec::order)
      .def_property_readonly("lower", [](const ChainSpec& s) { return from_vec3(s.lower); })
      .def_property_readonly("upper", [](const ChainSpec& s) { return from_vec3(s.upper); })
      .def_readonly("tangent_entry", &ChainSpec::tangent_entry)
      .def_property_readonly("rail_direction", [](const ChainSpec& s) { return from_vec3(s.rail_direction); });

  m.def("chain_map", [](const ChainSpec& spec) {
        AffineMap map;
        raise_if_error(chain_map(spec, &map));
        return map;
      }, py::arg("spec"),
      "The affine map of the C1 chain: P_{k+1,1} = 2 P_{k,m} - P_{k,m-1} at each junction (Eq. 18); free "
      "P_{1,1..m-1} and P_{k,2..m-1} (k >= 2), or h for P_{1,1} = entrance + h * rail with tangent_entry.");

  m.def("single_target_map", [](const Array& target, const Tank& tank, int order, bool tangent_entry, const Array& rail) {
        raise_if_error(validate(tank));
        const AxisBox interior = tank.interior();
        AffineMap map;
        raise_if_error(single_target_map(tank.entrance, to_vec3(target, "target"), interior.min_corner,
                                         interior.max_corner, order, tangent_entry, to_vec3(rail, "rail_direction"), &map));
        return map;
      }, py::arg("target"), py::arg("tank") = Tank{}, py::arg("order") = 4, py::arg("tangent_entry") = false,
      py::arg("rail_direction") = from_vec3(Vec3::UnitZ()),
      "The default map: one segment from tank.entrance (fixed) to target (fixed), interior points free in "
      "the tank box (shrunk by wall_clearance). tangent_entry: P1 = entrance + h * rail (one number).");

  m.def("arch_guesses", [](const AffineMap& map, const Tank& tank, int count, const Array& rail) {
        const auto guesses = arch_guesses(map, tank, to_vec3(rail, "rail_direction"), count);
        Array result({static_cast<py::ssize_t>(guesses.size()), static_cast<py::ssize_t>(map.dimension())});
        for (size_t g = 0; g < guesses.size(); ++g) std::copy(guesses[g].begin(), guesses[g].end(), result.mutable_data(g, 0));
        return result;
      }, py::arg("map"), py::arg("tank") = Tank{}, py::arg("count") = 15, py::arg("rail_direction") = from_vec3(Vec3::UnitZ()),
      "The arch-shaped initial guesses (count, dimension) the planner seeds its swarm with.");

  py::class_<PlanProblem>(m, "PlanProblem", "One planning task: arm, tank, obstacles, margin, affine map, guide sampling.")
      .def(py::init([](const Manipulator& arm, const Tank& tank, std::vector<Obstacle> obstacles, const AffineMap& map,
                       double safety_margin, const GuideOptions& guide) {
             PlanProblem p;
             p.manipulator = arm;
             p.tank = tank;
             p.obstacles = std::move(obstacles);
             p.safety_margin = safety_margin;
             p.map = map;
             p.guide = guide;
             raise_if_error(validate(p));
             return p;
           }),
           py::arg("manipulator"), py::arg("tank"), py::arg("obstacles"), py::arg("map"),
           py::arg("safety_margin") = PlanProblem{}.safety_margin, py::arg("guide") = GuideOptions{},
           "A planning task (validated: raises SnakeplanError naming a bad field).")
      .def_readonly("manipulator", &PlanProblem::manipulator)
      .def_readonly("tank", &PlanProblem::tank)
      .def_readonly("obstacles", &PlanProblem::obstacles)
      .def_readonly("safety_margin", &PlanProblem::safety_margin)
      .def_readonly("map", &PlanProblem::map)
      .def_readonly("guide", &PlanProblem::guide)
      .def_property_readonly("portions_per_segment", [](const PlanProblem& p) { return p.guide.portions_per_segment; });

  py::class_<PlannerOptions>(m, "PlannerOptions",
                             "Planner settings: the swarm (`pso`, or the shortcuts swarm_size, max_iterations, seed, "
                             "threads, stop), the initialiser and the dense re-check.")
      .def(py::init<>(), "The C++ defaults.")
      .def_readwrite("pso", &PlannerOptions::pso)
      .def_property("objective", [](const PlannerOptions& o) { return name_of(kObjectiveNames, o.objective); },
                    [](PlannerOptions& o, const std::string& v) { o.objective = from_name(kObjectiveNames, v, "objective"); },
                    "'min-theta' (the paper) or 'max-clearance' (subject to theta < theta_max).")
      .def_property("initializer", [](const PlannerOptions& o) { return name_of(kInitializerNames, o.initializer); },
                    [](PlannerOptions& o, const std::string& v) { o.initializer = from_name(kInitializerNames, v, "initializer"); },
                    "'arches' (part of the swarm seeded with arch-shaped paths) or 'uniform' (the paper).")
      .def_readwrite("seeded_fraction", &PlannerOptions::seeded_fraction)
      .def_readwrite("route_seeds", &PlannerOptions::route_seeds, "Seeds from the global route search (0 = none).")
      .def_readwrite("dense_substeps", &PlannerOptions::dense_substeps, "Poses per portion of the feasibility re-check.")
      .def_readwrite("search_margin", &PlannerOptions::search_margin, "Extra clearance demanded during the search.")
      .def_readwrite("refine_min_improvement", &PlannerOptions::refine_min_improvement,
                     "Gains in J (rad) below this are not re-checked densely.")
      .def_readwrite("max_dense_per_iteration", &PlannerOptions::max_dense_per_iteration,
                     "Dense re-checks per iteration at most (0 = no limit).")
      .def_readwrite("period", &PlannerOptions::period, "Sample period tau of the motion.")
      .def_readwrite("max_attempts", &PlannerOptions::max_attempts, "Swarm runs at most while infeasible (>= 1).")
      .def_readwrite("gathered_fraction", &PlannerOptions::gathered_fraction, "Share of a later run gathered round a guess.")
      .def_readwrite("gathered_spread", &PlannerOptions::gathered_spread, "Half-width of the gathering box / bound width.")
      .def_readwrite("time_limit_s", &PlannerOptions::time_limit_s, "Wall-clock limit over all runs (s); 0 = none.")
      .def_property("swarm_size", [](const PlannerOptions& o) { return o.pso.swarm_size; },
                    [](PlannerOptions& o, int v) { o.pso.swarm_size = v; })
      .def_property("max_iterations", [](const PlannerOptions& o) { return o.pso.max_iterations; },
                    [](PlannerOptions& o, int v) { o.pso.max_iterations = v; })
      .def_property("seed", [](const PlannerOptions& o) { return o.pso.seed; },
                    [](PlannerOptions& o, std::uint64_t v) { o.pso.seed = v; })
      .def_property("threads", [](const PlannerOptions& o) { return o.pso.threads; },
                    [](PlannerOptions& o, int v) { o.pso.threads = resolve_threads(v); }, "0 = all cores.")
      .def_property("stop", [](const PlannerOptions& o) { return name_of(kStopRuleNames, o.pso.stop_rule); },
                    [](PlannerOptions& o, const std::string& v) { o.pso.stop_rule = from_name(kStopRuleNames, v, "stop"); },
                    "'converged' or 'first_feasible' ('first-feasible' accepted).")
      .def("validate", [](const PlannerOptions& o) { raise_if_error(validate(o)); }, "Raises ValueError naming a bad field.");

  py::class_<PlanResult>(m, "PlanResult", "A plan: best path, motion, dense metrics, history. Angles in radians.")
      .def_readonly("feasible", &PlanResult::feasible, "From the dense re-check.")
      .def_readonly("reason", &PlanResult::reason, "Why not feasible ('' when feasible).")
      .def_property_readonly("decision", [](const PlanResult& r) { return doubles(r.decision); })
      .def_property_readonly("chain", [](const PlanResult& r) { return chain_array(r.chain, chain_order(r.chain)); },
                             "Best control points (S, m + 1, 3).")
      .def_readonly("path", &PlanResult::path)
      .def_readonly("motion", &PlanResult::motion)
      .def_readonly("evaluation", &PlanResult::evaluation, "Dense evaluation of the best path.")
      .def_property_readonly("initial_chain", [](const PlanResult& r) {
            return chain_array(r.initial_chain, chain_order(r.initial_chain));
          }, "The first arch guess (S, m + 1, 3), the 'before optimisation' path.")
      .def_readonly("initial_evaluation", &PlanResult::initial_evaluation)
      .def_readonly("initial_motion", &PlanResult::initial_motion)
      .def_property_readonly("history_objective", [](const PlanResult& r) { return doubles(r.history_objective); },
                             "Best J (rad) after the initial swarm and each iteration.")
      .def_property_readonly("history_violation", [](const PlanResult& r) { return doubles(r.history_violation); })
      .def_readonly("evaluations", &PlanResult::evaluations)
      .def_readonly("dense_evaluations", &PlanResult::dense_evaluations)
      .def_readonly("evaluations_to_first_feasible", &PlanResult::evaluations_to_first_feasible)
      .def_readonly("iterations", &PlanResult::iterations)
      .def_readonly("restarts", &PlanResult::restarts)
      .def_readonly("attempts", &PlanResult::attempts, "Swarm runs made.")
      .def_readonly("route_seeds", &PlanResult::route_seeds, "Routes found by the global route search.")
      .def_readonly("time_limited", &PlanResult::time_limited, "The time limit cut the search short.")
      .def_readonly("time_to_first_feasible_s", &PlanResult::time_to_first_feasible_s, "-1 if never feasible.")
      .def_readonly("total_time_s", &PlanResult::total_time_s)
      .def_readonly("seed", &PlanResult::seed)
      .def_readonly("threads", &PlanResult::threads)
      .def_property_readonly("stop_reason", [](const PlanResult& r) { return std::string(stop_reason_name(r.stop_reason)); })
      .def("__repr__", [](const PlanResult& r) {
        return "PlanResult(feasible=" + std::string(r.feasible ? "True" : "False") + ", max_theta_deg=" +
               std::to_string(rad_to_deg(r.evaluation.max_theta)) + ", evaluations=" + std::to_string(r.evaluations) +
               ", total_time_s=" + std::to_string(r.total_time_s) + ")";
      });

  m.def("plan", &run_plan, py::arg("problem"), py::arg("options") = PlannerOptions{}, py::arg("progress") = py::none(),
        "Plans with the C++ swarm, GIL released. progress(PsoProgress) runs on the calling thread between "
        "iterations; returning False stops the search (the best so far is returned). Ctrl-C stops it and "
        "raises KeyboardInterrupt. An unreachable target returns feasible=False with a reason; bad input "
        "raises ValueError.");
}

}  // namespace

void bind_planner(py::module_& m) {
  bind_pso(m);
  bind_plan(m);
}

}  // namespace snakeplan::py_bind
