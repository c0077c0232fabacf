#pragma once
// Axis-aligned boxes kept as structure-of-arrays and scanned in full for those meeting a query
// box: for up to a few hundred boxes a straight pass of comparisons (each box against four
// queries per step with AVX2 where the CPU has it, else one by one) costs less than a query of
// FCL's dynamic AABB tree (a query object, then a recursion with virtual calls at every node).
// The test is fcl::AABB::overlap's, comparison for comparison (closed intervals; a box is missed
// only when some lo > query hi or some hi < query lo), so on the same boxes the set found is
// exactly the tree's (its inner nodes' boxes are exact unions of their leaves' boxes).
#include <algorithm>
#include <utility>
#include <vector>
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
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

  /// Appends, in increasing order, the indices of the boxes meeting [lo, hi] (one query, box by
  /// box: CollisionWorld::overlapping_boxes; the evaluator asks many at once, overlapping_each).
  void overlapping(const Vec3& lo, const Vec3& hi, std::vector<int>* indices) const {
    for (int o = 0, n = size(); o < n; ++o)
      if (meets(o, lo, hi)) indices->push_back(o);
  }

  /// For every box i meeting query box q < count ([lo[q], hi[q]]), the pair (i, q) appended to
  /// pairs, each box's queries in increasing order, with each box loaded once for many queries
  /// (AVX2: four queries per comparison).
  void overlapping_each(const Vec3* lo, const Vec3* hi, int count, std::vector<std::pair<int, int>>* pairs) const {
    int o = 0;
#if defined(__x86_64__) && defined(__GNUC__)
    if (avx2_) o = overlapping_each_avx2(lo, hi, count, pairs);
#endif
    for (const int n = size(); o < n; ++o)
      for (int q = 0; q < count; ++q)
        if (meets(o, lo[q], hi[q])) pairs->emplace_back(o, q);
  }

 private:
  // fcl::AABB::overlap: missed only when some lo > query hi or some hi < query lo.
  bool meets(int o, const Vec3& lo, const Vec3& hi) const {
    return !(lo_[0][o] > hi.x() || lo_[1][o] > hi.y() || lo_[2][o] > hi.z() || hi_[0][o] < lo.x() ||
             hi_[1][o] < lo.y() || hi_[2][o] < lo.z());
  }
#if defined(__x86_64__) && defined(__GNUC__)
  // overlapping_each with four queries at a time against each box (the ordered comparisons
  // lo > q_hi and hi < q_lo, _CMP_GT_OQ / _CMP_LT_OQ, on every lane); returns the number of boxes
  // examined (all of them).
  __attribute__((target("avx2"))) int overlapping_each_avx2(const Vec3* lo, const Vec3* hi, int count,
                                                             std::vector<std::pair<int, int>>* pairs) const {
    alignas(32) double q[6][kQueryBlock];  // a block's query bounds: hi x, y, z, lo x, y, z
    for (int first = 0; first < count; first += kQueryBlock) {
      const int size = std::min(kQueryBlock, count - first), quads = (size + 3) / 4;
      for (int k = 0; k < 4 * quads; ++k) {
        const int at = first + std::min(k, size - 1);  // past the end: the last query again, masked below
        for (int c = 0; c < 3; ++c) {
          q[c][k] = hi[at][c];
          q[3 + c][k] = lo[at][c];
        }
      }
      const unsigned valid = size == kQueryBlock ? 0xffffu : (1u << size) - 1u;
      switch (quads) {
        case 1: scan_boxes_avx2<1>(q, valid, first, pairs); break;
        case 2: scan_boxes_avx2<2>(q, valid, first, pairs); break;
        case 3: scan_boxes_avx2<3>(q, valid, first, pairs); break;
        default: scan_boxes_avx2<4>(q, valid, first, pairs); break;
      }
    }
    return size();
  }
  static constexpr int kQueryBlock = 16;  // queries per pass over the boxes: four registers per bound

  // Every box against Quads x 4 queries (bounds q as in overlapping_each_avx2; bit k of `valid`:
  // query first + k exists). The hits are kept per block of boxes, then appended (no call in the
  // comparisons' loop).
  template <int Quads>
  __attribute__((target("avx2"))) void scan_boxes_avx2(const double (*q)[kQueryBlock], unsigned valid, int first,
                                                       std::vector<std::pair<int, int>>* pairs) const {
    const int n = size();
    const double *lx = lo_[0].data(), *ly = lo_[1].data(), *lz = lo_[2].data();
    const double *hx = hi_[0].data(), *hy = hi_[1].data(), *hz = hi_[2].data();
    constexpr int kBoxes = 64;
    unsigned hits[kBoxes];
    int hit_box[kBoxes];
    for (int first_box = 0; first_box < n; first_box += kBoxes) {
      const int boxes = std::min(kBoxes, n - first_box);
      int found = 0;
      for (int b = 0; b < boxes; ++b) {
        const int o = first_box + b;
        const __m256d blx = _mm256_broadcast_sd(lx + o), bly = _mm256_broadcast_sd(ly + o), blz = _mm256_broadcast_sd(lz + o);
        const __m256d bhx = _mm256_broadcast_sd(hx + o), bhy = _mm256_broadcast_sd(hy + o), bhz = _mm256_broadcast_sd(hz + o);
        unsigned miss = 0;
        for (int g = 0; g < Quads; ++g) {
          const __m256d m = _mm256_or_pd(
              _mm256_or_pd(_mm256_or_pd(_mm256_cmp_pd(blx, _mm256_load_pd(q[0] + 4 * g), _CMP_GT_OQ),
                                        _mm256_cmp_pd(bly, _mm256_load_pd(q[1] + 4 * g), _CMP_GT_OQ)),
                           _mm256_or_pd(_mm256_cmp_pd(blz, _mm256_load_pd(q[2] + 4 * g), _CMP_GT_OQ),
                                        _mm256_cmp_pd(bhx, _mm256_load_pd(q[3] + 4 * g), _CMP_LT_OQ))),
              _mm256_or_pd(_mm256_cmp_pd(bhy, _mm256_load_pd(q[4] + 4 * g), _CMP_LT_OQ),
                           _mm256_cmp_pd(bhz, _mm256_load_pd(q[5] + 4 * g), _CMP_LT_OQ)));
          miss |= static_cast<unsigned>(_mm256_movemask_pd(m)) << (4 * g);
        }
        const unsigned hit = ~miss & valid;
        hits[found] = hit;
        hit_box[found] = o;
        found += hit != 0;
      }
      for (int k = 0; k < found; ++k)
        for (unsigned hit = hits[k]; hit != 0; hit &= hit - 1) pairs->emplace_back(hit_box[k], first + __builtin_ctz(hit));
    }
  }
  bool avx2_ = cpu_has_avx2();
#endif
  std::vector<double> lo_[3], hi_[3];
};

}  // namespace snakeplan::detail
