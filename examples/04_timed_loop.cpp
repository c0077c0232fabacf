// 04: the executable motion. The plan's follow-the-leader poses become continuous joint commands
// (unwrapped rolls, straight modules pre-positioned), the fastest timing that respects the
// modules' rate and acceleration limits is computed once, and a 1 kHz controller loop follows
// it with a TimedTracker: no allocation, no exception on the tick path.
#include <snakeplan/snakeplan.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace snakeplan;

int main() {
  const Manipulator arm{12, 9.0, 4.0, deg_to_rad(30.0), 0.0};
  const BezierChain plan{{BezierCurve{{Vec3(0, 0, 0), Vec3(0, 0, 20), Vec3(20, 10, 25), Vec3(40, 25, 20),
                                       Vec3(50, 30, 0)}}}};
  // Setup (may allocate): poses, continuous commands, time-optimal timing, tracker.
  GuidePath path;
  Motion motion;
  JointTrajectory commands;
  TimedMotion timed;
  MotionLimits limits;  // documented defaults: 2 cm/s feed, 20 deg/s bend, 45 deg/s roll, ...
  if (Outcome ok = compute_motion(plan, arm, GuideOptions{}, 1.0, &path, &motion); !ok.ok()) return 1;
  if (Outcome ok = compute_joint_trajectory(motion, path, arm, JointTrajectoryOptions{}, &commands); !ok.ok()) return 1;
  if (Outcome ok = time_optimal_timing(commands, limits, &timed); !ok.ok()) {
    std::fprintf(stderr, "timing: %s\n", ok.message.c_str());
    return 1;
  }
  std::printf("%d steps, fastest motion under the limits: %.2f s\n", timed.num_steps(), timed.total_time());

  const double period = 0.001;  // 1 kHz
  TimedTracker tracker;
  if (Outcome ok = tracker.load(timed, period); !ok.ok()) return 1;
  std::vector<Vec3> joints(arm.num_links + 1);
  std::vector<double> roll(arm.num_links), bend(arm.num_links), roll_rate(arm.num_links);
  TimedTrackerOutput out;
  out.joints = joints.data();
  out.first = roll.data();
  out.second = bend.data();
  out.first_rate = roll_rate.data();

  Status status = Status::Ok;
  double fastest_roll = 0.0;
  while (status == Status::Ok) {
    status = tracker.update(&out);  // the tick path
    for (double r : roll_rate) fastest_roll = std::max(fastest_roll, std::abs(r));
    if (out.tick % 5000 == 0 || status != Status::Ok)
      std::printf("t = %6.3f s  s = %6.2f cm  s-dot = %4.2f cm/s  tip (%6.2f, %6.2f, %6.2f)  [%s]\n", out.time,
                  out.base_s, out.base_rate, joints.back().x(), joints.back().y(), joints.back().z(),
                  status_name(status));
  }
  std::printf("fastest roll %.2f deg/s (limit %.0f deg/s)\n", rad_to_deg(fastest_roll), rad_to_deg(limits.roll_rate));
  return status == Status::Finished && fastest_roll <= limits.roll_rate * (1 + 1e-9) ? 0 : 1;
}
