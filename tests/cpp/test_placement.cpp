#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "random_paths.hpp"
#include "snakeplan/joint_commands.hpp"
#include "snakeplan/motion.hpp"
#include "snakeplan/placement.hpp"

using namespace snakeplan;

namespace {

// Nearest point behind arc position s_next at distance l, by a fine backward scan of the
// polyline plus bisection: independent of the engine's quadratic.
double brute_force_previous_arc(const GuidePath& path, double s_next, double l) {
  const Vec3 next = point_at_arc(path, s_next);
  const double step = 1e-3;
  for (double s = s_next - step; s > -step; s -= step) {
    const double lo_s = std::max(s, 0.0);
    if ((point_at_arc(path, lo_s) - next).norm() >= l) {
      double lo = lo_s, hi = std::min(lo_s + step, s_next);  // distance >= l at lo, < l at hi
      for (int i = 0; i < 80; ++i) {
        const double mid = 0.5 * (lo + hi);
        ((point_at_arc(path, mid) - next).norm() >= l ? lo : hi) = mid;
      }
      return 0.5 * (lo + hi);
    }
  }
  return -1;
}

}  // namespace

TEST(Placement, JointsOnThePathAtExactLinkLengthOnRandomPaths) {
  std::mt19937_64 rng(2024);
  Manipulator arm;
  for (int trial = 0; trial < 60; ++trial) {
    const BezierCurve curve = test_support::random_tank_curve(rng);
    GuidePath path;
    Motion motion;
    ASSERT_TRUE(compute_motion(BezierChain{{curve}}, arm, GuideOptions{}, 1.0, &path, &motion).ok()) << test_support::describe(curve);
    for (int k = 0; k < motion.num_steps; ++k) {
      for (int j = 0; j <= arm.num_links; ++j)
        ASSERT_LT(test_support::distance_to_polyline(path.points, motion.joint(k, j)), 1e-9)
            << test_support::describe(curve) << " step " << k << " joint " << j;
      for (int j = 0; j < arm.num_links; ++j)
        ASSERT_NEAR((motion.joint(k, j + 1) - motion.joint(k, j)).norm(), arm.link_length, 1e-9)
            << test_support::describe(curve) << " step " << k << " link " << j;
      EXPECT_LT((motion.joint(k, arm.num_links) - path.points[path.stops[k]]).norm(), 1e-12);
    }
  }
}

TEST(Placement, EachJointIsTheNearestSolutionBehindAlongThePath) {
  std::mt19937_64 rng(99);
  Manipulator arm;
  for (int trial = 0; trial < 8; ++trial) {
    const BezierCurve curve = test_support::random_tank_curve(rng);
    GuidePath path;
    ASSERT_TRUE(build_guide_path(BezierChain{{curve}}, arm, GuideOptions{}, &path).ok());
    std::vector<Vec3> joints(arm.num_links + 1);
    std::vector<double> arcs(arm.num_links + 1);
    for (int k = 0; k < path.num_steps(); k += 12) {
      ASSERT_EQ(place_arm(path, locate_point(path, path.stops[k]), arm.num_links, arm.link_length, joints.data(), arcs.data()), Status::Ok);
      for (int j = arm.num_links - 1; j >= 0; --j)
        EXPECT_NEAR(arcs[j], brute_force_previous_arc(path, arcs[j + 1], arm.link_length), 1e-6)
            << test_support::describe(curve) << " step " << k << " joint " << j;
    }
  }
}

TEST(Placement, StraightVerticalPathGivesZeroBendEverywhere) {
  const BezierCurve up{{Vec3(0, 0, 0), Vec3(0, 0, 7), Vec3(0, 0, 14), Vec3(0, 0, 21), Vec3(0, 0, 28)}};
  GuidePath path;
  Motion motion;
  ASSERT_TRUE(compute_motion(BezierChain{{up}}, Manipulator{}, GuideOptions{}, 0.5, &path, &motion).ok());
  for (double theta : motion.theta) EXPECT_LT(std::abs(theta), 1e-12);
  // The base rises exactly as much as the tip: s_k = tip height, speed = ds / period.
  for (int k = 0; k < motion.num_steps; ++k) {
    EXPECT_NEAR(motion.base_s[k], motion.joint(k, 12).z(), 1e-9);
    if (k > 0) EXPECT_NEAR(motion.base_speed[k], (motion.base_s[k] - motion.base_s[k - 1]) / 0.5, 1e-12);
  }
  EXPECT_NEAR(motion.base_s.back(), 28.0, 1e-9);
}

TEST(Placement, CircularArcGivesTheConstantChordAngle) {
  const double radius = 30.0, l = 5.0, expected = 2 * std::asin(l / (2 * radius));
  const int n = 8;
  // Densely sampled circle in the xz plane, preceded by a straight lead-in tangent to it.
  Points polyline;
  for (int i = 0; i <= 50; ++i) polyline.emplace_back(radius, 0, -60.0 + 60.0 * i / 50);
  const int samples = 20000;
  for (int i = 1; i <= samples; ++i) {
    const double a = kPi * i / samples;  // half circle
    polyline.emplace_back(radius * std::cos(a), 0, radius * std::sin(a));
  }
  GuidePath path;
  ASSERT_TRUE(guide_path_from_polyline(polyline, &path).ok());
  std::vector<Vec3> joints(n + 1);
  std::vector<double> theta(n);
  const PathLocation tip = locate_point(path, static_cast<int>(polyline.size()) - 1);
  ASSERT_EQ(place_arm(path, tip, n, l, joints.data()), Status::Ok);
  compute_joint_angles(joints.data(), n, Vec3(0, 0, 1), theta.data(), nullptr, nullptr);
  for (int i = 1; i < n; ++i) EXPECT_NEAR(theta[i], expected, 1e-6) << "joint " << i;
  // With polygon vertices exactly one link apart, joints fall on vertices: exact to 1e-9.
  Points chords;
  const double step = expected;
  for (int i = 0; i <= 20; ++i) chords.emplace_back(radius * std::cos(step * i), radius * std::sin(step * i), 0);
  ASSERT_TRUE(guide_path_from_polyline(chords, &path).ok());
  ASSERT_EQ(place_arm(path, locate_point(path, 20), n, l, joints.data()), Status::Ok);
  compute_joint_angles(joints.data(), n, Vec3(0, 0, 1), theta.data(), nullptr, nullptr);
  for (int i = 1; i < n; ++i) EXPECT_NEAR(theta[i], expected, 1e-9) << "joint " << i;
}

TEST(Placement, PathShorterThanTheArmIsAnError) {
  GuidePath path;
  ASSERT_TRUE(guide_path_from_polyline({Vec3(0, 0, 0), Vec3(0, 0, 10), Vec3(5, 0, 15)}, &path).ok());
  std::vector<Vec3> joints(13);
  EXPECT_EQ(place_arm(path, locate_point(path, 2), 12, 9.0, joints.data()), Status::ErrorPathTooShort);
  EXPECT_EQ(place_arm(path, locate_point(path, 2), 1, 9.0, joints.data()), Status::Ok);
}

TEST(Placement, TipBetweenStopsStaysOnThePath) {
  std::mt19937_64 rng(5);
  Manipulator arm;
  const BezierCurve curve = test_support::random_tank_curve(rng);
  GuidePath path;
  ASSERT_TRUE(build_guide_path(BezierChain{{curve}}, arm, GuideOptions{}, &path).ok());
  std::vector<Vec3> joints(arm.num_links + 1);
  for (double s = path.entrance_arc(); s <= path.total_length(); s += 0.37) {
    ASSERT_EQ(place_arm(path, locate_arc(path, s), arm.num_links, arm.link_length, joints.data()), Status::Ok);
    EXPECT_LT((joints.back() - point_at_arc(path, s)).norm(), 1e-9);
    for (int j = 0; j < arm.num_links; ++j) EXPECT_NEAR((joints[j + 1] - joints[j]).norm(), arm.link_length, 1e-9);
  }
}
