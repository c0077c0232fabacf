#pragma once
// Obstacles (Sec. 4.1): five shape types, their validation, bounding spheres and the 42 spheres
// of the paper's Sec. 5. Each is enclosed in an envelope inflated by the link radius and a safety
// margin (see collision_world.hpp).
#include <array>
#include <vector>

#include "snakeplan/enum_names.hpp"
#include "snakeplan/status.hpp"
#include "snakeplan/types.hpp"

namespace snakeplan {

enum class ObstacleType : int { Sphere = 0, Box = 1, Cylinder = 2, Capsule = 3, Mesh = 4 };
inline constexpr std::array<EnumName<ObstacleType>, 5> kObstacleTypeNames = {{{ObstacleType::Sphere, "sphere"},
                                                                             {ObstacleType::Box, "box"},
                                                                             {ObstacleType::Cylinder, "cylinder"},
                                                                             {ObstacleType::Capsule, "capsule"},
                                                                             {ObstacleType::Mesh, "mesh"}}};
inline const char* obstacle_type_name(ObstacleType type) noexcept { return name_of(kObstacleTypeNames, type); }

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

}  // namespace snakeplan
