// The real-time tracker, for simulation and prototyping from Python (the tick itself is C++).
#include <pybind11/stl.h>

#include <memory>

#include "timed_motion_caster.hpp"
#include "snakeplan/timed_tracker.hpp"
#include "snakeplan/tracker.hpp"

namespace snakeplan::py_bind {
namespace {

// 'ok' / 'finished', or ValueError naming the status.
std::string tracker_status(Status status, const char* who, const char* note) {
  if (status == Status::Ok || status == Status::Finished) return status_name(status);
  throw py::value_error(std::string(who) + ": " + status_name(status) + " (status " +
                        std::to_string(static_cast<int>(status)) + ")" + note);
}

// A tracker with its own output buffers (the C++ API leaves them to the caller).
class PyTracker {
 public:
  PyTracker(const py::object& segments, const Manipulator& arm, double period, const GuideOptions& guide, int max_links,
            int max_path_points)
      : tracker_(TrackerCapacity{max_links, max_path_points}) {
    raise_if_error(tracker_.load(to_chain(segments), arm, guide, period));
    const size_t n = static_cast<size_t>(tracker_.num_links());  // validated by load()
    joints_.resize(n + 1);
    theta_.resize(n);
    phi_relative_.resize(n);
    phi_azimuth_.resize(n);
    output_.joints = joints_.data();
    output_.theta = theta_.data();
    output_.phi_relative = phi_relative_.data();
    output_.phi_azimuth = phi_azimuth_.data();
    check(tracker_.reset(&output_));
  }

  std::string update(double feed, const std::string& unit) {
    return check(tracker_.update({feed, from_name(kFeedUnitNames, unit, "unit")}, &output_));
  }

  std::string reset() { return check(tracker_.reset(&output_)); }

  const Tracker& tracker() const { return tracker_; }
  const TrackerOutput& output() const { return output_; }
  Array joints() const { return from_points(joints_); }
  Array theta() const { return from_vector(theta_, {static_cast<py::ssize_t>(theta_.size())}); }
  Array phi_relative() const { return from_vector(phi_relative_, {static_cast<py::ssize_t>(theta_.size())}); }
  Array phi_azimuth() const { return from_vector(phi_azimuth_, {static_cast<py::ssize_t>(theta_.size())}); }

 private:
  static std::string check(Status status) { return tracker_status(status, "tracker", "; the pose is held"); }

  Tracker tracker_;
  Points joints_;
  std::vector<double> theta_, phi_relative_, phi_azimuth_;
  TrackerOutput output_;
};

// A timed-plan follower with its own output buffers.
class PyTimedTracker {
 public:
  PyTimedTracker(const TimedMotion& timed, double period) {
    raise_if_error(tracker_.load(timed, period));
    const size_t n = static_cast<size_t>(timed.num_links());
    joints_.resize(n + 1);
    first_.resize(n);
    second_.resize(n);
    first_rate_.resize(n);
    second_rate_.resize(n);
    output_.joints = joints_.data();
    output_.first = first_.data();
    output_.second = second_.data();
    output_.first_rate = first_rate_.data();
    output_.second_rate = second_rate_.data();
    check(tracker_.reset(&output_));
  }

  std::string update() { return check(tracker_.update(&output_)); }
  std::string reset() { return check(tracker_.reset(&output_)); }

  const TimedTracker& tracker() const { return tracker_; }
  const TimedTrackerOutput& output() const { return output_; }
  Array joints() const { return from_points(joints_); }
  Array values(const std::vector<double>& v) const { return from_vector(v, {static_cast<py::ssize_t>(v.size())}); }
  const std::vector<double>& first() const { return first_; }
  const std::vector<double>& second() const { return second_; }
  const std::vector<double>& first_rate() const { return first_rate_; }
  const std::vector<double>& second_rate() const { return second_rate_; }

 private:
  static std::string check(Status status) { return tracker_status(status, "timed tracker", ""); }

  TimedTracker tracker_;
  Points joints_;
  std::vector<double> first_, second_, first_rate_, second_rate_;
  TimedTrackerOutput output_;
};

}  // namespace

void bind_tracker(py::module_& m) {
  py::class_<PyTracker>(m, "Tracker",
                        "Real-time follow-the-leader tracker: each update() advances the tip by the feed.")
      .def(py::init<const py::object&, const Manipulator&, double, const GuideOptions&, int, int>(),
           py::arg("segments"), py::arg("manipulator"), py::arg("period"), py::arg("guide") = GuideOptions{},
           py::arg("max_links") = TrackerCapacity{}.max_links, py::arg("max_path_points") = TrackerCapacity{}.max_path_points,
           "A tracker along `segments` (buffers sized here: no allocation in update()).")
      .def("update", &PyTracker::update, py::arg("feed"), py::arg("unit") = "per_tick",
           "Advances the tip by feed (arc length per tick, or a speed with unit='per_second'); "
           "returns 'ok' or 'finished', raises ValueError on an error status (the pose is held).")
      .def("reset", &PyTracker::reset, "Tip back at the entrance; returns 'ok'.")
      .def("stop_travel", [](const PyTracker& t, int step) { return t.tracker().stop_travel(step); }, py::arg("step"),
           "Arc length from the entrance to the tip's stop at plan step k.")
      .def_property_readonly("joints", &PyTracker::joints, "Joint positions (n+1, 3), base first.")
      .def_property_readonly("theta", &PyTracker::theta, "Bending angles (n,), rad.")
      .def_property_readonly("phi_relative", &PyTracker::phi_relative, "Relative roll (n,), rad.")
      .def_property_readonly("phi_azimuth", &PyTracker::phi_azimuth, "Inertial azimuth, Eq. 7 (n,), rad.")
      .def_property_readonly("base_s", [](const PyTracker& t) { return t.output().base_s; })
      .def_property_readonly("base_speed", [](const PyTracker& t) { return t.output().base_speed; })
      .def_property_readonly("travelled", [](const PyTracker& t) { return t.output().travelled; })
      .def_property_readonly("remaining", [](const PyTracker& t) { return t.output().remaining; })
      .def_property_readonly("tick", [](const PyTracker& t) { return t.output().tick; })
      .def_property_readonly("total_travel", [](const PyTracker& t) { return t.tracker().total_travel(); })
      .def_property_readonly("num_steps", [](const PyTracker& t) { return t.tracker().path().num_steps(); })
      .def_property_readonly("period", [](const PyTracker& t) { return t.tracker().period(); });
}

// After bind_motion (TimedMotion must be registered first for the signature).
void bind_timed_tracker(py::module_& m) {

  py::class_<PyTimedTracker>(m, "TimedTracker",
                             "Real-time follower of a timed plan: each update() advances the clock by the period "
                             "and writes the continuous commands of the time-optimal timing at that instant (C++ "
                             "TimedTracker, allocation-free on the tick).")
      .def(py::init<const TimedMotion&, double>(), py::arg("timed"), py::arg("period"),
           "Loads `timed` (from timed_motion) for a controller ticking every `period` s; ValueError on "
           "period <= 0 or an empty plan. Starts at time 0.")
      .def("update", &PyTimedTracker::update,
           "time += period (clamped to the end), commands at that time; returns 'ok', or 'finished' at the end.")
      .def("reset", &PyTimedTracker::reset, "Back to time 0 (tick 0) and that pose; returns 'ok'.")
      .def_property_readonly("time", [](const PyTimedTracker& t) { return t.output().time; }, "Clock, s.")
      .def_property_readonly("tick", [](const PyTimedTracker& t) { return t.output().tick; })
      .def_property_readonly("arc", [](const PyTimedTracker& t) { return t.output().arc; }, "Tip arc from the entrance.")
      .def_property_readonly("speed", [](const PyTimedTracker& t) { return t.output().speed; }, "Tip speed along the path.")
      .def_property_readonly("base_s", [](const PyTimedTracker& t) { return t.output().base_s; }, "Base rise s.")
      .def_property_readonly("base_rate", [](const PyTimedTracker& t) { return t.output().base_rate; }, "s-dot.")
      .def_property_readonly("first", [](const PyTimedTracker& t) { return t.values(t.first()); },
                             "Roll phi (roll-bend) or pitch (pitch-yaw) (n,), rad, unwrapped.")
      .def_property_readonly("second", [](const PyTimedTracker& t) { return t.values(t.second()); },
                             "Bend theta (roll-bend) or yaw (pitch-yaw) (n,), rad.")
      .def_property_readonly("first_rate", [](const PyTimedTracker& t) { return t.values(t.first_rate()); }, "(n,), rad/s.")
      .def_property_readonly("second_rate", [](const PyTimedTracker& t) { return t.values(t.second_rate()); }, "(n,), rad/s.")
      .def_property_readonly("joints", &PyTimedTracker::joints, "Joint positions (n+1, 3) from the commands' FK, base first.")
      .def_property_readonly("total_time", [](const PyTimedTracker& t) { return t.tracker().total_time(); }, "s.")
      .def_property_readonly("period", [](const PyTimedTracker& t) { return t.tracker().period(); }, "s.");
}

}  // namespace snakeplan::py_bind
