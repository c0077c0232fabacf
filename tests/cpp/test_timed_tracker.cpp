// TimedTracker: follows the time-optimal timing at any tick rate, allocation-free, within the
// rate limits, from the first pose to the last.
#include <gtest/gtest.h>

#include <cmath>

#include "allocation_counter.hpp"
#include "expect_outcome.hpp"
#include "snakeplan/timed_tracker.hpp"

using namespace snakeplan;
using test_support::AllocationCounter;

namespace {

struct Timed {
  Motion motion;
  TimedMotion timed;
};

Timed paper_like(BendSign sign) {
  Manipulator arm;
  BezierCurve curve;
  curve.control_points = {Vec3(0, 0, 0), Vec3(0, 0, 25), Vec3(-20, 30, 30), Vec3(40, 20, 25), Vec3(50, 30, 0)};
  GuidePath path;
  Timed out;
  EXPECT_TRUE(compute_motion(BezierChain{{curve}}, arm, GuideOptions{}, 1.0, &path, &out.motion).ok());
  JointTrajectoryOptions options;
  options.bend_sign = sign;
  JointTrajectory commands;
  EXPECT_TRUE(compute_joint_trajectory(out.motion, path, arm, options, &commands).ok());
  EXPECT_TRUE(time_optimal_timing(commands, MotionLimits{}, &out.timed).ok());
  return out;
}

}  // namespace

TEST(TimedTracker, OneKilohertzLoopIsAllocationFreeWithinTheLimitsAndEndsOnTheLastPose) {
  for (BendSign sign : {BendSign::Positive, BendSign::Signed}) {
    const Timed plan = paper_like(sign);
    TimedTracker tracker;
    ASSERT_TRUE(tracker.load(plan.timed, 0.001).ok());
    const int n = plan.motion.num_links;
    std::vector<Vec3> joints(n + 1);
    std::vector<double> first(n), second(n), previous_first(n), previous_second(n);
    TimedTrackerOutput out;
    out.joints = joints.data();
    out.first = first.data();
    out.second = second.data();
    ASSERT_EQ(tracker.reset(&out), Status::Ok);
    for (int j = 0; j <= n; ++j) EXPECT_LT((joints[j] - plan.motion.joint(0, j)).norm(), 1e-9);
    const MotionLimits limits;
    double worst = 0.0, previous_s = out.base_s;
    long long ticks = 0;
    Status status = Status::Ok;
    AllocationCounter::start();
    while (status == Status::Ok) {
      previous_first = first;  // no allocation: same size
      previous_second = second;
      previous_s = out.base_s;
      status = tracker.update(&out);
      ++ticks;
      for (int i = 0; i < n; ++i) {
        worst = std::max(worst, std::abs(first[i] - previous_first[i]) - limits.roll_rate * 0.001);
        worst = std::max(worst, std::abs(second[i] - previous_second[i]) - limits.bend_rate * 0.001);
      }
      worst = std::max(worst, std::abs(out.base_s - previous_s) - limits.feed_speed * 0.001);
    }
    EXPECT_EQ(AllocationCounter::stop(), 0);
    EXPECT_EQ(status, Status::Finished);
    EXPECT_LE(worst, 1e-9);
    EXPECT_EQ(ticks, static_cast<long long>(std::ceil(tracker.total_time() / 0.001 - 1e-9)));
    EXPECT_NEAR(out.time, tracker.total_time(), 1e-12);
    const int last = plan.motion.num_steps - 1;
    for (int j = 0; j <= n; ++j) EXPECT_LT((joints[j] - plan.motion.joint(last, j)).norm(), 1e-9);
    EXPECT_EQ(tracker.update(&out), Status::Finished);  // stays at the end
  }
}

TEST(TimedTracker, AnyTickRateGivesTheSameCommandsAtTheSameTime) {
  const Timed plan = paper_like(BendSign::Positive);
  TimedTracker fast, slow;
  ASSERT_TRUE(fast.load(plan.timed, 0.001).ok());
  ASSERT_TRUE(slow.load(plan.timed, 0.25).ok());
  std::vector<double> a(plan.motion.num_links), b(plan.motion.num_links);
  TimedTrackerOutput fa, sb;
  fa.first = a.data();
  sb.first = b.data();
  for (int k = 0; k < 20; ++k) {
    slow.update(&sb);
    for (int i = 0; i < 250; ++i) fast.update(&fa);
    ASSERT_NEAR(fa.time, sb.time, 1e-9);
    for (size_t i = 0; i < a.size(); ++i) ASSERT_NEAR(a[i], b[i], 1e-9);
  }
}

TEST(TimedTracker, RejectsBadSetupAndUseBeforeLoad) {
  TimedTracker tracker;
  TimedTrackerOutput out;
  EXPECT_EQ(tracker.update(&out), Status::ErrorNotInitialized);
  const Timed plan = paper_like(BendSign::Positive);
  test_support::expect_error(tracker.load(plan.timed, 0.0), Status::ErrorInvalidParameter, "period");
  test_support::expect_error(tracker.load(TimedMotion{}, 0.01), Status::ErrorNotInitialized, "empty");
  EXPECT_FALSE(tracker.loaded());
}

TEST(TimedTracker, RejectsATimedMotionWhoseArraysDoNotMatchNamingTheField) {
  const Timed plan = paper_like(BendSign::Positive);
  TimedTracker tracker;
  ASSERT_TRUE(validate(plan.timed).ok());
  auto broken = [&](auto&& change) {
    TimedMotion timed = plan.timed;
    change(timed);
    return tracker.load(timed, 0.01);
  };
  test_support::expect_error(broken([](TimedMotion& t) { t.grid_time.pop_back(); }), Status::ErrorDimensionMismatch, "grid_time");
  test_support::expect_error(broken([](TimedMotion& t) { t.first_slope.resize(3); }), Status::ErrorDimensionMismatch, "first_slope");
  test_support::expect_error(broken([](TimedMotion& t) { t.commands.second.clear(); }), Status::ErrorDimensionMismatch, "commands.second");
  test_support::expect_error(broken([](TimedMotion& t) { t.substeps = 7; }), Status::ErrorDimensionMismatch, "grid_arc");
  test_support::expect_error(broken([](TimedMotion& t) { t.substeps = 0; }), Status::ErrorInvalidParameter, "substeps");
  test_support::expect_error(broken([](TimedMotion& t) { t.grid_time[5] = -1.0; }), Status::ErrorInvalidParameter, "grid_time");
  test_support::expect_error(broken([](TimedMotion& t) { t.commands.num_links = 0; }), Status::ErrorDimensionMismatch, "num_links");
  EXPECT_FALSE(tracker.loaded());
  EXPECT_TRUE(tracker.load(plan.timed, 0.01).ok());
}
