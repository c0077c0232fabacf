// The pybind11 module snakeplan._core: each topic registers itself from its bind_*.cpp.
#include <pybind11/pybind11.h>

namespace py = pybind11;

namespace snakeplan::py_bind {
void bind_geometry(py::module_& m);
void bind_world(py::module_& m);
void bind_tracker(py::module_& m);
void bind_planner(py::module_& m);
void bind_route(py::module_& m);
}  // namespace snakeplan::py_bind

PYBIND11_MODULE(_core, m) {
  m.doc() = "snakeplan C++ engine (private; use the snakeplan package)";
  m.attr("__version__") = SNAKEPLAN_VERSION;
  snakeplan::py_bind::bind_geometry(m);
  snakeplan::py_bind::bind_world(m);
  snakeplan::py_bind::bind_tracker(m);
  snakeplan::py_bind::bind_planner(m);
  snakeplan::py_bind::bind_route(m);
}
