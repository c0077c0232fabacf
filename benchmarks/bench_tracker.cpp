// Cost of one tracker tick (the real-time path) against the offline motion (compute_motion per
// pose) for arms of 12, 50 and 200 links, and the tick's tail (p99, max) - what a controller's
// period must allow. Prints its figures; run by hand: bench_tracker [ticks]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "snakeplan/motion.hpp"
#include "snakeplan/tracker.hpp"

using namespace snakeplan;
using Clock = std::chrono::steady_clock;

namespace {

struct Case {
  int links;
  double link_length;
  double max_spacing;
};

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * (v.size() - 1))];
}

}  // namespace

int main(int argc, char** argv) {
  const long ticks = argc > 1 ? std::atol(argv[1]) : 200000;
  const BezierChain plan{{BezierCurve{{Vec3(0, 0, 0), Vec3(0, 0, 20), Vec3(20, 10, 25), Vec3(40, 25, 20), Vec3(50, 30, 0)}},
                          BezierCurve{{Vec3(50, 30, 0), Vec3(60, 35, -20), Vec3(20, 30, 20), Vec3(-20, 10, 25), Vec3(-40, -30, 5)}}}};
  const Case cases[] = {{12, 9.0, 0.0}, {12, 9.0, 0.5}, {50, 3.0, 0.0}, {200, 1.0, 0.0}, {200, 1.0, 0.25}};
  std::printf("tracker tick vs compute_motion per pose (%ld ticks per case)\n", ticks);
  std::printf("%6s %8s %10s | %10s %10s %10s | %14s | %6s\n", "links", "spacing", "path pts", "tick p50", "tick p99",
              "tick max", "motion/pose", "ratio");
  for (const Case& c : cases) {
    const Manipulator arm{c.links, c.link_length, 0.8, deg_to_rad(45.0), 1e6};
    GuideOptions guide;
    guide.max_spacing = c.max_spacing;
    Tracker tracker;
    if (Outcome ok = tracker.load(plan, arm, guide, 0.001); !ok.ok()) {
      std::fprintf(stderr, "%s\n", ok.message.c_str());
      return 1;
    }
    std::vector<Vec3> joints(c.links + 1);
    std::vector<double> theta(c.links), roll(c.links), azimuth(c.links);
    TrackerOutput out{joints.data(), theta.data(), roll.data(), azimuth.data()};
    const double feed = tracker.total_travel() / 5000.0;  // 5000 ticks per pass, then back
    std::vector<double> ns(static_cast<size_t>(ticks));
    double sink = 0.0;
    for (long i = 0; i < ticks; ++i) {
      const double command = (i / 5000) % 2 == 0 ? feed : -feed;
      const auto t0 = Clock::now();
      tracker.update({command, FeedUnit::PerTick}, &out);
      ns[i] = std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
      sink += theta[0];
    }
    // The offline motion: all poses at once, per pose.
    GuidePath path;
    Motion motion;
    const int repeats = std::max(1L, ticks / 2000);
    const auto m0 = Clock::now();
    for (int r = 0; r < repeats; ++r) {
      compute_motion(tracker.path(), arm, 0.001, &motion);
      sink += motion.theta[0];
    }
    const double per_pose = std::chrono::duration<double, std::nano>(Clock::now() - m0).count() /
                            (static_cast<double>(repeats) * motion.num_steps);
    const double p50 = percentile(ns, 0.5);
    std::printf("%6d %8.2f %10zu | %8.0f ns %8.0f ns %8.0f ns | %11.0f ns | %6.2f\n", c.links, c.max_spacing,
                tracker.path().points.size(), p50, percentile(ns, 0.99), percentile(ns, 1.0), per_pose, p50 / per_pose);
    if (sink == 12345.678) std::printf(" ");
  }
  std::printf("ratio = tick p50 / compute_motion per pose (same work, one pose; < 1: the tick is cheaper).\n"
              "max includes preemption by the OS: on a controller run it under a real-time scheduler.\n");
  return 0;
}
