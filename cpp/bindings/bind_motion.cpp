// Continuous joint commands, motion limits and the time-optimal timing (joint_trajectory.hpp,
// timing.hpp). Angles in radians, lengths in the plan's unit.
#include <pybind11/stl.h>

#include "timed_motion_caster.hpp"
#include "snakeplan/joint_trajectory.hpp"
#include "snakeplan/timing.hpp"

namespace snakeplan::py_bind {
namespace {

ModuleModel to_model(const std::string& name) { return from_name(kModuleModelNames, name, "module"); }

BendSign to_sign(const std::string& name) { return from_name(kBendSignNames, name, "bend_sign"); }

// A Motion holding what compute_joint_trajectory reads: joints (T, n+1, 3), tip arcs, base s.
Motion motion_from_arrays(const Array& joints, const Array& tip_arc, const Array& base_s) {
  if (joints.ndim() != 3 || joints.shape(2) != 3 || joints.shape(1) < 2)
    throw py::value_error("joints must be an array of shape (T, n + 1, 3)");
  Motion motion;
  motion.num_steps = static_cast<int>(joints.shape(0));
  motion.num_links = static_cast<int>(joints.shape(1)) - 1;
  const std::vector<double> arcs = to_vector(tip_arc, "tip_arc"), s = to_vector(base_s, "base_s");
  if (arcs.size() != static_cast<size_t>(motion.num_steps) || s.size() != arcs.size())
    throw py::value_error("tip_arc and base_s must hold one value per step (T = " + std::to_string(motion.num_steps) + ")");
  const int n = motion.num_links;
  motion.joints.resize(static_cast<size_t>(motion.num_steps) * (n + 1));
  motion.joint_arcs.assign(motion.joints.size(), 0.0);
  auto view = joints.unchecked<3>();
  for (int k = 0; k < motion.num_steps; ++k) {
    for (int j = 0; j <= n; ++j) motion.joints[static_cast<size_t>(k) * (n + 1) + j] = Vec3(view(k, j, 0), view(k, j, 1), view(k, j, 2));
    motion.joint_arcs[static_cast<size_t>(k) * (n + 1) + n] = arcs[k];
  }
  motion.base_s = s;
  return motion;
}

py::dict sample(const TimedMotion& timed, const Array& times) {
  const std::vector<double> t = to_vector(times, "times");
  const py::ssize_t rows = static_cast<py::ssize_t>(t.size()), n = timed.num_links();
  Array time(rows), arc(rows), speed(rows), base_s(rows), base_rate(rows);
  Array first({rows, n}), second({rows, n}), first_rate({rows, n}), second_rate({rows, n});
  int hint = 0;
  for (py::ssize_t r = 0; r < rows; ++r) {
    TimedSample s{};
    s.first = first.mutable_data() + r * n;
    s.second = second.mutable_data() + r * n;
    s.first_rate = first_rate.mutable_data() + r * n;
    s.second_rate = second_rate.mutable_data() + r * n;
    sample_timed_motion(timed, t[r], &s, &hint);
    time.mutable_at(r) = s.time;
    arc.mutable_at(r) = s.arc;
    speed.mutable_at(r) = s.speed;
    base_s.mutable_at(r) = s.base_s;
    base_rate.mutable_at(r) = s.base_rate;
  }
  py::dict out;
  out["time"] = time; out["arc"] = arc; out["speed"] = speed; out["base_s"] = base_s; out["base_rate"] = base_rate;
  out["first"] = first; out["second"] = second; out["first_rate"] = first_rate; out["second_rate"] = second_rate;
  return out;
}

}  // namespace

void bind_motion(py::module_& m) {
  m.attr("DEFAULT_TIMING_SUBSTEPS") = kDefaultTimingSubsteps;
  py::class_<MotionLimits>(m, "MotionLimits", "Actuator limits (length/s, length/s^2, rad/s, rad/s^2).")
      .def(py::init<>(), "The C++ defaults.")
      .def_readwrite("feed_speed", &MotionLimits::feed_speed)
      .def_readwrite("feed_accel", &MotionLimits::feed_accel)
      .def_readwrite("bend_rate", &MotionLimits::bend_rate)
      .def_readwrite("bend_accel", &MotionLimits::bend_accel)
      .def_readwrite("roll_rate", &MotionLimits::roll_rate)
      .def_readwrite("roll_accel", &MotionLimits::roll_accel);

  py::class_<TimedMotion> timed_motion_class(m, "TimedMotion", "Continuous commands and their time-optimal timing.");
  // A TimedMotion comes from timed_motion() or a copy of one, never empty: TimedMotion.__new__
  // alone (or copy.copy without __copy__) would hand the tracker an unconstructed object.
  timed_motion_class.attr("__new__") = py::staticmethod(py::cpp_function(
      [](const py::args&, const py::kwargs&) -> py::object {
        throw py::type_error("TimedMotion cannot be created empty: get one from timed_motion() (or copy one)");
      },
      py::name("__new__")));
  timed_motion_class
      .def("__copy__", [](const TimedMotion& t) { return t; })
      .def("__deepcopy__", [](const TimedMotion& t, const py::dict&) { return t; }, py::arg("memo"))
      .def_property_readonly("num_steps", &TimedMotion::num_steps)
      .def_property_readonly("num_links", &TimedMotion::num_links)
      .def_property_readonly("total_time", &TimedMotion::total_time)
      .def_property_readonly("module", [](const TimedMotion& t) { return module_model_name(t.commands.model); })
      .def_property_readonly("bend_sign", [](const TimedMotion& t) { return bend_sign_name(t.commands.bend_sign); })
      .def_property_readonly("arc", [](const TimedMotion& t) { return from_vector(t.commands.arc, {t.num_steps()}); })
      .def_property_readonly("base_s", [](const TimedMotion& t) { return from_vector(t.commands.base_s, {t.num_steps()}); })
      .def_property_readonly("first", [](const TimedMotion& t) { return from_vector(t.commands.first, {t.num_steps(), t.num_links()}); },
                             "Roll phi (roll-bend) or pitch (pitch-yaw) per step, (T, n), rad, unwrapped.")
      .def_property_readonly("second", [](const TimedMotion& t) { return from_vector(t.commands.second, {t.num_steps(), t.num_links()}); },
                             "Bend theta (roll-bend) or yaw (pitch-yaw) per step, (T, n), rad.")
      .def_property_readonly("time", [](const TimedMotion& t) { return from_vector(t.time, {t.num_steps()}); })
      .def_property_readonly("speed", [](const TimedMotion& t) { return from_vector(t.speed, {t.num_steps()}); })
      .def_property_readonly("substeps", [](const TimedMotion& t) { return t.substeps; })
      .def_property_readonly("grid_arc", [](const TimedMotion& t) { return from_vector(t.grid_arc, {static_cast<py::ssize_t>(t.grid_arc.size())}); })
      .def_property_readonly("grid_time", [](const TimedMotion& t) { return from_vector(t.grid_time, {static_cast<py::ssize_t>(t.grid_time.size())}); })
      .def_property_readonly("active", [](const TimedMotion& t) {
        std::vector<std::string> names;
        for (ActiveLimit a : t.active) names.emplace_back(active_limit_name(a));
        return names;
      }, "Name of the limit that bounds each step ('none', 'feed_speed', ..., 'roll_accel').")
      .def_property_readonly("active_module", [](const TimedMotion& t) { return t.active_module; })
      .def("sample", &sample, py::arg("times"),
           "The commands at the given times: dict of arrays time, arc, speed, base_s, base_rate, first, second, "
           "first_rate, second_rate.");

  m.def("timed_motion", [](const Array& joints, const Array& tip_arc, const Array& base_s, const Array& base_rest,
                           const Array& rail_direction, double link_length, const std::string& module,
                           const std::string& bend_sign, const MotionLimits& limits, int substeps) {
        const Motion motion = motion_from_arrays(joints, tip_arc, base_s);
        ArmMount mount;
        mount.base_rest = to_vec3(base_rest, "base_rest");
        mount.rail_direction = to_vec3(rail_direction, "rail_direction");
        mount.link_length = link_length;
        JointTrajectoryOptions options;
        options.model = to_model(module);
        options.bend_sign = to_sign(bend_sign);
        JointTrajectory commands;
        raise_if_error(compute_joint_trajectory(motion, mount, options, &commands));
        TimedMotion timed;
        raise_if_error(time_optimal_timing(commands, limits, &timed, substeps));
        return timed;
      }, py::arg("joints"), py::arg("tip_arc"), py::arg("base_s"), py::arg("base_rest"), py::arg("rail_direction"),
      py::arg("link_length"), py::arg("module") = module_model_name(JointTrajectoryOptions{}.model),
      py::arg("bend_sign") = bend_sign_name(JointTrajectoryOptions{}.bend_sign),
      py::arg("limits") = MotionLimits{}, py::arg("substeps") = kDefaultTimingSubsteps,
      "Continuous commands of the poses `joints` (T, n+1, 3) at tip arcs `tip_arc` (from the entrance) and their "
      "time-optimal timing under `limits`.");

  m.def("forward_kinematics_model", [](const std::string& module, double base_s, const Array& first, const Array& second,
                                       double link_length, const Array& base_rest, const Array& rail_direction) {
        const std::vector<double> f = to_vector(first, "first"), s = to_vector(second, "second");
        if (f.size() != s.size() || f.empty()) throw py::value_error("first and second must hold n >= 1 values each");
        Points joints(f.size() + 1);
        forward_kinematics(to_model(module), base_s, f.data(), s.data(), static_cast<int>(f.size()), link_length,
                           to_vec3(base_rest, "base_rest"), to_vec3(rail_direction, "rail_direction"), joints.data());
        return from_points(joints);
      }, py::arg("module"), py::arg("base_s"), py::arg("first"), py::arg("second"), py::arg("link_length"),
      py::arg("base_rest"), py::arg("rail_direction"),
      "Joints (n+1, 3) of the commands `first`, `second` (rad) of a `module` model with the base at `base_s`.");
}

}  // namespace snakeplan::py_bind
