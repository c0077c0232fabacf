#include <algorithm>
#include <cmath>
#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>
#include <limits>
#include <map>
#include <utility>

#include "snakeplan/distance.hpp"
#include "snakeplan/collision_world.hpp"
#include "flat_box_scan.hpp"
#include "mesh_distance_field.hpp"
#include "segment_box_gap.hpp"
#include "triangle_distance_tree.hpp"
#include "triangle_ray_tree.hpp"
#include "validation.hpp"

namespace snakeplan {
namespace {

using detail::str;
using Geometry = std::shared_ptr<fcl::CollisionGeometryd>;

Geometry make_geometry(const Obstacle& o) {
  switch (o.type) {
    case ObstacleType::Sphere: return std::make_shared<fcl::Sphered>(o.radius);
    case ObstacleType::Box: return std::make_shared<fcl::Boxd>(2.0 * o.half_extents);
    case ObstacleType::Cylinder: return std::make_shared<fcl::Cylinderd>(o.radius, o.length);
    case ObstacleType::Capsule: return std::make_shared<fcl::Capsuled>(o.radius, o.length);
    case ObstacleType::Mesh: {
      auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
      std::vector<fcl::Triangle> triangles;
      triangles.reserve(o.triangles.size());
      for (const auto& t : o.triangles) triangles.emplace_back(t[0], t[1], t[2]);
      model->beginModel();
      model->addSubModel(o.vertices, triangles);
      model->endModel();
      model->computeLocalAABB();
      return model;
    }
  }
  return nullptr;
}

fcl::Transform3d pose_of(const Obstacle& o) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = o.rotation;
  tf.translation() = o.center;
  return tf;
}

// Every undirected edge used by exactly two triangles: the mesh bounds a volume.
bool is_closed(const Obstacle& o) {
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : o.triangles)
    for (int c = 0; c < 3; ++c) {
      const int u = t[c], v = t[(c + 1) % 3];
      ++edges[{std::min(u, v), std::max(u, v)}];
    }
  for (const auto& [edge, count] : edges)
    if (count != 2) return false;
  return true;
}

// Ray parity from the point, counted over the mesh's triangle tree (the same count as every
// triangle in turn).
bool inside_closed_mesh(const Obstacle& o, const detail::TriangleRayTree& tree, const Vec3& world_point) {
  return detail::inside_by_parity(tree, o.vertices, o.triangles, o.rotation.transpose() * (world_point - o.center));
}

// A capsule of radius `radius` around the segment a-b (fcl::Capsule is centred, along z).
fcl::CollisionObjectd link_object(const Vec3& a, const Vec3& b, double radius) {
  const Vec3 axis = b - a;
  const double length = axis.norm();
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  if (length > 0.0)
    tf.linear() = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), axis / length).toRotationMatrix();
  tf.translation() = 0.5 * (a + b);
  fcl::CollisionObjectd object(std::make_shared<fcl::Capsuled>(radius, length), tf);
  object.computeAABB();
  return object;
}

double fcl_unsigned_distance(const fcl::CollisionObjectd& link, const fcl::CollisionObjectd& obstacle) {
  fcl::DistanceRequestd request;
  request.rel_err = 0.0;
  request.abs_err = 0.0;
  request.distance_tolerance = 1e-9;
  fcl::DistanceResultd result;
  fcl::distance(&link, &obstacle, request, result);
  return result.min_distance;
}

double fcl_penetration_depth(const fcl::CollisionObjectd& link, const fcl::CollisionObjectd& obstacle) {
  fcl::CollisionRequestd request(1000, /*enable_contact=*/true);
  fcl::CollisionResultd result;
  fcl::collide(&link, &obstacle, request, result);
  double depth = 0.0;
  for (size_t k = 0; k < result.numContacts(); ++k) depth = std::max(depth, result.getContact(k).penetration_depth);
  return depth;
}

// A query object whose world AABB is set directly (CollisionObject::aabb is protected).
class QueryBox : public fcl::CollisionObjectd {
 public:
  QueryBox(const Geometry& geometry, const Vec3& lo, const Vec3& hi) : fcl::CollisionObjectd(geometry) {
    aabb = fcl::AABBd(lo, hi);
  }
};

struct QueryData {
  std::vector<int>* indices;
};

bool collect(fcl::CollisionObjectd* tree_object, fcl::CollisionObjectd* /*query*/, void* data) {
  auto* query = static_cast<QueryData*>(data);
  query->indices->push_back(static_cast<int>(reinterpret_cast<std::intptr_t>(tree_object->getUserData())));
  return false;  // keep going
}

// segment_box_signed_distance for a segment and a mesh's box (centred at 0): the common case,
// apart, by the triangle tree's sort-free closed form (segment_box_gap.hpp; equal to rounding).
double mesh_box_distance(const Vec3& a, const Vec3& b, const Vec3& half) {
  const double outside = detail::SegmentBoxGap(a, b).squared(-half, half);
  return outside > 0.0 ? std::sqrt(outside) : segment_box_signed_distance(a, b, half);
}

}  // namespace

struct CollisionWorld::Impl {
  Tank tank;
  std::vector<Obstacle> obstacles;
  double link_radius = 0.0;
  double safety_margin = 0.0;
  std::vector<BoundingSphere> bounds;
  std::vector<char> closed_mesh;
  std::vector<detail::TriangleRayTree> ray_trees;  // per obstacle (empty unless a closed mesh)
  std::vector<detail::TriangleDistanceTree> distance_trees;  // per obstacle (empty unless a mesh)
  std::vector<detail::MeshDistanceField> fields;  // per obstacle (empty unless a large mesh)
  std::vector<std::pair<Vec3, Vec3>> mesh_boxes;    // per obstacle: local AABB centre, half extents
  std::vector<std::pair<int, int>> id_to_index;  // sorted by id
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  fcl::DynamicAABBTreeCollisionManagerd manager;
  detail::FlatBoxScan flat_boxes;  // the objects' FCL boxes (filled when the flat scan is used)
  bool flat = false;
  Geometry query_geometry = std::make_shared<fcl::Sphered>(1.0);
};

CollisionWorld::CollisionWorld() : impl_(std::make_unique<Impl>()) {}
CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

Outcome CollisionWorld::build(const Tank& tank, std::vector<Obstacle> obstacles, double link_radius,
                              double safety_margin, CollisionWorld* out, const MeshFieldOptions& mesh_field,
                              const BroadphaseOptions& broadphase) {
  if (Outcome ok = validate(tank); !ok.ok()) return ok;
  if (!std::isfinite(link_radius)) return Outcome::error(Status::ErrorNonFinite, "link_radius is not finite");
  if (!(link_radius > 0.0))
    return Outcome::error(Status::ErrorInvalidDiameter, "link_radius must be > 0 (got " + str(link_radius) + ")");
  if (!std::isfinite(safety_margin)) return Outcome::error(Status::ErrorNonFinite, "safety_margin is not finite");
  if (safety_margin < 0.0)
    return Outcome::error(Status::ErrorInvalidParameter, "safety_margin must be >= 0 (got " + str(safety_margin) + ")");
  if (link_radius > tank.entrance_radius())
    return Outcome::error(Status::ErrorInvalidWorkspace, "the link diameter " + str(2.0 * link_radius) +
                                                             " does not fit through tank.entrance_diameter " +
                                                             str(tank.entrance_diameter));
  auto impl = std::make_unique<Impl>();
  for (size_t k = 0; k < obstacles.size(); ++k) {
    if (Outcome ok = validate(obstacles[k]); !ok.ok()) {
      ok.message = "obstacles[" + str(k) + "]: " + ok.message;
      return ok;
    }
    impl->id_to_index.emplace_back(obstacles[k].id, static_cast<int>(k));
  }
  std::sort(impl->id_to_index.begin(), impl->id_to_index.end());
  for (size_t k = 1; k < impl->id_to_index.size(); ++k)
    if (impl->id_to_index[k].first == impl->id_to_index[k - 1].first)
      return Outcome::error(Status::ErrorInvalidObstacle,
                            "obstacle id " + str(impl->id_to_index[k].first) + " is used twice (obstacles[" +
                                str(impl->id_to_index[k - 1].second) + "] and obstacles[" +
                                str(impl->id_to_index[k].second) + "]); ids must be unique");

  impl->tank = tank;
  impl->link_radius = link_radius;
  impl->safety_margin = safety_margin;
  std::vector<fcl::CollisionObjectd*> registered;
  for (size_t k = 0; k < obstacles.size(); ++k) {
    const Obstacle& o = obstacles[k];
    impl->bounds.push_back(bounding_sphere(o));
    impl->closed_mesh.push_back(o.type == ObstacleType::Mesh && is_closed(o));
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
    if (o.type == ObstacleType::Mesh && !o.vertices.empty()) {
      lo = hi = o.vertices.front();
      for (const Vec3& v : o.vertices) { lo = lo.cwiseMin(v); hi = hi.cwiseMax(v); }
    }
    impl->mesh_boxes.emplace_back(0.5 * (lo + hi), 0.5 * (hi - lo));
    impl->ray_trees.push_back(impl->closed_mesh.back() ? detail::TriangleRayTree(o.vertices, o.triangles)
                                                       : detail::TriangleRayTree());
    impl->distance_trees.push_back(o.type == ObstacleType::Mesh ? detail::TriangleDistanceTree(o.vertices, o.triangles)
                                                                : detail::TriangleDistanceTree());
    const bool field = mesh_field.enabled && o.type == ObstacleType::Mesh &&
                       static_cast<long>(o.triangles.size()) >= mesh_field.min_triangles;
    const double inflation = link_radius + safety_margin;
    impl->fields.push_back(field ? detail::MeshDistanceField(o.vertices, o.triangles, impl->distance_trees.back(),
                                                             impl->closed_mesh.back() ? &impl->ray_trees.back() : nullptr,
                                                             mesh_field.spacing * inflation, mesh_field.reach * inflation,
                                                             mesh_field.max_nodes)
                                 : detail::MeshDistanceField());
    auto object = std::make_unique<fcl::CollisionObjectd>(make_geometry(o), pose_of(o));
    object->computeAABB();
    object->setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(k)));
    registered.push_back(object.get());
    impl->objects.push_back(std::move(object));
  }
  impl->flat = static_cast<long>(obstacles.size()) <= static_cast<long>(broadphase.flat_scan_max_obstacles);
  if (impl->flat)
    for (const auto& object : impl->objects) impl->flat_boxes.add(object->getAABB().min_, object->getAABB().max_);
  impl->obstacles = std::move(obstacles);
  impl->manager.registerObjects(registered);
  impl->manager.setup();
  out->impl_ = std::move(impl);
  return Outcome::success();
}

const Tank& CollisionWorld::tank() const noexcept { return impl_->tank; }
const std::vector<Obstacle>& CollisionWorld::obstacles() const noexcept { return impl_->obstacles; }
int CollisionWorld::num_obstacles() const noexcept { return static_cast<int>(impl_->obstacles.size()); }
double CollisionWorld::link_radius() const noexcept { return impl_->link_radius; }
double CollisionWorld::safety_margin() const noexcept { return impl_->safety_margin; }
double CollisionWorld::inflation() const noexcept { return impl_->link_radius + impl_->safety_margin; }
const BoundingSphere& CollisionWorld::bound(int index) const noexcept { return impl_->bounds[index]; }

int CollisionWorld::index_of_id(int id) const noexcept {
  const auto& ids = impl_->id_to_index;
  auto it = std::lower_bound(ids.begin(), ids.end(), std::make_pair(id, -1));
  return it != ids.end() && it->first == id ? it->second : -1;
}

double CollisionWorld::link_clearance(const Vec3& a, const Vec3& b, int index) const {
  const Obstacle& o = impl_->obstacles[index];
  const double inflation = this->inflation();
  switch (o.type) {
    case ObstacleType::Sphere:
      return segment_point_distance(a, b, o.center) - o.radius - inflation;
    case ObstacleType::Capsule: {
      const Vec3 half = 0.5 * o.length * o.rotation.col(2);
      return segment_segment_distance(a, b, o.center - half, o.center + half) - o.radius - inflation;
    }
    case ObstacleType::Box: {
      const Mat3 to_local = o.rotation.transpose();
      return segment_box_signed_distance(to_local * (a - o.center), to_local * (b - o.center), o.half_extents) - inflation;
    }
    case ObstacleType::Cylinder: {
      const Mat3 to_local = o.rotation.transpose();
      return segment_cylinder_signed_distance(to_local * (a - o.center), to_local * (b - o.center), o.radius,
                                              0.5 * o.length) - inflation;
    }
    case ObstacleType::Mesh:
      return link_clearance_below(a, b, index, std::numeric_limits<double>::infinity());
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double CollisionWorld::link_clearance_below(const Vec3& a, const Vec3& b, int index, double threshold) const {
  const Obstacle& o = impl_->obstacles[index];
  if (o.type != ObstacleType::Mesh) return link_clearance(a, b, index);
  const double inflation = this->inflation();
  const Mat3 to_local = o.rotation.transpose();
  const Vec3 la = to_local * (a - o.center), lb = to_local * (b - o.center);
  const detail::TriangleDistanceTree& tree = impl_->distance_trees[index];
  const detail::MeshDistanceField& field = impl_->fields[index];
  // Sphere tracing through the field: pieces proven outside and at least t from the surface
  // cannot bring the clearance below max(threshold, 0); t > inflation, so they never overlap.
  const double t = std::max(threshold, 0.0) + inflation;
  double s0 = 0.0, s1 = 0.0;
  if (!field.empty() && std::isfinite(t)) {
    // The mesh lies in its box: a link farther than t from the box needs no lookup (the links
    // asked are mostly near their threshold, where tracing through the field rarely succeeds).
    const auto& [centre, half] = impl_->mesh_boxes[index];
    if (mesh_box_distance(la - centre, lb - centre, half) >= t + 1e-6 * (1.0 + half.norm()))
      return std::max(threshold, 0.0);
    if (field.clears(la, lb, t, &s0, &s1)) return std::max(threshold, 0.0);
    const double length = (lb - la).norm();
    if (s0 > 0.0 || s1 < length) {
      // Part of the link is proven outside: so is all of it unless it meets the surface, which
      // the search below finds (a distance <= inflation < t). The search for triangles nearer
      // than t runs around the rest; every triangle is measured against the whole link.
      const Vec3 u = (lb - la) / length;
      const double apart = tree.distance(o.vertices, o.triangles, la, lb, la + s0 * u, la + s1 * u, t);
      // Not below t: at least max(threshold, 0) (so said outright: apart - inflation may round below it).
      if (!(apart < t)) return std::max(apart - inflation, std::max(threshold, 0.0));
      if (apart <= inflation) {
        const fcl::CollisionObjectd link = link_object(a, b, inflation);
        return -fcl_penetration_depth(link, *impl_->objects[index]);
      }
      return apart - inflation;
    }
  }
  // The axis's exact distance to the surface, when below the cutoff (else >= it); the cutoff
  // stays above the inflation so that an overlap is always told apart.
  const double cutoff = std::max(threshold + inflation, 2.0 * inflation);
  double apart = tree.distance(o.vertices, o.triangles, la, lb, cutoff);
  const bool beyond = !(apart < cutoff);  // then the value returned is only some value >= threshold
  if (apart <= inflation) {
    // The capsule overlaps the surface: FCL's penetration depth (EPA), as the exact path has it.
    const fcl::CollisionObjectd link = link_object(a, b, inflation);
    return -fcl_penetration_depth(link, *impl_->objects[index]);
  }
  // Apart from the surface, so the whole axis is on one side of it; a link wholly inside a closed
  // mesh is still a collision (depth = distance to the surface, a lower bound of the deepest point).
  if (impl_->closed_mesh[index]) {
    const auto& [centre, half] = impl_->mesh_boxes[index];
    const bool in_box = ((la - centre).cwiseAbs() - half).maxCoeff() <= 0.0;  // else outside the mesh
    if (in_box && inside_closed_mesh(o, impl_->ray_trees[index], a)) {
      if (beyond) apart = tree.distance(o.vertices, o.triangles, la, lb, std::numeric_limits<double>::infinity());
      return -apart - inflation;
    }
  }
  // Beyond the cutoff, apart - inflation may round below the threshold: not a value to report.
  return beyond ? std::max(apart - inflation, threshold) : apart - inflation;
}

double CollisionWorld::mesh_clearance_lower_bound(const Vec3& a, const Vec3& b, int index) const {
  if (impl_->obstacles[index].type != ObstacleType::Mesh) return -std::numeric_limits<double>::infinity();
  const double unsampled = std::numeric_limits<double>::quiet_NaN();
  MeshFieldSample at_a{unsampled, 0.0}, at_b{unsampled, 0.0};
  double bound = 0.0, estimate = 0.0;
  mesh_segment_cheap_bounds(a, b, index, &at_a, &at_b, &bound, &estimate);
  return bound;
}

CollisionWorld::MeshFieldSample CollisionWorld::mesh_field_sample(const Vec3& p, int index) const {
  const detail::MeshDistanceField& field = impl_->fields[index];
  if (field.empty()) return {};
  const Obstacle& o = impl_->obstacles[index];
  const Vec3 local = o.rotation.transpose() * (p - o.center);
  return {field.lower_bound(local), field.upper_estimate(local)};
}

void CollisionWorld::mesh_segment_cheap_bounds(const Vec3& a, const Vec3& b, int index, MeshFieldSample* at_a,
                                               MeshFieldSample* at_b, double* lower_bound, double* estimate) const {
  const Obstacle& o = impl_->obstacles[index];
  // The mesh lies in its box: no point of it is nearer the axis than the box. Outside the box by
  // more than the inflation, the capsule is apart and FCL's distance is that of the axis minus
  // the inflation (to its tolerance); the link's start is outside the box, so not inside the mesh.
  const auto& [centre, half] = impl_->mesh_boxes[index];
  const Mat3 to_local = o.rotation.transpose();
  const double apart = mesh_box_distance(to_local * (a - o.center - o.rotation * centre),
                                          to_local * (b - o.center - o.rotation * centre), half);
  const double tolerance = 1e-6 * (1.0 + half.norm());
  double bound = apart;
  *estimate = std::numeric_limits<double>::infinity();
  const detail::MeshDistanceField& field = impl_->fields[index];
  if (!field.empty() && !(apart >= field.reach())) {
    if (std::isnan(at_a->lower)) *at_a = mesh_field_sample(a, index);
    if (std::isnan(at_b->lower)) *at_b = mesh_field_sample(b, index);
    const Vec3 la = to_local * (a - o.center), lb = to_local * (b - o.center), mid = 0.5 * (la + lb);
    // Every point of the axis is within |ab| / 4 of a, b or the midpoint.
    const double ends = std::min({at_a->lower, field.lower_bound(mid), at_b->lower});
    bound = std::max(bound, ends - 0.25 * (lb - la).norm());
    *estimate = std::min({at_a->estimate, field.upper_estimate(mid), at_b->estimate});
  }
  *lower_bound = bound - inflation() - tolerance;
}

double CollisionWorld::mesh_segment_lower_bound(const Vec3& a, const Vec3& b, int index, double cutoff) const {
  const Obstacle& o = impl_->obstacles[index];
  const double none = -std::numeric_limits<double>::infinity();
  if (o.type != ObstacleType::Mesh) return none;
  const Mat3 to_local = o.rotation.transpose();
  const Vec3 la = to_local * (a - o.center), lb = to_local * (b - o.center);
  const auto& [centre, half] = impl_->mesh_boxes[index];
  // Far above the rounding of a computed distance (~1e-16 of the coordinates), like the field's.
  const double tolerance = 1e-9 * (1.0 + half.norm() + centre.cwiseAbs().maxCoeff() + la.cwiseAbs().maxCoeff() +
                                   lb.cwiseAbs().maxCoeff());
  const double apart = impl_->distance_trees[index].distance(o.vertices, o.triangles, la, lb, cutoff + tolerance);
  if (!(apart > 2.0 * tolerance)) return none;
  // Apart from the surface: the whole segment is on one side of a closed mesh (its start tells).
  if (impl_->closed_mesh[index]) {
    const bool in_box = ((la - centre).cwiseAbs() - half).maxCoeff() <= 0.0;
    if (in_box && inside_closed_mesh(o, impl_->ray_trees[index], a)) return none;
  }
  return apart - tolerance;
}

double CollisionWorld::mesh_segment_distance_estimate(const Vec3& a, const Vec3& b, int index) const {
  const detail::MeshDistanceField& field = impl_->fields[index];
  if (field.empty()) return std::numeric_limits<double>::infinity();
  const Obstacle& o = impl_->obstacles[index];
  const Mat3 to_local = o.rotation.transpose();
  const Vec3 la = to_local * (a - o.center), lb = to_local * (b - o.center);
  return std::min({field.upper_estimate(la), field.upper_estimate(0.5 * (la + lb)), field.upper_estimate(lb)});
}

long CollisionWorld::mesh_field_nodes(int index) const noexcept { return impl_->fields[index].num_nodes(); }

double CollisionWorld::link_clearance_fcl(const Vec3& a, const Vec3& b, int index) const {
  const fcl::CollisionObjectd link = link_object(a, b, inflation());
  const fcl::CollisionObjectd& obstacle = *impl_->objects[index];
  const double apart = fcl_unsigned_distance(link, obstacle);
  if (apart > 0.0) return apart;
  fcl::DistanceRequestd request(false, /*enable_signed_distance=*/true);
  fcl::DistanceResultd result;
  fcl::distance(&link, &obstacle, request, result);
  return std::min(result.min_distance, 0.0);
}

void CollisionWorld::query_box(const Vec3& lo, const Vec3& hi, std::vector<int>* indices) const {
  if (impl_->obstacles.empty()) return;
  QueryBox query(impl_->query_geometry, lo, hi);
  QueryData data{indices};
  impl_->manager.collide(&query, &data, collect);
}

void CollisionWorld::overlapping_boxes(const Vec3& lo, const Vec3& hi, std::vector<int>* indices) const {
  if (impl_->flat) impl_->flat_boxes.overlapping(lo, hi, indices);
  else query_box(lo, hi, indices);
}

void CollisionWorld::overlapping_boxes_each(const Vec3* lo, const Vec3* hi, int count,
                                            std::vector<std::pair<int, int>>* pairs, std::vector<int>* scratch) const {
  if (impl_->flat) {
    impl_->flat_boxes.overlapping_each(lo, hi, count, pairs);
    return;
  }
  for (int q = 0; q < count; ++q) {
    scratch->clear();
    query_box(lo[q], hi[q], scratch);
    for (const int index : *scratch) pairs->emplace_back(index, q);
  }
}

bool CollisionWorld::flat_broadphase() const noexcept { return impl_->flat; }

ContainmentExcess CollisionWorld::containment_excess(const Vec3& a, const Vec3& b,
                                                     const Vec3& rail_direction) const noexcept {
  return link_containment_excess(impl_->tank, impl_->link_radius, rail_direction, a, b);
}

}  // namespace snakeplan
