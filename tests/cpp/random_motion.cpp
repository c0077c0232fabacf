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
// more than its rate limit x P (+1e-9). Prints the failing path and exits 1 on the first failure.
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

bool check_rates(const TimedMotion& timed, double period, std::string* what) {
  const int n = timed.num_links();
  const bool roll_bend = timed.commands.model == ModuleModel::RollBend;
  const double first_rate = roll_bend ? timed.limits.roll_rate : timed.limits.bend_rate;
  std::vector<double> f0(n), s0(n), f1(n), s1(n);
  TimedSample a{}, b{};
  a.first = f0.data(); a.second = s0.data();
  int hint = 0;
  sample_timed_motion(timed, 0.0, &a, &hint);
  const int rows = static_cast<int>(std::ceil(timed.total_time() / period)) + 1;
  for (int r = 1; r < rows; ++r) {
    b.first = f1.data(); b.second = s1.data();
    sample_timed_motion(timed, r * period, &b, &hint);
    const double span = b.time - a.time;
    if (std::abs(b.base_s - a.base_s) > timed.limits.feed_speed * span + 1e-9) {
      *what = "feed step at row " + std::to_string(r);
      return false;
    }
    for (int i = 0; i < n; ++i)
      if (std::abs(f1[i] - f0[i]) > first_rate * span + 1e-9 ||
          std::abs(s1[i] - s0[i]) > timed.limits.bend_rate * span + 1e-9) {
        *what = "module " + std::to_string(i) + " steps above its rate limit at row " + std::to_string(r);
        return false;
      }
    a = b;
    std::swap(f0, f1);
    std::swap(s0, s1);
    a.first = f0.data(); a.second = s0.data();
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
    if (!check_rates(timed, period, &what)) return fail(name + ": " + what, curve, index, seed);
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
  for (; used < paths && drawn < 50 * paths; ++drawn) {
    bool counted = false;
    if (!check_path(drawn, seed, period, &counted)) return 1;
    used += counted;
  }
  std::printf("random_motion: %d paths (of %d drawn) x 3 module configurations passed (seed %lld, period %g s)\n",
              used, drawn, seed, period);
  if (used < paths) return 1;
  return 0;
}
