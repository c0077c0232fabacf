#pragma once
// Real-time follower of a timed plan: at every controller tick (any period) it advances the
// clock and writes the continuous joint commands of the time-optimal timing at that instant,
// their rates and the joint positions (forward kinematics of the commands). Same contract as
// Tracker: load() is setup and may allocate; update() never allocates, never throws and returns
// Ok (working), Finished (the end of the motion) or an error.
#include "snakeplan/timing.hpp"

namespace snakeplan {

/// Results of one tick; arrays owned by the caller with num_links values (joints: n + 1), any
/// pointer may be null.
struct TimedTrackerOutput {
  Vec3* joints = nullptr;
  double* first = nullptr;        ///< Roll phi_i (roll-bend) or pitch (pitch-yaw), rad, unwrapped.
  double* second = nullptr;       ///< Bend theta_i (roll-bend) or yaw (pitch-yaw), rad.
  double* first_rate = nullptr;   ///< rad/s
  double* second_rate = nullptr;  ///< rad/s
  double time = 0.0;              ///< s since the start of the motion
  double arc = 0.0;               ///< tip arc from the entrance
  double speed = 0.0;             ///< tip speed
  double base_s = 0.0;
  double base_rate = 0.0;         ///< s-dot
  long long tick = 0;
};

class TimedTracker {
 public:
  /// Setup: copies the timed plan and reserves the pose buffers. Fails on period <= 0 or an
  /// empty plan. On failure the tracker is left unloaded.
  Outcome load(const TimedMotion& timed, double period);

  /// One tick: time += period (clamped to the end) and the commands at that time.
  /// ErrorNotInitialized before a successful load.
  Status update(TimedTrackerOutput* output) noexcept;

  /// Back to time 0 (tick 0) and that pose.
  Status reset(TimedTrackerOutput* output) noexcept;

  bool loaded() const noexcept { return loaded_; }
  double period() const noexcept { return period_; }
  double total_time() const noexcept { return timed_.total_time(); }
  const TimedMotion& plan() const noexcept { return timed_; }

 private:
  Status write(TimedTrackerOutput* output) noexcept;

  TimedMotion timed_;
  std::vector<double> first_, second_;  // n: the commands when the caller does not ask for them
  double period_ = 0.0;
  long long tick_ = 0;
  int hint_ = 0;
  bool loaded_ = false;
};

}  // namespace snakeplan
