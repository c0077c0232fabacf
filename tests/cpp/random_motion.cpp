// Seeded randomised test of the executable motion over random smooth paths:
//
//   random_motion [--paths N] [--seed S] [--period P]
//
// For every path (a random 4th-order curve in the tank, n 8-16, l 5-9, whose bends stay below
// 60 deg; others are drawn again) and every module
// configuration (roll-bend positive, roll-bend signed, pitch-yaw): forward kinematics of the
// continuous commands reproduces every step's joints to 1e-9; no roll (pitch) steps by more than
// a half-turn between plan steps (a quarter-turn for the signed branch and for pitch-yaw), so
// nothing wraps, and positive bends stay >= 0; and the time-optimal timing sampled every P seconds never moves a command by
// more than its rate limit x P (+1e-9), nor its second difference by more than its acceleration
// limit x P^2 (+1e-9). Prints the failing path and exits 1 on the first failure.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "random_paths.hpp"
#include "snakeplan/timing.hpp"

using namespace snakeplan;

namespace {

struct Config {
  ModuleModel model;
  BendSign sign;
  double step_bound;
};

bool fail(const std::string& what, const BezierCurve& curve, int path, long long seed) {
  std::printf("FAIL path %d (seed %lld): %s\n  %s\n", path, seed, what.c_str(),
              test_support::describe(curve).c_str());
  return false;
}

// Samples every `period` s; first differences within rate x span (+1e-9) and second differences
// of equally spaced samples within accel x period^2 (+1e-9): a function whose second derivative
// stays within a moves its second difference by at most a h^2, so this fails if an acceleration
// limit is broken anywhere between the timing's grid points.
bool check_limits(const TimedMotion& timed, double period, std::string* what) {
  const int n = timed.num_links();
  const bool roll_bend = timed.commands.model == ModuleModel::RollBend;
  const MotionLimits& lim = timed.limits;
  const double first_rate = roll_bend ? lim.roll_rate : lim.bend_rate;
  const double first_accel = roll_bend ? lim.roll_accel : lim.bend_accel;
  const int rows = static_cast<int>(std::ceil(timed.total_time() / period)) + 1;
  // Rolling window of three samples: q[0] base, q[1..n] first, q[n+1..2n] second.
  std::vector<std::vector<double>> q(3, std::vector<double>(2 * n + 1));
  std::vector<double> times(3);
  int hint = 0;
  for (int r = 0; r < rows; ++r) {
    std::vector<double>& now = q[r % 3];
    TimedSample sample{};
    sample.first = now.data() + 1;
    sample.second = now.data() + 1 + n;
    sample_timed_motion(timed, r * period, &sample, &hint);
    now[0] = sample.base_s;
    times[r % 3] = sample.time;
    if (r == 0) continue;
    const std::vector<double>& before = q[(r + 2) % 3];
    const double span = sample.time - times[(r + 2) % 3];
    for (int c = 0; c <= 2 * n; ++c) {
      const double rate = c == 0 ? lim.feed_speed : c <= n ? first_rate : lim.bend_rate;
      const double accel = c == 0 ? lim.feed_accel : c <= n ? first_accel : lim.bend_accel;
      if (std::abs(now[c] - before[c]) > rate * span + 1e-9) {
        *what = "command " + std::to_string(c) + " steps above its rate limit at row " + std::to_string(r);
        return false;
      }
      if (r >= 2 && std::abs(span - period) < 1e-12 * period + 1e-15) {
        const double second = now[c] - 2.0 * before[c] + q[(r + 1) % 3][c];
        if (std::abs(second) > accel * period * period + 1e-9) {
          const auto& gt = timed.grid_time;
          const int g = static_cast<int>(std::upper_bound(gt.begin(), gt.end(), sample.time) - gt.begin()) - 1;
          char where[256];
          std::snprintf(where, sizeof where, " (t %.4f of %.4f s, grid %d of %zu: sigma-dot %.6g -> %.6g, sigma-ddot %.6g)",
                        sample.time, timed.total_time(), g, gt.size(), timed.grid_speed[std::max(0, g - 1)],
                        timed.grid_speed[std::min<size_t>(g + 1, gt.size() - 1)],
                        timed.grid_accel[std::clamp<int>(g, 0, static_cast<int>(gt.size()) - 2)]);
          if (std::getenv("RANDOM_MOTION_DEBUG")) {
            for (int gg = std::max(0, g - 3); gg <= std::min<int>(g + 3, static_cast<int>(gt.size()) - 2); ++gg)
              std::printf("grid %d arc %.9g t %.6f sd %.9g sdd %.9g\n", gg, timed.grid_arc[gg], gt[gg], timed.grid_speed[gg], timed.grid_accel[gg]);
            for (int d = -3; d <= 3; ++d) {
              TimedSample probe{}; std::vector<double> f(n), q(n); probe.first = f.data(); probe.second = q.data();
              sample_timed_motion(timed, sample.time + d * 0.002, &probe);
              std::printf("t %.4f arc %.9g speed %.9g s %.12g s_rate %.9g\n", probe.time, probe.arc, probe.speed, probe.base_s, probe.base_rate);
            }
          }
          *what = "command " + std::to_string(c) + " second difference " + std::to_string(second) +
                  " above accel x period^2 = " + std::to_string(accel * period * period) + " at row " +
                  std::to_string(r) + where;
          return false;
        }
      }
    }
  }
  return true;
}

// Returns false on a failure; *used is false when the path is skipped (the arm cannot follow it:
// too short, or a bend above 60 deg, a cusp rather than a smooth path for a real module).
bool check_path(int index, long long seed, double period, bool* used) {
  *used = false;
  std::mt19937_64 rng(static_cast<unsigned long long>(seed) * 1000003ULL + index);
  const BezierCurve curve = test_support::random_tank_curve(rng);
  Manipulator arm;
  arm.num_links = 8 + static_cast<int>(rng() % 9);
  arm.link_length = 5.0 + static_cast<double>(rng() % 5);
  arm.theta_max = kPi / 2;
  GuidePath path;
  Motion motion;
  if (!compute_motion(BezierChain{{curve}}, arm, GuideOptions{}, 1.0, &path, &motion).ok()) return true;
  for (double theta : motion.theta)
    if (theta > deg_to_rad(60.0)) return true;
  *used = true;
  const Config configs[] = {{ModuleModel::RollBend, BendSign::Positive, kPi},
                            {ModuleModel::RollBend, BendSign::Signed, kPi / 2},
                            {ModuleModel::PitchYaw, BendSign::Positive, kPi / 2}};
  for (const Config& config : configs) {
    JointTrajectoryOptions options;
    options.model = config.model;
    options.bend_sign = config.sign;
    JointTrajectory t;
    const std::string name = std::string(module_model_name(config.model)) + "/" + bend_sign_name(config.sign);
    if (Outcome ok = compute_joint_trajectory(motion, path, arm, options, &t); !ok.ok())
      return fail(name + ": " + ok.message, curve, index, seed);
    const double error = forward_kinematics_error(t, motion, arm.effective_feed_limit());
    if (!(error <= 1e-9)) return fail(name + ": FK error " + std::to_string(error), curve, index, seed);
    for (size_t v = arm.num_links; v < t.first.size(); ++v)
      if (std::abs(t.first[v] - t.first[v - arm.num_links]) > config.step_bound + 1e-12 ||
          (config.model == ModuleModel::RollBend && config.sign == BendSign::Positive && t.second[v] < 0.0))
        return fail(name + ": step above the bound at step " + std::to_string(v / arm.num_links) + " module " +
                        std::to_string(v % arm.num_links) + ": first " + std::to_string(t.first[v - arm.num_links]) +
                        " -> " + std::to_string(t.first[v]) + ", second " + std::to_string(t.second[v - arm.num_links]) +
                        " -> " + std::to_string(t.second[v]), curve, index, seed);
    TimedMotion timed;
    if (Outcome ok = time_optimal_timing(t, MotionLimits{}, &timed); !ok.ok())
      return fail(name + ": " + ok.message, curve, index, seed);
    std::string what;
    if (!check_limits(timed, period, &what)) return fail(name + ": " + what, curve, index, seed);
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  int paths = 1000;
  long long seed = 1;
  double period = 0.01;
  for (int a = 1; a + 1 < argc; a += 2) {
    if (!std::strcmp(argv[a], "--paths")) paths = std::atoi(argv[a + 1]);
    else if (!std::strcmp(argv[a], "--seed")) seed = std::atoll(argv[a + 1]);
    else if (!std::strcmp(argv[a], "--period")) period = std::atof(argv[a + 1]);
    else { std::fprintf(stderr, "unknown option %s\n", argv[a]); return 2; }
  }
  int used = 0, drawn = 0;
  if (const char* first = std::getenv("RANDOM_MOTION_FIRST")) drawn = std::atoi(first);  // debugging: start there
  for (const int start = drawn; used < paths && drawn < start + 50 * paths; ++drawn) {
    bool counted = false;
    if (!check_path(drawn, seed, period, &counted)) return 1;
    used += counted;
  }
  std::printf("random_motion: %d paths (of %d drawn) x 3 module configurations passed (seed %lld, period %g s)\n",
              used, drawn, seed, period);
  if (used < paths) return 1;
  return 0;
}
