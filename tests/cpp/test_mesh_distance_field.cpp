// The mesh distance field (issue 14): its node bounds against brute-force signed distances, its
// sphere tracing against brute-force segment distances, and link_clearance_below and whole
// evaluations with the field against the same world without it (bit-identical values) and
// against FCL. Every failure prints the whole case.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <sstream>

#include "../../benchmarks/rib_mesh.hpp"
#include "mesh_cases.hpp"
#include "../../cpp/src/mesh_distance_field.hpp"
#include "snakeplan/distance.hpp"
#include "snakeplan/evaluation.hpp"
#include "snakeplan/world.hpp"

namespace snakeplan {
namespace {

using namespace mesh_cases;  // NOLINT: the shared helpers and the rib's link radius and margin

// Brute force: the smallest segment-triangle distance over every triangle.
double brute_distance(const Obstacle& mesh, const Vec3& a, const Vec3& b) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles)
    best = std::min(best, segment_triangle_distance(a, b, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]));
  return best;
}

bool inside_box(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  return (p - lo).minCoeff() > 0.0 && (hi - p).minCoeff() > 0.0;
}

struct FieldCase {
  Obstacle mesh;
  Vec3 lo, hi;  // the (box) mesh's extent: inside it = inside the mesh
  bool closed;
};

std::vector<FieldCase> field_cases() {
  const Vec3 lo(-6, -4, 2), hi(6, 4, 5);
  // An open mesh: the box without its two top triangles' worth of faces (the first face pair dropped).
  Obstacle open = bench::tessellated_box(1, lo, hi, 3);
  open.triangles.erase(open.triangles.begin(), open.triangles.begin() + 18);
  return {{welded(bench::tessellated_box(0, lo, hi, 3)), lo, hi, true}, {open, lo, hi, false}};
}

detail::MeshDistanceField field_of(const FieldCase& c, const detail::TriangleDistanceTree& tree,
                                   const detail::TriangleRayTree& rays, double spacing) {
  return detail::MeshDistanceField(c.mesh.vertices, c.mesh.triangles, tree, c.closed ? &rays : nullptr, spacing, 4.0,
                                   1'000'000);
}

// Every bound is at most the signed distance (unsigned for the open mesh), and within the
// proven error h * sqrt(3) (plus 2 h next to the surface) of it inside the grid's reach. The
// interpolated estimate (only used to skip exact searches that cannot settle a link) is within
// h * sqrt(3) of the unsigned distance wherever it is finite (the node values are exact distances,
// the distance is 1-Lipschitz), and finite over most of the reach.
TEST(MeshDistanceField, PointBoundsAgainstBruteForce) {
  std::mt19937_64 rng(4141);
  std::uniform_real_distribution<double> x(-12, 12), y(-10, 10), z(-4, 11);
  for (const FieldCase& c : field_cases()) {
    const detail::TriangleDistanceTree tree(c.mesh.vertices, c.mesh.triangles);
    const detail::TriangleRayTree rays(c.mesh.vertices, c.mesh.triangles);
    const double h = 0.5;
    const detail::MeshDistanceField field = field_of(c, tree, rays, h);
    ASSERT_FALSE(field.empty());
    int tight = 0, estimated = 0;
    for (int k = 0; k < 400; ++k) {
      const Vec3 p(x(rng), y(rng), z(rng));
      const double unsigned_distance = brute_distance(c.mesh, p, p);
      const double estimate = field.upper_estimate(p);
      if (std::isfinite(estimate)) {
        ++estimated;
        ASSERT_LE(std::abs(estimate - unsigned_distance), h * std::sqrt(3.0) + 1e-5) << show(p) << " " << estimate;
      } else {
        ASSERT_GT(unsigned_distance, 4.0 - h * std::sqrt(3.0) - 1e-9) << show(p);  // only next to a capped node
      }
      const double sd = c.closed && inside_box(p, c.lo, c.hi) ? -unsigned_distance : unsigned_distance;
      const double bound = field.lower_bound(p);
      const std::string what = std::string(c.closed ? "closed" : "open") + " mesh, point " + show(p) + ": bound " +
                               std::to_string(bound) + " signed distance " + std::to_string(sd);
      ASSERT_LE(bound, sd + 1e-12) << what;
      if (sd > 2.0 * h + h * std::sqrt(3.0) && sd < 4.0 - h * std::sqrt(3.0)) {
        ASSERT_GE(bound, sd - h * std::sqrt(3.0) - 1e-5) << what;
        ++tight;
      }
    }
    EXPECT_GT(tight, 30);
    EXPECT_GT(estimated, 100);
  }
}

// A segment the field clears is at least t from the mesh and outside it; when it does not, the
// pieces it reports proven are so.
TEST(MeshDistanceField, SphereTracingAgainstBruteForce) {
  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> x(-12, 12), y(-10, 10), z(-4, 11), t_of(0.5, 3.0);
  for (const FieldCase& c : field_cases()) {
    const detail::TriangleDistanceTree tree(c.mesh.vertices, c.mesh.triangles);
    const detail::TriangleRayTree rays(c.mesh.vertices, c.mesh.triangles);
    const detail::MeshDistanceField field = field_of(c, tree, rays, 0.5);
    int cleared = 0, partly = 0;
    for (int k = 0; k < 300; ++k) {
      const Vec3 a(x(rng), y(rng), z(rng));
      const Vec3 b = a + 9.0 * random_unit(rng);
      const double t = t_of(rng);
      double s0 = -1, s1 = -1;
      const bool clear = field.clears(a, b, t, &s0, &s1);
      const double length = (b - a).norm();
      const Vec3 u = (b - a) / length;
      const std::string what = std::string(c.closed ? "closed" : "open") + " mesh, segment " + show(a) + "-" + show(b) +
                               " t " + std::to_string(t) + " s0 " + std::to_string(s0) + " s1 " + std::to_string(s1);
      const bool a_inside = c.closed && inside_box(a, c.lo, c.hi);
      if (clear) {
        ++cleared;
        ASSERT_GE(brute_distance(c.mesh, a, b), t) << what;
        ASSERT_FALSE(a_inside) << what;
        continue;
      }
      ASSERT_LE(0.0, s0) << what;
      ASSERT_LE(s0, s1) << what;
      ASSERT_LE(s1, length) << what;
      if (s0 > 0.0) {
        ++partly;
        ASSERT_GE(brute_distance(c.mesh, a, a + s0 * u), t) << what;
        ASSERT_FALSE(a_inside) << what;
      }
      if (s1 < length) ASSERT_GE(brute_distance(c.mesh, a + s1 * u, b), t) << what;
    }
    EXPECT_GT(cleared, 30);
    EXPECT_GT(partly, 10);
  }
}

// Why a segment at least the reach from the mesh's box needs no field lookup for its cheap bound
// (CollisionWorld::mesh_segment_cheap_bounds): there the field's three-point bound minus a quarter
// of the length never exceeds the box distance, so max(box distance, it) is the box distance.
TEST(MeshDistanceField, FieldCannotRaiseTheBoxBoundBeyondTheReach) {
  std::mt19937_64 rng(4747);
  int far = 0;
  for (const FieldCase& c : field_cases()) {
    const detail::TriangleDistanceTree tree(c.mesh.vertices, c.mesh.triangles);
    const detail::TriangleRayTree rays(c.mesh.vertices, c.mesh.triangles);
    for (const double spacing : {0.5, 1.3}) {
      const detail::MeshDistanceField field = field_of(c, tree, rays, spacing);
      std::uniform_real_distribution<double> x(-20, 20), y(-18, 18), z(-12, 19), length(0.0, 30.0);
      for (int k = 0; k < 4000; ++k) {
        const Vec3 a(x(rng), y(rng), z(rng));
        const Vec3 b = a + length(rng) * random_unit(rng);
        const double apart = segment_aabb_distance(a, b, c.lo, c.hi);
        if (!(apart >= field.reach())) continue;
        ++far;
        const double ends = std::min({field.lower_bound(a), field.lower_bound(0.5 * (a + b)), field.lower_bound(b)});
        ASSERT_LT(ends - 0.25 * (b - a).norm(), apart) << show(a) << "-" << show(b) << " spacing " << spacing;
      }
    }
  }
  EXPECT_GT(far, 2000);
}

MeshFieldOptions no_field() {
  MeshFieldOptions options;
  options.enabled = false;
  return options;
}

MeshFieldOptions small_field(double spacing) {
  MeshFieldOptions options;
  options.min_triangles = 0;
  options.spacing = spacing;
  return options;
}

// The cheap bounds with the field samples shared along a polyline (as the evaluator calls them):
// the very value of mesh_clearance_lower_bound, and the estimate of mesh_segment_distance_estimate
// or +inf (none, beyond the field's reach from the box); the samples are only filled when needed.
TEST(MeshDistanceField, SharedSamplesGiveTheSameCheapBounds) {
  CollisionWorld world;
  ASSERT_TRUE(CollisionWorld::build(Tank{}, bench::rib_obstacles(3), kLinkRadius, kMargin, &world, small_field(0.5)).ok());
  std::mt19937_64 rng(4848);
  std::uniform_real_distribution<double> x(-10, 60), y(-30, 50), z(-5, 35);
  int sampled = 0, skipped = 0;
  for (int c = 0; c < 40; ++c) {
    Points polyline{Vec3(x(rng), y(rng), z(rng))};
    for (int k = 0; k < 30; ++k) polyline.push_back(polyline.back() + 2.5 * random_unit(rng));
    for (int o = 0; o < world.num_obstacles(); ++o) {
      const double unsampled = std::numeric_limits<double>::quiet_NaN();
      std::vector<CollisionWorld::MeshFieldSample> samples(polyline.size(), {unsampled, 0.0});
      for (size_t j = 0; j + 1 < polyline.size(); ++j) {
        const Vec3 &a = polyline[j], &b = polyline[j + 1];
        double lower = 0.0, estimate = 0.0;
        world.mesh_segment_cheap_bounds(a, b, o, &samples[j], &samples[j + 1], &lower, &estimate);
        ASSERT_EQ(lower, world.mesh_clearance_lower_bound(a, b, o)) << "case " << c << " segment " << j;
        if (std::isinf(estimate)) {
          ++skipped;
        } else {
          ++sampled;
          ASSERT_EQ(estimate, world.mesh_segment_distance_estimate(a, b, o)) << "case " << c << " segment " << j;
          ASSERT_FALSE(std::isnan(samples[j].lower));
          ASSERT_EQ(samples[j].lower, world.mesh_field_sample(a, o).lower);
        }
      }
    }
  }
  EXPECT_GT(sampled, 200);
  EXPECT_GT(skipped, 200);
}

// The rib (as 4 closed meshes, 432 triangles) with and without fields: link_clearance_below is
// bit-identical below the threshold and at least the threshold otherwise; link_clearance equals
// FCL's distance when the capsule is apart from the surface.
TEST(MeshDistanceField, LinkClearanceMatchesTheWorldWithoutField) {
  CollisionWorld with, without;
  ASSERT_TRUE(CollisionWorld::build(Tank{}, bench::rib_obstacles(3), kLinkRadius, kMargin, &with, small_field(0.5)).ok());
  ASSERT_TRUE(CollisionWorld::build(Tank{}, bench::rib_obstacles(3), kLinkRadius, kMargin, &without, no_field()).ok());
  for (int o = 0; o < 4; ++o) ASSERT_GT(with.mesh_field_nodes(o), 0);
  ASSERT_EQ(without.mesh_field_nodes(0), 0);
  std::mt19937_64 rng(4343);
  std::uniform_real_distribution<double> x(12, 38), y(-12, 42), z(-2, 32), threshold(-3, 8);
  int below = 0, above = 0, fcl_checked = 0;
  for (int c = 0; c < 200; ++c) {
    const Vec3 a(x(rng), y(rng), z(rng));
    const Vec3 b = a + 9.0 * random_unit(rng);
    for (int o = 0; o < with.num_obstacles(); ++o) {
      const double exact = without.link_clearance(a, b, o);
      const double t = threshold(rng);
      const double fast = with.link_clearance_below(a, b, o, t);
      const std::string what = "case " + std::to_string(c) + " obstacle " + std::to_string(o) + ": link " + show(a) + "-" +
                               show(b) + " threshold " + std::to_string(t) + " exact " + std::to_string(exact) +
                               " with field " + std::to_string(fast);
      ASSERT_EQ(with.link_clearance(a, b, o), exact) << what;
      if (exact < t) {
        ++below;
        ASSERT_EQ(fast, exact) << what;
      } else {
        ++above;
        ASSERT_GE(fast, t) << what;
      }
      ASSERT_LE(with.mesh_clearance_lower_bound(a, b, o), exact > 0.0 ? exact + 1e-9 : 1e-6) << what;
      if (c % 4 == 0 && exact > 1e-6) {
        const double fcl = with.link_clearance_fcl(a, b, o);
        if (fcl > 1e-6) {
          ++fcl_checked;
          ASSERT_NEAR(fast < t ? fast : exact, fcl, 1e-6) << what;
        }
      }
    }
  }
  EXPECT_GT(below, 100);
  EXPECT_GT(above, 100);
  EXPECT_GT(fcl_checked, 20);
}

// Whole evaluations through the rib, plain and dense: with the field every field of the result
// is bit-identical to the world without it and to brute force.
TEST(MeshDistanceField, EvaluationsMatchTheWorldWithoutField) {
  CollisionWorld with, without;
  ASSERT_TRUE(CollisionWorld::build(Tank{}, bench::rib_obstacles(2), kLinkRadius, kMargin, &with, small_field(0.5)).ok());
  ASSERT_TRUE(CollisionWorld::build(Tank{}, bench::rib_obstacles(2), kLinkRadius, kMargin, &without, no_field()).ok());
  const Manipulator arm;
  std::mt19937_64 rng(4444);
  std::uniform_real_distribution<double> wiggle(-6, 6);
  EvaluationOptions dense;
  dense.substeps = 3;
  int feasible = 0;
  for (const EvaluationOptions& options : {EvaluationOptions{}, dense}) {
    PathEvaluator fast(arm, with, GuideOptions{}, options), plain(arm, without, GuideOptions{}, options);
    for (int c = 0; c < 10; ++c) {
      const BezierChain chain{{BezierCurve{{Vec3(0, 0, 0), Vec3(3 + wiggle(rng), 5 + wiggle(rng), 20),
                                            Vec3(25 + wiggle(rng), 15 + wiggle(rng), 20 + wiggle(rng)),
                                            Vec3(42, 26 + wiggle(rng), 20 + wiggle(rng)), Vec3(50, 30, 0)}}}};
      GuidePath path;
      ASSERT_TRUE(build_guide_path(chain, arm, GuideOptions{}, &path).ok());
      const PathEvaluation f = fast.evaluate(path), p = plain.evaluate(path), brute = plain.evaluate_brute_force(path);
      const std::string what = "substeps " + std::to_string(options.substeps) + " case " + std::to_string(c) +
                               ": control points " + show(chain.segments[0].control_points[1]) + " " +
                               show(chain.segments[0].control_points[2]) + " " + show(chain.segments[0].control_points[3]) +
                               " min clearance " + std::to_string(f.min_clearance) + " vs " + std::to_string(p.min_clearance);
      for (const PathEvaluation* other : {&p, &brute}) {
        ASSERT_EQ(f.feasible, other->feasible) << what;
        ASSERT_EQ(f.min_clearance, other->min_clearance) << what;
        ASSERT_EQ(f.violation, other->violation) << what;
        ASSERT_EQ(f.clearance_step, other->clearance_step) << what;
        ASSERT_EQ(f.clearance_link, other->clearance_link) << what;
        ASSERT_EQ(f.clearance_obstacle_id, other->clearance_obstacle_id) << what;
      }
      feasible += f.feasible;
    }
  }
  EXPECT_GT(feasible, 0);
  EXPECT_LT(feasible, 20);
}

}  // namespace
}  // namespace snakeplan
