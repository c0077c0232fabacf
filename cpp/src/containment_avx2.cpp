// plainly_contained_crossings4: link_containment_excess's fast path (tank.cpp) for four links per
// AVX2 register. Only the function marked AVX2 uses AVX2; it runs only when the CPU reports it.
#include "containment_avx2.hpp"

#include <limits>

#include "cpu_features.hpp"
#include "joint_scan_avx2.hpp"

namespace snakeplan::detail {

#if SNAKEPLAN_HAS_AVX2_PIECES

namespace {

SNAKEPLAN_AVX2 inline __m256d lanes(const Vec3* const p[4], int c) {
  return _mm256_set_pd((*p[3])[c], (*p[2])[c], (*p[1])[c], (*p[0])[c]);
}

// All of x, y, z within [lo, hi] (false on NaN, as Eigen's array comparisons).
SNAKEPLAN_AVX2 inline __m256d in_box(__m256d x, __m256d y, __m256d z, const Vec3& lo, const Vec3& hi) {
  return _mm256_and_pd(
      _mm256_and_pd(_mm256_and_pd(_mm256_cmp_pd(x, _mm256_set1_pd(lo.x()), _CMP_GE_OQ),
                                  _mm256_cmp_pd(y, _mm256_set1_pd(lo.y()), _CMP_GE_OQ)),
                    _mm256_cmp_pd(z, _mm256_set1_pd(lo.z()), _CMP_GE_OQ)),
      _mm256_and_pd(_mm256_and_pd(_mm256_cmp_pd(x, _mm256_set1_pd(hi.x()), _CMP_LE_OQ),
                                  _mm256_cmp_pd(y, _mm256_set1_pd(hi.y()), _CMP_LE_OQ)),
                    _mm256_cmp_pd(z, _mm256_set1_pd(hi.z()), _CMP_LE_OQ)));
}

// |v - (v . r) r|^2 <= allowed2, Eigen's order.
SNAKEPLAN_AVX2 inline __m256d near_axis(__m256d vx, __m256d vy, __m256d vz, const Vec3& r, __m256d allowed2) {
  const __m256d rx = _mm256_set1_pd(r.x()), ry = _mm256_set1_pd(r.y()), rz = _mm256_set1_pd(r.z());
  const __m256d along = avx2::dot3(vx, vy, vz, rx, ry, rz);
  const __m256d px = _mm256_sub_pd(vx, _mm256_mul_pd(along, rx)), py = _mm256_sub_pd(vy, _mm256_mul_pd(along, ry)),
                pz = _mm256_sub_pd(vz, _mm256_mul_pd(along, rz));
  return _mm256_cmp_pd(avx2::dot3(px, py, pz, px, py, pz), allowed2, _CMP_LE_OQ);
}

SNAKEPLAN_AVX2 int crossings4(const ContainmentLimits& limits, const Vec3* const a[4], const Vec3* const b[4]) {
  const __m256d ax = lanes(a, 0), ay = lanes(a, 1), az = lanes(a, 2), bx = lanes(b, 0), by = lanes(b, 1), bz = lanes(b, 2);
  const __m256d floor = _mm256_set1_pd(limits.floor);
  const __m256d a_below = _mm256_cmp_pd(az, floor, _CMP_LT_OQ), b_below = _mm256_cmp_pd(bz, floor, _CMP_LT_OQ);
  const int crossing = _mm256_movemask_pd(_mm256_xor_pd(a_below, b_below));
  if (crossing == 0) return 0;
  // below = a where a is below, else b; above the other.
  const __m256d lx = _mm256_blendv_pd(bx, ax, a_below), ly = _mm256_blendv_pd(by, ay, a_below),
                lz = _mm256_blendv_pd(bz, az, a_below);
  const __m256d hx = _mm256_blendv_pd(ax, bx, a_below), hy = _mm256_blendv_pd(ay, by, a_below),
                hz = _mm256_blendv_pd(az, bz, a_below);
  const __m256d t = _mm256_div_pd(_mm256_sub_pd(floor, lz), _mm256_sub_pd(hz, lz));
  const __m256d cx = _mm256_add_pd(lx, _mm256_mul_pd(t, _mm256_sub_pd(hx, lx)));
  const __m256d cy = _mm256_add_pd(ly, _mm256_mul_pd(t, _mm256_sub_pd(hy, ly)));
  const __m256d cz = floor;
  const Vec3& e = limits.entrance;
  const __m256d ex = _mm256_set1_pd(e.x()), ey = _mm256_set1_pd(e.y()), ez = _mm256_set1_pd(e.z());
  const __m256d allowed2 = _mm256_set1_pd(limits.allowed * limits.allowed);
  const __m256d fx = _mm256_sub_pd(cx, ex), fy = _mm256_sub_pd(cy, ey), fz = _mm256_sub_pd(cz, ez);
  const __m256d inside = _mm256_and_pd(
      _mm256_and_pd(in_box(hx, hy, hz, limits.lo, limits.hi), in_box(cx, cy, cz, limits.lo, limits.hi)),
      _mm256_and_pd(_mm256_and_pd(_mm256_cmp_pd(avx2::dot3(fx, fy, fz, fx, fy, fz), allowed2, _CMP_LE_OQ),
                                  near_axis(_mm256_sub_pd(lx, ex), _mm256_sub_pd(ly, ey), _mm256_sub_pd(lz, ez),
                                            limits.rail, allowed2)),
                    near_axis(fx, fy, fz, limits.rail, allowed2)));
  return crossing & _mm256_movemask_pd(inside);
}

}  // namespace

int plainly_contained_crossings4(const ContainmentLimits& limits, const Vec3* const a[4], const Vec3* const b[4]) noexcept {
  const double allowed2 = limits.allowed * limits.allowed;
  // link_containment_excess takes its fast path only when allowed^2 is a normal finite number.
  if (!cpu_has_avx2() || !(limits.allowed > 0.0 && allowed2 >= std::numeric_limits<double>::min() &&
                             allowed2 <= std::numeric_limits<double>::max()))
    return 0;
  return crossings4(limits, a, b);
}

#else

int plainly_contained_crossings4(const ContainmentLimits&, const Vec3* const[4], const Vec3* const[4]) noexcept { return 0; }

#endif

}  // namespace snakeplan::detail
