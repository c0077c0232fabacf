#include "snakeplan/manipulator.hpp"

#include "validation.hpp"

namespace snakeplan {

Outcome validate(const Manipulator& arm) {
  using detail::str;
  if (arm.num_links < 1)
    return Outcome::error(Status::ErrorInvalidLinkCount,
                          "manipulator.num_links must be >= 1 (got " + str(arm.num_links) + ")");
  if (!std::isfinite(arm.link_length))
    return Outcome::error(Status::ErrorNonFinite, "manipulator.link_length is not finite");
  if (arm.link_length <= 0.0)
    return Outcome::error(Status::ErrorInvalidLinkLength,
                          "manipulator.link_length must be > 0 (got " + str(arm.link_length) + ")");
  if (!std::isfinite(arm.diameter))
    return Outcome::error(Status::ErrorNonFinite, "manipulator.diameter is not finite");
  if (arm.diameter <= 0.0)
    return Outcome::error(Status::ErrorInvalidDiameter,
                          "manipulator.diameter must be > 0 (got " + str(arm.diameter) + ")");
  if (!std::isfinite(arm.theta_max))
    return Outcome::error(Status::ErrorNonFinite, "manipulator.theta_max is not finite");
  if (arm.theta_max <= 0.0 || arm.theta_max >= kPi)
    return Outcome::error(Status::ErrorInvalidThetaMax,
                          "manipulator.theta_max must be in (0, 180) degrees (got " +
                              str(rad_to_deg(arm.theta_max)) + " deg)");
  if (!std::isfinite(arm.feed_limit))
    return Outcome::error(Status::ErrorNonFinite, "manipulator.feed_limit is not finite");
  return Outcome::success();
}

}  // namespace snakeplan
