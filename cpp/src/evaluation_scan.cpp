// The per-joint pass of an evaluation: scalar and AVX2 kernels (see evaluation_scan.hpp). Only the
// function marked target("avx2") uses AVX2; it runs only when the CPU reports AVX2.
#include "evaluation_scan.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "cpu_features.hpp"
#include "joint_scan_avx2.hpp"

#define SNAKEPLAN_AVX2_SCAN SNAKEPLAN_HAS_AVX2_PIECES

namespace snakeplan::detail {
namespace {

// Bitwise & rather than &&: no branches to mispredict where the arm crosses the box's faces.
inline JointPlace place_of(const Vec3& q, const JointPlaceTest& t) {
  const bool inside = (q.x() >= t.lo.x()) & (q.y() >= t.lo.y()) & (q.z() >= t.lo.z()) & (q.x() <= t.hi.x()) &
                      (q.y() <= t.hi.y()) & (q.z() <= t.hi.z());
  const Vec3 v = q - t.origin;
  const double along = v.dot(t.axis);
  const bool on_rail = (q.z() < t.floor) & (v.squaredNorm() - along * along <= t.radius2);
  return inside ? kInside : on_rail ? kOnRail : kElsewhere;
}

// The scan of poses [first, poses), continuing `out`.
void scan_scalar(const Vec3* joints, const double* arcs, int first, int poses, int n, double link_length,
                 const Vec3& rail, const JointPlaceTest& test, unsigned char* places, BendScan* out) {
  const size_t stride = static_cast<size_t>(n) + 1;
  const double inv_l = 1.0 / link_length, l2 = link_length * link_length;
  for (int p = first; p < poses; ++p) {
    const Vec3* joint = &joints[p * stride];
    const double* arc = &arcs[p * stride];
    unsigned char* place = &places[p * stride];
    Vec3 previous = rail;
    place[0] = place_of(joint[0], test);
    for (int i = 0; i < n; ++i) {
      const Vec3 u = (joint[i + 1] - joint[i]) * inv_l;
      const double bend = (previous - u).squaredNorm();
      if (bend > out->worst_bend) *out = {bend, p, i, out->deviation};
      previous = u;
      const double span = arc[i + 1] - arc[i];
      out->deviation = std::max(out->deviation, span * span - l2);
      place[i + 1] = place_of(joint[i + 1], test);
    }
  }
}

#if SNAKEPLAN_AVX2_SCAN

using avx2::dot3;
using avx2::PlaceTest4;

// Joint i of poses p..p+3 as x, y, z registers.
struct Joint4 {
  __m256d x, y, z;
};

SNAKEPLAN_AVX2 inline Joint4 load_joint(const Vec3* joints, size_t stride, int p, int i) {
  const double* a = joints[p * stride + i].data();
  const double* b = joints[(p + 1) * stride + i].data();
  const double* c = joints[(p + 2) * stride + i].data();
  const double* d = joints[(p + 3) * stride + i].data();
  return {_mm256_set_pd(d[0], c[0], b[0], a[0]), _mm256_set_pd(d[1], c[1], b[1], a[1]),
          _mm256_set_pd(d[2], c[2], b[2], a[2])};
}

// place_of for four joints, written to places[at[k]].
SNAKEPLAN_AVX2 inline void place4(const Joint4& q, const PlaceTest4& t, unsigned char* places, const size_t* at) {
  const uint32_t word = avx2::place_word(q.x, q.y, q.z, t);
  for (int k = 0; k < 4; ++k) places[at[k]] = static_cast<unsigned char>(word >> (8 * k));
}

// Poses [0, 4 * (poses / 4)) four at a time; returns the poses scanned.
SNAKEPLAN_AVX2 int scan_avx2(const Vec3* joints, const double* arcs, int poses, int n, double link_length,
                             const Vec3& rail, const JointPlaceTest& test, unsigned char* places, BendScan* out) {
  const size_t stride = static_cast<size_t>(n) + 1;
  const double inv_l = 1.0 / link_length, l2 = link_length * link_length;
  const __m256d vinv_l = _mm256_set1_pd(inv_l), vl2 = _mm256_set1_pd(l2);
  const PlaceTest4 t = avx2::broadcast(test);
  __m256d deviation = _mm256_set1_pd(out->deviation);
  const int groups = poses / 4;
  for (int g = 0; g < groups; ++g) {
    const int p = 4 * g;
    size_t at[4] = {p * stride, (p + 1) * stride, (p + 2) * stride, (p + 3) * stride};
    Joint4 here = load_joint(joints, stride, p, 0);
    place4(here, t, places, at);
    __m256d px = _mm256_set1_pd(rail.x()), py = _mm256_set1_pd(rail.y()), pz = _mm256_set1_pd(rail.z());
    // Per lane: the largest bend so far and its first joint (strict >, as the scalar scan).
    __m256d best = _mm256_set1_pd(-1.0);
    __m256d best_joint = _mm256_setzero_pd();
    for (int i = 0; i < n; ++i) {
      const Joint4 next = load_joint(joints, stride, p, i + 1);
      const __m256d ux = _mm256_mul_pd(_mm256_sub_pd(next.x, here.x), vinv_l),
                    uy = _mm256_mul_pd(_mm256_sub_pd(next.y, here.y), vinv_l),
                    uz = _mm256_mul_pd(_mm256_sub_pd(next.z, here.z), vinv_l);
      const __m256d dx = _mm256_sub_pd(px, ux), dy = _mm256_sub_pd(py, uy), dz = _mm256_sub_pd(pz, uz);
      const __m256d bend = dot3(dx, dy, dz, dx, dy, dz);
      const __m256d better = _mm256_cmp_pd(bend, best, _CMP_GT_OQ);
      best = _mm256_blendv_pd(best, bend, better);
      best_joint = _mm256_blendv_pd(best_joint, _mm256_set1_pd(i), better);
      px = ux, py = uy, pz = uz;
      // at[k] is pose p + k's joint i.
      const __m256d span = _mm256_set_pd(arcs[at[3] + 1] - arcs[at[3]], arcs[at[2] + 1] - arcs[at[2]],
                                         arcs[at[1] + 1] - arcs[at[1]], arcs[at[0] + 1] - arcs[at[0]]);
      const __m256d excess = _mm256_sub_pd(_mm256_mul_pd(span, span), vl2);
      // std::max(deviation, excess): excess where deviation < excess.
      deviation = _mm256_blendv_pd(deviation, excess, _mm256_cmp_pd(deviation, excess, _CMP_LT_OQ));
      for (size_t& a : at) ++a;
      place4(next, t, places, at);
      here = next;
    }
    alignas(32) double lane_best[4], lane_joint[4];
    _mm256_store_pd(lane_best, best);
    _mm256_store_pd(lane_joint, best_joint);
    for (int k = 0; k < 4; ++k)
      if (lane_best[k] > out->worst_bend) *out = {lane_best[k], p + k, static_cast<int>(lane_joint[k]), out->deviation};
  }
  alignas(32) double lanes[4];
  _mm256_store_pd(lanes, deviation);
  for (const double d : lanes) out->deviation = std::max(out->deviation, d);
  return 4 * groups;
}

#endif

}  // namespace

#if SNAKEPLAN_AVX2_SCAN
bool avx2_scan_available() noexcept { return cpu_has_avx2(); }
#else
bool avx2_scan_available() noexcept { return false; }
#endif

uint64_t links_to_measure(const unsigned char* place, int n) noexcept {
  static_assert(kElsewhere == 2 && kInside < 2 && kOnRail < 2, "the masks below");
  uint64_t out = 0;
  for (int i = 0; i < n; i += 8) {
    uint64_t here, next;
    std::memcpy(&here, place + i, 8);
    std::memcpy(&next, place + i + 1, 8);
    // Each byte j: nonzero where places i + j and i + j + 1 differ or the first is kElsewhere (bit 1).
    const uint64_t differ = (here ^ next) | (here & 0x0202020202020202ull);
    uint64_t bytes = (differ | (differ >> 1)) & 0x0101010101010101ull;  // bit 8j: link i + j
    bytes = (bytes * 0x0102040810204080ull) >> 56;  // gather the eight bits into one byte
    out |= bytes << i;
  }
  return n >= 64 ? out : out & ((uint64_t{1} << n) - 1);
}

BendScan scan_joints(ScanKernel kernel, const Vec3* joints, const double* arcs, int poses, int n, double link_length,
                     const Vec3& rail, const JointPlaceTest& test, unsigned char* places) noexcept {
  BendScan out;
  int first = 0;
#if SNAKEPLAN_AVX2_SCAN
  if (kernel != ScanKernel::Scalar && avx2_scan_available())
    first = scan_avx2(joints, arcs, poses, n, link_length, rail, test, places, &out);
#else
  (void)kernel;
#endif
  scan_scalar(joints, arcs, first, poses, n, link_length, rail, test, places, &out);
  return out;
}

}  // namespace snakeplan::detail
