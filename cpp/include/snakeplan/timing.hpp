#pragma once
// Time-optimal timing of a joint trajectory (TOPP-RA, Pham & Pham 2018, on the plan's steps).
//
// Path parameter: the tip's arc sigma from the entrance; the grid is the plan's steps. Every
// command q (base rise s, and both angles of every module) is a piecewise cubic Hermite curve
// q(sigma) through the step values with monotone (Fritsch-Carlson / PCHIP) slopes, so it never
// overshoots the step values. With x = sigma-dot^2 at each step and a constant path acceleration
// u_k on each interval (x_{k+1} = x_k + 2 (sigma_{k+1} - sigma_k) u_k):
//  - rate limits:  |q'(sigma)| sigma-dot <= rate, with q' bounded over both neighbouring
//    intervals, so the limit holds everywhere between steps, not only at them;
//  - accel limits: q-ddot = q'(sigma) u_k + q''(sigma) x(sigma) is a quadratic in sigma on every
//    grid interval (x is linear there); its three Bernstein coefficients, each linear in
//    (x_k, u_k), are held within +-accel, so by the convex-hull property the limit holds
//    everywhere between grid points, not only at them;
//  - the motion starts and ends at rest.
// The timing grid splits every plan interval into `substeps` parts (the same cubics). A backward
// pass computes the largest controllable x at every grid point and a greedy forward pass takes
// the largest admissible u_k: the time-optimal timing on this grid. The constraints of a grid
// interval are computed when the backward pass reaches it (no per-point table); it keeps only
// the few bands that can bind the forward pass, and curves that hold still over a plan interval
// are skipped there.
#include "snakeplan/joint_trajectory.hpp"
#include "snakeplan/status.hpp"

namespace snakeplan {

/// Default timing grid points per plan interval (see time_optimal_timing).
inline constexpr int kDefaultTimingSubsteps = 128;

/// Actuator limits. Lengths in the plan's unit (cm for the paper), angles in rad. For pitch-yaw
/// modules both angles are bends (bend_rate, bend_accel); roll limits apply to roll-bend rolls.
struct MotionLimits {
  double feed_speed = 2.0;                ///< |s-dot| of the base (length/s).
  double feed_accel = 4.0;                ///< |s-ddot| (length/s^2).
  double bend_rate = deg_to_rad(20.0);    ///< |theta-dot| (rad/s).
  double bend_accel = deg_to_rad(40.0);   ///< |theta-ddot| (rad/s^2).
  double roll_rate = deg_to_rad(45.0);    ///< |phi-dot| (rad/s).
  double roll_accel = deg_to_rad(90.0);   ///< |phi-ddot| (rad/s^2).
};

/// Every field finite and > 0; the message names the first bad one.
Outcome validate(const MotionLimits& limits);

/// Which limit bounds the timing at a step.
enum class ActiveLimit : int {
  None = 0,  ///< Start/end at rest only.
  FeedSpeed = 1,
  FeedAccel = 2,
  BendRate = 3,
  BendAccel = 4,
  RollRate = 5,
  RollAccel = 6,
};
inline constexpr std::array<EnumName<ActiveLimit>, 7> kActiveLimitNames{
    {{ActiveLimit::None, "none"},
     {ActiveLimit::FeedSpeed, "feed_speed"},
     {ActiveLimit::FeedAccel, "feed_accel"},
     {ActiveLimit::BendRate, "bend_rate"},
     {ActiveLimit::BendAccel, "bend_accel"},
     {ActiveLimit::RollRate, "roll_rate"},
     {ActiveLimit::RollAccel, "roll_accel"}}};
inline const char* active_limit_name(ActiveLimit limit) noexcept { return name_of(kActiveLimitNames, limit); }

/// The timed motion: the commands as Hermite curves over sigma and the timing of every step.
struct TimedMotion {
  JointTrajectory commands;            ///< Step values (q at each step).
  std::vector<double> base_slope;      ///< T, ds/dsigma at each step
  std::vector<double> first_slope;     ///< T x n, d first / dsigma
  std::vector<double> second_slope;    ///< T x n, d second / dsigma
  std::vector<double> time;            ///< T, time of each step (s); time[0] = 0
  std::vector<double> speed;           ///< T, sigma-dot at each step
  std::vector<ActiveLimit> active;     ///< T, the limit that bounds the motion leaving step k
  std::vector<int> active_module;      ///< T, the module of that limit (-1 for the feed or none)
  MotionLimits limits;
  int substeps = kDefaultTimingSubsteps;  ///< Timing grid points per plan interval
  std::vector<double> grid_arc;        ///< G = (T - 1) substeps + 1 grid points of sigma
  std::vector<double> grid_time;       ///< G, time at each grid point
  std::vector<double> grid_speed;      ///< G, sigma-dot
  std::vector<double> grid_accel;      ///< G - 1, constant sigma-ddot on each grid interval

  int num_steps() const { return commands.num_steps; }
  int num_links() const { return commands.num_links; }
  double total_time() const { return time.empty() ? 0.0 : time.back(); }
};

/// A timed motion that sample_timed_motion and the tracker can follow: at least 2 steps, every
/// array the size num_steps, num_links and substeps make it, and a finite, non-decreasing grid
/// clock. ErrorNotInitialized for an empty one (never timed), else ErrorDimensionMismatch or
/// ErrorInvalidParameter naming the field.
Outcome validate(const TimedMotion& timed);

/// The time-optimal timing of `commands` under `limits` on a grid of `substeps` points per plan
/// interval (1-256). Finer grids lose less to the between-points bounds; the totals fall towards
/// the continuous optimum from above (toppra's collocation, which breaks limits between grid
/// points, rises towards it from below): at the default 128 the paper cases are within 1 % of
/// toppra on the same grid. Fails on bad limits,
/// fewer than 3 steps or a tip arc that does not increase from step to step.
Outcome time_optimal_timing(const JointTrajectory& commands, const MotionLimits& limits, TimedMotion* out,
                            int substeps = kDefaultTimingSubsteps);

/// The commands at time t (clamped to [0, total_time]). Arrays hold num_links values; any pointer
/// may be null. `hint` (optional) is the interval of the previous call, for O(1) sequential use.
/// Never allocates.
struct TimedSample {
  double time = 0.0;
  double arc = 0.0;         ///< sigma
  double speed = 0.0;       ///< sigma-dot
  double base_s = 0.0;
  double base_rate = 0.0;   ///< s-dot
  double* first = nullptr;
  double* second = nullptr;
  double* first_rate = nullptr;
  double* second_rate = nullptr;
};
void sample_timed_motion(const TimedMotion& timed, double t, TimedSample* sample, int* hint = nullptr) noexcept;

}  // namespace snakeplan
