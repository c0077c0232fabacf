// Bindings of the global route search (route_search.hpp).
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "common.hpp"
#include "snakeplan/route_search.hpp"
#include "snakeplan/via_points.hpp"

namespace snakeplan::py_bind {

void bind_route(py::module_& m) {
  py::class_<RouteSearchOptions>(m, "RouteSearchOptions", "Settings of the global route search.")
      .def(py::init<>(), "The C++ defaults.")
      .def_readwrite("turn_fraction", &RouteSearchOptions::turn_fraction, "Largest turn per link length / theta_max.")
      .def_readwrite("azimuths", &RouteSearchOptions::azimuths, "Directions tried round the heading.")
      .def_readwrite("clearance", &RouteSearchOptions::clearance, "Clearance kept from the envelopes.")
      .def_readwrite("heuristic_weight", &RouteSearchOptions::heuristic_weight, "Weight of the distance to go (>= 1).")
      .def_readwrite("max_expansions", &RouteSearchOptions::max_expansions, "Expansion budget.");
  py::class_<Route>(m, "Route", "A polyline from the entrance through every target.")
      .def_readonly("found", &Route::found)
      .def_property_readonly("points", [](const Route& r) { return from_points(r.points); })
      .def_readonly("target_index", &Route::target_index)
      .def_readonly("length", &Route::length)
      .def_readonly("expansions", &Route::expansions)
      .def_readonly("turn_fraction", &Route::turn_fraction, "The search's turn_fraction (1: no bending to spare).");
  m.def(
      "search_route",
      [](const Manipulator& arm, const CollisionWorld& world, const Array& targets, const Array& rail,
         const RouteSearchOptions& options) {
        Route route;
        const Points points = to_points(targets, "targets");
        const Vec3 direction = to_vec3(rail, "rail_direction");
        {
          py::gil_scoped_release release;
          raise_if_error(search_route(arm, world, points, direction, options, &route));
        }
        return route;
      },
      py::arg("arm"), py::arg("world"), py::arg("targets"), py::arg("rail_direction"),
      py::arg("options") = RouteSearchOptions{}, "Best-first search of one curvature-limited route.");
  m.def(
      "fit_route",
      [](const AffineMap& map, const Route& route) {
        double deviation = 0.0;
        std::vector<double> x = fit_route(map, route, &deviation);
        return py::make_tuple(x, deviation);
      },
      py::arg("map"), py::arg("route"), "(x, max_deviation): the decision vector following the route best.");
  m.def(
      "route_guesses",
      [](const Manipulator& arm, const CollisionWorld& world, const AffineMap& map, const Array& rail, int count) {
        const Vec3 direction = to_vec3(rail, "rail_direction");
        py::gil_scoped_release release;
        return route_guesses(arm, world, map, direction, count);
      },
      py::arg("arm"), py::arg("world"), py::arg("map"), py::arg("rail_direction"), py::arg("count") = 4,
      "Route seeds fitted to the map (decision vectors).");
  py::class_<ViaPointOptions>(m, "ViaPointOptions", "Settings of the automatic via points (defaults documented in C++).")
      .def(py::init<>())
      .def_readwrite("max_per_target", &ViaPointOptions::max_per_target, "Via points added per target at most.")
      .def_readwrite("tolerance", &ViaPointOptions::tolerance, "Largest fit deviation, fraction of a link length.");
  py::class_<ViaPointChoice>(m, "ViaPointChoice", "The chain spec with the via points the route needs.")
      .def_readonly("spec", &ViaPointChoice::spec)
      .def_readonly("added", &ViaPointChoice::added, "Via points added per target.")
      .def_readonly("route_found", &ViaPointChoice::route_found)
      .def_readonly("deviation_before", &ViaPointChoice::deviation_before)
      .def_readonly("deviation_after", &ViaPointChoice::deviation_after)
      .def_property_readonly("total_added", &ViaPointChoice::total_added);
  m.def(
      "choose_via_points",
      [](const Manipulator& arm, const CollisionWorld& world, const ChainSpec& spec, int max_per_target, double tolerance) {
        ViaPointOptions options;
        options.max_per_target = max_per_target;
        options.tolerance = tolerance;
        ViaPointChoice choice;
        {
          py::gil_scoped_release release;
          raise_if_error(choose_via_points(arm, world, spec, options, &choice));
        }
        return choice;
      },
      py::arg("arm"), py::arg("world"), py::arg("spec"), py::arg("max_per_target") = ViaPointOptions{}.max_per_target,
      py::arg("tolerance") = ViaPointOptions{}.tolerance,
      "Adds free via points where one segment per target cannot follow the route search's route (tolerance: "
      "fraction of a link length).");
}

}  // namespace snakeplan::py_bind
