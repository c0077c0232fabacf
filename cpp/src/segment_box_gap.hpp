#pragma once
// The squared distance from a segment to axis-aligned boxes, for the triangle distance tree's
// pruning (many boxes against one segment), in closed form without sorting: with x(k) = a + k d,
// k in [0, 1], and e_i(k) the excess of x_i over the slab [lo_i, hi_i] (0 inside it), the squared
// distance f(k) = sum_i e_i(k)^2 is convex, f'(k) / 2 = sum_i d_i e_i(k) is continuous,
// nondecreasing and linear between the (at most 6) slab crossings. The minimiser is k = 0 when
// f'(0) >= 0, k = 1 when f'(1) <= 0, else the root of f' on the bracket between the last crossing
// where f' <= 0 and the first where f' > 0 (no crossing inside it, so f' is linear there). The
// value at that k is the minimum to rounding (f' vanishes there: an error in k costs its square).
#include <algorithm>

#include "snakeplan/types.hpp"

namespace snakeplan::detail {

class SegmentBoxGap {
 public:
  SegmentBoxGap(const Vec3& a, const Vec3& b) : a_(a), b_(a + (b - a)), d_(b - a) {}

  /// min over the segment of the squared distance to [lo, hi] (0 when they meet).
  /// The excesses at the ends are those of x(0) = a and x(1) = a + d (b_ holds that sum, so the
  /// values are those of the formula at k = 0 and 1 bit for bit), each computed once for both the
  /// slope and the value; the excess as max(0, x - hi) + min(0, x - lo), the same number as the
  /// branches x > hi ? x - hi : (x < lo ? x - lo : 0) (one term is 0, added exactly).
  double squared(const Vec3& lo, const Vec3& hi) const {
    double e0[3], s0 = 0.0;
    for (int i = 0; i < 3; ++i) {
      e0[i] = excess(a_[i], lo[i], hi[i]);
      s0 += d_[i] * e0[i];
    }
    if (s0 >= 0.0) return e0[0] * e0[0] + e0[1] * e0[1] + e0[2] * e0[2];
    double e1[3], s1 = 0.0;
    for (int i = 0; i < 3; ++i) {
      e1[i] = excess(b_[i], lo[i], hi[i]);
      s1 += d_[i] * e1[i];
    }
    if (s1 <= 0.0) return e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2];
    double kl = 0.0, sl = s0, kr = 1.0, sr = s1;
    for (int i = 0; i < 3; ++i) {
      if (d_[i] == 0.0) continue;
      const double crossings[2] = {(lo[i] - a_[i]) / d_[i], (hi[i] - a_[i]) / d_[i]};
      for (const double k : crossings) {
        if (!(k > kl && k < kr)) continue;
        const double s = slope(k, lo, hi);
        if (s <= 0.0) kl = k, sl = s;
        else kr = k, sr = s;
      }
    }
    // sl <= 0 < sr: the root of the linear piece lies in [kl, kr].
    const double k = kl + (kr - kl) * (-sl / (sr - sl));
    return value(k, lo, hi);
  }

 private:
  // 0 first: std::max and std::min return their first argument unless the second is ordered
  // beyond it, so a NaN x gives 0 here, as the branches did.
  static double excess(double x, double lo, double hi) { return std::max(0.0, x - hi) + std::min(0.0, x - lo); }
  double slope(double k, const Vec3& lo, const Vec3& hi) const {
    double s = 0.0;
    for (int i = 0; i < 3; ++i) s += d_[i] * excess(a_[i] + k * d_[i], lo[i], hi[i]);
    return s;
  }
  double value(double k, const Vec3& lo, const Vec3& hi) const {
    double f = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double e = excess(a_[i] + k * d_[i], lo[i], hi[i]);
      f += e * e;
    }
    return f;
  }

  Vec3 a_, b_, d_;
};

}  // namespace snakeplan::detail
