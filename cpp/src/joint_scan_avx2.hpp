#pragma once
// AVX2 pieces of the joint scan (evaluation_scan.hpp) that the placement kernel does as it places
// each joint (placement_motion_avx2.cpp): where four joints lie and their stores; and, for every
// AVX2 kernel (Bezier samples, containment, stop locations too), the AVX2 target macros and
// Eigen's order of a 3-vector dot product. Include only from a file whose callers check the CPU
// for AVX2 at run time; the functions are marked target("avx2").
#include <cstddef>
#include <cstdint>

#include "evaluation_scan.hpp"

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define SNAKEPLAN_HAS_AVX2_PIECES 1
#include <immintrin.h>

#define SNAKEPLAN_AVX2 __attribute__((target("avx2")))

namespace snakeplan::detail::avx2 {

// (x x' + y y') + z z': Eigen's order for Vector3d::dot and squaredNorm.
SNAKEPLAN_AVX2 inline __m256d dot3(__m256d ax, __m256d ay, __m256d az, __m256d bx, __m256d by, __m256d bz) {
  return _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(ax, bx), _mm256_mul_pd(ay, by)), _mm256_mul_pd(az, bz));
}

// JointPlaceTest broadcast to four lanes.
struct PlaceTest4 {
  __m256d lo_x, lo_y, lo_z, hi_x, hi_y, hi_z, floor, origin_x, origin_y, origin_z, axis_x, axis_y, axis_z, radius2;
};

SNAKEPLAN_AVX2 inline PlaceTest4 broadcast(const JointPlaceTest& test) {
  return {_mm256_set1_pd(test.lo.x()),     _mm256_set1_pd(test.lo.y()),     _mm256_set1_pd(test.lo.z()),
          _mm256_set1_pd(test.hi.x()),     _mm256_set1_pd(test.hi.y()),     _mm256_set1_pd(test.hi.z()),
          _mm256_set1_pd(test.floor),      _mm256_set1_pd(test.origin.x()), _mm256_set1_pd(test.origin.y()),
          _mm256_set1_pd(test.origin.z()), _mm256_set1_pd(test.axis.x()),   _mm256_set1_pd(test.axis.y()),
          _mm256_set1_pd(test.axis.z()),   _mm256_set1_pd(test.radius2)};
}

// Where four joints lie (place_of in evaluation_scan.cpp), as 4-bit lane masks: *inside (bit k:
// lane k in the box) and *rail (below the floor within the rail cylinder, whether or not inside;
// place_of's kOnRail is rail & ~inside).
SNAKEPLAN_AVX2 inline void place_masks(__m256d x, __m256d y, __m256d z, const PlaceTest4& t, int* inside, int* rail) {
  const __m256d in = _mm256_and_pd(
      _mm256_and_pd(_mm256_and_pd(_mm256_cmp_pd(x, t.lo_x, _CMP_GE_OQ), _mm256_cmp_pd(y, t.lo_y, _CMP_GE_OQ)),
                    _mm256_and_pd(_mm256_cmp_pd(z, t.lo_z, _CMP_GE_OQ), _mm256_cmp_pd(x, t.hi_x, _CMP_LE_OQ))),
      _mm256_and_pd(_mm256_cmp_pd(y, t.hi_y, _CMP_LE_OQ), _mm256_cmp_pd(z, t.hi_z, _CMP_LE_OQ)));
  *inside = _mm256_movemask_pd(in);
  const __m256d below = _mm256_cmp_pd(z, t.floor, _CMP_LT_OQ);
  *rail = 0;
  if (_mm256_movemask_pd(below) != 0) {  // the rail test only matters below the floor
    const __m256d vx = _mm256_sub_pd(x, t.origin_x), vy = _mm256_sub_pd(y, t.origin_y), vz = _mm256_sub_pd(z, t.origin_z);
    const __m256d along = dot3(vx, vy, vz, t.axis_x, t.axis_y, t.axis_z);
    const __m256d near = _mm256_cmp_pd(_mm256_sub_pd(dot3(vx, vy, vz, vx, vy, vz), _mm256_mul_pd(along, along)),
                                       t.radius2, _CMP_LE_OQ);
    *rail = _mm256_movemask_pd(_mm256_and_pd(below, near));
  }
}

// Joint i of four consecutive poses (the first at `at`, then every `stride`) to a motion's arrays
// (joints, arcs, segments), from registers: what the placement kernels' store loop writes.
SNAKEPLAN_AVX2 inline void store_joints4(__m256d x, __m256d y, __m256d z, __m256d arc, const int* segment, Vec3* joints,
                                         double* joint_arcs, int* joint_segments, size_t at, size_t stride) {
  const __m256d xy02 = _mm256_unpacklo_pd(x, y), xy13 = _mm256_unpackhi_pd(x, y);
  const __m128d z01 = _mm256_castpd256_pd128(z), z23 = _mm256_extractf128_pd(z, 1);
  const __m128d a01 = _mm256_castpd256_pd128(arc), a23 = _mm256_extractf128_pd(arc, 1);
  double* d = joints[at].data();
  _mm_storeu_pd(d, _mm256_castpd256_pd128(xy02)), _mm_storel_pd(d + 2, z01);
  d += 3 * stride;
  _mm_storeu_pd(d, _mm256_castpd256_pd128(xy13)), _mm_storeh_pd(d + 2, z01);
  d += 3 * stride;
  _mm_storeu_pd(d, _mm256_extractf128_pd(xy02, 1)), _mm_storel_pd(d + 2, z23);
  d += 3 * stride;
  _mm_storeu_pd(d, _mm256_extractf128_pd(xy13, 1)), _mm_storeh_pd(d + 2, z23);
  _mm_storel_pd(joint_arcs + at, a01), _mm_storeh_pd(joint_arcs + at + stride, a01);
  _mm_storel_pd(joint_arcs + at + 2 * stride, a23), _mm_storeh_pd(joint_arcs + at + 3 * stride, a23);
  const __m128i segments = _mm_loadu_si128(reinterpret_cast<const __m128i*>(segment));
  joint_segments[at] = _mm_cvtsi128_si32(segments);
  joint_segments[at + stride] = _mm_extract_epi32(segments, 1);
  joint_segments[at + 2 * stride] = _mm_extract_epi32(segments, 2);
  joint_segments[at + 3 * stride] = _mm_extract_epi32(segments, 3);
}

}  // namespace snakeplan::detail::avx2

#else
#define SNAKEPLAN_HAS_AVX2_PIECES 0
#endif
