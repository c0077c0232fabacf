// The pybind11 module snakeplan._core: each topic registers itself from its bind_*.cpp.
#include <pybind11/gil_safe_call_once.h>
#include <pybind11/pybind11.h>

#include "common.hpp"
#include "snakeplan/bezier.hpp"
#include "snakeplan/blockers.hpp"
#include "snakeplan/enum_names.hpp"
#include "snakeplan/joint_trajectory.hpp"
#include "snakeplan/obstacle.hpp"
#include "snakeplan/planner.hpp"
#include "snakeplan/pso.hpp"

namespace py = pybind11;

namespace snakeplan::py_bind {
namespace {
template <class E, std::size_t N>
py::tuple names_of(const std::array<EnumName<E>, N>& table) {
  py::list names;
  for (const EnumName<E>& entry : table) names.append(entry.name);
  return py::tuple(names);
}
}  // namespace

void bind_geometry(py::module_& m);
void bind_world(py::module_& m);
void bind_tracker(py::module_& m);
void bind_planner(py::module_& m);
void bind_motion(py::module_& m);
void bind_timed_tracker(py::module_& m);
void bind_inspection(py::module_& m);
void bind_route(py::module_& m);
}  // namespace snakeplan::py_bind

PYBIND11_MODULE(_core, m) {
  m.doc() = "snakeplan C++ engine (private; use the snakeplan package)";
  m.attr("__version__") = SNAKEPLAN_VERSION;
  // Every failed engine Outcome raises SnakeplanError(ValueError) carrying the engine's status.
  PYBIND11_CONSTINIT static py::gil_safe_call_once_and_store<py::object> error_type;
  error_type.call_once_and_store_result([&]() {
    py::object type = py::reinterpret_steal<py::object>(
        PyErr_NewExceptionWithDoc("snakeplan._core.SnakeplanError",
                                  "An engine call failed: .status names the engine's Status, .code is its number "
                                  "(see status.hpp); the message names the field and the problem.",
                                  PyExc_ValueError, nullptr));
    if (!type) throw py::error_already_set();
    return type;
  });
  m.attr("SnakeplanError") = error_type.get_stored();
  py::dict codes;  // the engine's name tables, read the other way: SnakeplanError.status -> .code
  for (const auto& entry : snakeplan::kStatusNames) codes[entry.name] = static_cast<int>(entry.value);
  m.attr("STATUS_CODES") = codes;
  using snakeplan::py_bind::names_of;
  m.attr("OBSTACLE_TYPES") = names_of(snakeplan::kObstacleTypeNames);
  m.attr("BLOCKER_KINDS") = names_of(snakeplan::kBlockerKindNames);  // Blocker.to_dict()'s "kind"
  py::dict tables;  // the option enums' names in table order, first = the default ('-' reads as '_')
  tables["module"] = names_of(snakeplan::kModuleModelNames);
  tables["bend_sign"] = names_of(snakeplan::kBendSignNames);
  tables["sampling"] = names_of(snakeplan::kSamplingNames);
  tables["initializer"] = names_of(snakeplan::kInitializerNames);
  tables["objective"] = names_of(snakeplan::kObjectiveNames);
  tables["stop_rule"] = names_of(snakeplan::kStopRuleNames);
  m.attr("NAME_TABLES") = tables;
  m.attr("DEFAULT_SAFETY_MARGIN") = snakeplan::PlanProblem{}.safety_margin;  // planner.hpp (paper: 1 cm)
  // joint_trajectory.hpp's JointTrajectoryOptions: the paper's module (roll-bend) and bends (positive)
  m.attr("DEFAULT_MODULE") = snakeplan::module_model_name(snakeplan::JointTrajectoryOptions{}.model);
  m.attr("DEFAULT_BEND_SIGN") = snakeplan::bend_sign_name(snakeplan::JointTrajectoryOptions{}.bend_sign);
  m.attr("MAX_MAGNITUDE") = snakeplan::kMaxMagnitude;  // largest |coordinate| or size the engine accepts (cm)
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const snakeplan::py_bind::OutcomeError& e) {
      const py::object& type = error_type.get_stored();
      py::object error = type(e.what());
      error.attr("status") = snakeplan::status_name(e.status);
      error.attr("code") = static_cast<int>(e.status);
      PyErr_SetObject(type.ptr(), error.ptr());
    }
  });
  snakeplan::py_bind::bind_geometry(m);
  snakeplan::py_bind::bind_world(m);
  snakeplan::py_bind::bind_tracker(m);
  snakeplan::py_bind::bind_planner(m);
  snakeplan::py_bind::bind_motion(m);
  snakeplan::py_bind::bind_timed_tracker(m);
  snakeplan::py_bind::bind_inspection(m);  // after bind_planner: extends AffineMap
  snakeplan::py_bind::bind_route(m);
}
