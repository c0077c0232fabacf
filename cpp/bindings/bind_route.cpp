// Bindings of the global route search (route_search.hpp).
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "common.hpp"
#include "snakeplan/route_search.hpp"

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
      .def_readonly("expansions", &Route::expansions);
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
}

}  // namespace snakeplan::py_bind
