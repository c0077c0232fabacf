// The planner's affine decision map: the single-target layout, tangent entry, a two-segment C1
// chain, least-squares fitting, and input errors.
#include <gtest/gtest.h>

#include <algorithm>

#include "chain_maps.hpp"

#include "snakeplan/affine_map.hpp"

namespace snakeplan {
namespace {

const Vec3 kBoxMin(-60, -40, 0), kBoxMax(60, 40, 30);

TEST(AffineMap, SingleTargetFixesTheEndsAndFreesTheInterior) {
  AffineMap map;
  ASSERT_TRUE(single_target_map(Vec3::Zero(), Vec3(50, 30, 0), kBoxMin, kBoxMax, 4, false, Vec3::UnitZ(), &map).ok());
  ASSERT_TRUE(validate(map).ok());
  EXPECT_EQ(map.dimension(), 9);
  EXPECT_EQ(map.num_points(), 5);
  const std::vector<double> x = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  BezierChain chain;
  apply(map, x.data(), &chain);
  ASSERT_EQ(chain.segments.size(), 1u);
  const Points& p = chain.segments[0].control_points;
  ASSERT_EQ(p.size(), 5u);
  EXPECT_EQ(p[0], Vec3(0, 0, 0));
  EXPECT_EQ(p[1], Vec3(1, 2, 3));
  EXPECT_EQ(p[2], Vec3(4, 5, 6));
  EXPECT_EQ(p[3], Vec3(7, 8, 9));
  EXPECT_EQ(p[4], Vec3(50, 30, 0));
  for (int j = 0; j < 9; ++j) {
    EXPECT_EQ(map.lower[j], kBoxMin[j % 3]);
    EXPECT_EQ(map.upper[j], kBoxMax[j % 3]);
  }
  // Round trip: fitting the chain gives x back.
  EXPECT_EQ(fit_decision_vector(map, chain), x);
}

TEST(AffineMap, TangentEntryPutsP1OnTheRail) {
  AffineMap map;
  ASSERT_TRUE(single_target_map(Vec3::Zero(), Vec3(50, 30, 0), kBoxMin, kBoxMax, 4, true, Vec3::UnitZ(), &map).ok());
  EXPECT_EQ(map.dimension(), 7);
  EXPECT_EQ(map.lower[0], 0.0);
  EXPECT_EQ(map.upper[0], 30.0);
  const std::vector<double> x = {12.5, 4, 5, 6, 7, 8, 9};
  BezierChain chain;
  apply(map, x.data(), &chain);
  const Points& p = chain.segments[0].control_points;
  EXPECT_EQ(p[1], Vec3(0, 0, 12.5));
  EXPECT_EQ(p[2], Vec3(4, 5, 6));
  // The path leaves the entrance along the rail: B'(0) is parallel to z.
  const Vec3 d0 = bezier_derivative(chain.segments[0], 0.0);
  EXPECT_NEAR(d0.normalized().dot(Vec3::UnitZ()), 1.0, 1e-15);
}

// Two 4th-order segments, C1 at the junction (Eq. 16): P2,1 = 2 P1,4 - P1,3.
AffineMap two_segment_c1(const Vec3& t1, const Vec3& t2) {
  return test_support::two_segment_c1(Vec3::Zero(), t1, t2, kBoxMin, kBoxMax);
}

TEST(AffineMap, TwoSegmentC1ChainIsContinuousAndSmooth) {
  const Vec3 t1(20, 15, 15), t2(50, 40, 0);
  const AffineMap map = two_segment_c1(t1, t2);
  ASSERT_TRUE(validate(map).ok());
  std::vector<double> x(15);
  for (int j = 0; j < 15; ++j) x[j] = 0.5 * j - 3.0;
  BezierChain chain;
  apply(map, x.data(), &chain);
  ASSERT_TRUE(validate(chain).ok());
  EXPECT_EQ(chain.segments[0].control_points.back(), t1);
  EXPECT_EQ(chain.segments[1].control_points.front(), t1);
  const Vec3 d_end = bezier_derivative(chain.segments[0], 1.0), d_start = bezier_derivative(chain.segments[1], 0.0);
  EXPECT_LT((d_end - d_start).norm(), 1e-12);
}

TEST(AffineMap, ChainMapOfTwoTargetsEqualsTheHandBuiltMap) {
  const Vec3 t1(20, 15, 15), t2(50, 40, 0);
  ChainSpec spec;
  spec.targets = {t1, t2};
  spec.lower = kBoxMin;
  spec.upper = kBoxMax;
  AffineMap map;
  ASSERT_TRUE(chain_map(spec, &map).ok());
  const AffineMap expected = two_segment_c1(t1, t2);
  EXPECT_EQ(map.num_segments, 2);
  EXPECT_EQ(map.order, 4);
  EXPECT_EQ(map.A, expected.A);
  EXPECT_EQ(map.b, expected.b);
  EXPECT_EQ(map.lower, expected.lower);
  EXPECT_EQ(map.upper, expected.upper);
  const std::vector<std::string> names = {"P1,1.x", "P1,1.y", "P1,1.z", "P1,2.x", "P1,2.y", "P1,2.z", "P1,3.x", "P1,3.y",
                                          "P1,3.z", "P2,2.x", "P2,2.y", "P2,2.z", "P2,3.x", "P2,3.y", "P2,3.z"};
  EXPECT_EQ(map.variable_names, names);
  EXPECT_TRUE(validate(map).ok());
}

TEST(AffineMap, ChainMapTangentEntryLayoutAndBounds) {
  // Three 3rd-order segments with a tangent entry: h, then P1,2, P2,2, P3,2 (1 + 3 * 3 numbers).
  ChainSpec spec;
  spec.entrance = Vec3(3, -2, 0);
  spec.targets = {Vec3(10, 0, 5), Vec3(20, 5, 10), Vec3(50, 30, 0)};
  spec.order = 3;
  spec.tangent_entry = true;
  spec.rail_direction = Vec3(0, 0, 2);  // normalised by chain_map
  AffineMap map;
  ASSERT_TRUE(chain_map(spec, &map).ok());
  ASSERT_EQ(map.dimension(), 10);
  const std::vector<std::string> names = {"P1,1.h", "P1,2.x", "P1,2.y", "P1,2.z", "P2,2.x",
                                          "P2,2.y", "P2,2.z", "P3,2.x", "P3,2.y", "P3,2.z"};
  EXPECT_EQ(map.variable_names, names);
  EXPECT_EQ(map.lower.front(), 0.0);
  EXPECT_EQ(map.upper.front(), 30.0);  // the box height above the entrance
  for (int j = 1; j < 10; ++j) {
    EXPECT_EQ(map.lower[j], kBoxMin[(j - 1) % 3]);
    EXPECT_EQ(map.upper[j], kBoxMax[(j - 1) % 3]);
  }
  // P1,1 = entrance + h e_z: column 0 holds the rail, b the entrance.
  EXPECT_EQ(map.A.block(3, 0, 3, 1), Vec3(0, 0, 1));
  EXPECT_EQ(map.b.segment(3, 3), spec.entrance);
  // P2,1 = 2 t1 - P1,2 (Eq. 18): -I on P1,2's columns, b = 2 t1.
  EXPECT_EQ(map.A.block(4 * 3 + 3, 1, 3, 3), -Eigen::Matrix3d::Identity());
  EXPECT_EQ(map.b.segment(4 * 3 + 3, 3), 2.0 * spec.targets[0]);
  // P3,1 = 2 t2 - P2,2.
  EXPECT_EQ(map.A.block(8 * 3 + 3, 4, 3, 3), -Eigen::Matrix3d::Identity());
  EXPECT_EQ(map.b.segment(8 * 3 + 3, 3), 2.0 * spec.targets[1]);
  EXPECT_TRUE(validate(map).ok());
}

TEST(AffineMap, ChainMapsPassEveryTargetAndAreC1ForAnyCount) {
  for (int segments = 1; segments <= 6; ++segments)
    for (int order = 2; order <= 7; ++order)
      for (bool tangent : {false, true}) {
        ChainSpec spec;
        spec.order = order;
        spec.tangent_entry = tangent;
        for (int k = 0; k < segments; ++k) spec.targets.emplace_back(10.0 * k - 20.0, 3.0 * k, 5.0 + k);
        AffineMap map;
        ASSERT_TRUE(chain_map(spec, &map).ok());
        ASSERT_TRUE(validate(map).ok());
        const int expected = (tangent ? 1 : 3) + 3 * (order - 2) + 3 * (order - 2) * (segments - 1);
        ASSERT_EQ(map.dimension(), expected) << segments << " " << order;
        EXPECT_EQ(map.variable_names.size(), static_cast<size_t>(expected));
        std::vector<double> x(expected);
        for (int j = 0; j < expected; ++j) x[j] = map.lower[j] + (0.1 + 0.8 * ((j * 7) % 11) / 10.0) * (map.upper[j] - map.lower[j]);
        BezierChain chain;
        apply(map, x.data(), &chain);
        ASSERT_TRUE(validate(chain).ok());
        EXPECT_EQ(chain.segments[0].control_points.front(), spec.entrance);
        for (int k = 0; k < segments; ++k) {
          EXPECT_LT((bezier_point(chain.segments[k], 1.0) - spec.targets[k]).norm(), 1e-9);
          if (k + 1 < segments) {
            const Vec3 out = bezier_derivative(chain.segments[k], 1.0), in = bezier_derivative(chain.segments[k + 1], 0.0);
            EXPECT_LT((out - in).norm(), 1e-9 * (1.0 + out.norm()));
          }
        }
        if (tangent) EXPECT_LT((chain.segments[0].control_points[1] - spec.entrance).head<2>().norm(), 1e-12);
        // x round-trips through the control points.
        const std::vector<double> back = fit_decision_vector(map, chain);
        for (int j = 0; j < expected; ++j) EXPECT_NEAR(back[j], x[j], 1e-8 * (1.0 + std::abs(x[j])));
      }
}

TEST(AffineMap, ViaPointsAddC1SegmentsThatStillPassEveryTargetExactly) {
  // Issue 12: target k reached by via_points[k] + 1 segments; the via points are free.
  for (int order = 2; order <= 6; ++order)
    for (bool tangent : {false, true}) {
      ChainSpec spec;
      spec.order = order;
      spec.tangent_entry = tangent;
      spec.targets = {Vec3(0, 0, 15), Vec3(-40, 30, 0), Vec3(20, -10, 8)};
      spec.via_points = {2, 0, 1};
      AffineMap map;
      ASSERT_TRUE(chain_map(spec, &map).ok());
      ASSERT_TRUE(validate(map).ok());
      ASSERT_EQ(map.num_segments, 6);
      EXPECT_EQ(map.target_segments, (std::vector<int>{2, 3, 5}));
      // Per segment its inner points (the first after a junction fixed by C1) plus 3 per via end.
      const int expected = (tangent ? 1 : 3) + 3 * (order - 2) + 3 * (order - 2) * 5 + 3 * 3;
      ASSERT_EQ(map.dimension(), expected) << order;
      EXPECT_EQ(std::count(map.variable_names.begin(), map.variable_names.end(), "V1,2.z"), 1);
      EXPECT_EQ(std::count(map.variable_names.begin(), map.variable_names.end(), "V3,1.x"), 1);
      for (int trial = 0; trial < 3; ++trial) {
        std::vector<double> x(expected);
        for (int j = 0; j < expected; ++j)
          x[j] = map.lower[j] + (0.05 + 0.9 * (((j + 3 * trial) * 7) % 13) / 12.0) * (map.upper[j] - map.lower[j]);
        BezierChain chain;
        apply(map, x.data(), &chain);
        ASSERT_TRUE(validate(chain).ok());
        EXPECT_EQ(chain.segments[0].control_points.front(), spec.entrance);
        for (int k = 0; k < 3; ++k)  // exactly at every target
          EXPECT_LT((bezier_point(chain.segments[map.target_segments[k]], 1.0) - spec.targets[k]).norm(), 1e-12);
        for (int s = 0; s + 1 < map.num_segments; ++s) {
          // Continuity and C1 checked by finite differences of the curves themselves.
          const BezierCurve &a = chain.segments[s], &b = chain.segments[s + 1];
          EXPECT_LT((bezier_point(a, 1.0) - bezier_point(b, 0.0)).norm(), 1e-12);
          const double h = 1e-6;
          const Vec3 out = (bezier_point(a, 1.0) - bezier_point(a, 1.0 - h)) / h;
          const Vec3 in = (bezier_point(b, h) - bezier_point(b, 0.0)) / h;
          EXPECT_LT((out - in).norm(), 1e-3 * (1.0 + out.norm())) << "junction " << s << " order " << order;
        }
        const std::vector<double> back = fit_decision_vector(map, chain);  // x round-trips
        for (int j = 0; j < expected; ++j) EXPECT_NEAR(back[j], x[j], 1e-8 * (1.0 + std::abs(x[j])));
      }
    }
  ChainSpec bad;
  bad.targets = {Vec3(1, 2, 3)};
  AffineMap out;
  bad.via_points = {1, 1};
  EXPECT_EQ(chain_map(bad, &out).status, Status::ErrorDimensionMismatch);
  bad.via_points = {kMaxViaPoints + 1};
  EXPECT_EQ(chain_map(bad, &out).status, Status::ErrorInvalidParameter);
  bad.via_points = {0};  // no via points: the plain chain, with no target_segments
  ASSERT_TRUE(chain_map(bad, &out).ok());
  EXPECT_TRUE(out.target_segments.empty());
  EXPECT_EQ(target_segments(out), (std::vector<int>{0}));
}

TEST(AffineMap, ChainMapRejectsBadSpecs) {
  ChainSpec spec;
  AffineMap out;
  EXPECT_EQ(chain_map(spec, &out).status, Status::ErrorInvalidParameter);  // no target
  spec.targets = {Vec3(50, 30, 0), Vec3(1, 2, std::nan(""))};
  EXPECT_EQ(chain_map(spec, &out).status, Status::ErrorNonFinite);
  spec.targets.pop_back();
  spec.order = 1;
  EXPECT_EQ(chain_map(spec, &out).status, Status::ErrorInvalidParameter);
  EXPECT_EQ(out.A.size(), 0);  // untouched on error
}

TEST(AffineMap, BadMapsNameTheProblem) {
  AffineMap good;
  ASSERT_TRUE(single_target_map(Vec3::Zero(), Vec3(50, 30, 0), kBoxMin, kBoxMax, 4, false, Vec3::UnitZ(), &good).ok());
  auto expect = [](const AffineMap& m, Status status, const char* text) {
    const Outcome out = validate(m);
    EXPECT_EQ(out.status, status) << out.message;
    EXPECT_NE(out.message.find(text), std::string::npos) << out.message;
  };
  AffineMap m = good;
  m.A.conservativeResize(12, 9);
  expect(m, Status::ErrorDimensionMismatch, "map.A");
  m = good;
  m.b.resize(3);
  expect(m, Status::ErrorDimensionMismatch, "map.b");
  m = good;
  m.lower.pop_back();
  expect(m, Status::ErrorDimensionMismatch, "map.lower");
  m = good;
  m.upper[4] = m.lower[4];
  expect(m, Status::ErrorInvalidParameter, "variable 4");
  m = good;
  m.lower[2] = std::nan("");
  expect(m, Status::ErrorNonFinite, "map.lower[2]");
  m = good;
  m.A(3, 0) = std::numeric_limits<double>::infinity();
  expect(m, Status::ErrorNonFinite, "map.A");
  m = good;
  m.order = 0;
  expect(m, Status::ErrorInvalidParameter, "map.order");
  m = two_segment_c1(Vec3(20, 15, 15), Vec3(50, 40, 0));
  m.b[(1 * 5 + 0) * 3 + 2] += 1.0;  // segment 2 starts 1 cm above where segment 1 ends
  expect(m, Status::ErrorDiscontinuousChain, "segment 0");

  AffineMap out;
  EXPECT_EQ(single_target_map(Vec3::Zero(), Vec3(50, 30, 0), kBoxMin, kBoxMax, 1, false, Vec3::UnitZ(), &out).status,
            Status::ErrorInvalidParameter);
  EXPECT_EQ(single_target_map(Vec3::Zero(), Vec3(50, 30, 0), kBoxMax, kBoxMin, 4, false, Vec3::UnitZ(), &out).status,
            Status::ErrorInvalidWorkspace);
  EXPECT_EQ(single_target_map(Vec3(0, 0, std::nan("")), Vec3(50, 30, 0), kBoxMin, kBoxMax, 4, false, Vec3::UnitZ(), &out).status,
            Status::ErrorNonFinite);
  EXPECT_EQ(single_target_map(Vec3::Zero(), Vec3(50, 30, 0), kBoxMin, kBoxMax, 4, true, Vec3::Zero(), &out).status,
            Status::ErrorInvalidParameter);
}

}  // namespace
}  // namespace snakeplan
