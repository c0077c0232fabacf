#pragma once
// The scalar steps of the vector placement kernels (placement_motion_avx2.cpp, 4 lanes, and
// placement_motion_avx512.cpp, 8 lanes): a chunk of up to kChunk poses placed joint by joint from
// the tip back, its state in structure-of-arrays form. Each step is place_arm's arithmetic
// (placement_step.hpp), so every kernel gives the same bits.
#include <algorithm>
#include <cstdint>

#include "evaluation_scan.hpp"
#include "placement_step.hpp"
#include "snakeplan/placement.hpp"

namespace snakeplan::detail::chunk {

constexpr int kChunk = 64;  // poses placed together; the state lives on the stack

// Per pose of the chunk: the next joint, its arc and the fraction `limit` on its segment.
struct alignas(64) State {
  double x[kChunk], y[kChunk], z[kChunk], arc[kChunk], limit[kChunk];
};

// Per pose of the chunk, for the joint scan: the link in front's unit direction, the largest
// bend so far and its joint.
struct alignas(64) Scan {
  double ux[kChunk], uy[kChunk], uz[kChunk], best[kChunk], best_joint[kChunk];
};

/// The tips of poses [p0, p0 + lanes) into `now` and segment (lanes past count repeat the last
/// pose and are not stored), and the stored tip joints of the first count.
inline void load_tips(const GuidePath& path, const PathLocation* tips, int p0, int count, int lanes, int n,
                      State* now, int* segment, Vec3* joints, double* joint_arcs, int* joint_segments) {
  const size_t stride = static_cast<size_t>(n) + 1;
  for (int k = 0; k < lanes; ++k) {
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
}

/// skip_to_window_from for every lane, pose by pose, from where the previous pose's joint is
/// (`previous`: that segment for the chunk's first pose, -1 if none). The hint only changes the
/// cost: arc is nondecreasing, so the answer is the last segment before s starting at or before
/// the window wherever the search starts.
inline void skip_to_windows(const double* arc, int lanes, double reach, int previous, State* now, int* segment) {
  if (previous < 0) previous = 1 << 30;  // no hint: start at s - 1, as skip_to_window does
  for (int k = 0; k < lanes; ++k) {
    const int s = segment[k];
    const double window = now->arc[k] - reach;  // placement_window, the product rounded once
    if (s > 0 && arc[s] > window) {
      // The answer is where the previous pose's joint was, or (most often: the tip moved one
      // point) the segment after it; that guess is checked first, in one predictable branch.
      // arc[s] > window, so no search reaches s: h + 1 <= s needs no bound check.
      int h = std::min(previous + 1, s - 1);
      if (!(arc[h] <= window && !(arc[h + 1] <= window))) {
        h = std::min(previous, s - 1);
        if (arc[h] <= window) {
          while (arc[h + 1] <= window) ++h;
        } else {
          while (h > 0 && arc[h] > window) --h;
        }
      }
      segment[k] = h;
      now->limit[k] = 1.0;
    }
    previous = segment[k];
  }
}

/// solve_behind for the lanes set in `unsolved` (their root is on an earlier segment than the
/// window's): solve_joint from the segment before, from the joint in front. False if the
/// polyline ran out.
inline bool solve_behind(const GuidePath& path, double l2, uint64_t unsolved, const State* now, State* next,
                         int* segment) {
  for (; unsolved != 0; unsolved &= unsolved - 1) {
    const int k = __builtin_ctzll(unsolved);
    if (segment[k] == 0) return false;
    PlacementCursor c{segment[k] - 1, 1.0, Vec3(now->x[k], now->y[k], now->z[k]), now->arc[k]};
    if (!solve_joint(path, l2, &c)) return false;
    segment[k] = c.segment;
    next->x[k] = c.next.x(), next->y[k] = c.next.y(), next->z[k] = c.next.z();
    next->arc[k] = c.next_arc, next->limit[k] = c.limit;
  }
  return true;
}

/// Joint i of lanes [from, count) (held in `now`) to the motion's arrays.
inline void store_joints(int p0, int from, int count, int i, int n, const State* now, const int* segment, Vec3* joints,
                         double* joint_arcs, int* joint_segments) {
  const size_t stride = static_cast<size_t>(n) + 1;
  for (int k = from; k < count; ++k) {
    const size_t at = (p0 + k) * stride + i;
    joints[at] = Vec3(now->x[k], now->y[k], now->z[k]);
    joint_arcs[at] = now->arc[k];
    joint_segments[at] = segment[k];
  }
}

/// The chunk's largest bends into out, poses in order (strict >: the first pose keeps a tie).
inline void finish_scan(const Scan& scan, int p0, int count, BendScan* out) {
  for (int k = 0; k < count; ++k)
    if (scan.best[k] > out->worst_bend) *out = {scan.best[k], p0 + k, static_cast<int>(scan.best_joint[k]), out->deviation};
}

}  // namespace snakeplan::detail::chunk
