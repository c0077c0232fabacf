#pragma once
// The collision world: tank + obstacles with their envelopes. Clearances are measured on the link
// AXIS: a link is clear of an obstacle when every point of its axis is farther than
// link_radius + safety_margin from the obstacle's surface. FCL stays behind the pimpl.
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "snakeplan/obstacle.hpp"
#include "snakeplan/status.hpp"
#include "snakeplan/tank.hpp"
#include "snakeplan/types.hpp"

namespace snakeplan {

/// How CollisionWorld::build prepares mesh obstacles: a distance field of each large mesh (a grid
/// of proven lower bounds of the signed distance, see link_clearance_below) lets links that clear
/// a mesh by more than the threshold be told apart in a few lookups instead of an exact distance.
/// The field never changes a result, only its cost (and the world's build time and memory).
struct MeshFieldOptions {
  bool enabled = true;
  /// Meshes with fewer triangles go without a field (their triangle tree is already cheap).
  int min_triangles = 1000;
  /// Grid spacing, in units of inflation() (link radius + safety margin).
  double spacing = 1.0 / 3.0;
  /// The grid covers the mesh's bounding box grown by this many inflation()s (node values are
  /// capped there; a link farther than that from the box is settled by the box).
  double reach = 3.0;
  /// Most grid nodes per mesh (4 bytes each); the spacing grows to fit.
  long max_nodes = 2'000'000;
};

/// How CollisionWorld::overlapping_boxes_each (the evaluator's broadphase) and overlapping_boxes
/// find the obstacles whose box meets a query box. It never changes the set found, only its cost.
struct BroadphaseOptions {
  /// Worlds of at most this many obstacles scan every obstacle's box (kept as arrays, compared
  /// branch-free), which there costs less than a query of FCL's tree; larger ones ask the tree.
  /// 0 or less: always the tree.
  int flat_scan_max_obstacles = 256;
};

/// Tank + obstacles with their envelopes. Static obstacles live in an FCL DynamicAABBTree
/// broadphase; all const member functions are thread-safe. Movable (a moved-from world may only
/// be assigned to or destroyed), not copyable.
class CollisionWorld {
 public:
  /// Validates everything (tank, each obstacle, unique ids, link_radius > 0, margin >= 0, the
  /// link fits through the entrance) and builds the broadphase. `out` is untouched on error.
  static Outcome build(const Tank& tank, std::vector<Obstacle> obstacles, double link_radius,
                       double safety_margin, CollisionWorld* out, const MeshFieldOptions& mesh_field = {},
                       const BroadphaseOptions& broadphase = {});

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
  /// cylinders; for meshes the exact distance from the axis to the triangles (a triangle tree)
  /// when the capsule is apart from the surface, FCL's EPA depth when it overlaps.
  double link_clearance(const Vec3& a, const Vec3& b, int index) const;
  /// link_clearance when it is below `threshold` (the very same value); otherwise some value >=
  /// threshold. For a mesh with a distance field (MeshFieldOptions), a finite threshold first
  /// sphere-traces the link through the field: a link proven outside the mesh and at least
  /// max(threshold, 0) + inflation() from it returns max(threshold, 0) after a few lookups; else
  /// the triangle tree is searched only around the piece of the link not proven so (each
  /// triangle still measured against the whole link). Without a field, a link farther than
  /// threshold + inflation() from every triangle costs a few box tests of the triangle tree (and
  /// the inside test if it starts in the mesh's box); other types: exact.
  double link_clearance_below(const Vec3& a, const Vec3& b, int index, double threshold) const;
  /// A cheap bound for a mesh: the link axis's distance to the mesh's bounding box and, with a
  /// field, the least of the field's bounds at its ends and midpoint minus a quarter of its
  /// length, minus the inflation
  /// and a tolerance far above FCL's; -inf for other types. At most link_clearance when that is
  /// positive (the capsule apart from the surface), and <= 0 otherwise (FCL's EPA depth of an
  /// overlapping capsule can exceed the axis's depth, so there it is no lower bound).
  double mesh_clearance_lower_bound(const Vec3& a, const Vec3& b, int index) const;
  /// A lower bound of the signed distance (unsigned for an open mesh) from every point of the
  /// segment a-b to the surface of mesh `index`, to settle many links near that segment at once:
  /// the exact computed distance of the segment to the triangles (when below `cutoff`, else some
  /// value >= cutoff) less a tolerance far above its rounding, or -inf when the segment comes that
  /// near the surface or starts inside a closed mesh (-inf for other types). When positive, every
  /// point of the segment is outside the mesh (apart from an open one).
  double mesh_segment_lower_bound(const Vec3& a, const Vec3& b, int index, double cutoff) const;
  /// For a mesh with a distance field: an estimate of the segment a-b's distance to the surface
  /// (the least of the field's interpolated distances at its ends and midpoint), +inf otherwise.
  /// Only to skip a mesh_segment_lower_bound search that is not expected to reach a target: it
  /// never changes a result (a skipped search leaves the links to be measured exactly).
  double mesh_segment_distance_estimate(const Vec3& a, const Vec3& b, int index) const;
  /// The distance field's values at the point p of mesh `index` that a segment ending at p uses
  /// (see mesh_segment_cheap_bounds): a polyline's neighbouring segments share them, so they are
  /// sampled once per point. Both +inf without a field; lower NaN: not sampled yet.
  struct MeshFieldSample {
    double lower = std::numeric_limits<double>::infinity();     ///< the field's lower bound at p
    double estimate = std::numeric_limits<double>::infinity();  ///< its interpolated estimate at p
  };
  MeshFieldSample mesh_field_sample(const Vec3& p, int index) const;
  /// mesh_clearance_lower_bound(a, b, index) (the very same value) and an estimate as
  /// mesh_segment_distance_estimate's, given the caller's samples at a and b, filled in here when
  /// first needed (lower NaN: not yet sampled). A segment at least the field's reach from the
  /// mesh's box needs no lookup: the field cannot raise its bound above the box distance (every
  /// field bound at a point is below max(reach, the point's box distance), and one of a, b and the
  /// midpoint is within |ab| / 4 of the segment's point nearest the box); its estimate is then +inf
  /// (none: it only ever lets an exact search run).
  void mesh_segment_cheap_bounds(const Vec3& a, const Vec3& b, int index, MeshFieldSample* at_a,
                                 MeshFieldSample* at_b, double* lower_bound, double* estimate) const;
  /// The same value computed by FCL's narrowphase for every shape type (a capsule of radius
  /// inflation() against the obstacle). Slower; for cross-checks. Accurate when apart; on
  /// overlap FCL's signed distance (GJK/EPA, about sqrt(tolerance) accurate) is returned.
  double link_clearance_fcl(const Vec3& a, const Vec3& b, int index) const;

  /// Grid nodes of mesh `index`'s distance field (0: none).
  long mesh_field_nodes(int index) const noexcept;

  /// Appends the indices of obstacles whose bounding box overlaps [lo, hi] (broadphase).
  void query_box(const Vec3& lo, const Vec3& hi, std::vector<int>* indices) const;
  /// The same set as query_box (the same boxes and the same closed overlap test), found by a
  /// flat scan in increasing index order in small worlds (BroadphaseOptions), else by query_box
  /// in the tree's order.
  void overlapping_boxes(const Vec3& lo, const Vec3& hi, std::vector<int>* indices) const;
  /// overlapping_boxes for `count` query boxes [lo[q], hi[q]] at once: a pair (index, q) appended
  /// to pairs for every index it would find for query q, each index's queries in increasing order
  /// (the order among indices unspecified). `scratch` is working space for the tree's queries.
  void overlapping_boxes_each(const Vec3* lo, const Vec3* hi, int count, std::vector<std::pair<int, int>>* pairs,
                              std::vector<int>* scratch) const;
  /// Whether overlapping_boxes scans the boxes (true) or asks the tree.
  bool flat_broadphase() const noexcept;

  /// Containment of a link axis in this world's tank (see link_containment_excess).
  ContainmentExcess containment_excess(const Vec3& a, const Vec3& b, const Vec3& rail_direction) const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace snakeplan
