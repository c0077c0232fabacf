#include "snakeplan/tracker.hpp"

#include <algorithm>
#include <cmath>

#include "snakeplan/joint_commands.hpp"
#include "snakeplan/placement.hpp"
#include "validation.hpp"

namespace snakeplan {
namespace {

template <class T>
void reserve_exactly(std::vector<T>& v, int count) {
  v.reserve(static_cast<size_t>(std::max(0, count)));
}

// Copies into `to` without giving up the storage reserved at construction.
template <class T>
void copy_into(std::vector<T>& to, const std::vector<T>& from) {
  to.assign(from.begin(), from.end());
}

}  // namespace

Tracker::Tracker(const TrackerCapacity& capacity) : capacity_(capacity) {
  reserve_exactly(path_.points, capacity.max_path_points);
  reserve_exactly(path_.arc, capacity.max_path_points);
  reserve_exactly(path_.stops, capacity.max_path_points);
  joints_.resize(static_cast<size_t>(std::max(0, capacity.max_links) + 1));
  arcs_.resize(joints_.size());
}

Outcome Tracker::load(const BezierChain& chain, const Manipulator& arm, const GuideOptions& guide,
                      double period) {
  using detail::str;
  loaded_ = false;
  if (!std::isfinite(period) || period <= 0.0)
    return Outcome::error(Status::ErrorInvalidParameter,
                          "tracker period must be finite and > 0 (got " + str(period) + ")");
  if (Outcome ok = validate(arm); !ok.ok()) return ok;
  if (arm.num_links > capacity_.max_links)
    return Outcome::error(Status::ErrorCapacityExceeded,
                          "manipulator.num_links " + str(arm.num_links) + " exceeds the tracker capacity max_links " +
                              str(capacity_.max_links));
  GuidePath built;
  if (Outcome ok = build_guide_path(chain, arm, guide, &built); !ok.ok()) return ok;
  if (built.points.size() > static_cast<size_t>(std::max(0, capacity_.max_path_points)))
    return Outcome::error(Status::ErrorCapacityExceeded,
                          "the guide path has " + str(built.points.size()) +
                              " points, more than the tracker capacity max_path_points " +
                              str(capacity_.max_path_points));

  copy_into(path_.points, built.points);
  copy_into(path_.arc, built.arc);
  copy_into(path_.stops, built.stops);
  path_.entrance_index = built.entrance_index;
  path_.rail_direction = built.rail_direction;
  path_.rest_base_arc = built.rest_base_arc;
  arm_ = arm;
  period_ = period;
  feed_limit_ = arm.effective_feed_limit();
  loaded_ = true;
  if (reset(nullptr) != Status::Ok) {
    loaded_ = false;
    return Outcome::error(Status::ErrorPathTooShort, "the arm cannot be placed at the entrance");
  }
  return Outcome::success();
}

Status Tracker::place_and_write(double tip_arc, TrackerOutput* output) noexcept {
  const int n = arm_.num_links;
  const Status placed = place_arm(path_, locate_arc(path_, tip_arc), n, arm_.link_length, joints_.data(), arcs_.data());
  if (placed != Status::Ok) return placed;
  const double base_s = arcs_[0] - path_.rest_base_arc;
  if (base_s > feed_limit_ + 1e-9 * (1.0 + feed_limit_)) return Status::ErrorFeedLimitExceeded;

  if (output) {
    compute_joint_angles(joints_.data(), n, path_.rail_direction, output->theta, output->phi_relative,
                         output->phi_azimuth);
    if (output->joints) std::copy(joints_.begin(), joints_.begin() + n + 1, output->joints);
    output->base_speed = (base_s - base_s_) / period_;
    output->base_s = base_s;
    output->travelled = tip_arc - path_.entrance_arc();
    output->remaining = path_.total_length() - tip_arc;
  }
  tip_arc_ = tip_arc;
  base_s_ = base_s;
  return Status::Ok;
}

Status Tracker::reset(TrackerOutput* output) noexcept {
  if (!loaded_) return Status::ErrorNotInitialized;
  tick_ = 0;
  tip_arc_ = path_.entrance_arc();
  base_s_ = 0.0;
  const Status placed = place_and_write(tip_arc_, output);
  base_s_ = arcs_[0] - path_.rest_base_arc;
  if (output) {
    output->base_speed = 0.0;
    output->tick = 0;
  }
  return placed;
}

Status Tracker::update(const TrackerInput& input, TrackerOutput* output) noexcept {
  if (!loaded_) return Status::ErrorNotInitialized;
  if (!std::isfinite(input.feed)) return Status::ErrorNonFinite;
  const double advance = input.unit == FeedUnit::PerSecond ? input.feed * period_ : input.feed;
  if (!std::isfinite(advance)) return Status::ErrorNonFinite;

  const double end = path_.total_length();
  const double target = std::clamp(tip_arc_ + advance, path_.entrance_arc(), end);
  const Status placed = place_and_write(target, output);
  if (placed != Status::Ok) return placed;
  ++tick_;
  if (output) output->tick = tick_;
  return target >= end ? Status::Finished : Status::Ok;
}

double Tracker::stop_travel(int step) const noexcept {
  if (!loaded_ || path_.stops.empty()) return 0.0;
  step = std::clamp(step, 0, path_.num_steps() - 1);
  return path_.arc[path_.stops[step]] - path_.entrance_arc();
}

double Tracker::total_travel() const noexcept {
  return loaded_ ? path_.total_length() - path_.entrance_arc() : 0.0;
}

}  // namespace snakeplan
