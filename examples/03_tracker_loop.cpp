// 03: a controller loop. The tracker is set up once (all memory reserved), then every 1 ms tick
// advances the tip along the plan at the commanded speed and returns the joint commands. The
// tick path allocates nothing and throws nothing; it reports a Status instead.
#include <snakeplan/tracker.hpp>

#include <algorithm>
#include <cstdio>
#include <vector>

using namespace snakeplan;

int main() {
  const Manipulator arm{12, 9.0, 4.0, deg_to_rad(30.0), 0.0};
  const BezierChain plan{{BezierCurve{{Vec3(0, 0, 0), Vec3(0, 0, 20), Vec3(20, 10, 25), Vec3(40, 25, 20),
                                       Vec3(50, 30, 0)}}}};
  const double period = 0.001;  // 1 kHz controller

  // Setup (may allocate): capacity, then the plan.
  Tracker tracker(TrackerCapacity{64, 4096});
  if (Outcome ok = tracker.load(plan, arm, GuideOptions{}, period); !ok.ok()) {
    std::fprintf(stderr, "load: %s (%s)\n", ok.message.c_str(), status_name(ok.status));
    return 1;
  }
  // Caller-owned outputs (static arrays on a controller).
  std::vector<Vec3> joints(arm.num_links + 1);
  std::vector<double> theta(arm.num_links), roll(arm.num_links);
  TrackerOutput out;
  out.joints = joints.data();
  out.theta = theta.data();
  out.phi_relative = roll.data();

  std::printf("plan: %.2f cm of path; feeding at up to 10 cm/s\n", tracker.total_travel());
  Status status = Status::Ok;
  double max_theta = 0.0;
  for (long tick = 1; status == Status::Ok; ++tick) {
    const double speed = std::min(10.0, 10.0 * tick * period);  // ramp up over the first second
    status = tracker.update({speed, FeedUnit::PerSecond}, &out);
    for (double t : theta) max_theta = std::max(max_theta, t);
    if (tick % 2000 == 0 || status != Status::Ok)
      std::printf("t = %6.3f s  travelled %6.2f cm  s = %6.2f cm  s-dot = %5.2f cm/s  theta_0 = %5.2f deg  [%s]\n",
                  tick * period, out.travelled, out.base_s, out.base_speed, rad_to_deg(theta[0]), status_name(status));
  }
  std::printf("%lld ticks, largest bend %.2f deg\n", out.tick, rad_to_deg(max_theta));
  return status == Status::Finished ? 0 : 1;
}
