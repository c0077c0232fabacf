#pragma once
// The kernels behind place_motion (placement_motion.cpp): poses placed in lockstep, in portable
// scalar code (four poses at a time) or with AVX2 (64 poses at a time, four per register, chosen
// at run time when the CPU has it). Both compute place_arm's expressions operation for operation
// (no FMA contraction), so every kernel gives the same bits; test_placement pins each against
// place_arm.
#include "evaluation_scan.hpp"
#include "snakeplan/guide_path.hpp"
#include "snakeplan/placement.hpp"

namespace snakeplan::detail {

constexpr int kMotionLanes = 4;  // poses of the scalar kernel in lockstep

enum class PlacementKernel { Automatic, Scalar, Avx2 };

/// True if this build has the AVX2 kernel and the CPU (and OS) can run it.
bool avx2_placement_available() noexcept;

/// place_motion with a chosen kernel (Automatic: AVX2 when available, else scalar; Avx2 when it
/// is not available runs the scalar kernel).
Status place_motion_with(PlacementKernel kernel, const GuidePath& path, const PathLocation* tips, int poses, int num_links,
                         double link_length, Vec3* joints, double* joint_arcs, int* joint_segments,
                         int* failed_pose) noexcept;

/// place_motion_with, then scan_joints of what it placed (the evaluator's first two passes), the
/// same results in one pass where the AVX2 kernel runs (Automatic or Avx2 when available): it
/// scans each joint as it places it. Writes *out (the scan; undefined on failure) and the
/// unsettled link masks as scan_joints does.
Status place_and_scan_motion(PlacementKernel kernel, const GuidePath& path, const PathLocation* tips, int poses,
                             int num_links, double link_length, Vec3* joints, double* joint_arcs, int* joint_segments,
                             const JointPlaceTest& test, uint64_t* unsettled, BendScan* out,
                             int* failed_pose) noexcept;

/// The whole motion with the AVX2 kernel: writes every pose's joints, arcs and segments and
/// returns true, or returns false (outputs partly written) if some pose ran out of polyline, for
/// the scalar kernel to redo the motion and name the pose. Only call when
/// avx2_placement_available().
bool place_motion_avx2(const GuidePath& path, const PathLocation* tips, int poses, int num_links, double link_length,
                       Vec3* joints, double* joint_arcs, int* joint_segments) noexcept;

/// place_motion_avx2 that also scans each joint once placed (place_and_scan_motion's kernel); on
/// false `out` and the masks are partly written.
bool place_and_scan_motion_avx2(const GuidePath& path, const PathLocation* tips, int poses, int num_links,
                                double link_length, Vec3* joints, double* joint_arcs, int* joint_segments,
                                const JointPlaceTest& test, uint64_t* unsettled, BendScan* out) noexcept;

}  // namespace snakeplan::detail
