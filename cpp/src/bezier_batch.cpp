// bezier_uniform_points, chords_and_points: four values at a time. Only the functions marked AVX2
// use AVX2; they run only when the CPU reports it.
#include "bezier_batch.hpp"

#include "cpu_features.hpp"
#include "joint_scan_avx2.hpp"

namespace snakeplan::detail {
namespace {

#if SNAKEPLAN_HAS_AVX2_PIECES

// Points [0, 4 * (count / 4)) of a curve of M control points (M > 0: unrolled for that count, 0:
// any count); returns how many were done. Per lane the scalar expressions: t = k / portions,
// u = 1 - t, then work[i] = u * work[i] + t * work[i + 1], level by level, one coordinate at a
// time (for the unrolled orders its m values stay in registers).
template <int M>
SNAKEPLAN_AVX2 int bezier_uniform_avx2(const BezierCurve& curve, int first, int count, int portions, double* x,
                                       double* y, double* z) {
  const int groups = count / 4;
  if (groups == 0) return 0;
  const int m = M > 0 ? M : static_cast<int>(curve.control_points.size());
  constexpr int kCapacity = M > 0 ? M : kMaxBezierOrder + 1;
  const double* control = curve.control_points.front().data();  // Vec3 is three packed doubles
  double* const out[3] = {x, y, z};
  const __m256d divisor = _mm256_set1_pd(static_cast<double>(portions));
  __m128i k = _mm_add_epi32(_mm_set1_epi32(first), _mm_setr_epi32(0, 1, 2, 3));
  __m256d broadcast[3][kCapacity];  // each control coordinate in every lane, read from memory by the multiplies
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < m; ++i) broadcast[c][i] = _mm256_broadcast_sd(control + 3 * i + c);
  for (int g = 0; g < groups; ++g) {
    const __m256d t = _mm256_div_pd(_mm256_cvtepi32_pd(k), divisor);
    const __m256d u = _mm256_sub_pd(_mm256_set1_pd(1.0), t);
    k = _mm_add_epi32(k, _mm_set1_epi32(4));
    for (int c = 0; c < 3; ++c) {
      __m256d w[kCapacity];
      for (int i = 0; i < m; ++i) w[i] = broadcast[c][i];
      for (int level = m - 1; level > 0; --level)
        for (int i = 0; i < level; ++i) w[i] = _mm256_add_pd(_mm256_mul_pd(u, w[i]), _mm256_mul_pd(t, w[i + 1]));
      _mm256_storeu_pd(out[c] + 4 * g, w[0]);
    }
  }
  return 4 * groups;
}

int bezier_uniform_avx2(const BezierCurve& curve, int first, int count, int portions, double* x, double* y,
                        double* z) {
  switch (curve.control_points.size()) {  // the common orders (cubic, quartic) unrolled
    case 4: return bezier_uniform_avx2<4>(curve, first, count, portions, x, y, z);
    case 5: return bezier_uniform_avx2<5>(curve, first, count, portions, x, y, z);
    default: return bezier_uniform_avx2<0>(curve, first, count, portions, x, y, z);
  }
}

// Chords and points [0, 4 * (count / 4)): chord[q] = sqrt((dx * dx + dy * dy) + dz * dz), Eigen's
// norm of a Vec3, and points[q] the point it ends at, written as three packed doubles.
SNAKEPLAN_AVX2 int chords_and_points_avx2(const double* x, const double* y, const double* z, int count,
                                          double* chord, Vec3* points) {
  const int groups = count / 4;
  for (int g = 0; g < groups; ++g) {
    const int i = 4 * g;
    double* xyz = points[i].data();  // Vec3 is three packed doubles
    const __m256d px = _mm256_loadu_pd(x + i + 1), py = _mm256_loadu_pd(y + i + 1), pz = _mm256_loadu_pd(z + i + 1);
    const __m256d dx = _mm256_sub_pd(px, _mm256_loadu_pd(x + i));
    const __m256d dy = _mm256_sub_pd(py, _mm256_loadu_pd(y + i));
    const __m256d dz = _mm256_sub_pd(pz, _mm256_loadu_pd(z + i));
    const __m256d squared =
        _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)), _mm256_mul_pd(dz, dz));
    _mm256_storeu_pd(chord + i, _mm256_sqrt_pd(squared));
    // (x0 x1 x2 x3), (y..), (z..) -> x0 y0 z0 x1 | y1 z1 x2 y2 | z2 x3 y3 z3
    const __m256d xy = _mm256_unpacklo_pd(px, py);     // x0 y0 x2 y2
    const __m256d yz = _mm256_unpackhi_pd(py, pz);     // y1 z1 y3 z3
    const __m256d zx = _mm256_blend_pd(pz, px, 0b1010);  // z0 x1 z2 x3
    _mm256_storeu_pd(xyz, _mm256_permute2f128_pd(xy, zx, 0x20));
    _mm256_storeu_pd(xyz + 4, _mm256_permute2f128_pd(yz, xy, 0x30));
    _mm256_storeu_pd(xyz + 8, _mm256_permute2f128_pd(zx, yz, 0x31));
  }
  return 4 * groups;
}

#else

int bezier_uniform_avx2(const BezierCurve&, int, int, int, double*, double*, double*) { return 0; }
int chords_and_points_avx2(const double*, const double*, const double*, int, double*, Vec3*) { return 0; }

#endif

}  // namespace

void bezier_uniform_points_scalar(const BezierCurve& curve, int first, int count, int portions, double* x, double* y,
                                  double* z) noexcept {
  for (int q = 0; q < count; ++q) {
    const Vec3 p = bezier_point(curve, static_cast<double>(first + q) / portions);
    x[q] = p.x(), y[q] = p.y(), z[q] = p.z();
  }
}

void bezier_uniform_points(const BezierCurve& curve, int first, int count, int portions, double* x, double* y,
                           double* z) noexcept {
  const int done = cpu_has_avx2() ? bezier_uniform_avx2(curve, first, count, portions, x, y, z) : 0;
  bezier_uniform_points_scalar(curve, first + done, count - done, portions, x + done, y + done, z + done);
}

void chords_and_points_scalar(const double* x, const double* y, const double* z, int count, double* chord,
                              Vec3* points) noexcept {
  for (int q = 0; q < count; ++q) {
    points[q] = Vec3(x[q + 1], y[q + 1], z[q + 1]);
    chord[q] = (points[q] - Vec3(x[q], y[q], z[q])).norm();
  }
}

void chords_and_points(const double* x, const double* y, const double* z, int count, double* chord,
                       Vec3* points) noexcept {
  const int done = cpu_has_avx2() ? chords_and_points_avx2(x, y, z, count, chord, points) : 0;
  chords_and_points_scalar(x + done, y + done, z + done, count - done, chord + done, points + done);
}

}  // namespace snakeplan::detail
