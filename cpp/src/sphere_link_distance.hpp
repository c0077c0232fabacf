#pragma once
// Distance from a point to link axes, four links at a time: the clearance pass's sphere case.
// Each distance has the very bits of segment_point_distance(a, b, p) (distance.hpp): the same
// operations in the same order on every lane, (x + y) + z for each sum as Eigen's fixed-size
// reduction does, no fused multiply-add, and IEEE division and square root, which are correctly
// rounded in AVX as in scalar code (tests: SphereLinkDistance.*).
#include <cmath>
#include <limits>
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

#include "cpu_features.hpp"

namespace snakeplan::detail {

/// segment_point_distance(a, b, p) with a = ab[0..2], b = ab[3..5] (two consecutive Vec3s).
inline double link_point_distance(const double* ab, const double* p) noexcept {
  const double dx = ab[3] - ab[0], dy = ab[4] - ab[1], dz = ab[5] - ab[2];
  const double dd = (dx * dx + dy * dy) + dz * dz;
  double k = 0.0;
  if (dd > 0.0) {
    k = (((p[0] - ab[0]) * dx + (p[1] - ab[1]) * dy) + (p[2] - ab[2]) * dz) / dd;
    k = k < 0.0 ? 0.0 : (k > 1.0 ? 1.0 : k);
  }
  const double ex = (ab[0] + k * dx) - p[0], ey = (ab[1] + k * dy) - p[1], ez = (ab[2] + k * dz) - p[2];
  return std::sqrt((ex * ex + ey * ey) + ez * ez);
}

/// The first k of smallest clearance (link_point_distance(joints + 3 * links[k], p) - radius) -
/// inflation over k < count, as a scan k = 0, 1, ... keeping a value only when strictly smaller
/// finds it (joints: x, y, z of consecutive points; link j runs from point j to point j + 1).
struct NearestLink {
  double clearance = std::numeric_limits<double>::infinity();
  int index = -1;  // -1: none below +inf (NaN is never below)
};

inline NearestLink nearest_link_scalar(const double* joints, const int* links, int count, const double* p,
                                       double radius, double inflation) noexcept {
  NearestLink out;
  for (int k = 0; k < count; ++k) {
    const double clearance = link_point_distance(joints + 3 * static_cast<long>(links[k]), p) - radius - inflation;
    if (clearance < out.clearance) out = NearestLink{clearance, k};
  }
  return out;
}

#if defined(__x86_64__) && defined(__GNUC__)
/// The clearances of four links (each six coordinates a, b at ab[j]) from point (px, py, pz).
__attribute__((target("avx2"))) inline __m256d link_clearances_avx2(const double* ab0, const double* ab1,
                                                                    const double* ab2, const double* ab3, __m256d px,
                                                                    __m256d py, __m256d pz, __m256d radius,
                                                                    __m256d inflation) noexcept {
  const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
  // Each link's six coordinates as three pairs, lanes (0, 2) and (1, 3) side by side, then
  // unpacked into one coordinate per register, lanes 0..3 in order.
  const __m256d xy02 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(ab0)), _mm_loadu_pd(ab2), 1);
  const __m256d xy13 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(ab1)), _mm_loadu_pd(ab3), 1);
  const __m256d zx02 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(ab0 + 2)), _mm_loadu_pd(ab2 + 2), 1);
  const __m256d zx13 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(ab1 + 2)), _mm_loadu_pd(ab3 + 2), 1);
  const __m256d yz02 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(ab0 + 4)), _mm_loadu_pd(ab2 + 4), 1);
  const __m256d yz13 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(ab1 + 4)), _mm_loadu_pd(ab3 + 4), 1);
  const __m256d ax = _mm256_unpacklo_pd(xy02, xy13), ay = _mm256_unpackhi_pd(xy02, xy13);
  const __m256d az = _mm256_unpacklo_pd(zx02, zx13), bx = _mm256_unpackhi_pd(zx02, zx13);
  const __m256d by = _mm256_unpacklo_pd(yz02, yz13), bz = _mm256_unpackhi_pd(yz02, yz13);
  const __m256d dx = _mm256_sub_pd(bx, ax), dy = _mm256_sub_pd(by, ay), dz = _mm256_sub_pd(bz, az);
  const __m256d dd = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)), _mm256_mul_pd(dz, dz));
  const __m256d dot = _mm256_add_pd(
      _mm256_add_pd(_mm256_mul_pd(_mm256_sub_pd(px, ax), dx), _mm256_mul_pd(_mm256_sub_pd(py, ay), dy)),
      _mm256_mul_pd(_mm256_sub_pd(pz, az), dz));
  __m256d t = _mm256_div_pd(dot, dd);
  // t < 0 ? 0 : (t > 1 ? 1 : t), then 0 where !(dd > 0) (t may be NaN there).
  t = _mm256_blendv_pd(t, one, _mm256_cmp_pd(t, one, _CMP_GT_OQ));
  t = _mm256_blendv_pd(t, zero, _mm256_cmp_pd(t, zero, _CMP_LT_OQ));
  t = _mm256_and_pd(t, _mm256_cmp_pd(dd, zero, _CMP_GT_OQ));
  const __m256d ex = _mm256_sub_pd(_mm256_add_pd(ax, _mm256_mul_pd(t, dx)), px);
  const __m256d ey = _mm256_sub_pd(_mm256_add_pd(ay, _mm256_mul_pd(t, dy)), py);
  const __m256d ez = _mm256_sub_pd(_mm256_add_pd(az, _mm256_mul_pd(t, dz)), pz);
  const __m256d ee = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(ex, ex), _mm256_mul_pd(ey, ey)), _mm256_mul_pd(ez, ez));
  return _mm256_sub_pd(_mm256_sub_pd(_mm256_sqrt_pd(ee), radius), inflation);
}

/// nearest_link_scalar, four links at a time: every lane keeps its first smallest (strictly
/// smaller replaces), then the smallest over the lanes, ties to the smaller index.
__attribute__((target("avx2"))) inline NearestLink nearest_link_avx2(const double* joints, const int* links,
                                                                     int count, const double* p, double radius,
                                                                     double inflation) noexcept {
  const __m256d px = _mm256_set1_pd(p[0]), py = _mm256_set1_pd(p[1]), pz = _mm256_set1_pd(p[2]);
  const __m256d vradius = _mm256_set1_pd(radius), vinflation = _mm256_set1_pd(inflation);
  __m256d best = _mm256_set1_pd(std::numeric_limits<double>::infinity()), best_index = _mm256_set1_pd(-1.0);
  __m256d index = _mm256_setr_pd(0.0, 1.0, 2.0, 3.0);
  const __m256d four = _mm256_set1_pd(4.0);
  const auto at = [&](int k) { return joints + 3 * static_cast<long>(links[k]); };
  int k = 0;
  for (; k + 4 <= count; k += 4) {
    const __m256d clearance = link_clearances_avx2(at(k), at(k + 1), at(k + 2), at(k + 3), px, py, pz, vradius, vinflation);
    const __m256d smaller = _mm256_cmp_pd(clearance, best, _CMP_LT_OQ);
    best = _mm256_blendv_pd(best, clearance, smaller);
    best_index = _mm256_blendv_pd(best_index, index, smaller);
    index = _mm256_add_pd(index, four);
  }
  if (k < count) {  // one to three more: link k again in the other lanes, its value replaced by NaN there
    const double* ab0 = at(k);
    __m256d clearance = link_clearances_avx2(ab0, k + 1 < count ? at(k + 1) : ab0, k + 2 < count ? at(k + 2) : ab0, ab0,
                                             px, py, pz, vradius, vinflation);
    clearance = _mm256_blendv_pd(_mm256_set1_pd(std::numeric_limits<double>::quiet_NaN()), clearance,
                                 _mm256_cmp_pd(index, _mm256_set1_pd(static_cast<double>(count)), _CMP_LT_OQ));
    const __m256d smaller = _mm256_cmp_pd(clearance, best, _CMP_LT_OQ);
    best = _mm256_blendv_pd(best, clearance, smaller);
    best_index = _mm256_blendv_pd(best_index, index, smaller);
  }
  alignas(32) double lane[4], lane_index[4];
  _mm256_store_pd(lane, best);
  _mm256_store_pd(lane_index, best_index);
  NearestLink out;
  for (int j = 0; j < 4; ++j)
    if (lane_index[j] >= 0.0 && (lane[j] < out.clearance || (lane[j] == out.clearance && lane_index[j] < out.index)))
      out = NearestLink{lane[j], static_cast<int>(lane_index[j])};
  return out;
}
#endif

/// nearest_link_scalar, with AVX2 where the CPU has it (the same result).
inline NearestLink nearest_link(const double* joints, const int* links, int count, const double* p, double radius,
                                double inflation) noexcept {
#if defined(__x86_64__) && defined(__GNUC__)
  if (cpu_has_avx2()) return nearest_link_avx2(joints, links, count, p, radius, inflation);
#endif
  return nearest_link_scalar(joints, links, count, p, radius, inflation);
}

}  // namespace snakeplan::detail
