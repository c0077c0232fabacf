// Link-obstacle clearance: the engine's closed forms and FCL against independent references on
// tens of thousands of seeded random pairs (each failure prints the full case).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "snakeplan/distance.hpp"
#include "snakeplan/world.hpp"
#include "world_cases.hpp"

namespace snakeplan {
namespace {

using test_support::classify_eq11;
using test_support::describe;
using test_support::describe_link;
using test_support::Fig5Case;
using test_support::random_rotation;
using test_support::random_unit;
using test_support::reference_min_01;

constexpr double kLinkRadius = 2.0, kMargin = 1.0, kInflation = kLinkRadius + kMargin, kLinkLength = 9.0;

Tank big_tank() {
  Tank tank;
  tank.min_corner = Vec3(-500, -500, 0);
  tank.max_corner = Vec3(500, 500, 500);
  return tank;
}

CollisionWorld build(std::vector<Obstacle> obstacles) {
  CollisionWorld world;
  const Outcome ok = CollisionWorld::build(big_tank(), std::move(obstacles), kLinkRadius, kMargin, &world);
  EXPECT_TRUE(ok.ok()) << ok.message;
  return world;
}

// A link of length 9 passing at a random distance from `center` (up to `spread` beyond `reach`),
// with the nearest point anywhere from well before the link to well after it.
void random_link_near(std::mt19937_64& rng, const Vec3& center, double reach, double spread, Vec3* a, Vec3* b) {
  std::uniform_real_distribution<double> offset(0.0, reach + spread), along(-13.0, 4.0);
  const Vec3 through = center + offset(rng) * random_unit(rng);
  const Vec3 dir = random_unit(rng);
  *a = through + along(rng) * dir;
  *b = *a + kLinkLength * dir;
}

// Independent point-to-segment distance by minimisation over k (Eq. 9).
double reference_sphere_clearance(const Vec3& a, const Vec3& b, const Vec3& c, double r) {
  return reference_min_01([&](double k) { return ((1 - k) * a + k * b - c).norm(); }) - r - kInflation;
}

TEST(ClearanceParity, SpheresAgainstBruteForceEq11AndFcl) {
  std::mt19937_64 rng(20240601);
  std::uniform_real_distribution<double> coord(-20, 20), radius(0.2, 3.0);
  std::vector<Obstacle> spheres;
  for (int k = 0; k < 500; ++k) spheres.push_back(Obstacle::sphere(k, Vec3(coord(rng), coord(rng), coord(rng)), radius(rng)));
  const CollisionWorld world = build(spheres);

  int count[3] = {0, 0, 0}, both_inside = 0, pairs = 0, fcl_apart = 0, fcl_overlap = 0;
  for (int s = 0; s < 500; ++s) {
    const Obstacle& o = spheres[s];
    const double envelope = o.radius + kInflation;
    for (int t = 0; t < 100; ++t, ++pairs) {
      Vec3 a, b;
      random_link_near(rng, o.center, envelope, 6.0, &a, &b);
      const std::string what = describe_link(a, b) + " vs " + describe(o);
      const double closed = world.link_clearance(a, b, s);
      ASSERT_NEAR(closed, reference_sphere_clearance(a, b, o.center, o.radius), 1e-9) << what;

      // Fig. 5: no root -> clear; roots outside [0, 1] -> clear unless the whole link is inside;
      // a root inside [0, 1] -> collision.
      const Fig5Case fig5 = classify_eq11(a, b, o.center, envelope);
      ++count[static_cast<int>(fig5)];
      const bool inside = (a - o.center).norm() < envelope && (b - o.center).norm() < envelope;
      if (fig5 == Fig5Case::RootInside) ASSERT_LE(closed, 1e-9) << what;
      if (fig5 == Fig5Case::NoRoot) ASSERT_GE(closed, -1e-9) << what;
      if (fig5 == Fig5Case::RootsOutside) {
        both_inside += inside;
        if (inside) ASSERT_LT(closed, 0.0) << "link wholly inside the envelope: " << what;
        else ASSERT_GE(closed, -1e-9) << what;
      }

      // FCL's signed distance (GJK/EPA on overlap) is slow: every 10th overlapping pair.
      if (closed > 1e-6) {
        ++fcl_apart;
        ASSERT_NEAR(world.link_clearance_fcl(a, b, s), closed, 1e-6) << what;
      } else if (closed < -1e-6 && pairs % 10 == 0) {
        ++fcl_overlap;
        ASSERT_LE(world.link_clearance_fcl(a, b, s), 0.0) << what;
      }
    }
  }
  EXPECT_EQ(pairs, 50000);
  for (int c = 0; c < 3; ++c) EXPECT_GT(count[c], 1000) << "Fig. 5 case " << c << " too rare";
  EXPECT_GT(both_inside, 50);
  EXPECT_GT(fcl_apart, 10000);
  EXPECT_GT(fcl_overlap, 1000);
}

TEST(ClearanceParity, DenseSamplingBoundsTheClosedForm) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(-10, 10), radius(0.5, 2.0);
  std::vector<Obstacle> spheres;
  for (int k = 0; k < 100; ++k) spheres.push_back(Obstacle::sphere(k, Vec3(coord(rng), coord(rng), coord(rng)), radius(rng)));
  const CollisionWorld world = build(spheres);
  constexpr int kSamples = 4000;
  for (int s = 0; s < 100; ++s)
    for (int t = 0; t < 20; ++t) {
      Vec3 a, b;
      random_link_near(rng, spheres[s].center, spheres[s].radius + kInflation, 4.0, &a, &b);
      double sampled = 1e300;
      for (int q = 0; q <= kSamples; ++q)
        sampled = std::min(sampled, ((a + (b - a) * q / kSamples) - spheres[s].center).norm() - spheres[s].radius - kInflation);
      const double closed = world.link_clearance(a, b, s);
      ASSERT_LE(closed, sampled + 1e-12) << describe_link(a, b) << " vs " << describe(spheres[s]);
      ASSERT_LE(sampled - closed, kLinkLength / (2.0 * kSamples) + 1e-12) << describe_link(a, b) << " vs " << describe(spheres[s]);
    }
}

TEST(ClearanceParity, PaperFigure5ThreeCases) {
  const CollisionWorld world = build({Obstacle::sphere(0, Vec3(4.5, 10, 0), 1.0), Obstacle::sphere(1, Vec3(14, 0, 0), 1.0),
                                      Obstacle::sphere(2, Vec3(4.5, 1, 0), 1.0)});
  const Vec3 a(0, 0, 0), b(9, 0, 0);
  const double envelope = 1.0 + kInflation;
  EXPECT_EQ(classify_eq11(a, b, Vec3(4.5, 10, 0), envelope), Fig5Case::NoRoot);
  EXPECT_NEAR(world.link_clearance(a, b, 0), 10 - envelope, 1e-12);
  EXPECT_EQ(classify_eq11(a, b, Vec3(14, 0, 0), envelope), Fig5Case::RootsOutside);
  EXPECT_NEAR(world.link_clearance(a, b, 1), 5 - envelope, 1e-12);
  EXPECT_EQ(classify_eq11(a, b, Vec3(4.5, 1, 0), envelope), Fig5Case::RootInside);
  EXPECT_NEAR(world.link_clearance(a, b, 2), 1 - envelope, 1e-12);
}

TEST(ClearanceParity, TangentLinksAndEndpointInside) {
  const double envelope = 1.0 + kInflation;
  // Tangent at an interior point, tangent at the end (k would be > 1), end point inside.
  const CollisionWorld world = build({Obstacle::sphere(0, Vec3(0.3, envelope, 0), 1.0),
                                      Obstacle::sphere(1, Vec3(4.5 + envelope, 0, 0), 1.0),
                                      Obstacle::sphere(2, Vec3(-4.5, 0.5, 0.25), 1.0)});
  const Vec3 a(-4.5, 0, 0), b(4.5, 0, 0);
  EXPECT_NEAR(world.link_clearance(a, b, 0), 0.0, 1e-12);
  EXPECT_NEAR(world.link_clearance_fcl(a, b, 0), 0.0, 1e-6);
  EXPECT_NEAR(world.link_clearance(a, b, 1), 0.0, 1e-12);
  EXPECT_NEAR(world.link_clearance_fcl(a, b, 1), 0.0, 1e-6);
  EXPECT_NEAR(world.link_clearance(a, b, 2), std::hypot(0.5, 0.25) - envelope, 1e-12);
  EXPECT_LT(world.link_clearance_fcl(a, b, 2), 0.0);
}

TEST(ClearanceParity, CapsulesAgainstNestedMinimisationAndFcl) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> coord(-15, 15), radius(0.2, 2.0), length(0.0, 12.0);
  std::vector<Obstacle> capsules;
  for (int k = 0; k < 200; ++k)
    capsules.push_back(Obstacle::capsule(k, Vec3(coord(rng), coord(rng), coord(rng)), radius(rng), length(rng), random_rotation(rng)));
  const CollisionWorld world = build(capsules);
  for (int c = 0; c < 200; ++c) {
    const Obstacle& o = capsules[c];
    const Vec3 p0 = o.center - 0.5 * o.length * o.rotation.col(2), p1 = o.center + 0.5 * o.length * o.rotation.col(2);
    for (int t = 0; t < 50; ++t) {
      Vec3 a, b;
      random_link_near(rng, o.center, o.radius + kInflation + 0.5 * o.length, 4.0, &a, &b);
      const auto distance = [&](double s) {
        const Vec3 p = a + s * (b - a);
        return reference_min_01([&](double u) { return (p - (p0 + u * (p1 - p0))).norm(); }, 60);
      };
      const double reference = reference_min_01(distance, 60) - o.radius - kInflation;
      const double closed = world.link_clearance(a, b, c);
      const std::string what = describe_link(a, b) + " vs " + describe(o);
      ASSERT_NEAR(closed, reference, 1e-8) << what;
      const double fcl = world.link_clearance_fcl(a, b, c);
      if (closed > 1e-6) ASSERT_NEAR(fcl, closed, 1e-5) << what;
      if (closed < -1e-6) ASSERT_LE(fcl, 0.0) << what;
    }
  }
}

TEST(ClearanceParity, ParallelAndDegenerateSegments) {
  // Parallel overlapping, parallel disjoint, collinear, and a zero-length capsule (a sphere).
  EXPECT_NEAR(segment_segment_distance(Vec3(0, 0, 0), Vec3(9, 0, 0), Vec3(3, 2, 0), Vec3(12, 2, 0)), 2.0, 1e-12);
  EXPECT_NEAR(segment_segment_distance(Vec3(0, 0, 0), Vec3(9, 0, 0), Vec3(12, 2, 0), Vec3(20, 2, 0)), std::hypot(3.0, 2.0), 1e-12);
  EXPECT_NEAR(segment_segment_distance(Vec3(0, 0, 0), Vec3(9, 0, 0), Vec3(10, 0, 0), Vec3(15, 0, 0)), 1.0, 1e-12);
  EXPECT_NEAR(segment_segment_distance(Vec3(0, 0, 0), Vec3(9, 0, 0), Vec3(4, 3, 4), Vec3(4, 3, 4)), 5.0, 1e-12);
  EXPECT_NEAR(segment_segment_distance(Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(3, 4, 0), Vec3(3, 4, 0)), 5.0, 1e-12);
}

// --- boxes and cylinders against meshes of the same shapes and dense point sampling ----------

Obstacle box_mesh(int id, const Vec3& center, const Vec3& h, const Mat3& rotation) {
  Points v;
  for (int k = 0; k < 8; ++k) v.emplace_back((k & 1 ? 1 : -1) * h.x(), (k & 2 ? 1 : -1) * h.y(), (k & 4 ? 1 : -1) * h.z());
  const std::vector<std::array<int, 3>> t = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                                             {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
  return Obstacle::mesh(id, v, t, center, rotation);
}

// A closed prism with `sides` faces inscribed in the cylinder.
Obstacle prism_mesh(int id, const Vec3& center, double radius, double length, const Mat3& rotation, int sides) {
  Points v;
  std::vector<std::array<int, 3>> t;
  for (int k = 0; k < sides; ++k) {
    const double angle = 2.0 * kPi * k / sides;
    v.emplace_back(radius * std::cos(angle), radius * std::sin(angle), -0.5 * length);
    v.emplace_back(radius * std::cos(angle), radius * std::sin(angle), 0.5 * length);
  }
  const int bottom = static_cast<int>(v.size()), top = bottom + 1;
  v.emplace_back(0, 0, -0.5 * length);
  v.emplace_back(0, 0, 0.5 * length);
  for (int k = 0; k < sides; ++k) {
    const int a0 = 2 * k, a1 = 2 * k + 1, b0 = 2 * ((k + 1) % sides), b1 = b0 + 1;
    t.push_back({a0, b0, b1});
    t.push_back({a0, b1, a1});
    t.push_back({bottom, b0, a0});
    t.push_back({top, a1, b1});
  }
  return Obstacle::mesh(id, v, t, center, rotation);
}

// Independent signed distances from a world point to the shapes (by projection / faces).
double reference_box_signed(const Obstacle& o, const Vec3& p) {
  const Vec3 q = o.rotation.transpose() * (p - o.center);
  Vec3 clamped;
  for (int c = 0; c < 3; ++c) clamped[c] = std::clamp(q[c], -o.half_extents[c], o.half_extents[c]);
  const double outside = (q - clamped).norm();
  if (outside > 0.0) return outside;
  double depth = 1e300;
  for (int c = 0; c < 3; ++c) depth = std::min(depth, o.half_extents[c] - std::abs(q[c]));
  return -depth;
}

double reference_cylinder_signed(const Obstacle& o, const Vec3& p) {
  const Vec3 q = o.rotation.transpose() * (p - o.center);
  const double rho = std::sqrt(q.x() * q.x() + q.y() * q.y()), h = 0.5 * o.length;
  const double dr = rho - o.radius, dz = std::abs(q.z()) - h;
  if (dr <= 0.0 && dz <= 0.0) return -std::min(-dr, -dz);
  return std::sqrt(std::pow(std::max(dr, 0.0), 2) + std::pow(std::max(dz, 0.0), 2));
}

template <class Reference>
void check_against_sampling(const CollisionWorld& world, int index, const Vec3& a, const Vec3& b, Reference reference,
                            const std::string& what) {
  constexpr int kSamples = 2000;
  double sampled = 1e300;
  for (int q = 0; q <= kSamples; ++q) sampled = std::min(sampled, reference(a + (b - a) * q / kSamples) - kInflation);
  const double closed = world.link_clearance(a, b, index);
  // Signed distance is 1-Lipschitz: sampling overestimates the minimum by at most half a step.
  ASSERT_LE(closed, sampled + 1e-9) << what;
  ASSERT_LE(sampled - closed, kLinkLength / (2.0 * kSamples) + 1e-9) << what;
}

TEST(ClearanceParity, BoxesAgainstBoxMeshesFclAndSampling) {
  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> coord(-15, 15), half(0.2, 4.0);
  std::vector<Obstacle> obstacles;
  for (int k = 0; k < 100; ++k) {
    const Vec3 c(coord(rng), coord(rng), coord(rng)), h(half(rng), half(rng), half(rng));
    const Mat3 r = random_rotation(rng);
    obstacles.push_back(Obstacle::box(2 * k, c, h, r));
    obstacles.push_back(box_mesh(2 * k + 1, c, h, r));
  }
  const CollisionWorld world = build(obstacles);
  int apart = 0, overlap = 0;
  for (int k = 0; k < 100; ++k) {
    const Obstacle& box = obstacles[2 * k];
    for (int t = 0; t < 40; ++t) {
      Vec3 a, b;
      random_link_near(rng, box.center, box.half_extents.norm() + kInflation, 3.0, &a, &b);
      const std::string what = describe_link(a, b) + " vs " + describe(box);
      check_against_sampling(world, 2 * k, a, b, [&](const Vec3& p) { return reference_box_signed(box, p); }, what);
      const double closed = world.link_clearance(a, b, 2 * k);
      const double mesh = world.link_clearance(a, b, 2 * k + 1);
      const double fcl = world.link_clearance_fcl(a, b, 2 * k);
      if (closed > 1e-5) {
        ++apart;
        ASSERT_NEAR(mesh, closed, 1e-5) << what;
        ASSERT_NEAR(fcl, closed, 1e-5) << what;
      } else if (closed < -1e-5) {
        ++overlap;
        ASSERT_LE(mesh, 0.0) << what;
        ASSERT_LE(fcl, 0.0) << what;
      }
    }
  }
  EXPECT_GT(apart, 500);
  EXPECT_GT(overlap, 500);
}

TEST(ClearanceParity, CylindersAgainstPrismMeshesFclAndSampling) {
  std::mt19937_64 rng(777);
  std::uniform_real_distribution<double> coord(-15, 15), radius(0.3, 3.0), length(0.5, 8.0);
  constexpr int kSides = 128;
  std::vector<Obstacle> obstacles;
  for (int k = 0; k < 40; ++k) {
    const Vec3 c(coord(rng), coord(rng), coord(rng));
    const double r = radius(rng), l = length(rng);
    const Mat3 rot = random_rotation(rng);
    obstacles.push_back(Obstacle::cylinder(2 * k, c, r, l, rot));
    obstacles.push_back(prism_mesh(2 * k + 1, c, r, l, rot, kSides));
  }
  const CollisionWorld world = build(obstacles);
  int apart = 0, overlap = 0;
  for (int k = 0; k < 40; ++k) {
    const Obstacle& cyl = obstacles[2 * k];
    const double facet_gap = cyl.radius * (1.0 - std::cos(kPi / kSides));  // inscribed prism vs circle
    for (int t = 0; t < 40; ++t) {
      Vec3 a, b;
      random_link_near(rng, cyl.center, std::hypot(cyl.radius, 0.5 * cyl.length) + kInflation, 3.0, &a, &b);
      const std::string what = describe_link(a, b) + " vs " + describe(cyl);
      check_against_sampling(world, 2 * k, a, b, [&](const Vec3& p) { return reference_cylinder_signed(cyl, p); }, what);
      const double closed = world.link_clearance(a, b, 2 * k);
      const double mesh = world.link_clearance(a, b, 2 * k + 1);
      if (closed > 1e-5) {
        ++apart;
        ASSERT_GE(mesh, closed - 1e-5) << what;
        ASSERT_LE(mesh, closed + facet_gap + 1e-5) << what;
        ASSERT_NEAR(world.link_clearance_fcl(a, b, 2 * k), closed, 1e-4) << what;
      } else if (closed < -facet_gap - 1e-5) {
        ++overlap;
        ASSERT_LE(mesh, 0.0) << what;
      }
    }
  }
  EXPECT_GT(apart, 200);
  EXPECT_GT(overlap, 200);
}

TEST(ClearanceParity, LinkWhollyInsideAClosedMeshCollides) {
  const CollisionWorld world = build({box_mesh(0, Vec3::Zero(), Vec3(20, 20, 20), Mat3::Identity())});
  const double clearance = world.link_clearance(Vec3(-4.5, 0, 0), Vec3(4.5, 0, 0), 0);
  EXPECT_LT(clearance, -kInflation);
  // An open mesh (one face) has no inside: the same link is simply apart from it.
  const CollisionWorld open = build({Obstacle::mesh(0, {Vec3(-20, -20, 20), Vec3(20, -20, 20), Vec3(0, 20, 20)}, {{0, 1, 2}})});
  EXPECT_NEAR(open.link_clearance(Vec3(-4.5, 0, 0), Vec3(4.5, 0, 0), 0), 20 - kInflation, 1e-6);
}

}  // namespace
}  // namespace snakeplan
