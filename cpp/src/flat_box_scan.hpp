#pragma once
// Axis-aligned boxes kept as structure-of-arrays and scanned in full for those meeting a query
// box: for a few dozen boxes a straight pass of comparisons (vectorised by the compiler) costs a
// fraction of a tree query (FCL's dynamic AABB tree: a recursion with two virtual calls per node).
// The test is fcl::AABB::overlap's, comparison for comparison (closed intervals; a box is missed
// only when some lo > query hi or some hi < query lo), so on the same boxes the set found is
// exactly the tree's (its inner nodes' boxes are exact unions of their leaves' boxes).
#include <vector>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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
    const int n = size();
    const double *lx = lo_[0].data(), *ly = lo_[1].data(), *lz = lo_[2].data();
    const double *hx = hi_[0].data(), *hy = hi_[1].data(), *hz = hi_[2].data();
    int o = 0;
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
  std::vector<double> lo_[3], hi_[3];
};

}  // namespace snakeplan::detail
