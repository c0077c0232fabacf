#include <algorithm>
#include <cmath>
#include <limits>

#include "snakeplan/tank.hpp"
#include "validation.hpp"

namespace snakeplan {
namespace {

using detail::str;

Outcome bad(Status status, const std::string& what) { return Outcome::error(status, "tank." + what); }

double outside_box(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).norm();
}

double off_axis(const Vec3& p, const Vec3& origin, const Vec3& axis) {
  const Vec3 v = p - origin;
  return (v - v.dot(axis) * axis).norm();
}

}  // namespace

Outcome validate(const Tank& tank) {
  const char* axis[] = {"x", "y", "z"};
  if (!detail::finite(tank.min_corner)) return bad(Status::ErrorNonFinite, "min_corner is not finite");
  if (!detail::finite(tank.max_corner)) return bad(Status::ErrorNonFinite, "max_corner is not finite");
  if (!detail::finite(tank.entrance)) return bad(Status::ErrorNonFinite, "entrance is not finite");
  const std::string too_large = " is larger than " + str(kMaxMagnitude) + " (cm), where distances overflow";
  if (!detail::bounded(tank.min_corner)) return bad(Status::ErrorInvalidWorkspace, "min_corner" + too_large);
  if (!detail::bounded(tank.max_corner)) return bad(Status::ErrorInvalidWorkspace, "max_corner" + too_large);
  if (!detail::bounded(tank.entrance)) return bad(Status::ErrorInvalidWorkspace, "entrance" + too_large);
  for (int c = 0; c < 3; ++c)
    if (!(tank.max_corner[c] > tank.min_corner[c]))
      return bad(Status::ErrorInvalidWorkspace, std::string("max_corner.") + axis[c] + " (" + str(tank.max_corner[c]) +
                                                    ") must be > min_corner." + axis[c] + " (" + str(tank.min_corner[c]) +
                                                    "): the tank box is empty or inverted");
  if (!std::isfinite(tank.entrance_diameter)) return bad(Status::ErrorNonFinite, "entrance_diameter is not finite");
  if (tank.entrance_diameter > kMaxMagnitude) return bad(Status::ErrorInvalidWorkspace, "entrance_diameter" + too_large);
  if (!(tank.entrance_diameter > 0.0))
    return bad(Status::ErrorInvalidWorkspace, "entrance_diameter must be > 0 (got " + str(tank.entrance_diameter) + ")");
  if (!std::isfinite(tank.wall_clearance)) return bad(Status::ErrorNonFinite, "wall_clearance is not finite");
  if (tank.wall_clearance < 0.0)
    return bad(Status::ErrorInvalidWorkspace, "wall_clearance must be >= 0 (got " + str(tank.wall_clearance) + ")");
  const Vec3 extent = tank.max_corner - tank.min_corner;
  if (2.0 * tank.wall_clearance >= std::min(extent.x(), extent.y()) || tank.wall_clearance >= extent.z())
    return bad(Status::ErrorInvalidWorkspace, "wall_clearance " + str(tank.wall_clearance) + " leaves no room in a tank of " +
                                                  str(extent) + "");
  const double floor_tolerance = 1e-9 * std::max(1.0, extent.maxCoeff());
  if (std::abs(tank.entrance.z() - tank.min_corner.z()) > floor_tolerance)
    return bad(Status::ErrorInvalidWorkspace, "entrance " + str(tank.entrance) + " must lie on the floor z = " +
                                                  str(tank.min_corner.z()));
  const double r = tank.entrance_radius();
  for (int c = 0; c < 2; ++c)
    if (tank.entrance[c] - r < tank.min_corner[c] || tank.entrance[c] + r > tank.max_corner[c])
      return bad(Status::ErrorInvalidWorkspace, "entrance hole (centre " + str(tank.entrance) + ", radius " + str(r) +
                                                    ") must lie within the floor along " + axis[c]);
  return Outcome::success();
}

ContainmentLimits::ContainmentLimits(const Tank& tank, double link_radius, const Vec3& rail_direction)
    : lo(tank.interior().min_corner),
      hi(tank.interior().max_corner),
      floor(tank.min_corner.z()),
      entrance(tank.entrance),
      rail(rail_direction),
      allowed(tank.entrance_radius() - link_radius) {}

ContainmentExcess link_containment_excess(const Tank& tank, double link_radius, const Vec3& rail_direction,
                                          const Vec3& a, const Vec3& b) noexcept {
  return link_containment_excess(ContainmentLimits(tank, link_radius, rail_direction), a, b);
}

ContainmentExcess link_containment_excess(const ContainmentLimits& limits, const Vec3& a, const Vec3& b) noexcept {
  const double floor = limits.floor;
  const Vec3& lo = limits.lo;
  const Vec3& hi = limits.hi;
  const Vec3& entrance = limits.entrance;
  const Vec3& rail_direction = limits.rail;
  const double allowed = limits.allowed;
  ContainmentExcess out;
  const bool a_below = a.z() < floor, b_below = b.z() < floor;
  if (!a_below && !b_below) {
    out.workspace = std::max(outside_box(a, lo, hi), outside_box(b, lo, hi));
    return out;
  }
  if (a_below && b_below) {
    out.entrance = std::max(0.0, std::max(off_axis(a, entrance, rail_direction), off_axis(b, entrance, rail_direction)) -
                                     allowed);
    return out;
  }
  // The link crosses the floor plane: split it at the crossing point.
  const Vec3& below = a_below ? a : b;
  const Vec3& above = a_below ? b : a;
  const double t = (floor - below.z()) / (above.z() - below.z());
  Vec3 crossing = below + t * (above - below);
  crossing.z() = floor;
  // The usual case, without square roots: above and the crossing in the box, and the three
  // radial distances within `allowed`. Then both excesses are exactly 0 as below: outside_box is
  // +0 for a point in the box, and sqrt is monotone with sqrt(fl(r * r)) == r (r > 0, no
  // overflow), so |v|^2 <= fl(allowed^2) gives |v| <= allowed and max(0, |v| - allowed) == 0.
  const double allowed2 = allowed * allowed;
  if (allowed > 0.0 && allowed2 >= std::numeric_limits<double>::min() && allowed2 <= std::numeric_limits<double>::max()) {
    const Vec3 from_entrance = crossing - entrance;
    const Vec3 v_below = below - entrance, v_crossing = from_entrance;
    const bool in_box = (above.array() >= lo.array()).all() && (above.array() <= hi.array()).all() &&
                        (crossing.array() >= lo.array()).all() && (crossing.array() <= hi.array()).all();
    if (in_box && from_entrance.squaredNorm() <= allowed2 &&
        (v_below - v_below.dot(rail_direction) * rail_direction).squaredNorm() <= allowed2 &&
        (v_crossing - v_crossing.dot(rail_direction) * rail_direction).squaredNorm() <= allowed2)
      return out;
  }
  out.workspace = std::max(outside_box(above, lo, hi), outside_box(crossing, lo, hi));
  const double radial = std::max({(crossing - entrance).norm(), off_axis(below, entrance, rail_direction),
                                  off_axis(crossing, entrance, rail_direction)});
  out.entrance = std::max(0.0, radial - allowed);
  return out;
}

}  // namespace snakeplan
