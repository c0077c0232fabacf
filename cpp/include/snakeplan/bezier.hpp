#pragma once
#include "snakeplan/enum_names.hpp"
#include "snakeplan/status.hpp"
#include "snakeplan/types.hpp"

namespace snakeplan {

/// Highest Bezier order the engine evaluates without allocation.
constexpr int kMaxBezierOrder = 24;

/// A Bezier curve of order m = control_points.size() - 1 (Eq. 1-2), t in [0, 1].
struct BezierCurve {
  Points control_points;
  int order() const { return static_cast<int>(control_points.size()) - 1; }
};

/// Consecutive segments, the end of one being the start of the next.
struct BezierChain {
  std::vector<BezierCurve> segments;
};

Outcome validate(const BezierCurve& curve);
Outcome validate(const BezierChain& chain);

/// B(t) by de Casteljau's algorithm (stable for any order up to kMaxBezierOrder).
Vec3 bezier_point(const BezierCurve& curve, double t);
/// B'(t) (Eq. 14): the order m-1 curve of differences m (P_{i+1} - P_i).
Vec3 bezier_derivative(const BezierCurve& curve, double t);
/// Arc length of B over [t0, t1] by composite Gauss-Legendre quadrature of |B'|.
double bezier_arc_length(const BezierCurve& curve, double t0 = 0.0, double t1 = 1.0);

enum class Sampling : int {
  UniformT = 0,          ///< t_k = k / portions (the paper)
  UniformArcLength = 1,  ///< equal arc length between consecutive samples
};
inline constexpr std::array<EnumName<Sampling>, 2> kSamplingNames = {
    {{Sampling::UniformT, "uniform_t"}, {Sampling::UniformArcLength, "arc_length"}}};

/// Parameters t_0 = 0 < ... < t_portions = 1 of the samples of one curve.
std::vector<double> sample_parameters(const BezierCurve& curve, int portions, Sampling sampling);
/// The points at those parameters (portions + 1 points).
Points sample_curve(const BezierCurve& curve, int portions, Sampling sampling);

}  // namespace snakeplan
