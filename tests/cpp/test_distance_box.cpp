// segment_box_signed_distance: the closed form outside the box and the convex search inside
// agree with brute force (dense sampling of the point distance along the segment). The triangle
// tree's sort-free segment-box gap (detail::SegmentBoxGap) agrees with segment_aabb_distance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "../../cpp/src/segment_box_gap.hpp"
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

// Random segments and boxes, with coordinates snapped to a coarse grid half the time so that
// segments parallel to faces, starting on a face plane, touching an edge or of zero length occur:
// the two closed forms agree to rounding.
TEST(SegmentBoxGap, AgreesWithTheSortedClosedForm) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(-6.0, 6.0), h(0.0, 3.0);
  std::uniform_int_distribution<int> grid(-4, 4), coin(0, 1);
  int apart = 0, meeting = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const bool snapped = coin(rng) == 1;
    const auto coordinate = [&] { return snapped ? 1.5 * grid(rng) : u(rng); };
    Vec3 a(coordinate(), coordinate(), coordinate()), b(coordinate(), coordinate(), coordinate());
    if (trial % 17 == 0) b = a;
    if (trial % 13 == 0) b[trial % 3] = a[trial % 3];
    const Vec3 centre(coordinate(), coordinate(), coordinate());
    // Snapped boxes may be flat (0 thick along an axis), like the tree's boxes of planar patches.
    const auto extent = [&] { return snapped ? 1.5 * ((grid(rng) + 4) % 3) : h(rng); };
    const Vec3 half(extent(), extent(), extent());
    const Vec3 lo = centre - half, hi = centre + half;
    const double reference = segment_aabb_distance(a, b, lo, hi);
    const double gap = std::sqrt(detail::SegmentBoxGap(a, b).squared(lo, hi));
    (reference > 0.0 ? apart : meeting) += 1;
    ASSERT_NEAR(gap, reference, 1e-12 * (1.0 + reference)) << "trial " << trial << " a " << a.transpose() << " b "
                                                           << b.transpose() << " lo " << lo.transpose() << " hi "
                                                           << hi.transpose();
  }
  EXPECT_GT(apart, 10000);
  EXPECT_GT(meeting, 500);
}

// The form before the end excesses were shared and the no-crossing case skipped the search:
// slope and value recomputed at k = 0 and 1, every crossing tried. The same number, bit for bit.
double reference_gap2(const Vec3& a, const Vec3& b, const Vec3& lo, const Vec3& hi) {
  const Vec3 d = b - a;
  const auto excess = [](double x, double l, double h) { return x > h ? x - h : (x < l ? x - l : 0.0); };
  const auto slope = [&](double k) {
    double s = 0.0;
    for (int i = 0; i < 3; ++i) s += d[i] * excess(a[i] + k * d[i], lo[i], hi[i]);
    return s;
  };
  const auto value = [&](double k) {
    double f = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double e = excess(a[i] + k * d[i], lo[i], hi[i]);
      f += e * e;
    }
    return f;
  };
  const double s0 = slope(0.0);
  if (s0 >= 0.0) return value(0.0);
  const double s1 = slope(1.0);
  if (s1 <= 0.0) return value(1.0);
  double kl = 0.0, sl = s0, kr = 1.0, sr = s1;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) continue;
    for (const double k : {(lo[i] - a[i]) / d[i], (hi[i] - a[i]) / d[i]}) {
      if (!(k > kl && k < kr)) continue;
      const double s = slope(k);
      if (s <= 0.0) kl = k, sl = s;
      else kr = k, sr = s;
    }
  }
  return value(kl + (kr - kl) * (-sl / (sr - sl)));
}

// Random, snapped (segments on face planes, parallel to faces, ends on planes, points) and tiny
// segments near a box: bit-identical to the reference form, both with and without crossings.
TEST(SegmentBoxGap, BitIdenticalToTheReferenceForm) {
  std::mt19937_64 rng(78);
  std::uniform_real_distribution<double> u(-6.0, 6.0), h(0.0, 3.0), tiny(-1e-9, 1e-9);
  std::uniform_int_distribution<int> grid(-4, 4), kind(0, 2);
  for (int trial = 0; trial < 50000; ++trial) {
    const int k = kind(rng);
    const auto coordinate = [&] { return k == 1 ? 1.5 * grid(rng) : u(rng); };
    const Vec3 a(coordinate(), coordinate(), coordinate());
    Vec3 b(coordinate(), coordinate(), coordinate());
    if (k == 2) b = a + Vec3(tiny(rng), tiny(rng), tiny(rng));
    if (trial % 11 == 0) b[trial % 3] = a[trial % 3];
    const Vec3 centre(coordinate(), coordinate(), coordinate());
    const auto extent = [&] { return k == 1 ? 1.5 * ((grid(rng) + 4) % 3) : h(rng); };
    const Vec3 half(extent(), extent(), extent()), lo = centre - half, hi = centre + half;
    const double expected = reference_gap2(a, b, lo, hi), got = detail::SegmentBoxGap(a, b).squared(lo, hi);
    ASSERT_EQ(got, expected) << "trial " << trial;
  }
  // A NaN coordinate: the branches' excess is 0 on that axis, and so is this one's.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Vec3& a : {Vec3(nan, 5, 5), Vec3(5, nan, 5), Vec3(5, 5, nan)}) {
    const Vec3 b(6, 7, 8), lo(-1, -1, -1), hi(1, 1, 1);
    const double expected = reference_gap2(a, b, lo, hi), got = detail::SegmentBoxGap(a, b).squared(lo, hi);
    EXPECT_TRUE(got == expected || (std::isnan(got) && std::isnan(expected))) << got << " vs " << expected;
  }
}

TEST(SegmentBoxGap, ClosedFormCases) {
  const Vec3 lo(-1, -2, -3), hi(1, 2, 3);
  const auto gap = [&](const Vec3& a, const Vec3& b) { return std::sqrt(detail::SegmentBoxGap(a, b).squared(lo, hi)); };
  EXPECT_NEAR(gap(Vec3(2.5, -5, 0), Vec3(2.5, 5, 0)), 1.5, 1e-15);       // parallel to a face
  EXPECT_NEAR(gap(Vec3(2, 3, -10), Vec3(2, 3, 10)), std::sqrt(2.0), 1e-15);  // past an edge
  EXPECT_NEAR(gap(Vec3(4, 6, 3), Vec3(4, 6, 3)), 5.0, 1e-15);             // a point
  EXPECT_EQ(gap(Vec3(-5, 0, 0), Vec3(5, 0, 0)), 0.0);                     // through the box
  // Diagonal past a corner: the nearest point is inside the segment, off both ends.
  EXPECT_NEAR(gap(Vec3(3, 0, 3), Vec3(1, 4, 3)), std::sqrt(0.8), 1e-12);
}

}  // namespace
}  // namespace snakeplan
