#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

#include "allocation_counter.hpp"
#include "random_paths.hpp"
#include "snakeplan/motion.hpp"
#include "snakeplan/tracker.hpp"

using namespace snakeplan;
using test_support::AllocationCounter;

namespace {

// Caller-owned output buffers for an n-link arm.
struct OutputBuffers {
  explicit OutputBuffers(int n) : joints(n + 1), theta(n), phi_relative(n), phi_azimuth(n) {
    out.joints = joints.data();
    out.theta = theta.data();
    out.phi_relative = phi_relative.data();
    out.phi_azimuth = phi_azimuth.data();
  }
  Points joints;
  std::vector<double> theta, phi_relative, phi_azimuth;
  TrackerOutput out;
};

// A chain of `segments` random 4th-order curves joined end to start.
BezierChain random_chain(std::mt19937_64& rng, int segments) {
  BezierChain chain{{test_support::random_tank_curve(rng)}};
  std::uniform_real_distribution<double> offset(-15, 15);
  for (int s = 1; s < segments; ++s) {
    const Vec3 start = chain.segments.back().control_points.back();
    BezierCurve next;
    next.control_points.push_back(start);
    for (int i = 0; i < 4; ++i) next.control_points.push_back(start + Vec3(offset(rng), offset(rng), offset(rng)));
    chain.segments.push_back(next);
  }
  return chain;
}

std::string describe(const BezierChain& chain) {
  std::string text;
  for (const BezierCurve& c : chain.segments) text += test_support::describe(c) + "\n";
  return text;
}

}  // namespace

static_assert(noexcept(std::declval<Tracker&>().update(TrackerInput{}, nullptr)), "the tick path must be noexcept");
static_assert(noexcept(std::declval<Tracker&>().reset(nullptr)), "reset must be noexcept");

// Stores a pointer where the optimiser must assume it escapes (new/delete pairs may be elided).
void* volatile escaped = nullptr;

TEST(AllocationCounter, DetectsAllocations) {
  AllocationCounter::start();
  auto* v = new std::vector<double>(100);
  escaped = v;
  escaped = std::malloc(64);
  const long long counted = AllocationCounter::stop();
  std::free(escaped);
  delete v;
  EXPECT_EQ(counted, 3);  // the vector object, its storage, and the malloc
}

TEST(Tracker, ZeroHeapAllocationsOverAMillionTicks) {
  std::mt19937_64 rng(7);
  GuideOptions guide;
  guide.max_spacing = 0.5;
  const Manipulator arm{16, 6.0, 4.0, deg_to_rad(45.0), 0.0};
  Tracker tracker;  // construction and load() are setup: they may allocate
  ASSERT_TRUE(tracker.load(random_chain(rng, 2), arm, guide, 0.001).ok());
  OutputBuffers buffers(arm.num_links);
  // Forward, faster (per second), retract, fast forward.
  const TrackerInput inputs[] = {{0.05, FeedUnit::PerTick}, {80.0, FeedUnit::PerSecond},
                                 {-0.03, FeedUnit::PerTick}, {0.4, FeedUnit::PerTick}};

  long long ok = 0, finished = 0, errors = 0;
  constexpr long long kTicks = 1000000;
  AllocationCounter::start();
  for (long long tick = 0; tick < kTicks; ++tick) {
    const Status status = tracker.update(inputs[(tick / 97) % 4], &buffers.out);
    if (status == Status::Ok) {
      ++ok;
    } else if (status == Status::Finished) {
      ++finished;
      tracker.reset(&buffers.out);
    } else {
      ++errors;
    }
  }
  const long long allocations = AllocationCounter::stop();
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(errors, 0);
  EXPECT_EQ(ok + finished, kTicks);
  EXPECT_GT(finished, 10);  // the loop really went to the end of the plan and back many times
}

TEST(Tracker, AtThePlannersSampleTimesJointsEqualComputeMotion) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 24; ++trial) {
    const int segments = 1 + trial % 3;
    const BezierChain chain = random_chain(rng, segments);
    GuideOptions guide;
    guide.portions_per_segment = 20 + 20 * (trial % 3);
    guide.sampling = trial % 2 ? Sampling::UniformArcLength : Sampling::UniformT;
    guide.max_spacing = trial % 4 == 3 ? 0.7 : 0.0;
    // A feed limit beyond any path here: this test is about geometry, not the rail's length.
    const Manipulator arm{2 + trial * 8, 1.0 + 0.7 * trial, 2.0, deg_to_rad(60.0), 1e6};
    const double period = 0.02 * (1 + trial % 5);

    GuidePath path;
    Motion motion;
    const Outcome planned = compute_motion(chain, arm, guide, period, &path, &motion);
    ASSERT_TRUE(planned.ok()) << planned.message << "\n" << describe(chain);
    Tracker tracker;
    ASSERT_TRUE(tracker.load(chain, arm, guide, period).ok()) << describe(chain);
    ASSERT_EQ(tracker.path().num_steps(), motion.num_steps);

    OutputBuffers out(arm.num_links);
    ASSERT_EQ(tracker.reset(&out.out), Status::Ok);
    for (int k = 0; k < motion.num_steps; ++k) {
      if (k > 0) {
        const Status status = tracker.update({tracker.stop_travel(k) - tracker.travelled(), FeedUnit::PerTick}, &out.out);
        ASSERT_EQ(status, k + 1 == motion.num_steps ? Status::Finished : Status::Ok) << "step " << k;
      }
      for (int j = 0; j <= arm.num_links; ++j)
        ASSERT_LT((out.joints[j] - motion.joint(k, j)).norm(), 1e-9)
            << describe(chain) << "trial " << trial << " step " << k << " joint " << j;
      for (int i = 0; i < arm.num_links; ++i) {
        const size_t at = static_cast<size_t>(k) * arm.num_links + i;
        ASSERT_NEAR(out.theta[i], motion.theta[at], 1e-9) << "step " << k << " joint " << i;
        // Roll and azimuth are ill-conditioned where the module barely bends / the link is
        // nearly vertical; the positions above already pin those cases down.
        const Vec3 link = motion.joint(k, i + 1) - motion.joint(k, i);
        if (std::hypot(link.x(), link.y()) > 1e-3 * arm.link_length) {
          ASSERT_NEAR(std::remainder(out.phi_azimuth[i] - motion.phi_azimuth[at], 2 * kPi), 0.0, 1e-8);
        }
        if (motion.theta[at] > 1e-3) {
          ASSERT_NEAR(std::remainder(out.phi_relative[i] - motion.phi_relative[at], 2 * kPi), 0.0, 1e-8);
        }
      }
      ASSERT_NEAR(out.out.base_s, motion.base_s[k], 1e-9) << "step " << k;
      ASSERT_NEAR(out.out.base_speed, motion.base_speed[k], 1e-9 / period) << "step " << k;
      ASSERT_EQ(out.out.tick, k);
    }
  }
}

TEST(Tracker, BetweenStopsJointsStayOnThePathAtExactLinkLength) {
  std::mt19937_64 rng(5);
  const Manipulator arm{14, 5.0, 3.0, deg_to_rad(45.0), 1e6};
  Tracker tracker;
  const BezierChain chain = random_chain(rng, 2);
  ASSERT_TRUE(tracker.load(chain, arm, GuideOptions{}, 0.01).ok());
  OutputBuffers out(arm.num_links);
  Status status = Status::Ok;
  int ticks = 0;
  while (status == Status::Ok) {
    status = tracker.update({37.3, FeedUnit::PerSecond}, &out.out);  // 0.373 per tick, off the stops
    ++ticks;
    for (int j = 0; j <= arm.num_links; ++j)
      ASSERT_LT(test_support::distance_to_polyline(tracker.path().points, out.joints[j]), 1e-9) << "tick " << ticks;
    for (int j = 0; j < arm.num_links; ++j)
      ASSERT_NEAR((out.joints[j + 1] - out.joints[j]).norm(), arm.link_length, 1e-9) << "tick " << ticks;
    ASSERT_NEAR(out.out.travelled + out.out.remaining, tracker.total_travel(), 1e-9);
  }
  EXPECT_EQ(status, Status::Finished);
  EXPECT_EQ(ticks, static_cast<int>(std::ceil(tracker.total_travel() / 0.373 - 1e-9)));
  // The tip ends on the last control point.
  EXPECT_LT((out.joints[arm.num_links] - chain.segments.back().control_points.back()).norm(), 1e-9);
}

TEST(Tracker, PerSecondFeedAdvancesSpeedTimesPeriodAndSpeedIsTheBaseRate) {
  const BezierCurve up{{Vec3(0, 0, 0), Vec3(0, 0, 10), Vec3(0, 0, 20)}};
  const Manipulator arm{6, 4.0, 2.0, deg_to_rad(30.0), 0.0};
  Tracker tracker;
  ASSERT_TRUE(tracker.load(BezierChain{{up}}, arm, GuideOptions{}, 0.004).ok());
  OutputBuffers out(arm.num_links);
  for (int tick = 1; tick <= 100; ++tick) {
    ASSERT_EQ(tracker.update({25.0, FeedUnit::PerSecond}, &out.out), Status::Ok);
    // Straight vertical path: the whole arm translates, so base rise = tip travel.
    ASSERT_NEAR(out.out.travelled, 0.1 * tick, 1e-12);
    ASSERT_NEAR(out.out.base_s, 0.1 * tick, 1e-12);
    ASSERT_NEAR(out.out.base_speed, 25.0, 1e-9);
  }
}

TEST(Tracker, RetractingToTheEntranceRestoresTheStartPose) {
  std::mt19937_64 rng(3);
  const Manipulator arm{10, 7.0, 3.0, deg_to_rad(45.0), 0.0};
  Tracker tracker;
  ASSERT_TRUE(tracker.load(random_chain(rng, 1), arm, GuideOptions{}, 0.01).ok());
  OutputBuffers start(arm.num_links), out(arm.num_links);
  ASSERT_EQ(tracker.reset(&start.out), Status::Ok);
  for (int i = 0; i < 50; ++i) ASSERT_EQ(tracker.update({0.6, FeedUnit::PerTick}, &out.out), Status::Ok);
  EXPECT_GT(out.out.base_s, 0.0);
  for (int i = 0; i < 60; ++i) ASSERT_EQ(tracker.update({-0.6, FeedUnit::PerTick}, &out.out), Status::Ok);
  EXPECT_EQ(out.out.travelled, 0.0);  // clamped at the entrance
  EXPECT_NEAR(out.out.base_s, 0.0, 1e-12);
  for (int j = 0; j <= arm.num_links; ++j) EXPECT_LT((out.joints[j] - start.joints[j]).norm(), 1e-12);
}

TEST(Tracker, AtTheEndItReportsFinishedAndHolds) {
  const BezierCurve up{{Vec3(0, 0, 0), Vec3(0, 0, 5)}};
  const Manipulator arm{3, 2.0, 1.0, deg_to_rad(30.0), 0.0};
  Tracker tracker;
  ASSERT_TRUE(tracker.load(BezierChain{{up}}, arm, GuideOptions{}, 0.1).ok());
  OutputBuffers out(arm.num_links);
  EXPECT_EQ(tracker.update({4.0, FeedUnit::PerTick}, &out.out), Status::Ok);
  EXPECT_EQ(tracker.update({4.0, FeedUnit::PerTick}, &out.out), Status::Finished);
  EXPECT_NEAR(out.out.travelled, 5.0, 1e-12);
  EXPECT_EQ(tracker.update({4.0, FeedUnit::PerTick}, &out.out), Status::Finished);
  EXPECT_NEAR(out.out.base_speed, 0.0, 1e-12);
  EXPECT_NEAR(out.joints[3].z(), 5.0, 1e-12);
}

TEST(Tracker, NullOutputArraysAreSkipped) {
  const BezierCurve up{{Vec3(0, 0, 0), Vec3(0, 3, 5)}};
  const Manipulator arm{3, 2.0, 1.0, deg_to_rad(60.0), 0.0};
  Tracker tracker;
  ASSERT_TRUE(tracker.load(BezierChain{{up}}, arm, GuideOptions{}, 0.1).ok());
  TrackerOutput scalars_only;
  EXPECT_EQ(tracker.update({1.0, FeedUnit::PerTick}, &scalars_only), Status::Ok);
  EXPECT_NEAR(scalars_only.travelled, 1.0, 1e-12);
  EXPECT_EQ(tracker.update({1.0, FeedUnit::PerTick}, nullptr), Status::Ok);
  EXPECT_NEAR(tracker.travelled(), 2.0, 1e-12);
}

// --- bad input -------------------------------------------------------------------------

namespace {
const BezierChain kCurve{{BezierCurve{{Vec3(0, 0, 0), Vec3(0, 0, 10), Vec3(10, 0, 20)}}}};
const Manipulator kArm{5, 3.0, 2.0, deg_to_rad(45.0), 0.0};
}  // namespace

TEST(TrackerBadInput, PeriodMustBeFiniteAndPositive) {
  for (double period : {0.0, -0.001, std::nan(""), std::numeric_limits<double>::infinity()}) {
    Tracker tracker;
    const Outcome outcome = tracker.load(kCurve, kArm, GuideOptions{}, period);
    EXPECT_EQ(outcome.status, Status::ErrorInvalidParameter) << period;
    EXPECT_NE(outcome.message.find("period"), std::string::npos) << outcome.message;
    EXPECT_FALSE(tracker.loaded());
    EXPECT_EQ(tracker.update({1.0, FeedUnit::PerTick}, nullptr), Status::ErrorNotInitialized);
  }
}

TEST(TrackerBadInput, NonFiniteFeedIsRejectedAndThePoseHeld) {
  Tracker tracker;
  ASSERT_TRUE(tracker.load(kCurve, kArm, GuideOptions{}, 0.01).ok());
  OutputBuffers out(kArm.num_links);
  ASSERT_EQ(tracker.update({2.0, FeedUnit::PerTick}, &out.out), Status::Ok);
  const Points before = out.joints;
  const double inf = std::numeric_limits<double>::infinity();
  for (TrackerInput bad : {TrackerInput{std::nan(""), FeedUnit::PerTick}, TrackerInput{inf, FeedUnit::PerTick},
                           TrackerInput{-inf, FeedUnit::PerSecond}, TrackerInput{std::nan(""), FeedUnit::PerSecond}}) {
    EXPECT_EQ(tracker.update(bad, &out.out), Status::ErrorNonFinite) << bad.feed;
    EXPECT_EQ(out.out.tick, 1);
    for (int j = 0; j <= kArm.num_links; ++j) EXPECT_EQ(out.joints[j], before[j]);
  }
  EXPECT_NEAR(tracker.travelled(), 2.0, 1e-12);
  // A finite speed whose advance (speed x period) overflows is rejected too.
  Tracker slow;
  ASSERT_TRUE(slow.load(kCurve, kArm, GuideOptions{}, 10.0).ok());
  EXPECT_EQ(slow.update({1e308, FeedUnit::PerSecond}, nullptr), Status::ErrorNonFinite);
  EXPECT_EQ(slow.travelled(), 0.0);
}

TEST(TrackerBadInput, CapacityExceededNamesTheLimit) {
  Tracker small_links(TrackerCapacity{4, 1 << 12});
  Outcome outcome = small_links.load(kCurve, kArm, GuideOptions{}, 0.01);
  EXPECT_EQ(outcome.status, Status::ErrorCapacityExceeded);
  EXPECT_NE(outcome.message.find("max_links"), std::string::npos) << outcome.message;

  Tracker small_path(TrackerCapacity{16, 40});
  outcome = small_path.load(kCurve, kArm, GuideOptions{}, 0.01);  // 2 rail + 60 samples > 40
  EXPECT_EQ(outcome.status, Status::ErrorCapacityExceeded);
  EXPECT_NE(outcome.message.find("max_path_points"), std::string::npos) << outcome.message;
  EXPECT_EQ(small_path.update({1.0, FeedUnit::PerTick}, nullptr), Status::ErrorNotInitialized);

  GuideOptions fewer;
  fewer.portions_per_segment = 30;
  EXPECT_TRUE(small_path.load(kCurve, kArm, fewer, 0.01).ok());  // 32 points fit

  Tracker zero(TrackerCapacity{0, 0});
  EXPECT_EQ(zero.load(kCurve, kArm, GuideOptions{}, 0.01).status, Status::ErrorCapacityExceeded);
}

TEST(TrackerBadInput, InvalidPlanOrArmIsRejectedAtLoad) {
  Tracker tracker;
  Manipulator no_links = kArm;
  no_links.num_links = 0;
  EXPECT_EQ(tracker.load(kCurve, no_links, GuideOptions{}, 0.01).status, Status::ErrorInvalidLinkCount);
  const BezierChain one_point{{BezierCurve{{Vec3(0, 0, 0)}}}};
  EXPECT_EQ(tracker.load(one_point, kArm, GuideOptions{}, 0.01).status, Status::ErrorTooFewControlPoints);
  const BezierChain nan_point{{BezierCurve{{Vec3(0, 0, 0), Vec3(0, std::nan(""), 1)}}}};
  EXPECT_EQ(tracker.load(nan_point, kArm, GuideOptions{}, 0.01).status, Status::ErrorNonFinite);
  const BezierChain coincident{{BezierCurve{{Vec3(1, 1, 0), Vec3(1, 1, 0), Vec3(1, 1, 0)}}}};
  EXPECT_EQ(tracker.load(coincident, kArm, GuideOptions{}, 0.01).status, Status::ErrorDegeneratePath);
  EXPECT_FALSE(tracker.loaded());
  // A failed load after a good one unloads: no stale plan is driven.
  ASSERT_TRUE(tracker.load(kCurve, kArm, GuideOptions{}, 0.01).ok());
  EXPECT_FALSE(tracker.load(one_point, kArm, GuideOptions{}, 0.01).ok());
  EXPECT_EQ(tracker.update({1.0, FeedUnit::PerTick}, nullptr), Status::ErrorNotInitialized);
  EXPECT_EQ(tracker.reset(nullptr), Status::ErrorNotInitialized);
}

TEST(TrackerBadInput, BaseIsNeverCommandedAboveTheFeedLimit) {
  const BezierCurve up{{Vec3(0, 0, 0), Vec3(0, 0, 30)}};
  const Manipulator arm{5, 3.0, 2.0, deg_to_rad(45.0), 10.0};  // the rail allows only 10 of rise
  Tracker tracker;
  ASSERT_TRUE(tracker.load(BezierChain{{up}}, arm, GuideOptions{}, 0.01).ok());
  OutputBuffers out(arm.num_links);
  Status status = Status::Ok;
  int ticks = 0;
  while (status == Status::Ok && ticks < 1000) {
    status = tracker.update({0.3, FeedUnit::PerTick}, &out.out);
    ++ticks;
  }
  EXPECT_EQ(status, Status::ErrorFeedLimitExceeded);
  EXPECT_LE(out.out.base_s, 10.0 + 1e-9);
  EXPECT_GT(out.out.base_s, 10.0 - 0.3 - 1e-9);  // held at the last pose within the limit
  EXPECT_EQ(tracker.update({0.3, FeedUnit::PerTick}, &out.out), Status::ErrorFeedLimitExceeded);
  EXPECT_EQ(tracker.update({-0.3, FeedUnit::PerTick}, &out.out), Status::Ok);  // retracting is allowed
}

TEST(TrackerBadInput, StatusNamesAreDistinct) {
  EXPECT_STREQ(status_name(Status::ErrorFeedLimitExceeded), "feed limit exceeded");
  EXPECT_STRNE(status_name(Status::ErrorCapacityExceeded), status_name(Status::ErrorNotInitialized));
  EXPECT_LT(static_cast<int>(Status::ErrorFeedLimitExceeded), 0);
}
