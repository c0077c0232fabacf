// Time-optimal timing: closed forms (trapezoidal feed), limits held between the steps at a fine
// sampling, field-named errors for bad limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "expect_outcome.hpp"
#include "snakeplan/timing.hpp"

using namespace snakeplan;
using namespace snakeplan::test_support;

namespace {

// Hand-made commands over `steps` steps of tip arc 0..length: base s = sigma, module angles from f.
JointTrajectory commands(int steps, int n, double length, double (*f)(double, int, bool)) {
  JointTrajectory t;
  t.num_steps = steps;
  t.num_links = n;
  t.link_length = 5.0;
  for (int k = 0; k < steps; ++k) {
    const double sigma = length * k / (steps - 1);
    t.arc.push_back(sigma);
    t.base_s.push_back(sigma);
    for (int i = 0; i < n; ++i) t.first.push_back(f(sigma, i, true));
  }
  for (int k = 0; k < steps; ++k)
    for (int i = 0; i < n; ++i) t.second.push_back(f(t.arc[k], i, false));
  return t;
}

double still(double, int, bool) { return 0.0; }

double wavy(double sigma, int i, bool first) {
  // A roll that turns half a turn quickly near sigma = 30, and smooth bends.
  if (first) return (i + 1) * 0.3 * std::sin(0.05 * sigma) + (i == 1 ? kPi / (1 + std::exp(-(sigma - 30) * 2)) : 0.0);
  return 0.4 * std::sin(0.08 * sigma + i);
}

// Module i holds still (roll 0.7 i, bend 0) until sigma = 12 i, then rolls and bends fast enough
// for the rate and acceleration limits to bind: idle curves next to moving ones.
double entering(double sigma, int i, bool first) {
  const double moving = std::max(0.0, sigma - 12.0 * i);
  if (first) return 0.7 * i + (moving > 0.0 ? 2.0 * std::sin(0.3 * moving) : 0.0);
  return moving > 0.0 ? 0.8 * (1.0 - std::cos(0.3 * moving)) : 0.0;
}

}  // namespace

TEST(Timing, PureFeedIsTheTrapezoidalClosedForm) {
  MotionLimits limits;
  limits.feed_speed = 3.0;
  limits.feed_accel = 2.0;
  for (double length : {50.0, 2.0}) {  // cruise at the speed limit / triangular profile
    TimedMotion timed;
    ASSERT_TRUE(time_optimal_timing(commands(2001, 1, length, still), limits, &timed).ok());
    const double v = limits.feed_speed, a = limits.feed_accel;
    const double expected = length >= v * v / a ? length / v + v / a : 2.0 * std::sqrt(length / a);
    EXPECT_NEAR(timed.total_time(), expected, 2e-3 * expected) << "length " << length;
    EXPECT_EQ(timed.speed.front(), 0.0);
    EXPECT_NEAR(timed.speed.back(), 0.0, 1e-6);
    if (length == 50.0) {
      EXPECT_EQ(timed.active[1000], ActiveLimit::FeedSpeed);
      EXPECT_EQ(timed.active[5], ActiveLimit::FeedAccel);
    }
  }
}

TEST(Timing, EveryRateLimitHoldsBetweenTheSteps) {
  MotionLimits limits;
  TimedMotion timed;
  const int n = 4;
  ASSERT_TRUE(time_optimal_timing(commands(121, n, 60.0, wavy), limits, &timed).ok());
  for (int k = 0; k + 1 < timed.num_steps(); ++k) ASSERT_GT(timed.time[k + 1], timed.time[k]);
  const double dt = 1e-3;
  std::vector<double> f0(n), s0(n), f1(n), s1(n);
  TimedSample a{}, b{};
  a.first = f0.data(); a.second = s0.data();
  b.first = f1.data(); b.second = s1.data();
  int hint = 0;
  sample_timed_motion(timed, 0.0, &a, &hint);
  bool roll_active = false;
  for (double t = dt; t < timed.total_time() + dt; t += dt) {
    sample_timed_motion(timed, t, &b, &hint);
    const double span = b.time - a.time;
    ASSERT_LE(std::abs(b.base_s - a.base_s), limits.feed_speed * span + 1e-9) << "t " << t;
    for (int i = 0; i < n; ++i) {
      ASSERT_LE(std::abs(f1[i] - f0[i]), limits.roll_rate * span + 1e-9) << "roll " << i << " t " << t;
      ASSERT_LE(std::abs(s1[i] - s0[i]), limits.bend_rate * span + 1e-9) << "bend " << i << " t " << t;
    }
    std::swap(a, b);
    std::swap(f0, f1);
    std::swap(s0, s1);
    a.first = f0.data(); a.second = s0.data();
    b.first = f1.data(); b.second = s1.data();
  }
  for (ActiveLimit limit : timed.active) roll_active |= limit == ActiveLimit::RollRate;
  EXPECT_TRUE(roll_active);  // the half-turn of roll 1 is what slows the motion down
}

TEST(Timing, SamplesAtTheStepTimesAreTheStepValues) {
  TimedMotion timed;
  const int n = 3;
  ASSERT_TRUE(time_optimal_timing(commands(61, n, 40.0, wavy), MotionLimits{}, &timed).ok());
  std::vector<double> first(n), second(n);
  TimedSample sample{};
  sample.first = first.data();
  sample.second = second.data();
  for (int k = 0; k < timed.num_steps(); ++k) {
    sample_timed_motion(timed, timed.time[k], &sample);
    EXPECT_NEAR(sample.arc, timed.commands.arc[k], 1e-9);
    EXPECT_NEAR(sample.base_s, timed.commands.base_s[k], 1e-9);
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(first[i], timed.commands.first_at(k, i), 1e-9);
      EXPECT_NEAR(second[i], timed.commands.second_at(k, i), 1e-9);
    }
  }
}

TEST(Timing, FasterLimitsNeverTakeLonger) {
  MotionLimits slow, fast;
  fast.roll_rate *= 2;
  fast.bend_accel *= 2;
  TimedMotion a, b;
  ASSERT_TRUE(time_optimal_timing(commands(81, 3, 60.0, wavy), slow, &a).ok());
  ASSERT_TRUE(time_optimal_timing(commands(81, 3, 60.0, wavy), fast, &b).ok());
  EXPECT_LE(b.total_time(), a.total_time() * (1 + 1e-12));
}

TEST(Timing, RejectsBadLimitsByName) {
  const JointTrajectory t = commands(10, 1, 5.0, still);
  TimedMotion timed;
  MotionLimits limits;
  limits.roll_accel = 0.0;
  expect_error(time_optimal_timing(t, limits, &timed), Status::ErrorInvalidParameter, "limits.roll_accel");
  limits = {};
  limits.feed_speed = std::nan("");
  expect_error(time_optimal_timing(t, limits, &timed), Status::ErrorInvalidParameter, "limits.feed_speed");
  limits = {};
  limits.bend_rate = -1.0;
  expect_error(time_optimal_timing(t, limits, &timed), Status::ErrorInvalidParameter, "limits.bend_rate");
  expect_error(time_optimal_timing(commands(2, 1, 5.0, still), MotionLimits{}, &timed), Status::ErrorPathTooShort,
               "at least 3 steps");
  JointTrajectory flat = t;
  flat.arc[3] = flat.arc[2];
  expect_error(time_optimal_timing(flat, MotionLimits{}, &timed), Status::ErrorDegeneratePath, "does not increase");
}

// The passes compute the constraints on the fly, skip idle curves and keep only the bands that
// can bind the forward pass; the times are those of the earlier implementation that stored every
// grid point's constraints (printed by it with %.17g, bit-identical when this was written).
TEST(Timing, TotalsAndClockMatchThePinnedMaterialisedImplementation) {
  struct Pinned {
    ModuleModel model;
    int substeps;
    double total, clock_sum;
  };
  const Pinned pinned[] = {{ModuleModel::RollBend, 128, 44.036643774328923, 166680.4173870126},
                           {ModuleModel::RollBend, 16, 44.259031919646922, 20977.209034043593},
                           {ModuleModel::RollBend, 1, 47.663153521915667, 1452.5299528015953},
                           {ModuleModel::PitchYaw, 128, 88.832277925933482, 323756.14230362867},
                           {ModuleModel::PitchYaw, 16, 89.636562064195402, 40935.725302031809},
                           {ModuleModel::PitchYaw, 1, 101.34387913218714, 3002.0433342708434}};
  for (const Pinned& p : pinned) {
    JointTrajectory c = commands(61, 4, 60.0, entering);
    c.model = p.model;
    TimedMotion timed;
    ASSERT_TRUE(time_optimal_timing(c, MotionLimits{}, &timed, p.substeps).ok());
    double clock_sum = 0.0;
    for (double t : timed.grid_time) clock_sum += t;
    EXPECT_NEAR(timed.total_time(), p.total, 1e-12 * p.total) << p.substeps;
    EXPECT_NEAR(clock_sum, p.clock_sum, 1e-12 * p.clock_sum) << p.substeps;
  }
}
