// The planner's affine decision map: the single-target layout, tangent entry, a two-segment C1
// chain, least-squares fitting, and input errors.
#include <gtest/gtest.h>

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
