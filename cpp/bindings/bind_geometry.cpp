// Bezier curves, guide path, follow-the-leader placement, joint commands, forward kinematics.
#include <pybind11/stl.h>

#include "common.hpp"
#include "snakeplan/snakeplan.hpp"

namespace snakeplan::py_bind {

void bind_geometry(py::module_& m) {
  py::class_<Manipulator>(m, "Manipulator", "The arm: n links of length l, diameter d, bend limit (rad).")
      .def(py::init([](int num_links, double link_length, double diameter, double theta_max, double feed_limit) {
             Manipulator arm{num_links, link_length, diameter, theta_max, feed_limit};
             raise_if_error(validate(arm));
             return arm;
           }),
           py::arg("num_links") = 12, py::arg("link_length") = 9.0, py::arg("diameter") = 4.0,
           py::arg("theta_max") = deg_to_rad(30.0), py::arg("feed_limit") = 0.0,
           "An arm of num_links links (feed_limit 0: n * l); raises SnakeplanError naming a bad field.")
      .def_readonly("num_links", &Manipulator::num_links)
      .def_readonly("link_length", &Manipulator::link_length)
      .def_readonly("diameter", &Manipulator::diameter)
      .def_readonly("theta_max", &Manipulator::theta_max)
      .def_readonly("feed_limit", &Manipulator::feed_limit)
      .def_property_readonly("arm_length", &Manipulator::arm_length)
      .def_property_readonly("effective_feed_limit", &Manipulator::effective_feed_limit,
                             "The base's largest rise: feed_limit, or the arm length when feed_limit <= 0.")
      .def("__repr__", [](const Manipulator& a) {
        return "Manipulator(num_links=" + std::to_string(a.num_links) + ", link_length=" + std::to_string(a.link_length) +
               ", diameter=" + std::to_string(a.diameter) + ", theta_max=" + std::to_string(a.theta_max) + ")";
      });

  m.def("bezier_points", [](const Array& control_points, const Array& t) {
        BezierCurve curve{to_points(control_points, "control_points")};
        raise_if_error(validate(curve));
        std::vector<double> ts = to_vector(t, "t");
        Points out(ts.size());
        for (size_t k = 0; k < ts.size(); ++k) out[k] = bezier_point(curve, ts[k]);
        return from_points(out);
      }, py::arg("control_points"), py::arg("t"), "B(t) for control points (m+1, 3) at parameters t (k,) -> (k, 3).");

  m.def("bezier_derivatives", [](const Array& control_points, const Array& t) {
        BezierCurve curve{to_points(control_points, "control_points")};
        raise_if_error(validate(curve));
        std::vector<double> ts = to_vector(t, "t");
        Points out(ts.size());
        for (size_t k = 0; k < ts.size(); ++k) out[k] = bezier_derivative(curve, ts[k]);
        return from_points(out);
      }, py::arg("control_points"), py::arg("t"), "B'(t) (Eq. 14) -> (k, 3).");

  const GuideOptions defaults;
  py::class_<GuideOptions>(m, "GuideOptions", "How a chain is sampled into the guide path the arm follows.")
      .def(py::init([](int portions_per_segment, const std::string& sampling, double max_spacing, const Array& rail) {
             GuideOptions o;
             o.portions_per_segment = portions_per_segment;
             o.sampling = to_sampling(sampling);
             o.max_spacing = max_spacing;
             o.rail_direction = to_vec3(rail, "rail_direction");
             return o;
           }),
           py::arg("portions_per_segment") = defaults.portions_per_segment,
           py::arg("sampling") = name_of(kSamplingNames, defaults.sampling), py::arg("max_spacing") = defaults.max_spacing,
           py::arg("rail_direction") = from_vec3(defaults.rail_direction),
           "Guide sampling options (defaults from the C++ GuideOptions).")
      .def_readwrite("portions_per_segment", &GuideOptions::portions_per_segment, "Tip stops per Bezier segment (paper: 60).")
      .def_property("sampling", [](const GuideOptions& o) { return name_of(kSamplingNames, o.sampling); },
                    [](GuideOptions& o, const std::string& v) { o.sampling = to_sampling(v); },
                    "'uniform_t' (the paper) or 'arc_length'.")
      .def_readwrite("max_spacing", &GuideOptions::max_spacing, "If > 0, refine between stops so no chord exceeds it.")
      .def_property("rail_direction", [](const GuideOptions& o) { return from_vec3(o.rail_direction); },
                    [](GuideOptions& o, const Array& v) { o.rail_direction = to_vec3(v, "rail_direction"); },
                    "Direction in which the base feeds the arm (unit).");

  m.def("bezier_arc_length", [](const Array& control_points, double t0, double t1) {
        BezierCurve curve{to_points(control_points, "control_points")};
        raise_if_error(validate(curve));
        return bezier_arc_length(curve, t0, t1);
      }, py::arg("control_points"), py::arg("t0") = 0.0, py::arg("t1") = 1.0,
      "Arc length of the Bezier curve between parameters t0 and t1.");

  m.def("sample_curve", [](const Array& control_points, int portions, const std::string& sampling) {
        BezierCurve curve{to_points(control_points, "control_points")};
        raise_if_error(validate(curve));
        if (portions < 1) throw py::value_error("portions must be >= 1 (got " + std::to_string(portions) + ")");
        return from_points(sample_curve(curve, portions, to_sampling(sampling)));
      }, py::arg("control_points"), py::arg("portions") = 60, py::arg("sampling") = "uniform_t",
      "Samples (portions + 1, 3), uniform in t or in arc length.");

  py::class_<GuidePath>(m, "GuidePath", "The polyline the arm follows: rail, entrance, sampled curve.")
      .def_property_readonly("points", [](const GuidePath& p) { return from_points(p.points); })
      .def_property_readonly("arc", [](const GuidePath& p) { return from_vector(p.arc, {static_cast<py::ssize_t>(p.arc.size())}); })
      .def_property_readonly("stops", [](const GuidePath& p) { return p.stops; })
      .def_readonly("entrance_index", &GuidePath::entrance_index)
      .def_readonly("rest_base_arc", &GuidePath::rest_base_arc)
      .def_property_readonly("rail_direction", [](const GuidePath& p) { return from_vec3(p.rail_direction); })
      .def_property_readonly("num_steps", &GuidePath::num_steps)
      .def_property_readonly("max_curve_spacing", &max_curve_spacing);

  m.def("build_guide_path", [](const py::object& segments, const Manipulator& arm, const GuideOptions& guide) {
        GuidePath path;
        raise_if_error(build_guide_path(to_chain(segments), arm, guide, &path));
        return path;
      }, py::arg("segments"), py::arg("manipulator"), py::arg("guide") = GuideOptions{},
      "Guide path for one segment (m+1, 3) or a chain (S, m+1, 3) / list of segments.");

  m.def("guide_path_from_polyline", [](const Array& points) {
        GuidePath path;
        raise_if_error(guide_path_from_polyline(to_points(points, "points"), &path));
        return path;
      }, py::arg("points"), "A guide path from a raw polyline (k, 3); no rail is added.");

  py::class_<Motion>(m, "Motion", "Follow-the-leader motion: T steps, n links.")
      .def_readonly("num_steps", &Motion::num_steps)
      .def_readonly("num_links", &Motion::num_links)
      .def_readonly("period", &Motion::period)
      .def_property_readonly("joints", [](const Motion& mo) {
        Array out({static_cast<py::ssize_t>(mo.num_steps), static_cast<py::ssize_t>(mo.num_links + 1), py::ssize_t{3}});
        double* dst = out.mutable_data();
        for (const Vec3& p : mo.joints) { dst[0] = p.x(); dst[1] = p.y(); dst[2] = p.z(); dst += 3; }
        return out;
      }, "Joint positions (T, n+1, 3), base first.")
      .def_property_readonly("joint_arcs", [](const Motion& mo) { return from_vector(mo.joint_arcs, {mo.num_steps, mo.num_links + 1}); })
      .def_property_readonly("theta_rad", [](const Motion& mo) { return from_vector(mo.theta, {mo.num_steps, mo.num_links}); }, "Bending angles (T, n), rad.")
      .def_property_readonly("theta", [](const Motion& mo) {
        py::module_::import("warnings").attr("warn")("Motion.theta is deprecated: use Motion.theta_rad (the same radians)",
                                                     py::module_::import("builtins").attr("DeprecationWarning"), 2);
        return from_vector(mo.theta, {mo.num_steps, mo.num_links});
      }, "Deprecated: Motion.theta_rad (bending angles (T, n), rad).")
      .def_property_readonly("phi_relative", [](const Motion& mo) { return from_vector(mo.phi_relative, {mo.num_steps, mo.num_links}); }, "Relative roll (T, n), rad.")
      .def_property_readonly("phi_azimuth", [](const Motion& mo) { return from_vector(mo.phi_azimuth, {mo.num_steps, mo.num_links}); }, "Inertial azimuth, Eq. 7 (T, n), rad.")
      .def_property_readonly("base_s", [](const Motion& mo) { return from_vector(mo.base_s, {mo.num_steps}); })
      .def_property_readonly("base_speed", [](const Motion& mo) { return from_vector(mo.base_speed, {mo.num_steps}); });

  m.def("compute_motion", [](const GuidePath& path, const Manipulator& arm, double period) {
        Motion motion;
        raise_if_error(compute_motion(path, arm, period, &motion));
        return motion;
      }, py::arg("path"), py::arg("manipulator"), py::arg("period") = 1.0,
      "Follow-the-leader motion of the arm along the guide path, one step per stop, `period` s apart.");

  m.def("place_arm", [](const GuidePath& path, double tip_arc, int num_links, double link_length) {
        if (num_links < 1) throw py::value_error("num_links must be >= 1");
        if (!(link_length > 0.0)) throw py::value_error("link_length must be > 0");
        if (!std::isfinite(tip_arc)) throw py::value_error("tip_arc is not finite");
        Points joints(num_links + 1);
        if (place_arm(path, locate_arc(path, tip_arc), num_links, link_length, joints.data()) != Status::Ok)
          throw py::value_error("the path behind the tip is shorter than the arm");
        return from_points(joints);
      }, py::arg("path"), py::arg("tip_arc"), py::arg("num_links"), py::arg("link_length"),
      "Joint positions (n+1, 3) with the tip at arc position tip_arc.");

  m.def("joint_angles", [](const Array& joints, const Array& rail_direction) {
        Points p = to_points(joints, "joints");
        if (p.size() < 2) throw py::value_error("joints needs at least 2 points");
        const int n = static_cast<int>(p.size()) - 1;
        std::vector<double> theta(n), roll(n), azimuth(n);
        compute_joint_angles(p.data(), n, to_vec3(rail_direction, "rail_direction"), theta.data(), roll.data(), azimuth.data());
        return py::make_tuple(from_vector(theta, {n}), from_vector(roll, {n}), from_vector(azimuth, {n}));
      }, py::arg("joints"), py::arg("rail_direction") = from_vec3(Vec3::UnitZ()),
      "(theta, phi_relative, phi_azimuth), each (n,), from joint positions (n+1, 3).");

  m.def("forward_kinematics", [](double base_s, const Array& theta, const Array& phi_relative, double link_length,
                                 const Array& base_rest, const Array& rail_direction) {
        std::vector<double> th = to_vector(theta, "theta"), ph = to_vector(phi_relative, "phi_relative");
        if (th.size() != ph.size() || th.empty()) throw py::value_error("theta and phi_relative must have the same non-zero length");
        Points joints(th.size() + 1);
        forward_kinematics(base_s, th.data(), ph.data(), static_cast<int>(th.size()), link_length,
                           to_vec3(base_rest, "base_rest"), to_vec3(rail_direction, "rail_direction"), joints.data());
        return from_points(joints);
      }, py::arg("base_s"), py::arg("theta"), py::arg("phi_relative"), py::arg("link_length"), py::arg("base_rest"),
      py::arg("rail_direction") = from_vec3(Vec3::UnitZ()), "Joint positions (n+1, 3) from (s, theta, phi).");
}

}  // namespace snakeplan::py_bind
