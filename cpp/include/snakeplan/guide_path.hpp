#pragma once
#include "snakeplan/bezier.hpp"
#include "snakeplan/manipulator.hpp"

namespace snakeplan {

struct GuideOptions {
  int portions_per_segment = 60;       ///< Tip stops per Bezier segment (paper: 60 portions).
  Sampling sampling = Sampling::UniformT;
  double max_spacing = 0.0;            ///< If > 0, refine between stops so no chord exceeds it.
  Vec3 rail_direction = Vec3(0, 0, 1); ///< Direction in which the base feeds the arm (unit).
};

/// The polyline the whole arm follows (Sec. 3.2): the rail below the entrance, then the sampled
/// curve. The tip stops at `stops[k]` at time step k; the arm starts with its tip at the
/// entrance (step 0) and its base `arm_length` below it on the rail.
struct GuidePath {
  Points points;                ///< Rail start, entrance, curve samples (and refinements).
  std::vector<double> arc;      ///< Cumulative arc length, arc[0] = 0.
  std::vector<int> stops;       ///< Index in `points` of the tip at each time step.
  int entrance_index = 0;       ///< Index of the entrance (start of the curve).
  Vec3 rail_direction = Vec3(0, 0, 1);
  double rest_base_arc = 0.0;   ///< Arc position of the base at step 0 (s = 0).

  int num_steps() const { return static_cast<int>(stops.size()); }
  double entrance_arc() const { return arc[entrance_index]; }
  double total_length() const { return arc.back(); }
};

/// Builds the guide path for a chain (rail included). Fails on invalid input or zero length.
Outcome build_guide_path(const BezierChain& chain, const Manipulator& arm,
                         const GuideOptions& options, GuidePath* out);

/// A guide path from an arbitrary polyline (no rail added); every point is a stop.
Outcome guide_path_from_polyline(const Points& polyline, GuidePath* out);

/// Largest distance between consecutive guide points on the curve part (not the rail).
double max_curve_spacing(const GuidePath& path);

/// The point at arc position `s` (clamped to the path); `segment_hint` speeds up the search.
Vec3 point_at_arc(const GuidePath& path, double s, int* segment = nullptr);

}  // namespace snakeplan
