#pragma once
// Real-time tracker: at every controller tick the tip advances along the plan's guide path by
// the commanded feed and every joint follows it (follow-the-leader), giving the joint commands
// (s, s-dot, theta_i, phi_i) and joint positions for that tick.
//
// Real-time contract (after Ruckig): all storage is reserved when the Tracker is constructed
// (TrackerCapacity); load() is setup and may allocate; update() is the tick path: it never
// allocates, never throws and writes its results into memory the caller owns (TrackerOutput).
// update() returns a Status: Ok (working), Finished (the tip has reached the end of the plan)
// or a negative error code, in which case the outputs keep the last valid pose.
#include "snakeplan/enum_names.hpp"
#include "snakeplan/bezier.hpp"
#include "snakeplan/guide_path.hpp"
#include "snakeplan/manipulator.hpp"
#include "snakeplan/status.hpp"

namespace snakeplan {

/// Storage reserved at construction; load() fails with ErrorCapacityExceeded beyond it.
struct TrackerCapacity {
  int max_links = 256;            ///< Largest n the tracker can drive.
  int max_path_points = 1 << 16;  ///< Largest guide path (rail + samples + refinements).
};

/// How TrackerInput::feed is read.
enum class FeedUnit : int {
  PerTick = 0,    ///< Arc length the tip advances during this tick.
  PerSecond = 1,  ///< Tip speed along the path; the advance is feed * period.
};
inline constexpr std::array<EnumName<FeedUnit>, 2> kFeedUnitNames = {
    {{FeedUnit::PerTick, "per_tick"}, {FeedUnit::PerSecond, "per_second"}}};

/// The command for one tick. A negative feed retracts the arm along the same path.
struct TrackerInput {
  double feed = 0.0;
  FeedUnit unit = FeedUnit::PerTick;
};

/// Results of one tick. The arrays are owned by the caller and must hold num_links values
/// (joints: num_links + 1 points, base first); any array pointer may be null to skip it.
struct TrackerOutput {
  Vec3* joints = nullptr;
  double* theta = nullptr;         ///< Bending angles theta_i (rad), theta_0 at the rail.
  double* phi_relative = nullptr;  ///< Relative roll a roll-then-bend module executes (rad).
  double* phi_azimuth = nullptr;   ///< Inertial azimuth of link i+1, Eq. 7 (rad).
  double base_s = 0.0;             ///< Base rise above the rest position.
  double base_speed = 0.0;         ///< s-dot = (s - s_previous) / period (Eq. 8).
  double travelled = 0.0;          ///< Arc length of the tip from the entrance.
  double remaining = 0.0;          ///< Arc length left to the end of the plan.
  long long tick = 0;              ///< Ticks since load() or reset().
};

class Tracker {
 public:
  /// Reserves every buffer the tick path needs (the only allocation besides load()).
  explicit Tracker(const TrackerCapacity& capacity = {});

  /// Setup: builds the guide path of `chain` exactly as the planner does and puts the tip at
  /// the entrance. Fails on invalid input (message names the field), period <= 0 or a plan
  /// larger than the capacity. On failure the tracker is left unloaded.
  Outcome load(const BezierChain& chain, const Manipulator& arm, const GuideOptions& guide,
               double period);

  /// One tick: advances the tip by the commanded feed (clamped to [entrance, end]) and writes
  /// the pose into `output`. Errors: ErrorNotInitialized (no successful load), ErrorNonFinite
  /// (feed NaN/inf), ErrorFeedLimitExceeded (the base would rise above the feed limit; the pose
  /// is held), ErrorPathTooShort (cannot happen for a loaded plan; kept as a guard).
  Status update(const TrackerInput& input, TrackerOutput* output) noexcept;

  /// Puts the tip back at the entrance (tick 0) and writes that pose.
  Status reset(TrackerOutput* output) noexcept;

  bool loaded() const noexcept { return loaded_; }
  int num_links() const noexcept { return arm_.num_links; }
  double period() const noexcept { return period_; }
  const TrackerCapacity& capacity() const noexcept { return capacity_; }
  /// The guide path being tracked (the planner's); stops[k] is the tip at plan step k.
  const GuidePath& path() const noexcept { return path_; }
  /// Arc length from the entrance to plan step k's stop (the tip at the planner's sample k).
  double stop_travel(int step) const noexcept;
  double total_travel() const noexcept;
  double travelled() const noexcept { return tip_arc_ - path_.entrance_arc(); }

 private:
  Status place_and_write(double tip_arc, TrackerOutput* output) noexcept;

  TrackerCapacity capacity_;
  Manipulator arm_;
  double period_ = 1.0;
  double feed_limit_ = 0.0;
  GuidePath path_;             // vectors reserved to capacity_.max_path_points
  Points joints_;              // capacity_.max_links + 1: the pose before it is accepted
  std::vector<double> arcs_;   // capacity_.max_links + 1: arc position of each joint
  double tip_arc_ = 0.0;
  double base_s_ = 0.0;
  long long tick_ = 0;
  bool loaded_ = false;
};

}  // namespace snakeplan
