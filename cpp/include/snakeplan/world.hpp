#pragma once
// The world of Sec. 4.1: the tank workspace W with its entrance hole in the floor, and the
// obstacles, each enclosed in an envelope inflated by the link radius and a safety margin.
// Clearances are measured on the link AXIS: a link is clear of an obstacle when every point of
// its axis is farther than link_radius + safety_margin from the obstacle's surface.
#include <array>
#include <memory>
#include <vector>

#include "snakeplan/status.hpp"
#include "snakeplan/types.hpp"

namespace snakeplan {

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
};

/// Checks every field; the message names the first bad one.
Outcome validate(const Tank& tank);

enum class ObstacleType : int { Sphere = 0, Box = 1, Cylinder = 2, Capsule = 3, Mesh = 4 };
const char* obstacle_type_name(ObstacleType type) noexcept;

/// One obstacle. Its frame is `center` + `rotation` (columns = local axes in world); the shape:
///  Sphere   radius
///  Box      half_extents along the local axes
///  Cylinder radius, `length` = full height along the local z axis, centred on `center`
///  Capsule  radius, `length` = straight part along the local z axis (as fcl::Capsule lz)
///  Mesh     triangles over `vertices` given in the local frame (world = center + R v)
struct Obstacle {
  int id = 0;  ///< >= 0, unique within a world; results name obstacles by id (-1 = none).
  ObstacleType type = ObstacleType::Sphere;
  Vec3 center = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();
  double radius = 0.0;
  Vec3 half_extents = Vec3::Zero();
  double length = 0.0;
  Points vertices;
  std::vector<std::array<int, 3>> triangles;

  static Obstacle sphere(int id, const Vec3& center, double radius);
  static Obstacle box(int id, const Vec3& center, const Vec3& half_extents,
                      const Mat3& rotation = Mat3::Identity());
  /// Axis-aligned box from its corners; validation reports an inverted box (min > max).
  static Obstacle box_from_corners(int id, const Vec3& min_corner, const Vec3& max_corner);
  static Obstacle cylinder(int id, const Vec3& center, double radius, double length,
                           const Mat3& rotation = Mat3::Identity());
  static Obstacle capsule(int id, const Vec3& center, double radius, double length,
                          const Mat3& rotation = Mat3::Identity());
  static Obstacle mesh(int id, Points vertices, std::vector<std::array<int, 3>> triangles,
                       const Vec3& center = Vec3::Zero(), const Mat3& rotation = Mat3::Identity());
};

/// Checks one obstacle; the message names the obstacle (by id), the field and the problem.
Outcome validate(const Obstacle& obstacle);

/// The 42 spheres of Sec. 5 (6 rows of 7, r = 1 cm), ids 0..41 in the paper's order
/// (Obstacle 1 row first, y from -30 to 30).
std::vector<Obstacle> paper_obstacles();

/// A sphere enclosing the obstacle (used for conservative pruning).
struct BoundingSphere {
  Vec3 center = Vec3::Zero();
  double radius = 0.0;
};
BoundingSphere bounding_sphere(const Obstacle& obstacle);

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

/// Tank + obstacles with their envelopes. Static obstacles live in an FCL DynamicAABBTree
/// broadphase; all const member functions are thread-safe. Movable (a moved-from world may only
/// be assigned to or destroyed), not copyable.
class CollisionWorld {
 public:
  /// Validates everything (tank, each obstacle, unique ids, link_radius > 0, margin >= 0, the
  /// link fits through the entrance) and builds the broadphase. `out` is untouched on error.
  static Outcome build(const Tank& tank, std::vector<Obstacle> obstacles, double link_radius,
                       double safety_margin, CollisionWorld* out);

  CollisionWorld();
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  const Tank& tank() const noexcept;
  const std::vector<Obstacle>& obstacles() const noexcept;
  int num_obstacles() const noexcept;
  double link_radius() const noexcept;
  double safety_margin() const noexcept;
  /// link_radius + safety_margin: how far the link axis must stay from an obstacle surface.
  double inflation() const noexcept;
  const BoundingSphere& bound(int index) const noexcept;
  /// Index (into obstacles()) of the obstacle with this id, or -1.
  int index_of_id(int id) const noexcept;

  /// Signed clearance of the link axis a-b from obstacle `index`'s envelope: distance from the
  /// axis to the obstacle minus inflation() (negative = penetration depth of the axis into the
  /// envelope). Closed forms for spheres and capsules, exact convex minimisation for boxes and
  /// cylinders, FCL for meshes (unsigned distance when apart; EPA depth when overlapping).
  double link_clearance(const Vec3& a, const Vec3& b, int index) const;
  /// The same value computed by FCL's narrowphase for every shape type (a capsule of radius
  /// inflation() against the obstacle). Slower; for cross-checks. Accurate when apart; on
  /// overlap FCL's signed distance (GJK/EPA, about sqrt(tolerance) accurate) is returned.
  double link_clearance_fcl(const Vec3& a, const Vec3& b, int index) const;

  /// Appends the indices of obstacles whose bounding box overlaps [lo, hi] (broadphase).
  void query_box(const Vec3& lo, const Vec3& hi, std::vector<int>* indices) const;

  /// Containment of a link axis in this world's tank (see link_containment_excess).
  ContainmentExcess containment_excess(const Vec3& a, const Vec3& b, const Vec3& rail_direction) const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace snakeplan
