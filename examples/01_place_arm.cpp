// 01: follow-the-leader placement. A 4th-order Bezier path from the entrance hole to a point
// in the paper's tank; the 12-link arm is placed with its tip at several points of the path and
// its joint commands are computed, then checked by forward kinematics.
#include <snakeplan/snakeplan.hpp>

#include <algorithm>
#include <cstdio>
#include <vector>

using namespace snakeplan;

int main() {
  const Manipulator arm{12, 9.0, 4.0, deg_to_rad(30.0), 0.0};  // paper, Table 1
  const BezierChain chain{{BezierCurve{{Vec3(0, 0, 0), Vec3(0, 0, 20), Vec3(20, 10, 25), Vec3(40, 25, 20),
                                        Vec3(50, 30, 0)}}}};
  GuidePath path;
  if (Outcome ok = build_guide_path(chain, arm, GuideOptions{}, &path); !ok.ok()) {
    std::fprintf(stderr, "guide path: %s\n", ok.message.c_str());
    return 1;
  }
  std::printf("guide path: %zu points, curve length %.3f cm, %d time steps\n", path.points.size(),
              path.total_length() - path.entrance_arc(), path.num_steps());

  std::vector<Vec3> joints(arm.num_links + 1), rebuilt(arm.num_links + 1);
  std::vector<double> arcs(arm.num_links + 1), theta(arm.num_links), roll(arm.num_links);
  for (int step : {0, 20, 40, path.num_steps() - 1}) {
    if (place_arm(path, locate_point(path, path.stops[step]), arm.num_links, arm.link_length, joints.data(),
                  arcs.data()) != Status::Ok) {
      std::fprintf(stderr, "step %d: the path behind the tip is too short\n", step);
      return 1;
    }
    compute_joint_angles(joints.data(), arm.num_links, path.rail_direction, theta.data(), roll.data(), nullptr);
    const double s = arcs[0] - path.rest_base_arc;
    const Vec3 base_rest = path.points[0] + path.rest_base_arc * path.rail_direction;
    forward_kinematics(s, theta.data(), roll.data(), arm.num_links, arm.link_length, base_rest, path.rail_direction,
                       rebuilt.data());
    double max_theta = 0, fk_error = 0;
    for (int i = 0; i < arm.num_links; ++i) max_theta = std::max(max_theta, theta[i]);
    for (int j = 0; j <= arm.num_links; ++j) fk_error = std::max(fk_error, (rebuilt[j] - joints[j]).norm());
    const Vec3& tip = joints[arm.num_links];
    std::printf("step %2d: tip (%6.2f, %6.2f, %6.2f)  base rise s = %6.2f cm  max theta = %5.2f deg  "
                "FK round trip error = %.1e cm\n",
                step, tip.x(), tip.y(), tip.z(), s, rad_to_deg(max_theta), fk_error);
    if (fk_error > 1e-9) return 1;
  }
  return 0;
}
