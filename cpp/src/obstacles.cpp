#include <Eigen/LU>
#include <cmath>

#include "snakeplan/obstacle.hpp"
#include "validation.hpp"

namespace snakeplan {
namespace {

using detail::str;

Outcome bad(const Obstacle& o, Status status, const std::string& what) {
  return Outcome::error(status, "obstacle " + str(o.id) + " (" + obstacle_type_name(o.type) + "): " + what);
}

bool finite(const Mat3& m) { return m.allFinite(); }

std::string too_large() { return "is larger than " + detail::str(kMaxMagnitude) + " (cm), where distances overflow"; }

Outcome check_size(const Obstacle& o, const char* field, double value) {
  if (!std::isfinite(value)) return bad(o, Status::ErrorNonFinite, std::string(field) + " is not finite");
  if (value < 0.0) return bad(o, Status::ErrorInvalidObstacle, std::string(field) + " must be >= 0 (got " + str(value) + ")");
  if (value > kMaxMagnitude) return bad(o, Status::ErrorInvalidObstacle, std::string(field) + " " + too_large());
  return Outcome::success();
}

}  // namespace

Obstacle Obstacle::sphere(int id, const Vec3& center, double radius) {
  Obstacle o;
  o.id = id;
  o.type = ObstacleType::Sphere;
  o.center = center;
  o.radius = radius;
  return o;
}

Obstacle Obstacle::box(int id, const Vec3& center, const Vec3& half_extents, const Mat3& rotation) {
  Obstacle o;
  o.id = id;
  o.type = ObstacleType::Box;
  o.center = center;
  o.half_extents = half_extents;
  o.rotation = rotation;
  return o;
}

Obstacle Obstacle::box_from_corners(int id, const Vec3& min_corner, const Vec3& max_corner) {
  return box(id, 0.5 * (min_corner + max_corner), 0.5 * (max_corner - min_corner));
}

Obstacle Obstacle::cylinder(int id, const Vec3& center, double radius, double length, const Mat3& rotation) {
  Obstacle o;
  o.id = id;
  o.type = ObstacleType::Cylinder;
  o.center = center;
  o.radius = radius;
  o.length = length;
  o.rotation = rotation;
  return o;
}

Obstacle Obstacle::capsule(int id, const Vec3& center, double radius, double length, const Mat3& rotation) {
  Obstacle o = cylinder(id, center, radius, length, rotation);
  o.type = ObstacleType::Capsule;
  return o;
}

Obstacle Obstacle::mesh(int id, Points vertices, std::vector<std::array<int, 3>> triangles, const Vec3& center,
                        const Mat3& rotation) {
  Obstacle o;
  o.id = id;
  o.type = ObstacleType::Mesh;
  o.center = center;
  o.rotation = rotation;
  o.vertices = std::move(vertices);
  o.triangles = std::move(triangles);
  return o;
}

Outcome validate(const Obstacle& o) {
  if (o.id < 0) return bad(o, Status::ErrorInvalidObstacle, "id must be >= 0 (got " + str(o.id) + "; -1 means 'none' in results)");
  if (!detail::finite(o.center)) return bad(o, Status::ErrorNonFinite, "center is not finite");
  if (!detail::bounded(o.center)) return bad(o, Status::ErrorInvalidObstacle, "center " + too_large());
  if (!finite(o.rotation)) return bad(o, Status::ErrorNonFinite, "rotation is not finite");
  const double orthogonality = (o.rotation.transpose() * o.rotation - Mat3::Identity()).cwiseAbs().maxCoeff();
  if (orthogonality > 1e-9 || o.rotation.determinant() < 0.0)
    return bad(o, Status::ErrorInvalidObstacle, "rotation must be a proper rotation matrix (orthonormal, det +1)");
  switch (o.type) {
    case ObstacleType::Sphere:
      return check_size(o, "radius", o.radius);
    case ObstacleType::Box:
      for (int c = 0; c < 3; ++c) {
        const char* field[] = {"half_extents.x", "half_extents.y", "half_extents.z"};
        if (!std::isfinite(o.half_extents[c])) return bad(o, Status::ErrorNonFinite, std::string(field[c]) + " is not finite");
        if (o.half_extents[c] > kMaxMagnitude) return bad(o, Status::ErrorInvalidObstacle, std::string(field[c]) + " " + too_large());
        if (o.half_extents[c] < 0.0)
          return bad(o, Status::ErrorInvalidObstacle,
                     std::string(field[c]) + " must be >= 0 (got " + str(o.half_extents[c]) +
                         "): an inverted box (min corner above max corner)?");
      }
      return Outcome::success();
    case ObstacleType::Cylinder:
    case ObstacleType::Capsule:
      if (Outcome ok = check_size(o, "radius", o.radius); !ok.ok()) return ok;
      return check_size(o, "length", o.length);
    case ObstacleType::Mesh: {
      if (o.vertices.size() < 3) return bad(o, Status::ErrorInvalidObstacle, "a mesh needs at least 3 vertices (got " + str(o.vertices.size()) + ")");
      if (o.triangles.empty()) return bad(o, Status::ErrorInvalidObstacle, "a mesh needs at least 1 triangle");
      for (size_t v = 0; v < o.vertices.size(); ++v)
        if (!detail::finite(o.vertices[v])) return bad(o, Status::ErrorNonFinite, "vertices[" + str(v) + "] is not finite");
        else if (!detail::bounded(o.vertices[v])) return bad(o, Status::ErrorInvalidObstacle, "vertices[" + str(v) + "] " + too_large());
      const int count = static_cast<int>(o.vertices.size());
      for (size_t t = 0; t < o.triangles.size(); ++t) {
        const auto& tri = o.triangles[t];
        for (int c = 0; c < 3; ++c)
          if (tri[c] < 0 || tri[c] >= count)
            return bad(o, Status::ErrorInvalidObstacle, "triangles[" + str(t) + "] has vertex index " + str(tri[c]) +
                                                            " outside [0, " + str(count - 1) + "]");
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
          return bad(o, Status::ErrorInvalidObstacle, "triangles[" + str(t) + "] repeats a vertex");
      }
      return Outcome::success();
    }
  }
  return bad(o, Status::ErrorInvalidObstacle, "unknown type " + str(static_cast<int>(o.type)));
}

BoundingSphere bounding_sphere(const Obstacle& o) {
  switch (o.type) {
    case ObstacleType::Sphere: return {o.center, o.radius};
    case ObstacleType::Box: return {o.center, o.half_extents.norm()};
    case ObstacleType::Cylinder: return {o.center, std::hypot(o.radius, 0.5 * o.length)};
    case ObstacleType::Capsule: return {o.center, o.radius + 0.5 * o.length};
    case ObstacleType::Mesh: {
      Vec3 lo = o.vertices.front(), hi = lo;
      for (const Vec3& v : o.vertices) { lo = lo.cwiseMin(v); hi = hi.cwiseMax(v); }
      const Vec3 local_center = 0.5 * (lo + hi);
      double radius = 0.0;
      for (const Vec3& v : o.vertices) radius = std::max(radius, (v - local_center).norm());
      return {o.center + o.rotation * local_center, radius};
    }
  }
  return {o.center, 0.0};
}

}  // namespace snakeplan
