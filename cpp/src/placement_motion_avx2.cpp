// place_motion's AVX2 kernel: the four poses of a group in the four lanes of one register.
//
// Bit-identical to place_arm: every lane computes solve_joint's expressions in the same order
// ((x x' + y y') + z z' as Eigen's 3-vector dot product does), IEEE add, multiply, divide and
// square root are correctly rounded whatever the register width, comparisons are the ordered
// ones of C++ (false on NaN), clamp is a select as in std::clamp (keeping -0), and there is no
// FMA (the function targets "avx2" only, so no multiply-add can be formed). The few joints whose
// root is not on the segment the window search lands on go through the scalar solve_joint.
//
// Only the functions marked AVX2 below use AVX2 instructions; this file is compiled for the
// baseline ISA, and place_motion calls the kernel only when the CPU reports AVX2 at run time.
#include "placement_motion_kernels.hpp"

#include <algorithm>

#include "placement_step.hpp"

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define SNAKEPLAN_AVX2_KERNEL 1
#include <immintrin.h>
#else
#define SNAKEPLAN_AVX2_KERNEL 0
#endif

namespace snakeplan::detail {

#if SNAKEPLAN_AVX2_KERNEL

bool avx2_placement_available() noexcept {
  static const bool available = __builtin_cpu_supports("avx2");
  return available;
}

#define SNAKEPLAN_AVX2 __attribute__((target("avx2")))

namespace {

SNAKEPLAN_AVX2 inline __m256d select(__m256d if_false, __m256d if_true, __m256d mask) {
  return _mm256_blendv_pd(if_false, if_true, mask);
}

// (x x' + y y') + z z': Eigen's order for Vector3d::dot and squaredNorm.
SNAKEPLAN_AVX2 inline __m256d dot3(__m256d ax, __m256d ay, __m256d az, __m256d bx, __m256d by, __m256d bz) {
  return _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(ax, bx), _mm256_mul_pd(ay, by)), _mm256_mul_pd(az, bz));
}

// Poses placed together (16 groups of four); the state lives on the stack.
constexpr int kChunk = 64;

// The state of a chunk's poses, structure of arrays: per pose the next joint, its arc and the
// fraction `limit` on its segment.
struct alignas(32) ChunkState {
  double x[kChunk], y[kChunk], z[kChunk], arc[kChunk], limit[kChunk];
};

// Poses [p0, p0 + count), count <= kChunk, joint by joint from the tip back. Each joint in three
// sweeps over the chunk: the window search (scalar), the quadratic of four poses at a time (short
// independent iterations, so the core overlaps the divisions and square roots of several), then
// the few poses whose root lies on an earlier segment, and the stores.
SNAKEPLAN_AVX2 bool place_chunk(const GuidePath& path, const PathLocation* tips, int p0, int count, int n,
                                double link_length, Vec3* joints, double* joint_arcs, int* joint_segments) {
  constexpr int K = 4;
  const int lanes = (count + K - 1) / K * K;
  const size_t stride = static_cast<size_t>(n) + 1;
  const double l2 = link_length * link_length;
  const double* arc = path.arc.data();
  const double* xyz = path.points.data()->data();  // Vec3 is three packed doubles
  ChunkState buffers[2];
  ChunkState* now = &buffers[0];   // joint i + 1
  ChunkState* next = &buffers[1];  // joint i
  alignas(16) int segment[kChunk];
  int unsolved[kChunk / K];
  for (int k = 0; k < lanes; ++k) {
    // Lanes past the chunk's poses repeat its last pose and are not stored.
    const PathLocation& tip = tips[p0 + std::min(k, count - 1)];
    const Vec3 q = point_of(path, tip);
    now->x[k] = q.x(), now->y[k] = q.y(), now->z[k] = q.z();
    now->arc[k] = arc_of(path, tip);
    now->limit[k] = tip.fraction;
    segment[k] = tip.segment;
    if (k < count) {
      const size_t at = (p0 + k) * stride + n;
      joints[at] = q;
      joint_arcs[at] = now->arc[k];
      joint_segments[at] = tip.segment;
    }
  }
  const __m256d zero = _mm256_setzero_pd(), sign = _mm256_set1_pd(-0.0);
  const __m256d vl2 = _mm256_set1_pd(l2), tolerance = _mm256_set1_pd(kNodeTolerance),
                minus_tolerance = _mm256_set1_pd(-kNodeTolerance);
  // placement_window(next_arc, l) = next_arc - l * (1 - 1e-9), the product rounded once here too.
  const double reach = link_length * (1.0 - 1e-9);
  for (int i = n - 1; i >= 0; --i) {
    // (1) skip_to_window_from, pose by pose, from where the previous pose's joint i is.
    int previous = p0 > 0 ? joint_segments[(p0 - 1) * stride + i] : -1;
    for (int k = 0; k < lanes; ++k) {
      const int s = segment[k];
      const double window = now->arc[k] - reach;
      if (s > 0 && arc[s] > window) {
        int h = previous >= 0 ? std::clamp(previous, 0, s - 1) : s - 1;
        if (arc[h] <= window) {
          while (h + 1 < s && arc[h + 1] <= window) ++h;
        } else {
          while (h > 0 && arc[h] > window) --h;
        }
        segment[k] = h;
        now->limit[k] = 1.0;
      }
      previous = segment[k];
    }
    // (2) solve_on_segment, four poses at a time.
    for (int k = 0; k < lanes; k += K) {
      const int* j = segment + k;
      const __m256d vlimit = _mm256_load_pd(now->limit + k);
      // The segments' ends: (a, b.x) and (b.y, b.z) of each lane, transposed into a, w = b - a.
      const double* e0 = xyz + 3 * j[0];
      const double* e1 = xyz + 3 * j[1];
      const double* e2 = xyz + 3 * j[2];
      const double* e3 = xyz + 3 * j[3];
      const __m256d r0 = _mm256_loadu_pd(e0), r1 = _mm256_loadu_pd(e1), r2 = _mm256_loadu_pd(e2), r3 = _mm256_loadu_pd(e3);
      const __m256d t0 = _mm256_unpacklo_pd(r0, r1), t1 = _mm256_unpackhi_pd(r0, r1), t2 = _mm256_unpacklo_pd(r2, r3),
                    t3 = _mm256_unpackhi_pd(r2, r3);
      const __m256d ax = _mm256_permute2f128_pd(t0, t2, 0x20), az = _mm256_permute2f128_pd(t0, t2, 0x31),
                    ay = _mm256_permute2f128_pd(t1, t3, 0x20), bx = _mm256_permute2f128_pd(t1, t3, 0x31);
      const __m256d u0 = _mm256_set_m128d(_mm_loadu_pd(e2 + 4), _mm_loadu_pd(e0 + 4)),
                    u1 = _mm256_set_m128d(_mm_loadu_pd(e3 + 4), _mm_loadu_pd(e1 + 4));
      const __m256d wx = _mm256_sub_pd(bx, ax), wy = _mm256_sub_pd(_mm256_unpacklo_pd(u0, u1), ay),
                    wz = _mm256_sub_pd(_mm256_unpackhi_pd(u0, u1), az);
      const __m256d c0 = _mm256_set_m128d(_mm_loadu_pd(arc + j[2]), _mm_loadu_pd(arc + j[0])),
                    c1 = _mm256_set_m128d(_mm_loadu_pd(arc + j[3]), _mm_loadu_pd(arc + j[1]));
      const __m256d arc0 = _mm256_unpacklo_pd(c0, c1);
      const __m256d arc_span = _mm256_sub_pd(_mm256_unpackhi_pd(c0, c1), arc0);
      const __m256d ww = dot3(wx, wy, wz, wx, wy, wz);
      const __m256d dx = _mm256_sub_pd(ax, _mm256_load_pd(now->x + k)), dy = _mm256_sub_pd(ay, _mm256_load_pd(now->y + k)),
                    dz = _mm256_sub_pd(az, _mm256_load_pd(now->z + k));
      const __m256d half_b = dot3(wx, wy, wz, dx, dy, dz);
      const __m256d cc = _mm256_sub_pd(dot3(dx, dy, dz, dx, dy, dz), vl2);
      const __m256d disc = _mm256_sub_pd(_mm256_mul_pd(half_b, half_b), _mm256_mul_pd(ww, cc));
      const __m256d root_disc = _mm256_sqrt_pd(disc);
      const __m256d minus_half_b = _mm256_xor_pd(half_b, sign);
      const __m256d denom = _mm256_add_pd(minus_half_b, root_disc);
      // f = half_b <= 0 ? (denom > 0 ? cc / denom : 0) : (-half_b - root_disc) / ww, one division.
      const __m256d near_root = _mm256_cmp_pd(half_b, zero, _CMP_LE_OQ);
      const __m256d quotient = _mm256_div_pd(select(_mm256_sub_pd(minus_half_b, root_disc), cc, near_root),
                                             select(ww, denom, near_root));
      __m256d f = select(quotient, zero, _mm256_andnot_pd(_mm256_cmp_pd(denom, zero, _CMP_GT_OQ), near_root));
      const __m256d solved =
          _mm256_and_pd(_mm256_and_pd(_mm256_cmp_pd(ww, zero, _CMP_GT_OQ), _mm256_cmp_pd(disc, zero, _CMP_GE_OQ)),
                        _mm256_and_pd(_mm256_cmp_pd(f, minus_tolerance, _CMP_GE_OQ),
                                      _mm256_cmp_pd(f, _mm256_add_pd(vlimit, tolerance), _CMP_LE_OQ)));
      // std::clamp(f, 0, limit): f < 0 ? 0 : limit < f ? limit : f.
      f = select(f, zero, _mm256_cmp_pd(f, zero, _CMP_LT_OQ));
      f = select(f, vlimit, _mm256_cmp_pd(vlimit, f, _CMP_LT_OQ));
      _mm256_store_pd(next->x + k, _mm256_add_pd(ax, _mm256_mul_pd(f, wx)));
      _mm256_store_pd(next->y + k, _mm256_add_pd(ay, _mm256_mul_pd(f, wy)));
      _mm256_store_pd(next->z + k, _mm256_add_pd(az, _mm256_mul_pd(f, wz)));
      _mm256_store_pd(next->arc + k, _mm256_add_pd(arc0, _mm256_mul_pd(f, arc_span)));
      _mm256_store_pd(next->limit + k, f);
      unsolved[k / K] = _mm256_movemask_pd(solved) ^ ((1 << K) - 1);
    }
    // (3) solve_behind where the root is on an earlier segment: solve_joint from the segment
    // before, from the joint in front.
    for (int g = 0; g < lanes / K; ++g) {
      for (int m = unsolved[g], k = g * K; m != 0; m >>= 1, ++k) {
        if (!(m & 1)) continue;
        if (segment[k] == 0) return false;
        PlacementCursor c{segment[k] - 1, 1.0, Vec3(now->x[k], now->y[k], now->z[k]), now->arc[k]};
        if (!solve_joint(path, l2, &c)) return false;
        segment[k] = c.segment;
        next->x[k] = c.next.x(), next->y[k] = c.next.y(), next->z[k] = c.next.z();
        next->arc[k] = c.next_arc, next->limit[k] = c.limit;
      }
    }
    std::swap(now, next);
    for (int k = 0; k < count; ++k) {
      const size_t at = (p0 + k) * stride + i;
      joints[at] = Vec3(now->x[k], now->y[k], now->z[k]);
      joint_arcs[at] = now->arc[k];
      joint_segments[at] = segment[k];
    }
  }
  return true;
}

}  // namespace

bool place_motion_avx2(const GuidePath& path, const PathLocation* tips, int poses, int num_links, double link_length,
                       Vec3* joints, double* joint_arcs, int* joint_segments) noexcept {
  for (int p0 = 0; p0 < poses; p0 += kChunk)
    if (!place_chunk(path, tips, p0, std::min(kChunk, poses - p0), num_links, link_length, joints, joint_arcs,
                     joint_segments))
      return false;
  return true;
}

#else

bool avx2_placement_available() noexcept { return false; }

bool place_motion_avx2(const GuidePath&, const PathLocation*, int, int, double, Vec3*, double*, int*) noexcept {
  return false;
}

#endif

}  // namespace snakeplan::detail
