#pragma once
// The tank workspace W of Sec. 4.1 with its entrance hole in the floor, its validation and the
// containment of a link axis in it.
#include "snakeplan/status.hpp"
#include "snakeplan/types.hpp"

namespace snakeplan {

/// An axis-aligned box [min_corner, max_corner].
struct AxisBox {
  Vec3 min_corner = Vec3::Zero();
  Vec3 max_corner = Vec3::Zero();
};

/// The tank: an axis-aligned box whose floor (z = min_corner.z) holds the entrance hole.
/// Paper: 120 x 80 x 30 cm, origin at the entrance centre on the floor, z up.
struct Tank {
  Vec3 min_corner{-60, -40, 0};
  Vec3 max_corner{60, 40, 30};
  Vec3 entrance{0, 0, 0};         ///< Centre of the hole; must lie on the floor.
  double entrance_diameter = 10;  ///< Hole diameter (paper: 10 cm).
  /// The link axes keep this distance from the side walls and the ceiling. The floor is exempt:
  /// targets lie on it (paper: (50, 30, 0)) and the arm enters through it.
  double wall_clearance = 0;

  double entrance_radius() const { return 0.5 * entrance_diameter; }
  /// The region the link axes may occupy above the floor: the box shrunk by wall_clearance at
  /// the four side walls and the ceiling, the floor exempt (the one home of that shrink).
  AxisBox interior() const {
    return {Vec3(min_corner.x() + wall_clearance, min_corner.y() + wall_clearance, min_corner.z()),
            max_corner - Vec3::Constant(wall_clearance)};
  }
};

/// Checks every field; the message names the first bad one.
Outcome validate(const Tank& tank);

/// Where and how far a link axis leaves the allowed region (values > 0 are violations).
struct ContainmentExcess {
  double workspace = 0.0;  ///< Largest distance of the axis part above the floor outside W.
  double entrance = 0.0;   ///< Largest radial excess of the crossing point or the part below
                           ///< the floor over (entrance radius - link radius).
};

/// Containment of the link axis a-b. Above the floor plane the axis must lie in the tank box
/// shrunk by wall_clearance (floor exempt); where it crosses the floor plane, the crossing point
/// must be within entrance_radius - link_radius of the entrance centre; below the floor every
/// point must be within that radius of the rail axis (the line through the entrance along
/// rail_direction, a unit vector). Exact: each excess is convex along the segment, so its
/// maximum is at the ends of the clipped pieces.
ContainmentExcess link_containment_excess(const Tank& tank, double link_radius,
                                          const Vec3& rail_direction, const Vec3& a,
                                          const Vec3& b) noexcept;

/// What link_containment_excess tests, derived from the tank once for many links.
struct ContainmentLimits {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  ///< the interior box (Tank::interior)
  double floor = 0.0;
  Vec3 entrance = Vec3::Zero();
  Vec3 rail = Vec3::UnitZ();  ///< the rail direction (unit)
  double allowed = 0.0;       ///< entrance radius - link radius
  ContainmentLimits() = default;
  ContainmentLimits(const Tank& tank, double link_radius, const Vec3& rail_direction);
};

/// link_containment_excess with its limits computed once (the same values, bit for bit).
ContainmentExcess link_containment_excess(const ContainmentLimits& limits, const Vec3& a, const Vec3& b) noexcept;

}  // namespace snakeplan
