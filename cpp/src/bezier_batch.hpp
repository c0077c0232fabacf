#pragma once
// Points of one Bezier curve at several parameters (build_guide_path's samples): bezier_point's
// de Casteljau, four parameters per AVX2 register when the CPU has it, the same operations in the
// same order (no FMA), so each point is bezier_point's bit for bit.
#include "snakeplan/bezier.hpp"

namespace snakeplan::detail {

/// out[q] = bezier_point(curve, ts[q]) for q < count (curve valid: 1 to kMaxBezierOrder + 1 points).
void bezier_points(const BezierCurve& curve, const double* ts, int count, Vec3* out) noexcept;

/// The same with the portable scalar code only (the reference the AVX2 kernel is tested against).
void bezier_points_scalar(const BezierCurve& curve, const double* ts, int count, Vec3* out) noexcept;

}  // namespace snakeplan::detail
