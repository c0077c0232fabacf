#pragma once
// The per-joint pass of an evaluation (PathEvaluator::measure_angles_and_containment): each
// joint's bend |u_{i-1} - u_i|^2 (u the unit link directions, u_{-1} the rail), the chord
// deviation of each link and where each joint lies for the containment fast path. A portable
// scalar kernel and an AVX2 one (four poses per register, chosen at run time), computing the
// same expressions in the same order (no FMA), so the results are bit for bit the same.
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

enum class ScanKernel { Automatic, Scalar, Avx2 };

/// joints, arcs: poses x (n + 1), pose-major; places receives poses x (n + 1) JointPlace values.
BendScan scan_joints(ScanKernel kernel, const Vec3* joints, const double* arcs, int poses, int n, double link_length,
                     const Vec3& rail, const JointPlaceTest& test, unsigned char* places) noexcept;

/// Bit i set for each link i < n (1 <= n <= 64) that its joints' places do not settle as
/// contained (place[i] != place[i + 1], or kElsewhere), lowest bit first. Reads place[0, n + 8):
/// pad the places by 8 bytes past the last pose.
uint64_t links_to_measure(const unsigned char* place, int n) noexcept;

/// True if this build has the AVX2 kernel and the CPU can run it.
bool avx2_scan_available() noexcept;

}  // namespace snakeplan::detail
