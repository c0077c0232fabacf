#include "snakeplan/timed_tracker.hpp"

#include <algorithm>
#include <cmath>

#include "validation.hpp"

namespace snakeplan {

Outcome TimedTracker::load(const TimedMotion& timed, double period) {
  using detail::str;
  loaded_ = false;
  if (!std::isfinite(period) || period <= 0.0)
    return Outcome::error(Status::ErrorInvalidParameter, "tracker period must be finite and > 0 (got " + str(period) + ")");
  if (Outcome ok = validate(timed); !ok.ok()) return ok;
  timed_ = timed;
  first_.assign(timed.num_links(), 0.0);
  second_.assign(timed.num_links(), 0.0);
  period_ = period;
  loaded_ = true;
  reset(nullptr);
  return Outcome::success();
}

Status TimedTracker::write(TimedTrackerOutput* output) noexcept {
  const double t = std::min(tick_ * period_, timed_.total_time());
  TimedSample sample{};
  sample.first = output && output->first ? output->first : first_.data();
  sample.second = output && output->second ? output->second : second_.data();
  if (output) {
    sample.first_rate = output->first_rate;
    sample.second_rate = output->second_rate;
  }
  sample_timed_motion(timed_, t, &sample, &hint_);
  if (output) {
    const JointTrajectory& c = timed_.commands;
    if (output->joints)
      forward_kinematics(c.model, sample.base_s, sample.first, sample.second, c.num_links, c.link_length, c.base_rest,
                         c.rail_direction, output->joints);
    output->time = sample.time;
    output->arc = sample.arc;
    output->speed = sample.speed;
    output->base_s = sample.base_s;
    output->base_rate = sample.base_rate;
    output->tick = tick_;
  }
  return t >= timed_.total_time() ? Status::Finished : Status::Ok;
}

Status TimedTracker::reset(TimedTrackerOutput* output) noexcept {
  if (!loaded_) return Status::ErrorNotInitialized;
  tick_ = 0;
  hint_ = 0;
  write(output);
  return Status::Ok;
}

Status TimedTracker::update(TimedTrackerOutput* output) noexcept {
  if (!loaded_) return Status::ErrorNotInitialized;
  if (tick_ * period_ < timed_.total_time()) ++tick_;
  return write(output);
}

}  // namespace snakeplan
