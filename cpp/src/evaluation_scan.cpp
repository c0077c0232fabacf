// The per-joint pass of an evaluation, scalar (see evaluation_scan.hpp).
#include "evaluation_scan.hpp"

#include <algorithm>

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

}  // namespace

BendScan scan_joints(const Vec3* joints, const double* arcs, int poses, int n, double link_length, const Vec3& rail,
                     const JointPlaceTest& test, uint64_t* unsettled) noexcept {
  BendScan out;
  std::fill(unsettled, unsettled + unsettled_words(poses, n), uint64_t{0});
  const size_t stride = static_cast<size_t>(n) + 1;
  const double inv_l = 1.0 / link_length, l2 = link_length * link_length;
  for (int p = 0; p < poses; ++p) {
    const Vec3* joint = &joints[p * stride];
    const double* arc = &arcs[p * stride];
    uint64_t* word = &unsettled[static_cast<size_t>(p / kMaskPoses) * n];
    const uint64_t bit = uint64_t{1} << (p % kMaskPoses);
    Vec3 previous = rail;
    JointPlace back = place_of(joint[0], test);
    for (int i = 0; i < n; ++i) {
      const Vec3 u = (joint[i + 1] - joint[i]) * inv_l;
      const double bend = (previous - u).squaredNorm();
      if (bend > out.worst_bend) out = {bend, p, i, out.deviation};
      previous = u;
      const double span = arc[i + 1] - arc[i];
      out.deviation = std::max(out.deviation, span * span - l2);
      const JointPlace front = place_of(joint[i + 1], test);
      if (!(back == front && back != kElsewhere)) word[i] |= bit;
      back = front;
    }
  }
  return out;
}

}  // namespace snakeplan::detail
