// Inspection targets: ChainTarget (a point with an optional approach direction, tolerance and
// stand-off), the chain map through them, and the approach constraints it carries.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "common.hpp"
#include "snakeplan/target_chain_map.hpp"
#include "snakeplan/tank.hpp"

namespace snakeplan::py_bind {

void bind_inspection(py::module_& m) {
  py::class_<ChainTarget>(m, "ChainTarget",
                          "A target: `at`, optional `approach` (direction of travel on arrival; zero = free), "
                          "`tolerance` (rad, [0, pi/2]; 0 = exactly along the approach) and `standoff` (the tip "
                          "stops that far before `at`, on the approach line).")
      .def(py::init([](const Array& at, const Array& approach, double tolerance, double standoff) {
             ChainTarget t{to_vec3(at, "at"), to_vec3(approach, "approach"), tolerance, standoff};
             raise_if_error(validate(t, "target"));
             return t;
           }),
           py::arg("at"), py::arg("approach") = from_vec3(Vec3::Zero()), py::arg("tolerance") = 0.0,
           py::arg("standoff") = 0.0, "A target (validated: raises SnakeplanError naming a bad field).")
      .def_property_readonly("at", [](const ChainTarget& t) { return from_vec3(t.at); })
      .def_property_readonly("approach", [](const ChainTarget& t) { return from_vec3(t.approach); })
      .def_readonly("tolerance", &ChainTarget::tolerance)
      .def_readonly("standoff", &ChainTarget::standoff)
      .def_property_readonly("has_approach", &ChainTarget::has_approach)
      .def_property_readonly("tip_point", [](const ChainTarget& t) { return from_vec3(t.tip_point()); },
                             "Where the tip stops: at - standoff * unit(approach).");

  py::class_<ApproachConstraint>(m, "ApproachConstraint",
                                 "The end tangent of chain segment `segment` within `tolerance` (rad) of `direction`.")
      .def_readonly("segment", &ApproachConstraint::segment)
      .def_property_readonly("direction", [](const ApproachConstraint& c) { return from_vec3(c.direction); })
      .def_readonly("tolerance", &ApproachConstraint::tolerance);

  // AffineMap is registered by bind_planner; give it a read-only `approaches` property.
  py::object map_type = py::reinterpret_borrow<py::object>(py::type::of<AffineMap>());
  py::object property = py::module_::import("builtins").attr("property");
  map_type.attr("approaches") = property(py::cpp_function([](const AffineMap& map) { return map.approaches; }),
                                         py::none(), py::none(), "Approach constraints (judged by the evaluation).");

  m.def("target_chain_map", [](const std::vector<ChainTarget>& targets, const Tank& tank, int order, bool tangent_entry,
                               const Array& rail, double min_approach_length) {
        raise_if_error(validate(tank));
        TargetChainOptions o;
        o.order = order;
        o.box_min = tank.interior().min_corner;
        o.box_max = tank.interior().max_corner;
        o.tangent_entry = tangent_entry;
        o.rail_direction = to_vec3(rail, "rail_direction");
        o.min_approach_length = min_approach_length;
        AffineMap map;
        raise_if_error(target_chain_map(tank.entrance, targets, o, &map));
        return map;
      }, py::arg("targets"), py::arg("tank"), py::arg("order") = 4, py::arg("tangent_entry") = false,
      py::arg("rail_direction") = from_vec3(Vec3::UnitZ()), py::arg("min_approach_length") = 0.0,
      "The C1 chain from tank.entrance through the targets' tip points, free points in tank.interior(); an approach fixes each segment's last inner point to its approach line (see "
      "target_chain_map.hpp).");

  m.def("end_direction", [](const Array& control_points) {
        return from_vec3(end_direction(BezierCurve{to_points(control_points, "control_points")}));
      }, py::arg("control_points"), "Unit direction of travel at the end of one Bezier segment (m+1, 3).");
}

}  // namespace snakeplan::py_bind
