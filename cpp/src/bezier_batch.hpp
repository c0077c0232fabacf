#pragma once
// build_guide_path's samples, several at a time: the points of one Bezier curve at t = k / portions
// by bezier_point's de Casteljau, the chords between consecutive points by Eigen's norm, four
// per AVX2 register when the CPU has it, the same operations in the same order (no FMA), so every
// value is the one-at-a-time code's bit for bit. Points are passed as coordinate arrays.
#include "snakeplan/bezier.hpp"

namespace snakeplan::detail {

/// (x[q], y[q], z[q]) = bezier_point(curve, static_cast<double>(first + q) / portions) for
/// q < count (curve valid: 1 to kMaxBezierOrder + 1 points; portions >= 1).
void bezier_uniform_points(const BezierCurve& curve, int first, int count, int portions, double* x, double* y,
                           double* z) noexcept;
/// The same with the portable scalar code only (the reference the AVX2 kernel is tested against).
void bezier_uniform_points_scalar(const BezierCurve& curve, int first, int count, int portions, double* x, double* y,
                                  double* z) noexcept;

/// For q < count, p[i] = (x[i], y[i], z[i]) (count + 1 points): chord[q] = (p[q + 1] - p[q]).norm()
/// and points[q] = p[q + 1].
void chords_and_points(const double* x, const double* y, const double* z, int count, double* chord,
                       Vec3* points) noexcept;
/// The same with the portable scalar code only.
void chords_and_points_scalar(const double* x, const double* y, const double* z, int count, double* chord,
                              Vec3* points) noexcept;

}  // namespace snakeplan::detail
