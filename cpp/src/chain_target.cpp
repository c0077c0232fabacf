#include "snakeplan/chain_target.hpp"

#include <algorithm>
#include <cmath>

#include "snakeplan/joint_commands.hpp"
#include "validation.hpp"

namespace snakeplan {

Outcome validate(const TargetApproach& t, const std::string& name) {
  using detail::str;
  if (!detail::finite(t.direction))
    return Outcome::error(Status::ErrorNonFinite, name + ".approach is not finite: " + str(t.direction));
  if (!std::isfinite(t.tolerance) || t.tolerance < 0.0 || t.tolerance > 0.5 * kPi)
    return Outcome::error(Status::ErrorInvalidParameter, name + ".tolerance must be in [0, 90] deg (got " +
                                                             str(rad_to_deg(t.tolerance)) + " deg)");
  if (!std::isfinite(t.standoff) || t.standoff < 0.0)
    return Outcome::error(Status::ErrorInvalidParameter, name + ".standoff must be finite and >= 0 (got " +
                                                             str(t.standoff) + ")");
  if (t.standoff > 0.0 && !t.has_direction())
    return Outcome::error(Status::ErrorInvalidParameter, name + ".standoff needs an approach direction");
  return Outcome::success();
}

Outcome validate(const ChainTarget& t, const std::string& name) {
  if (!detail::finite(t.at)) return Outcome::error(Status::ErrorNonFinite, name + ".at is not finite: " + detail::str(t.at));
  return validate(t.how(), name);
}

Outcome validate(const ApproachConstraint& c, int num_segments) {
  using detail::str;
  if (c.segment < 0 || c.segment >= num_segments)
    return Outcome::error(Status::ErrorInvalidParameter, "approach constraint segment " + str(c.segment) +
                                                             " is not in [0, " + str(num_segments) + ")");
  if (!detail::finite(c.direction) || std::abs(c.direction.norm() - 1.0) > 1e-9)
    return Outcome::error(Status::ErrorInvalidParameter, "approach constraint direction must be a finite unit vector (got " +
                                                             str(c.direction) + ")");
  if (!std::isfinite(c.tolerance) || c.tolerance < 0.0 || c.tolerance > 0.5 * kPi)
    return Outcome::error(Status::ErrorInvalidParameter, "approach constraint tolerance must be in [0, pi/2] rad (got " +
                                                             str(c.tolerance) + ")");
  return Outcome::success();
}

Vec3 end_direction(const BezierCurve& curve) {
  const Points& p = curve.control_points;
  if (p.size() < 2) return Vec3::Zero();
  const Vec3& end = p.back();
  double scale = 0.0;
  for (const Vec3& q : p) scale = std::max(scale, q.cwiseAbs().maxCoeff());
  const double tiny = 1e-14 * std::max(1.0, scale);
  for (size_t j = 2; j <= p.size(); ++j) {
    const Vec3 d = end - p[p.size() - j];
    if (d.norm() > tiny) return d.normalized();
  }
  return Vec3::Zero();
}

ApproachExcess approach_excess(const BezierChain& chain, const std::vector<ApproachConstraint>& constraints) {
  ApproachExcess worst;
  for (size_t c = 0; c < constraints.size(); ++c) {
    const ApproachConstraint& k = constraints[c];
    if (k.segment < 0 || k.segment >= static_cast<int>(chain.segments.size())) continue;
    const Vec3 d = end_direction(chain.segments[k.segment]);
    const double angle = d.squaredNorm() > 0.0 ? angle_between(d, k.direction) : kPi;
    const double excess = std::max(0.0, angle - k.tolerance);
    if (worst.segment < 0 || excess > worst.excess || (worst.excess == 0.0 && excess == 0.0 && angle > worst.angle)) {
      worst.excess = excess;
      worst.angle = angle;
      worst.segment = k.segment;
    }
  }
  return worst;
}

}  // namespace snakeplan
