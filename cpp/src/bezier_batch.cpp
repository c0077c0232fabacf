// bezier_points: de Casteljau of four parameters at a time. Only the function marked AVX2 uses
// AVX2; it runs only when the CPU reports it.
#include "bezier_batch.hpp"

#include <algorithm>

#include "cpu_features.hpp"
#include "joint_scan_avx2.hpp"

namespace snakeplan::detail {
namespace {

#if SNAKEPLAN_HAS_AVX2_PIECES

// Parameters [0, 4 * (count / 4)) of a curve of M points (M > 0: unrolled for that count, 0: any
// count); returns how many were done. Per lane the scalar expressions: u = 1 - t, then
// work[i] = u * work[i] + t * work[i + 1] per coordinate, level by level.
template <int M>
SNAKEPLAN_AVX2 int bezier_points_avx2(const BezierCurve& curve, const double* ts, int count, Vec3* out) {
  const int m = M > 0 ? M : static_cast<int>(curve.control_points.size());
  constexpr int kCapacity = M > 0 ? M : kMaxBezierOrder + 1;
  const int groups = count / 4;
  for (int g = 0; g < groups; ++g) {
    const __m256d t = _mm256_loadu_pd(ts + 4 * g);
    const __m256d u = _mm256_sub_pd(_mm256_set1_pd(1.0), t);
    __m256d x[kCapacity], y[kCapacity], z[kCapacity];
    for (int i = 0; i < m; ++i) {
      const Vec3& p = curve.control_points[i];
      x[i] = _mm256_set1_pd(p.x()), y[i] = _mm256_set1_pd(p.y()), z[i] = _mm256_set1_pd(p.z());
    }
    for (int level = m - 1; level > 0; --level)
      for (int i = 0; i < level; ++i) {
        x[i] = _mm256_add_pd(_mm256_mul_pd(u, x[i]), _mm256_mul_pd(t, x[i + 1]));
        y[i] = _mm256_add_pd(_mm256_mul_pd(u, y[i]), _mm256_mul_pd(t, y[i + 1]));
        z[i] = _mm256_add_pd(_mm256_mul_pd(u, z[i]), _mm256_mul_pd(t, z[i + 1]));
      }
    alignas(32) double px[4], py[4], pz[4];
    _mm256_store_pd(px, x[0]), _mm256_store_pd(py, y[0]), _mm256_store_pd(pz, z[0]);
    for (int k = 0; k < 4; ++k) out[4 * g + k] = Vec3(px[k], py[k], pz[k]);
  }
  return 4 * groups;
}

int bezier_points_avx2(const BezierCurve& curve, const double* ts, int count, Vec3* out) {
  switch (curve.control_points.size()) {  // the common orders (cubic, quartic) unrolled
    case 4: return bezier_points_avx2<4>(curve, ts, count, out);
    case 5: return bezier_points_avx2<5>(curve, ts, count, out);
    default: return bezier_points_avx2<0>(curve, ts, count, out);
  }
}

#else

int bezier_points_avx2(const BezierCurve&, const double*, int, Vec3*) { return 0; }

#endif

}  // namespace

void bezier_points_scalar(const BezierCurve& curve, const double* ts, int count, Vec3* out) noexcept {
  for (int q = 0; q < count; ++q) out[q] = bezier_point(curve, ts[q]);
}

void bezier_points(const BezierCurve& curve, const double* ts, int count, Vec3* out) noexcept {
  const int done = cpu_has_avx2() ? bezier_points_avx2(curve, ts, count, out) : 0;
  bezier_points_scalar(curve, ts + done, count - done, out + done);
}

}  // namespace snakeplan::detail
