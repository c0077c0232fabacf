// segment_box_signed_distance: the closed form outside the box and the convex search inside
// agree with brute force (dense sampling of the point distance along the segment).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "snakeplan/distance.hpp"

namespace snakeplan {
namespace {

double sampled(const Vec3& a, const Vec3& b, const Vec3& half, int samples) {
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= samples; ++k)
    best = std::min(best, point_box_signed_distance(a + (b - a) * (static_cast<double>(k) / samples), half));
  return best;
}

TEST(SegmentBoxDistance, MatchesDenseSamplingOnRandomSegments) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-6.0, 6.0), h(0.2, 3.0);
  constexpr int kSamples = 4000;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 half(h(rng), h(rng), h(rng)), a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
    const double exact = segment_box_signed_distance(a, b, half);
    const double brute = sampled(a, b, half, kSamples);
    // The sampled minimum is never below the true one and exceeds it by at most |b - a| / samples.
    EXPECT_LE(exact, brute + 1e-12) << trial;
    EXPECT_GE(exact, brute - (b - a).norm() / kSamples - 1e-12) << trial;
  }
}

TEST(SegmentBoxDistance, ClosedFormCases) {
  const Vec3 half(1.0, 2.0, 3.0);
  // Parallel to a face at distance 1.5; past an edge (distance to the edge line); a point.
  EXPECT_NEAR(segment_box_signed_distance(Vec3(2.5, -5, 0), Vec3(2.5, 5, 0), half), 1.5, 1e-15);
  EXPECT_NEAR(segment_box_signed_distance(Vec3(2, 3, -10), Vec3(2, 3, 10), half), std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(segment_box_signed_distance(Vec3(4, 6, 3), Vec3(4, 6, 3), half), 5.0, 1e-15);
  // Through the centre: the depth of the centre (the smallest half extent).
  EXPECT_NEAR(segment_box_signed_distance(Vec3(-5, 0, 0), Vec3(5, 0, 0), half), -1.0, 1e-12);
}

}  // namespace
}  // namespace snakeplan
