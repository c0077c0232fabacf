#pragma once
// The per-joint pass of an evaluation (PathEvaluator::measure_angles_and_containment): each
// joint's bend |u_{i-1} - u_i|^2 (u the unit link directions, u_{-1} the rail), the chord
// deviation of each link and which links the containment check must measure. This is the
// portable scalar kernel; the AVX2 placement kernel (placement_motion_avx2.cpp) does the same
// scan as it places each joint, with the same expressions in the same order (no FMA), so the
// results are bit for bit the same.
#include <cstddef>
#include <cstdint>

#include "snakeplan/types.hpp"

namespace snakeplan::detail {

/// Where a joint lies: in the box [lo, hi] (kInside), else below the floor within the rail
/// cylinder (kOnRail: |v|^2 - (v . axis)^2 <= radius2, v = q - origin), else kElsewhere.
enum JointPlace : unsigned char { kInside = 0, kOnRail = 1, kElsewhere = 2 };

struct JointPlaceTest {
  Vec3 lo, hi;
  double floor = 0.0;
  Vec3 origin, axis;
  double radius2 = 0.0;
};

/// What the scan found over poses [0, poses): the largest bend and its first (pose, joint) in
/// pose-major order (pose -1 if none), and the largest span^2 - l^2 of a link (at least 0).
struct BendScan {
  double worst_bend = -1.0;
  int pose = -1, joint = -1;
  double deviation = 0.0;
};

/// The links the joints' places leave unsettled, as bit masks over blocks of kMaskPoses poses:
/// bit p % kMaskPoses of word (p / kMaskPoses) * n + i is set unless joints i and i + 1 of pose p
/// are both kInside or both kOnRail (then the link is contained: the box and the cylinder are
/// convex); the containment check measures the links whose bit is set.
constexpr int kMaskPoses = 64;

/// Words of the unsettled masks of `poses` poses of n links.
inline size_t unsettled_words(int poses, int n) {
  return static_cast<size_t>((poses + kMaskPoses - 1) / kMaskPoses) * static_cast<size_t>(n);
}

/// joints, arcs: poses x (n + 1), pose-major; writes all unsettled_words(poses, n) words of
/// `unsettled`.
BendScan scan_joints(const Vec3* joints, const double* arcs, int poses, int n, double link_length, const Vec3& rail,
                     const JointPlaceTest& test, uint64_t* unsettled) noexcept;

}  // namespace snakeplan::detail
