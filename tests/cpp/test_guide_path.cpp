#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "random_paths.hpp"
#include "snakeplan/guide_path.hpp"

using namespace snakeplan;

namespace {
const BezierCurve kArch{{Vec3(0, 0, 0), Vec3(0, 0, 25), Vec3(20, 15, 35), Vec3(45, 28, 25), Vec3(50, 30, 0)}};
}

TEST(GuidePath, RailBelowTheEntranceThenTheSampledCurve) {
  Manipulator arm;  // 12 x 9
  GuideOptions options;
  GuidePath path;
  ASSERT_TRUE(build_guide_path(BezierChain{{kArch}}, arm, options, &path).ok());
  ASSERT_EQ(path.num_steps(), 61);
  EXPECT_EQ(path.entrance_index, 1);
  EXPECT_LT((path.points[0] - Vec3(0, 0, -(12 * 9 + 9))).norm(), 1e-12);
  EXPECT_LT((path.points[path.entrance_index]).norm(), 1e-15);
  EXPECT_NEAR(path.rest_base_arc, 9.0, 1e-12);
  const Points samples = sample_curve(kArch, 60, Sampling::UniformT);
  for (int k = 0; k <= 60; ++k) EXPECT_LT((path.points[path.stops[k]] - samples[k]).norm(), 1e-12) << k;
  for (size_t i = 1; i < path.points.size(); ++i)
    EXPECT_NEAR(path.arc[i] - path.arc[i - 1], (path.points[i] - path.points[i - 1]).norm(), 1e-12);
}

TEST(GuidePath, MaxSpacingRefinesBetweenStopsWithoutMovingThem) {
  Manipulator arm;
  GuideOptions coarse, fine;
  fine.max_spacing = 0.25;
  GuidePath a, b;
  ASSERT_TRUE(build_guide_path(BezierChain{{kArch}}, arm, coarse, &a).ok());
  ASSERT_TRUE(build_guide_path(BezierChain{{kArch}}, arm, fine, &b).ok());
  EXPECT_GT(max_curve_spacing(a), 0.25);
  EXPECT_LE(max_curve_spacing(b), 0.25);
  ASSERT_EQ(a.num_steps(), b.num_steps());
  for (int k = 0; k < a.num_steps(); ++k) EXPECT_LT((a.points[a.stops[k]] - b.points[b.stops[k]]).norm(), 1e-12);
  // The refined points lie on the curve: each is within the sagitta bound of the coarse chords.
  for (const Vec3& p : b.points) EXPECT_LT(test_support::distance_to_polyline(a.points, p), 0.5);
}

TEST(GuidePath, ChainStopsPerSegmentMeetAtTheJunction) {
  const BezierCurve first{{Vec3(0, 0, 0), Vec3(0, 0, 10), Vec3(10, 10, 20), Vec3(15, 10, 18), Vec3(20, 15, 15)}};
  const Vec3 p3 = first.control_points[3], p4 = first.control_points[4];
  const BezierCurve second{{p4, 2 * p4 - p3, Vec3(40, 40, 20), Vec3(48, 40, 10), Vec3(50, 40, 0)}};
  GuideOptions options;
  options.portions_per_segment = 30;
  GuidePath path;
  ASSERT_TRUE(build_guide_path(BezierChain{{first, second}}, Manipulator{}, options, &path).ok());
  ASSERT_EQ(path.num_steps(), 61);
  EXPECT_LT((path.points[path.stops[30]] - p4).norm(), 1e-12);
  EXPECT_LT((path.points[path.stops[60]] - Vec3(50, 40, 0)).norm(), 1e-12);
}

TEST(GuidePath, BadInputIsAnErrorNamingTheProblem) {
  GuidePath path;
  const BezierCurve dot{{Vec3(1, 1, 0), Vec3(1, 1, 0), Vec3(1, 1, 0)}};
  EXPECT_EQ(build_guide_path(BezierChain{{dot}}, Manipulator{}, GuideOptions{}, &path).status, Status::ErrorDegeneratePath);
  GuideOptions zero;
  zero.portions_per_segment = 0;
  const Outcome portions = build_guide_path(BezierChain{{kArch}}, Manipulator{}, zero, &path);
  EXPECT_EQ(portions.status, Status::ErrorInvalidPortions);
  EXPECT_NE(portions.message.find("portions_per_segment"), std::string::npos);
  Manipulator bad;
  bad.link_length = -1;
  EXPECT_EQ(build_guide_path(BezierChain{{kArch}}, bad, GuideOptions{}, &path).status, Status::ErrorInvalidLinkLength);
  EXPECT_EQ(guide_path_from_polyline({Vec3(0, 0, 0)}, &path).status, Status::ErrorTooFewControlPoints);
}

TEST(GuidePath, SamplesAreBezierPointsOneByOneBitForBit) {
  // build_guide_path samples each curve in blocks (bezier_uniform_points, chord_lengths): the
  // same points, arcs and stops as the rail and bezier_point one at a time, on chains of random
  // curves (orders 1 to 9) and portions (1 to 90: blocks of 64 and a part).
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> coordinate(-40.0, 40.0);
  GuidePath path;  // rebuilt in place trial after trial, as the evaluator does
  for (int trial = 0; trial < 60; ++trial) {
    Manipulator arm;
    BezierChain chain;
    Vec3 start(0, 0, 0);
    for (int s = 0; s <= trial % 3; ++s) {
      Points points{start};
      for (int i = 0; i < 1 + trial % 9; ++i) points.push_back(Vec3(coordinate(rng), coordinate(rng), 5.0 + std::abs(coordinate(rng))));
      chain.segments.push_back(BezierCurve{points});
      start = points.back();
    }
    GuideOptions options;
    options.portions_per_segment = 1 + trial * 7 % 90;
    if (trial % 5 == 4) {  // the path left by the refining build (other sizes) is rebuilt as well
      GuideOptions refined = options;
      refined.max_spacing = 0.5;
      ASSERT_TRUE(build_guide_path(chain, arm, refined, &path).ok());
    }
    ASSERT_TRUE(build_guide_path(chain, arm, options, &path).ok());
    const Vec3 entrance = chain.segments.front().control_points.front();
    Points expected{entrance - (arm.arm_length() + arm.link_length) * options.rail_direction.normalized(), entrance};
    for (const BezierCurve& curve : chain.segments)
      for (int k = 0; k < options.portions_per_segment; ++k)
        expected.push_back(k + 1 == options.portions_per_segment
                               ? curve.control_points.back()
                               : bezier_point(curve, static_cast<double>(k + 1) / options.portions_per_segment));
    ASSERT_EQ(path.points.size(), expected.size());
    double arc = 0.0;
    for (size_t i = 0; i < expected.size(); ++i) {
      if (i > 0) arc += (expected[i] - expected[i - 1]).norm();
      EXPECT_EQ(std::memcmp(path.points[i].data(), expected[i].data(), sizeof(Vec3)), 0) << "trial " << trial << " point " << i;
      EXPECT_EQ(path.arc[i], arc) << "trial " << trial << " point " << i;
    }
    ASSERT_EQ(path.stops.size(), expected.size() - 1);
    for (size_t k = 0; k < path.stops.size(); ++k) EXPECT_EQ(path.stops[k], static_cast<int>(k + 1));
  }
}
