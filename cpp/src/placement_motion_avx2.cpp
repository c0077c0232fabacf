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

#include "cpu_features.hpp"
#include "joint_scan_avx2.hpp"
#include "placement_chunk.hpp"

#define SNAKEPLAN_AVX2_KERNEL SNAKEPLAN_HAS_AVX2_PIECES

namespace snakeplan::detail {

#if SNAKEPLAN_AVX2_KERNEL

bool avx2_placement_available() noexcept { return cpu_has_avx2(); }

namespace {

using avx2::dot3;
using avx2::PlaceTest4;

SNAKEPLAN_AVX2 inline __m256d select(__m256d if_false, __m256d if_true, __m256d mask) {
  return _mm256_blendv_pd(if_false, if_true, mask);
}

using chunk::kChunk;
using ChunkState = chunk::State;
using ChunkScan = chunk::Scan;

// The joint scan (evaluation_scan.hpp) done as the joints are placed, on the values stored: the
// bend at joint i + 1 is |u_i - u_{i+1}|^2 with u_i = (joint i+1 - joint i) / l, the expressions of
// scan_joints in its order; the joints come tip first, so each lane keeps the first joint of
// its largest bend by taking equal bends too (>=), which scan_joints' strict > base-first gives.
struct MotionScan {
  PlaceTest4 test;
  __m256d inv_l, l2, rail_x, rail_y, rail_z;
  __m256d deviation;  // per lane: the largest span^2 - l^2 so far
  uint64_t* unsettled;  // the motion's unsettled link masks (evaluation_scan.hpp)
  BendScan* out;
  // The motion's arrays, for the stores of whole groups of four.
  Vec3* joints;
  double* joint_arcs;
  int* joint_segments;
};

static_assert(kChunk == kMaskPoses, "a chunk fills one word of each link's unsettled mask");

// Where the joints of a sweep lie, bit k for lane k (the place_masks of its groups).
struct Places {
  uint64_t inside = 0, rail = 0;
};

SNAKEPLAN_AVX2 inline void add_places(Places* places, __m256d x, __m256d y, __m256d z, const PlaceTest4& test, int k) {
  int inside, rail;
  avx2::place_masks(x, y, z, test, &inside, &rail);
  places->inside |= static_cast<uint64_t>(inside) << k;
  places->rail |= static_cast<uint64_t>(rail) << k;
}

// Lanes whose link from joint `back` to joint `front` the places do not settle: not both inside
// and not both on the rail outside the box (place_of's kInside and kOnRail).
inline uint64_t unsettled_links(const Places& back, const Places& front) {
  return ~((back.inside & front.inside) | (back.rail & ~back.inside & front.rail & ~front.inside));
}

// The places of the tip joints of lanes [k, k + 4), before any link.
SNAKEPLAN_AVX2 inline void scan_tips(MotionScan* scan, ChunkScan* chunk, const ChunkState* tips, int k, Places* places) {
  add_places(places, _mm256_load_pd(tips->x + k), _mm256_load_pd(tips->y + k), _mm256_load_pd(tips->z + k), scan->test, k);
  _mm256_store_pd(chunk->best + k, _mm256_set1_pd(-1.0));
  _mm256_store_pd(chunk->best_joint + k, _mm256_setzero_pd());
}

// Best bend of lanes [k, k + 4) given the bend at `joint`.
SNAKEPLAN_AVX2 inline void take_bend(ChunkScan* chunk, int k, __m256d dx, __m256d dy, __m256d dz, int joint) {
  const __m256d bend = dot3(dx, dy, dz, dx, dy, dz);
  const __m256d best = _mm256_load_pd(chunk->best + k);
  const __m256d better = _mm256_cmp_pd(bend, best, _CMP_GE_OQ);
  _mm256_store_pd(chunk->best + k, _mm256_blendv_pd(best, bend, better));
  _mm256_store_pd(chunk->best_joint + k,
                  _mm256_blendv_pd(_mm256_load_pd(chunk->best_joint + k), _mm256_set1_pd(joint), better));
}

// Link i of lanes [k, k + 4): front = joint i + 1, back = joint i (just placed).
SNAKEPLAN_AVX2 inline void scan_link(MotionScan* scan, ChunkScan* chunk, const ChunkState* front,
                                     const ChunkState* back, const int* segment, int k, int i, int n, size_t at,
                                     size_t stride, int lanes, Places* places) {
  const __m256d bx = _mm256_load_pd(back->x + k), by = _mm256_load_pd(back->y + k), bz = _mm256_load_pd(back->z + k);
  if (lanes == 4)
    avx2::store_joints4(bx, by, bz, _mm256_load_pd(back->arc + k), segment + k, scan->joints, scan->joint_arcs,
                  scan->joint_segments, at, stride);
  const __m256d ux = _mm256_mul_pd(_mm256_sub_pd(_mm256_load_pd(front->x + k), bx), scan->inv_l),
                uy = _mm256_mul_pd(_mm256_sub_pd(_mm256_load_pd(front->y + k), by), scan->inv_l),
                uz = _mm256_mul_pd(_mm256_sub_pd(_mm256_load_pd(front->z + k), bz), scan->inv_l);
  if (i + 1 < n)
    take_bend(chunk, k, _mm256_sub_pd(ux, _mm256_load_pd(chunk->ux + k)), _mm256_sub_pd(uy, _mm256_load_pd(chunk->uy + k)),
              _mm256_sub_pd(uz, _mm256_load_pd(chunk->uz + k)), i + 1);
  _mm256_store_pd(chunk->ux + k, ux);
  _mm256_store_pd(chunk->uy + k, uy);
  _mm256_store_pd(chunk->uz + k, uz);
  const __m256d span = _mm256_sub_pd(_mm256_load_pd(front->arc + k), _mm256_load_pd(back->arc + k));
  const __m256d excess = _mm256_sub_pd(_mm256_mul_pd(span, span), scan->l2);
  // std::max(deviation, excess): excess where deviation < excess.
  scan->deviation = _mm256_blendv_pd(scan->deviation, excess, _mm256_cmp_pd(scan->deviation, excess, _CMP_LT_OQ));
  add_places(places, bx, by, bz, scan->test, k);
}

// The bend at joint 0 (rail to the first link), then the chunk's poses in order into out.
SNAKEPLAN_AVX2 inline void scan_end(MotionScan* scan, ChunkScan* chunk, int p0, int count, int lanes) {
  for (int k = 0; k < lanes; k += 4)
    take_bend(chunk, k, _mm256_sub_pd(scan->rail_x, _mm256_load_pd(chunk->ux + k)),
              _mm256_sub_pd(scan->rail_y, _mm256_load_pd(chunk->uy + k)),
              _mm256_sub_pd(scan->rail_z, _mm256_load_pd(chunk->uz + k)), 0);
  chunk::finish_scan(*chunk, p0, count, scan->out);
}

// Poses [p0, p0 + count), count <= kChunk, joint by joint from the tip back. Each joint in three
// sweeps over the chunk: the window search (scalar), the quadratic of four poses at a time (short
// independent iterations, so the core overlaps the divisions and square roots of several), then
// the few poses whose root lies on an earlier segment, and the stores.
// With a scan (kScan), each joint is scanned once placed.
template <bool kScan>
SNAKEPLAN_AVX2 bool place_chunk(const GuidePath& path, const PathLocation* tips, int p0, int count, int n,
                                double link_length, Vec3* joints, double* joint_arcs, int* joint_segments,
                                MotionScan* scan) {
  constexpr int K = 4;
  const int lanes = (count + K - 1) / K * K;
  const size_t stride = static_cast<size_t>(n) + 1;
  const double l2 = link_length * link_length;
  const double* arc = path.arc.data();
  const double* xyz = path.points.data()->data();  // Vec3 is three packed doubles
  ChunkState buffers[2];
  ChunkState* now = &buffers[0];   // joint i + 1
  ChunkState* next = &buffers[1];  // joint i
  alignas(32) int segment[kChunk];
  chunk::load_tips(path, tips, p0, count, lanes, n, now, segment, joints, joint_arcs, joint_segments);
  [[maybe_unused]] ChunkScan chunk;
  [[maybe_unused]] Places front_places;  // of joint i + 1
  [[maybe_unused]] const uint64_t counted = count == kChunk ? ~uint64_t{0} : (uint64_t{1} << count) - 1;
  if constexpr (kScan)
    for (int k = 0; k < lanes; k += K) scan_tips(scan, &chunk, now, k, &front_places);
  const __m256d zero = _mm256_setzero_pd(), sign = _mm256_set1_pd(-0.0);
  const __m256d vl2 = _mm256_set1_pd(l2), tolerance = _mm256_set1_pd(kNodeTolerance),
                minus_tolerance = _mm256_set1_pd(-kNodeTolerance);
  // placement_window(next_arc, l) = next_arc - l * (1 - 1e-9), the product rounded once here too.
  const double reach = link_length * (1.0 - 1e-9);
  for (int i = n - 1; i >= 0; --i) {
    // (1) skip_to_window_from, pose by pose, from where the previous pose's joint i is.
    chunk::skip_to_windows(arc, lanes, reach, p0 > 0 ? joint_segments[(p0 - 1) * stride + i] : -1, now, segment);
    // (2) solve_on_segment, four poses at a time.
    uint64_t unsolved = 0;  // bit k: lane k's root is not on its segment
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
      unsolved |= static_cast<uint64_t>(_mm256_movemask_pd(solved) ^ ((1 << K) - 1)) << k;
    }
    // (3) solve_behind where the root is on an earlier segment.
    if (unsolved != 0 && !chunk::solve_behind(path, l2, unsolved, now, next, segment)) return false;
    if constexpr (kScan) {
      Places places;
      for (int k = 0; k < lanes; k += K)
        scan_link(scan, &chunk, now, next, segment, k, i, n, (p0 + k) * stride + i, stride, std::min(K, count - k),
                  &places);
      scan->unsettled[static_cast<size_t>(p0 / kChunk) * n + i] = unsettled_links(places, front_places) & counted;
      front_places = places;
    }
    std::swap(now, next);
    // (With a scan, whole groups of four were stored by it.)
    chunk::store_joints(p0, kScan ? count / K * K : 0, count, i, n, now, segment, joints, joint_arcs, joint_segments);
  }
  if constexpr (kScan) scan_end(scan, &chunk, p0, count, lanes);
  return true;
}

}  // namespace

bool place_motion_avx2(const GuidePath& path, const PathLocation* tips, int poses, int num_links, double link_length,
                       Vec3* joints, double* joint_arcs, int* joint_segments) noexcept {
  for (int p0 = 0; p0 < poses; p0 += kChunk)
    if (!place_chunk<false>(path, tips, p0, std::min(kChunk, poses - p0), num_links, link_length, joints, joint_arcs,
                            joint_segments, nullptr))
      return false;
  return true;
}

SNAKEPLAN_AVX2 bool place_and_scan_motion_avx2(const GuidePath& path, const PathLocation* tips, int poses, int num_links,
                                               double link_length, Vec3* joints, double* joint_arcs,
                                               int* joint_segments, const JointPlaceTest& test,
                                               uint64_t* unsettled, BendScan* out) noexcept {
  const Vec3& rail = path.rail_direction;
  MotionScan scan{avx2::broadcast(test),
                  _mm256_set1_pd(1.0 / link_length),
                  _mm256_set1_pd(link_length * link_length),
                  _mm256_set1_pd(rail.x()),
                  _mm256_set1_pd(rail.y()),
                  _mm256_set1_pd(rail.z()),
                  _mm256_set1_pd(out->deviation),
                  unsettled,
                  out,
                  joints,
                  joint_arcs,
                  joint_segments};
  for (int p0 = 0; p0 < poses; p0 += kChunk)
    if (!place_chunk<true>(path, tips, p0, std::min(kChunk, poses - p0), num_links, link_length, joints, joint_arcs,
                           joint_segments, &scan))
      return false;
  alignas(32) double lanes[4];
  _mm256_store_pd(lanes, scan.deviation);
  for (const double d : lanes) out->deviation = std::max(out->deviation, d);
  return true;
}

#else

bool avx2_placement_available() noexcept { return false; }

bool place_motion_avx2(const GuidePath&, const PathLocation*, int, int, double, Vec3*, double*, int*) noexcept {
  return false;
}

bool place_and_scan_motion_avx2(const GuidePath&, const PathLocation*, int, int, double, Vec3*, double*, int*,
                                const JointPlaceTest&, uint64_t*, BendScan*) noexcept {
  return false;
}

#endif

}  // namespace snakeplan::detail
