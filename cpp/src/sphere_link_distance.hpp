#pragma once
// Distance from a point to link axes, four links at a time: the clearance pass's sphere case.
// Each result has the very bits of segment_point_distance(a, b, p) (distance.hpp): the same
// operations in the same order on every lane, (x + y) + z for each sum as Eigen's fixed-size
// reduction does, no fused multiply-add, and IEEE division and square root, which are correctly
// rounded in AVX as in scalar code (tests: SphereLinkDistance.*).
#include <cmath>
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

#if defined(__x86_64__) && defined(__GNUC__)
/// link_point_distance for four links (each ab[j] as above) into out[0..3].
__attribute__((target("avx2"))) inline void link_point_distances_avx2(const double* const ab[4], const double* p,
                                                                      double* out) noexcept {
  // Each link's six coordinates as three pairs, lanes (0, 2) and (1, 3) side by side, then
  // unpacked into one coordinate per register, lanes 0..3 in order.
  const __m256d xy02 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(ab[0])), _mm_loadu_pd(ab[2]), 1);
  const __m256d xy13 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(ab[1])), _mm_loadu_pd(ab[3]), 1);
  const __m256d zx02 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(ab[0] + 2)), _mm_loadu_pd(ab[2] + 2), 1);
  const __m256d zx13 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(ab[1] + 2)), _mm_loadu_pd(ab[3] + 2), 1);
  const __m256d yz02 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(ab[0] + 4)), _mm_loadu_pd(ab[2] + 4), 1);
  const __m256d yz13 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(ab[1] + 4)), _mm_loadu_pd(ab[3] + 4), 1);
  const __m256d ax = _mm256_unpacklo_pd(xy02, xy13), ay = _mm256_unpackhi_pd(xy02, xy13);
  const __m256d az = _mm256_unpacklo_pd(zx02, zx13), bx = _mm256_unpackhi_pd(zx02, zx13);
  const __m256d by = _mm256_unpacklo_pd(yz02, yz13), bz = _mm256_unpackhi_pd(yz02, yz13);
  const __m256d px = _mm256_set1_pd(p[0]), py = _mm256_set1_pd(p[1]), pz = _mm256_set1_pd(p[2]);
  const __m256d dx = _mm256_sub_pd(bx, ax), dy = _mm256_sub_pd(by, ay), dz = _mm256_sub_pd(bz, az);
  const __m256d dd = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)), _mm256_mul_pd(dz, dz));
  const __m256d dot = _mm256_add_pd(
      _mm256_add_pd(_mm256_mul_pd(_mm256_sub_pd(px, ax), dx), _mm256_mul_pd(_mm256_sub_pd(py, ay), dy)),
      _mm256_mul_pd(_mm256_sub_pd(pz, az), dz));
  const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
  __m256d k = _mm256_div_pd(dot, dd);
  // k < 0 ? 0 : (k > 1 ? 1 : k), then 0 where !(dd > 0) (k may be NaN there).
  k = _mm256_blendv_pd(k, one, _mm256_cmp_pd(k, one, _CMP_GT_OQ));
  k = _mm256_blendv_pd(k, zero, _mm256_cmp_pd(k, zero, _CMP_LT_OQ));
  k = _mm256_and_pd(k, _mm256_cmp_pd(dd, zero, _CMP_GT_OQ));
  const __m256d ex = _mm256_sub_pd(_mm256_add_pd(ax, _mm256_mul_pd(k, dx)), px);
  const __m256d ey = _mm256_sub_pd(_mm256_add_pd(ay, _mm256_mul_pd(k, dy)), py);
  const __m256d ez = _mm256_sub_pd(_mm256_add_pd(az, _mm256_mul_pd(k, dz)), pz);
  const __m256d ee = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(ex, ex), _mm256_mul_pd(ey, ey)), _mm256_mul_pd(ez, ez));
  _mm256_storeu_pd(out, _mm256_sqrt_pd(ee));
}
#endif

/// link_point_distance for four links, with AVX2 where the CPU has it.
inline void link_point_distances(const double* const ab[4], const double* p, double* out) noexcept {
#if defined(__x86_64__) && defined(__GNUC__)
  if (cpu_has_avx2()) {
    link_point_distances_avx2(ab, p, out);
    return;
  }
#endif
  for (int j = 0; j < 4; ++j) out[j] = link_point_distance(ab[j], p);
}

}  // namespace snakeplan::detail
