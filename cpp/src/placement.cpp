#include "snakeplan/placement.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "cpu_features.hpp"
#include "joint_scan_avx2.hpp"
#include "placement_step.hpp"

namespace snakeplan {
namespace {

#if SNAKEPLAN_HAS_AVX2_PIECES

static_assert(sizeof(PathLocation) == 16 && offsetof(PathLocation, fraction) == 8, "two locations per register");

// Locations [0, 4 * (count / 4)) of guide points index[q]: per lane index > 0 ? {index - 1, 1.0}
// : {0, 0.0}, the segment widened to 64 bits (its upper half fills the padding); returns how many.
SNAKEPLAN_AVX2 int locate_points_avx2(const int* index, int count, PathLocation* out) {
  const __m256d one = _mm256_set1_pd(1.0);
  const int groups = count / 4;
  for (int g = 0; g < groups; ++g) {
    const __m128i i = _mm_loadu_si128(reinterpret_cast<const __m128i*>(index + 4 * g));
    const __m128i positive = _mm_cmpgt_epi32(i, _mm_setzero_si128());
    const __m256i segment = _mm256_cvtepu32_epi64(_mm_and_si128(_mm_sub_epi32(i, _mm_set1_epi32(1)), positive));
    const __m256d wide = _mm256_castsi256_pd(_mm256_cvtepi32_epi64(positive));  // all ones where index > 0
    const __m256i fraction = _mm256_castpd_si256(_mm256_and_pd(wide, one));
    const __m256i even = _mm256_unpacklo_epi64(segment, fraction), odd = _mm256_unpackhi_epi64(segment, fraction);
    __m256i* to = reinterpret_cast<__m256i*>(out + 4 * g);
    _mm256_storeu_si256(to, _mm256_permute2x128_si256(even, odd, 0x20));
    _mm256_storeu_si256(to + 1, _mm256_permute2x128_si256(even, odd, 0x31));
  }
  return 4 * groups;
}

#else

int locate_points_avx2(const int*, int, PathLocation*) { return 0; }

#endif

}  // namespace

PathLocation locate_arc(const GuidePath& path, double s) noexcept {
  int j = 0;
  point_at_arc(path, s, &j);
  const double length = path.arc[j + 1] - path.arc[j];
  const double f = length > 0.0 ? std::clamp((s - path.arc[j]) / length, 0.0, 1.0) : 1.0;
  return {j, f};
}

void locate_stops(const GuidePath& path, int first, int count, PathLocation* out) noexcept {
  const int* index = path.stops.data() + first;
  const int done = detail::cpu_has_avx2() ? locate_points_avx2(index, count, out) : 0;
  for (int q = done; q < count; ++q) out[q] = locate_point(path, index[q]);
}

Status place_arm(const GuidePath& path, const PathLocation& tip, int num_links,
                 double link_length, Vec3* joints, double* joint_arcs) noexcept {
  const double l2 = link_length * link_length;
  detail::PlacementCursor c{tip.segment, tip.fraction, point_of(path, tip), arc_of(path, tip)};
  joints[num_links] = c.next;
  if (joint_arcs) joint_arcs[num_links] = c.next_arc;
  for (int i = num_links - 1; i >= 0; --i) {
    detail::skip_to_window(path, detail::placement_window(c.next_arc, link_length), &c);
    if (!detail::solve_joint(path, l2, &c)) return Status::ErrorPathTooShort;
    joints[i] = c.next;
    if (joint_arcs) joint_arcs[i] = c.next_arc;
  }
  return Status::Ok;
}

}  // namespace snakeplan
