#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "../../cpp/src/placement_motion_kernels.hpp"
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

namespace {

// place_motion against place_arm pose by pose: the same joints and arcs bit for bit, the same
// first failing pose; with each kernel (the scalar one and, where the CPU has it, AVX2) and the
// automatic choice place_motion makes.
void expect_motion_matches_per_pose(const GuidePath& path, const std::vector<PathLocation>& tips, int n, double l,
                                    const std::string& what) {
  const size_t stride = static_cast<size_t>(n) + 1;
  Points expected(tips.size() * stride);
  std::vector<double> expected_arcs(expected.size());
  int expected_failure = -1;
  for (size_t p = 0; p < tips.size() && expected_failure < 0; ++p)
    if (place_arm(path, tips[p], n, l, &expected[p * stride], &expected_arcs[p * stride]) != Status::Ok)
      expected_failure = static_cast<int>(p);
  using detail::PlacementKernel;
  for (const PlacementKernel kernel : {PlacementKernel::Automatic, PlacementKernel::Scalar, PlacementKernel::Avx2}) {
    if (kernel == PlacementKernel::Avx2 && !detail::avx2_placement_available()) continue;
    const std::string with = what + (kernel == PlacementKernel::Scalar ? " [scalar]" : kernel == PlacementKernel::Avx2 ? " [avx2]" : "");
    Points joints(expected.size(), Vec3::Constant(-7.0));
    std::vector<double> arcs(joints.size(), -7.0);
    std::vector<int> segments(joints.size(), -7);
    int failed = -1;
    const Status placed = detail::place_motion_with(kernel, path, tips.data(), static_cast<int>(tips.size()), n, l,
                                                    joints.data(), arcs.data(), segments.data(), &failed);
    ASSERT_EQ(placed == Status::Ok, expected_failure < 0) << with;
    ASSERT_EQ(failed, expected_failure) << with;
    const size_t compared = (expected_failure < 0 ? tips.size() : static_cast<size_t>(expected_failure)) * stride;
    for (size_t k = 0; k < compared; ++k) {
      // Exact, bit for bit (memcmp also tells -0 from +0).
      ASSERT_EQ(std::memcmp(joints[k].data(), expected[k].data(), sizeof(Vec3)), 0) << with << " value " << k;
      ASSERT_EQ(std::memcmp(&arcs[k], &expected_arcs[k], sizeof(double)), 0) << with << " value " << k;
      const PathLocation at{segments[k], 0.0};
      ASSERT_LE(path.arc[at.segment], arcs[k]) << with;
      ASSERT_GE(path.arc[at.segment + 1], arcs[k]) << with;
    }
  }
}

// A zig-zag with hairpins (the arm folds back on itself), repeated points (zero-length segments)
// and random steps: placement is not monotone along such paths.
Points random_rough_polyline(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> step(-6.0, 6.0), unit(0.0, 1.0);
  Points out{Vec3(0, 0, -120), Vec3(0, 0, 0)};
  for (int i = 0; i < 80; ++i) {
    const double kind = unit(rng);
    if (kind < 0.1) out.push_back(out.back());                              // zero-length segment
    else if (kind < 0.2 && out.size() > 3) out.push_back(out[out.size() - 3]);  // hairpin
    else out.push_back(out.back() + Vec3(step(rng), step(rng), step(rng)));
  }
  return out;
}

}  // namespace

TEST(Placement, LocateStopsIsLocatePointOfEachStop) {
  // Stops of every kind locate_point distinguishes (0, negative, positive), counts around the
  // four lanes and offsets: the batch (AVX2 where available) against locate_point one at a time.
  std::mt19937_64 rng(1234);
  std::uniform_int_distribution<int> index(-3, 500);
  for (int trial = 0; trial < 200; ++trial) {
    GuidePath path;
    for (int k = 0; k < 40; ++k) path.stops.push_back(k % 9 == 0 ? 0 : index(rng));
    const int first = trial % 7, count = trial % 33;
    std::vector<PathLocation> got(count, PathLocation{-7, 7.0});
    locate_stops(path, first, count, got.data());
    for (int q = 0; q < count; ++q) {
      const PathLocation expected = locate_point(path, path.stops[first + q]);
      EXPECT_EQ(got[q].segment, expected.segment) << "trial " << trial << " stop " << first + q;
      EXPECT_EQ(std::memcmp(&got[q].fraction, &expected.fraction, sizeof(double)), 0) << "trial " << trial << " stop " << first + q;
    }
  }
}

TEST(Placement, WholeMotionPlacementIsBitIdenticalToPerPosePlacement) {
  std::mt19937_64 rng(314);
  for (int trial = 0; trial < 40; ++trial) {
    Manipulator arm;
    arm.num_links = std::uniform_int_distribution<int>(1, 30)(rng);
    arm.link_length = std::uniform_real_distribution<double>(0.5, 12.0)(rng);
    GuidePath path;
    std::string what;
    if (trial % 2 == 0) {
      const BezierCurve curve = test_support::random_tank_curve(rng);
      ASSERT_TRUE(build_guide_path(BezierChain{{curve}}, arm, GuideOptions{}, &path).ok());
      what = test_support::describe(curve);
    } else {
      ASSERT_TRUE(guide_path_from_polyline(random_rough_polyline(rng), &path).ok());
      what = "rough polyline, trial " + std::to_string(trial);
    }
    const int n = arm.num_links;
    // The stops in order (the evaluator's motion), dense tips between them, random tips.
    std::vector<PathLocation> stops, dense, shuffled;
    for (int k = 0; k < path.num_steps(); ++k) stops.push_back(locate_point(path, path.stops[k]));
    for (double s = path.entrance_arc(); s <= path.total_length(); s += 0.173) dense.push_back(locate_arc(path, s));
    std::uniform_real_distribution<double> anywhere(0.0, path.total_length());
    for (int k = 0; k < 50; ++k) shuffled.push_back(locate_arc(path, anywhere(rng)));
    expect_motion_matches_per_pose(path, stops, n, arm.link_length, what + " (stops)");
    expect_motion_matches_per_pose(path, dense, n, arm.link_length, what + " (dense)");
    expect_motion_matches_per_pose(path, shuffled, n, arm.link_length, what + " (random order)");
  }
}
