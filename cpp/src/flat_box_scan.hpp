#pragma once
// Axis-aligned boxes kept as structure-of-arrays and scanned in full for those meeting a query
// box: for up to a few hundred boxes a straight pass of comparisons (four boxes per step with
// AVX2 where the CPU has it, two with SSE2, the last one by one) costs less than a query of FCL's
// dynamic AABB tree (a query object, then a recursion with virtual calls at every node).
// The test is fcl::AABB::overlap's, comparison for comparison (closed intervals; a box is missed
// only when some lo > query hi or some hi < query lo), so on the same boxes the set found is
// exactly the tree's (its inner nodes' boxes are exact unions of their leaves' boxes).
#include <vector>
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#elif defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "cpu_features.hpp"
#include "snakeplan/types.hpp"

namespace snakeplan::detail {

class FlatBoxScan {
 public:
  void add(const Vec3& lo, const Vec3& hi) {
    for (int i = 0; i < 3; ++i) {
      lo_[i].push_back(lo[i]);
      hi_[i].push_back(hi[i]);
    }
  }

  int size() const { return static_cast<int>(lo_[0].size()); }

  /// Appends, in increasing order, the indices of the boxes meeting [lo, hi].
  void overlapping(const Vec3& lo, const Vec3& hi, std::vector<int>* indices) const {
    int o = 0;
#if defined(__x86_64__) && defined(__GNUC__)
    if (avx2_) o = overlapping_avx2(lo, hi, indices);
#endif
    const int n = size();
    const double *lx = lo_[0].data(), *ly = lo_[1].data(), *lz = lo_[2].data();
    const double *hx = hi_[0].data(), *hy = hi_[1].data(), *hz = hi_[2].data();
#if defined(__SSE2__)
    // Two boxes at a time: a box is missed when any of its six ordered comparisons holds (an
    // ordered compare is false on NaN, as C++'s > and < are).
    const __m128d qlx = _mm_set1_pd(lo.x()), qly = _mm_set1_pd(lo.y()), qlz = _mm_set1_pd(lo.z());
    const __m128d qhx = _mm_set1_pd(hi.x()), qhy = _mm_set1_pd(hi.y()), qhz = _mm_set1_pd(hi.z());
    for (; o + 2 <= n; o += 2) {
      const __m128d miss = _mm_or_pd(
          _mm_or_pd(_mm_or_pd(_mm_cmpgt_pd(_mm_loadu_pd(lx + o), qhx), _mm_cmpgt_pd(_mm_loadu_pd(ly + o), qhy)),
                    _mm_or_pd(_mm_cmpgt_pd(_mm_loadu_pd(lz + o), qhz), _mm_cmplt_pd(_mm_loadu_pd(hx + o), qlx))),
          _mm_or_pd(_mm_cmplt_pd(_mm_loadu_pd(hy + o), qly), _mm_cmplt_pd(_mm_loadu_pd(hz + o), qlz)));
      const int hit = ~_mm_movemask_pd(miss) & 3;
      if (hit & 1) indices->push_back(o);
      if (hit & 2) indices->push_back(o + 1);
    }
#endif
    for (; o < n; ++o)
      if (!(lx[o] > hi.x() || ly[o] > hi.y() || lz[o] > hi.z() || hx[o] < lo.x() || hy[o] < lo.y() || hz[o] < lo.z()))
        indices->push_back(o);
  }

 private:
#if defined(__x86_64__) && defined(__GNUC__)
  // Four boxes at a time (the same ordered comparisons, _CMP_GT_OQ / _CMP_LT_OQ); returns the
  // first box not examined.
  __attribute__((target("avx2"))) int overlapping_avx2(const Vec3& lo, const Vec3& hi,
                                                        std::vector<int>* indices) const {
    const int n = size();
    const double *lx = lo_[0].data(), *ly = lo_[1].data(), *lz = lo_[2].data();
    const double *hx = hi_[0].data(), *hy = hi_[1].data(), *hz = hi_[2].data();
    const __m256d qlx = _mm256_set1_pd(lo.x()), qly = _mm256_set1_pd(lo.y()), qlz = _mm256_set1_pd(lo.z());
    const __m256d qhx = _mm256_set1_pd(hi.x()), qhy = _mm256_set1_pd(hi.y()), qhz = _mm256_set1_pd(hi.z());
    int o = 0;
    for (; o + 4 <= n; o += 4) {
      const __m256d miss = _mm256_or_pd(
          _mm256_or_pd(_mm256_or_pd(_mm256_cmp_pd(_mm256_loadu_pd(lx + o), qhx, _CMP_GT_OQ),
                                    _mm256_cmp_pd(_mm256_loadu_pd(ly + o), qhy, _CMP_GT_OQ)),
                       _mm256_or_pd(_mm256_cmp_pd(_mm256_loadu_pd(lz + o), qhz, _CMP_GT_OQ),
                                    _mm256_cmp_pd(_mm256_loadu_pd(hx + o), qlx, _CMP_LT_OQ))),
          _mm256_or_pd(_mm256_cmp_pd(_mm256_loadu_pd(hy + o), qly, _CMP_LT_OQ),
                       _mm256_cmp_pd(_mm256_loadu_pd(hz + o), qlz, _CMP_LT_OQ)));
      int hit = ~_mm256_movemask_pd(miss) & 15;
      while (hit != 0) {
        indices->push_back(o + __builtin_ctz(static_cast<unsigned>(hit)));
        hit &= hit - 1;
      }
    }
    return o;
  }
  bool avx2_ = cpu_has_avx2();
#endif
  std::vector<double> lo_[3], hi_[3];
};

}  // namespace snakeplan::detail
