#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "../../cpp/src/bezier_batch.hpp"
#include "snakeplan/bezier.hpp"

using namespace snakeplan;

namespace {

BezierCurve curve_of(std::initializer_list<Vec3> points) { return BezierCurve{Points(points)}; }

// Arc length by a dense chord sum: independent of the engine's quadrature.
double dense_arc(const BezierCurve& c, double t0, double t1, int n = 200000) {
  double sum = 0;
  Vec3 prev = bezier_point(c, t0);
  for (int i = 1; i <= n; ++i) {
    const Vec3 p = bezier_point(c, t0 + (t1 - t0) * i / n);
    sum += (p - prev).norm();
    prev = p;
  }
  return sum;
}

}  // namespace

TEST(Bezier, OrderOneIsTheStraightLine) {
  const Vec3 a(1, -2, 3), b(-4, 5, 0.5);
  const BezierCurve line = curve_of({a, b});
  for (double t : {0.0, 0.1, 0.37, 0.5, 0.99, 1.0})
    EXPECT_LT((bezier_point(line, t) - ((1 - t) * a + t * b)).norm(), 1e-14) << "t=" << t;
}

TEST(Bezier, OrderTwoIsTheParabolaOfTheClosedForm) {
  const Vec3 p0(0, 0, 0), p1(3, 7, -1), p2(10, 2, 4);
  const BezierCurve parabola = curve_of({p0, p1, p2});
  for (int k = 0; k <= 20; ++k) {
    const double t = k / 20.0;
    const Vec3 expected = (1 - t) * (1 - t) * p0 + 2 * t * (1 - t) * p1 + t * t * p2;
    EXPECT_LT((bezier_point(parabola, t) - expected).norm(), 1e-13) << "t=" << t;
  }
}

TEST(Bezier, OrderFourMatchesBernsteinSumOfEq2) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-50, 50);
  for (int trial = 0; trial < 100; ++trial) {
    Points p(5);
    for (Vec3& q : p) q = Vec3(u(rng), u(rng), u(rng));
    const BezierCurve c{p};
    const double binom[5] = {1, 4, 6, 4, 1};
    for (int k = 0; k <= 10; ++k) {
      const double t = k / 10.0;
      Vec3 sum = Vec3::Zero();
      for (int i = 0; i <= 4; ++i) sum += binom[i] * std::pow(t, i) * std::pow(1 - t, 4 - i) * p[i];
      EXPECT_LT((bezier_point(c, t) - sum).norm(), 1e-11);
    }
  }
}

TEST(Bezier, DerivativeMatchesCentralFiniteDifferences) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-50, 50);
  for (int order = 1; order <= 7; ++order) {
    Points p(order + 1);
    for (Vec3& q : p) q = Vec3(u(rng), u(rng), u(rng));
    const BezierCurve c{p};
    const double h = 1e-5;
    for (double t : {0.05, 0.3, 0.5, 0.77, 0.95}) {
      const Vec3 fd = (bezier_point(c, t + h) - bezier_point(c, t - h)) / (2 * h);
      const Vec3 d = bezier_derivative(c, t);
      EXPECT_LT((fd - d).norm(), 1e-6 * (1 + d.norm())) << "order " << order << " t " << t;
    }
  }
}

TEST(Bezier, ArcLengthOfALineIsExactAndOfACurveMatchesDenseChords) {
  const BezierCurve line = curve_of({Vec3(0, 0, 0), Vec3(3, 4, 12)});
  EXPECT_NEAR(bezier_arc_length(line), 13.0, 1e-12);
  const BezierCurve c = curve_of({Vec3(0, 0, 0), Vec3(0, 0, 25), Vec3(20, 15, 35), Vec3(45, 28, 25), Vec3(50, 30, 0)});
  EXPECT_NEAR(bezier_arc_length(c), dense_arc(c, 0, 1), 1e-6);
  EXPECT_NEAR(bezier_arc_length(c, 0.2, 0.7), dense_arc(c, 0.2, 0.7), 1e-6);
}

TEST(Bezier, ArcLengthSamplingGivesEqualSpacing) {
  const BezierCurve c = curve_of({Vec3(0, 0, 0), Vec3(0, 0, 40), Vec3(-10, 30, 5), Vec3(45, 28, 25), Vec3(50, 30, 0)});
  const int portions = 60;
  const std::vector<double> t = sample_parameters(c, portions, Sampling::UniformArcLength);
  ASSERT_EQ(t.size(), static_cast<size_t>(portions + 1));
  const double total = dense_arc(c, 0, 1);
  for (int k = 0; k < portions; ++k) {
    ASSERT_LT(t[k], t[k + 1]);
    EXPECT_NEAR(dense_arc(c, t[k], t[k + 1], 20000), total / portions, 1e-6) << "portion " << k;
  }
  // Uniform-in-t sampling of the same curve is clearly not equally spaced (the test can fail).
  const std::vector<double> tu = sample_parameters(c, portions, Sampling::UniformT);
  double spread = 0;
  for (int k = 0; k < portions; ++k) spread = std::max(spread, std::abs(dense_arc(c, tu[k], tu[k + 1], 2000) - total / portions));
  EXPECT_GT(spread, 0.1);
}

TEST(Bezier, SampleCurveHasPortionsPlusOnePointsFromStartToEnd) {
  const BezierCurve c = curve_of({Vec3(0, 0, 0), Vec3(1, 2, 3), Vec3(4, 4, 4)});
  const Points s = sample_curve(c, 7, Sampling::UniformT);
  ASSERT_EQ(s.size(), 8u);
  EXPECT_LT((s.front() - c.control_points.front()).norm(), 1e-15);
  EXPECT_LT((s.back() - c.control_points.back()).norm(), 1e-15);
}

TEST(Bezier, ValidationNamesTheProblem) {
  EXPECT_EQ(validate(curve_of({Vec3(0, 0, 0)})).status, Status::ErrorTooFewControlPoints);
  const Outcome nan = validate(curve_of({Vec3(0, 0, 0), Vec3(0, std::nan(""), 0)}));
  EXPECT_EQ(nan.status, Status::ErrorNonFinite);
  EXPECT_NE(nan.message.find("control point 1"), std::string::npos) << nan.message;
  BezierChain gap{{curve_of({Vec3(0, 0, 0), Vec3(1, 0, 0)}), curve_of({Vec3(2, 0, 0), Vec3(3, 0, 0)})}};
  EXPECT_EQ(validate(gap).status, Status::ErrorDiscontinuousChain);
  EXPECT_EQ(validate(BezierChain{}).status, Status::ErrorTooFewControlPoints);
}

TEST(Bezier, UnrolledOrdersGiveTheSameBitsAsThePlainDeCasteljauLoop) {
  // bezier_point unrolls de Casteljau for 3, 4 and 5 points; the plain loop for any count is
  // the reference, compared bit for bit (memcmp also tells -0 from +0).
  std::mt19937_64 rng(161);
  std::uniform_real_distribution<double> coordinate(-80.0, 80.0), unit(0.0, 1.0);
  for (int points = 2; points <= 8; ++points) {
    for (int trial = 0; trial < 200; ++trial) {
      BezierCurve curve;
      for (int k = 0; k < points; ++k) curve.control_points.emplace_back(coordinate(rng), coordinate(rng), coordinate(rng));
      const double t = trial == 0 ? 0.0 : trial == 1 ? 1.0 : unit(rng);
      Points work = curve.control_points;
      for (int level = points - 1; level > 0; --level)
        for (int i = 0; i < level; ++i) work[i] = (1.0 - t) * work[i] + t * work[i + 1];
      const Vec3 got = bezier_point(curve, t);
      ASSERT_EQ(std::memcmp(got.data(), work[0].data(), sizeof(Vec3)), 0) << points << " points, t = " << t;
    }
  }
}

TEST(BezierPoints, EveryBatchPointIsBezierPointBitForBit) {
  // Every order (1 to 25 control points), point counts around the four lanes, parameters k /
  // portions from 0 to 1 and a few beyond it: the batch (AVX2 where available) and its scalar
  // reference against bezier_point one at a time.
  std::mt19937_64 rng(90210);
  std::uniform_real_distribution<double> coordinate(-80.0, 80.0);
  for (int trial = 0; trial < 400; ++trial) {
    const int m = 1 + trial % (kMaxBezierOrder + 1);
    Points points;
    for (int i = 0; i < m; ++i) points.push_back(Vec3(coordinate(rng), coordinate(rng), coordinate(rng)));
    const BezierCurve curve{points};
    const int count = trial % 23, portions = 1 + trial % 67, first = trial % 5;
    std::vector<double> x(count, 7.0), y(count, 7.0), z(count, 7.0), sx(count, 9.0), sy(count, 9.0), sz(count, 9.0);
    detail::bezier_uniform_points(curve, first, count, portions, x.data(), y.data(), z.data());
    detail::bezier_uniform_points_scalar(curve, first, count, portions, sx.data(), sy.data(), sz.data());
    for (int q = 0; q < count; ++q) {
      const Vec3 expected = bezier_point(curve, static_cast<double>(first + q) / portions);
      const Vec3 got(x[q], y[q], z[q]), scalar(sx[q], sy[q], sz[q]);
      EXPECT_EQ(std::memcmp(got.data(), expected.data(), sizeof(Vec3)), 0) << "m " << m << " k " << first + q;
      EXPECT_EQ(std::memcmp(scalar.data(), expected.data(), sizeof(Vec3)), 0) << "m " << m << " k " << first + q;
    }
  }
}

TEST(BezierPoints, EveryBatchChordIsTheNormOfTheDifferenceBitForBit) {
  // Random points of every scale (and repeated ones): chords_and_points (AVX2 where available)
  // and its scalar reference against Eigen's (p[q + 1] - p[q]).norm(), and the points they end at.
  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), exponent(-30.0, 30.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int count = trial % 37;
    std::vector<double> x(count + 1), y(count + 1), z(count + 1), got(count, 7.0), scalar(count, 9.0);
    std::vector<Vec3> got_points(count, Vec3::Constant(7.0)), scalar_points(count, Vec3::Constant(9.0));
    const double scale = std::pow(2.0, exponent(rng));
    for (int i = 0; i <= count; ++i) {
      const bool repeat = i > 0 && i % 5 == 0;
      x[i] = repeat ? x[i - 1] : scale * unit(rng);
      y[i] = repeat ? y[i - 1] : scale * unit(rng);
      z[i] = repeat ? z[i - 1] : scale * unit(rng);
    }
    detail::chords_and_points(x.data(), y.data(), z.data(), count, got.data(), got_points.data());
    detail::chords_and_points_scalar(x.data(), y.data(), z.data(), count, scalar.data(), scalar_points.data());
    for (int q = 0; q < count; ++q) {
      const Vec3 end(x[q + 1], y[q + 1], z[q + 1]);
      const double expected = (end - Vec3(x[q], y[q], z[q])).norm();
      EXPECT_EQ(std::memcmp(&got[q], &expected, sizeof(double)), 0) << "trial " << trial << " chord " << q;
      EXPECT_EQ(std::memcmp(&scalar[q], &expected, sizeof(double)), 0) << "trial " << trial << " chord " << q;
      EXPECT_EQ(std::memcmp(got_points[q].data(), end.data(), sizeof(Vec3)), 0) << "trial " << trial << " point " << q;
      EXPECT_EQ(std::memcmp(scalar_points[q].data(), end.data(), sizeof(Vec3)), 0) << "trial " << trial << " point " << q;
    }
  }
}
