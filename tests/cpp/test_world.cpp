// Tank, obstacles, validation messages, containment (workspace + entrance) and the broadphase.
#include <gtest/gtest.h>

#include "../../cpp/src/containment_avx2.hpp"

#include "expect_outcome.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "snakeplan/world.hpp"
#include "world_cases.hpp"

namespace snakeplan {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using test_support::expect_error;

TEST(Tank, PaperTankIsValid) { EXPECT_TRUE(validate(Tank{}).ok()); }

TEST(Tank, BadFieldsAreNamed) {
  Tank t;
  t.max_corner.x() = -70;
  expect_error(validate(t), Status::ErrorInvalidWorkspace, "max_corner.x");
  t = Tank{};
  t.min_corner.y() = kNaN;
  expect_error(validate(t), Status::ErrorNonFinite, "min_corner");
  t = Tank{};
  t.entrance = Vec3(0, 0, 5);
  expect_error(validate(t), Status::ErrorInvalidWorkspace, "floor");
  t = Tank{};
  t.entrance = Vec3(58, 0, 0);
  expect_error(validate(t), Status::ErrorInvalidWorkspace, "within the floor");
  t = Tank{};
  t.entrance_diameter = -1;
  expect_error(validate(t), Status::ErrorInvalidWorkspace, "entrance_diameter");
  t = Tank{};
  t.wall_clearance = -0.5;
  expect_error(validate(t), Status::ErrorInvalidWorkspace, "wall_clearance");
  t = Tank{};
  t.wall_clearance = 30;
  expect_error(validate(t), Status::ErrorInvalidWorkspace, "wall_clearance");
}

TEST(Obstacle, BadFieldsAreNamed) {
  expect_error(validate(Obstacle::sphere(3, Vec3(0, 0, 0), -1)), Status::ErrorInvalidObstacle, "obstacle 3 (sphere): radius");
  expect_error(validate(Obstacle::sphere(3, Vec3(0, kNaN, 0), 1)), Status::ErrorNonFinite, "center");
  expect_error(validate(Obstacle::box_from_corners(4, Vec3(0, 0, 0), Vec3(1, -1, 1))), Status::ErrorInvalidObstacle,
               "half_extents.y");
  expect_error(validate(Obstacle::cylinder(5, Vec3(0, 0, 0), 1, -2)), Status::ErrorInvalidObstacle, "length");
  Mat3 skew = Mat3::Identity();
  skew(0, 1) = 0.3;
  expect_error(validate(Obstacle::box(6, Vec3(0, 0, 0), Vec3(1, 1, 1), skew)), Status::ErrorInvalidObstacle, "rotation");
  expect_error(validate(Obstacle::mesh(7, {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}, {{0, 1, 3}})),
               Status::ErrorInvalidObstacle, "triangles[0]");
  expect_error(validate(Obstacle::mesh(8, {Vec3(0, 0, 0), Vec3(1, 0, 0)}, {{0, 1, 1}})), Status::ErrorInvalidObstacle,
               "3 vertices");
  expect_error(validate(Obstacle::sphere(-2, Vec3(0, 0, 0), 1)), Status::ErrorInvalidObstacle, "id must be >= 0");
}

TEST(CollisionWorld, BuildRejectsBadInputAndLeavesTheOutputAlone) {
  CollisionWorld world;
  ASSERT_TRUE(CollisionWorld::build(Tank{}, {Obstacle::sphere(9, Vec3(1, 1, 1), 1)}, 2.0, 1.0, &world).ok());
  expect_error(CollisionWorld::build(Tank{}, {Obstacle::sphere(1, Vec3(0, 0, 5), 1), Obstacle::sphere(1, Vec3(5, 0, 5), 1)},
                                     2.0, 1.0, &world),
               Status::ErrorInvalidObstacle, "id 1 is used twice");
  expect_error(CollisionWorld::build(Tank{}, {Obstacle::sphere(0, Vec3(0, 0, 5), -1)}, 2.0, 1.0, &world),
               Status::ErrorInvalidObstacle, "obstacles[0]: obstacle 0 (sphere): radius");
  expect_error(CollisionWorld::build(Tank{}, {}, -2.0, 1.0, &world), Status::ErrorInvalidDiameter, "link_radius");
  expect_error(CollisionWorld::build(Tank{}, {}, 2.0, -1.0, &world), Status::ErrorInvalidParameter, "safety_margin");
  expect_error(CollisionWorld::build(Tank{}, {}, 6.0, 1.0, &world), Status::ErrorInvalidWorkspace, "entrance_diameter");
  EXPECT_EQ(world.num_obstacles(), 1);  // untouched by the failed builds
  EXPECT_EQ(world.index_of_id(9), 0);
  EXPECT_EQ(world.index_of_id(1), -1);
  EXPECT_DOUBLE_EQ(world.inflation(), 3.0);
}

TEST(PaperObstacles, FortyTwoUnitSpheresInSixRows) {
  const std::vector<Obstacle> obstacles = paper_obstacles();
  ASSERT_EQ(obstacles.size(), 42u);
  for (int k = 0; k < 42; ++k) {
    EXPECT_EQ(obstacles[k].id, k);
    EXPECT_EQ(obstacles[k].type, ObstacleType::Sphere);
    EXPECT_EQ(obstacles[k].radius, 1.0);
    EXPECT_EQ(obstacles[k].center.y(), -30.0 + 10.0 * (k % 7));
  }
  EXPECT_EQ(obstacles[0].center, Vec3(30, -30, 10));   // Obstacle 1, first
  EXPECT_EQ(obstacles[17].center, Vec3(0, 0, 10));     // Obstacle 3: the sphere above the hole
  EXPECT_EQ(obstacles[27].center, Vec3(50, 30, 20));   // Obstacle 4, last: above the target
  EXPECT_EQ(obstacles[41].center, Vec3(0, 30, 20));    // Obstacle 6, last
  CollisionWorld world;
  EXPECT_TRUE(CollisionWorld::build(Tank{}, obstacles, 2.0, 1.0, &world).ok());
}

// --- containment -----------------------------------------------------------------------------

ContainmentExcess excess(const Vec3& a, const Vec3& b, const Tank& tank = Tank{}) {
  return link_containment_excess(tank, 2.0, Vec3::UnitZ(), a, b);
}

TEST(Containment, InsideTheTankAndOnTheFloorIsFine) {
  EXPECT_EQ(excess(Vec3(0, 0, 5), Vec3(9, 0, 5)).workspace, 0.0);
  EXPECT_EQ(excess(Vec3(41, 30, 0), Vec3(50, 30, 0)).workspace, 0.0);  // on the floor, the paper's target
  EXPECT_EQ(excess(Vec3(0, 0, -9), Vec3(0, 0, 0)).entrance, 0.0);      // on the rail
}

TEST(Containment, WallsCeilingAndWallClearance) {
  EXPECT_NEAR(excess(Vec3(55, 0, 10), Vec3(61, 0, 10)).workspace, 1.0, 1e-12);
  EXPECT_NEAR(excess(Vec3(0, 0, 25), Vec3(0, 0, 31.5)).workspace, 1.5, 1e-12);
  EXPECT_NEAR(excess(Vec3(0, 38, 10), Vec3(0, 42, 13)).workspace, 2.0, 1e-12);
  Tank tank;
  tank.wall_clearance = 2.0;
  EXPECT_NEAR(excess(Vec3(50, 0, 10), Vec3(59, 0, 10), tank).workspace, 1.0, 1e-12);
  EXPECT_NEAR(excess(Vec3(0, 0, 20), Vec3(0, 0, 29), tank).workspace, 1.0, 1e-12);
  EXPECT_EQ(excess(Vec3(41, 30, 0), Vec3(50, 30, 0), tank).workspace, 0.0);  // the floor is exempt
  // A corner: the distance to the box, not the sum of the per-axis excesses.
  EXPECT_NEAR(excess(Vec3(55, 35, 10), Vec3(63, 44, 10)).workspace, 5.0, 1e-12);
}

TEST(Containment, LinkCrossingTheFloorOffCentreFailsEvenWithGoodJoints) {
  // Joint below on the rail axis, joint above well inside the tank; the crossing point is at
  // x = 4.5 > entrance radius 5 - link radius 2 = 3.
  const ContainmentExcess e = excess(Vec3(0, 0, -2), Vec3(9, 0, 2));
  EXPECT_NEAR(e.entrance, 1.5, 1e-12);
  EXPECT_EQ(e.workspace, 0.0);
  EXPECT_EQ(excess(Vec3(0, 0, -2), Vec3(0, 0, -2)).entrance, 0.0);
  EXPECT_EQ(excess(Vec3(9, 0, 2), Vec3(9, 0, 2)).entrance, 0.0);
  // Crossing at x = 2.25: inside the allowed radius.
  EXPECT_EQ(excess(Vec3(0, 0, -6), Vec3(3, 0, 2)).entrance, 0.0);
  // Diagonal crossing at (2.4, 2.4): radius 3.39 > 3.
  EXPECT_NEAR(excess(Vec3(0, 0, -1), Vec3(9.6, 9.6, 3)).entrance, std::hypot(2.4, 2.4) - 3.0, 1e-12);
}

TEST(Containment, BelowTheFloorStaysNearTheRailAxis) {
  EXPECT_NEAR(excess(Vec3(3.5, 0, -9), Vec3(0, 0, -1)).entrance, 0.5, 1e-12);
  EXPECT_NEAR(excess(Vec3(0, 0, -9), Vec3(0, 4, -1)).entrance, 1.0, 1e-12);
  // Off-centre entrance and a tilted rail.
  Tank tank;
  tank.entrance = Vec3(10, 5, 0);
  const Vec3 rail = Vec3(1, 0, 1).normalized();
  const Vec3 on_rail = tank.entrance - 6.0 * rail;
  EXPECT_EQ(link_containment_excess(tank, 2.0, rail, on_rail, tank.entrance + 0.5 * rail).entrance, 0.0);
  const Vec3 off = on_rail + Vec3(0, 4, 0);
  EXPECT_NEAR(link_containment_excess(tank, 2.0, rail, off, on_rail).entrance, 1.0, 1e-12);
}

// The containment of a link, written out in scalars from its definition (as the engine was
// before its square-root-free early exit, issue 14): sums in Eigen's order ((x + y) + z), so the
// bits must match on every link, crossing or not, near the hole's rim.
ContainmentExcess containment_reference(const Tank& tank, double link_radius, const Vec3& rail, const Vec3& a,
                                        const Vec3& b) {
  const Vec3 lo = tank.interior().min_corner, hi = tank.interior().max_corner;
  const auto length = [](double x, double y, double z) { return std::sqrt((x * x + y * y) + z * z); };
  const auto beyond = [](double lo, double v, double hi) { return std::max(std::max(lo - v, v - hi), 0.0); };
  const auto out_of_box = [&](const Vec3& p) {
    return length(beyond(lo.x(), p.x(), hi.x()), beyond(lo.y(), p.y(), hi.y()), beyond(lo.z(), p.z(), hi.z()));
  };
  const auto from_axis = [&](const Vec3& p) {
    const double vx = p.x() - tank.entrance.x(), vy = p.y() - tank.entrance.y(), vz = p.z() - tank.entrance.z();
    const double along = (vx * rail.x() + vy * rail.y()) + vz * rail.z();
    return length(vx - along * rail.x(), vy - along * rail.y(), vz - along * rail.z());
  };
  const double z0 = tank.min_corner.z(), allowed = tank.entrance_radius() - link_radius;
  ContainmentExcess want;
  if (a.z() >= z0 && b.z() >= z0) {
    want.workspace = std::max(out_of_box(a), out_of_box(b));
  } else if (a.z() < z0 && b.z() < z0) {
    want.entrance = std::max(0.0, std::max(from_axis(a), from_axis(b)) - allowed);
  } else {
    const Vec3 under = a.z() < z0 ? a : b, over = a.z() < z0 ? b : a;
    const double f = (z0 - under.z()) / (over.z() - under.z());
    const Vec3 cross(under.x() + f * (over.x() - under.x()), under.y() + f * (over.y() - under.y()), z0);
    want.workspace = std::max(out_of_box(over), out_of_box(cross));
    const double hole = length(cross.x() - tank.entrance.x(), cross.y() - tank.entrance.y(), cross.z() - tank.entrance.z());
    want.entrance = std::max(0.0, std::max(std::max(hole, from_axis(under)), from_axis(cross)) - allowed);
  }
  return want;
}

// A tank (entrance moved, wall clearance on some trials), a link radius leaving 3 or 2.5 cm of
// the hole, and a vertical or slightly tilted rail.
struct RimScene {
  Tank tank;
  double link_radius;
  Vec3 rail;
};

RimScene rim_scene(std::mt19937_64& rng, int trial) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RimScene scene{Tank{}, trial % 7 == 3 ? 2.5 : 2.0, Vec3(0, 0, 1)};
  if (trial % 3 == 1) scene.tank.entrance = Vec3(10, 5, 0);
  if (trial % 5 == 2) scene.tank.wall_clearance = 1.0;
  if (trial % 2 == 0) scene.rail = Vec3(0.2 * u(rng), 0.2 * u(rng), 1).normalized();
  return scene;
}

// A link of 9 with ends near the rim of the hole on either side of the floor, some exactly on it,
// some (every 11th) out at the tank's walls.
void rim_link(std::mt19937_64& rng, const Tank& tank, int trial, Vec3* a, Vec3* b) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double scale = trial % 11 == 0 ? 70.0 : 3.5;
  *a = tank.entrance + Vec3(scale * u(rng), scale * u(rng), 9.0 * u(rng));
  *b = *a + 9.0 * Vec3(u(rng), u(rng), u(rng)).normalized();
  if (trial % 13 == 0) b->z() = 0.0;
  if (trial % 2) std::swap(*a, *b);
}

TEST(Containment, FloorCrossingEarlyExitGivesTheSameBitsAsTheFullTest) {
  std::mt19937_64 rng(14);
  long crossing = 0, zero = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    const RimScene scene = rim_scene(rng, trial);
    Vec3 a, b;
    rim_link(rng, scene.tank, trial, &a, &b);
    const ContainmentExcess got = link_containment_excess(scene.tank, scene.link_radius, scene.rail, a, b);
    const ContainmentExcess want = containment_reference(scene.tank, scene.link_radius, scene.rail, a, b);
    ASSERT_EQ(0, std::memcmp(&got, &want, sizeof got)) << "trial " << trial;
    if ((a.z() < 0.0) != (b.z() < 0.0)) {
      ++crossing;
      zero += got.workspace == 0.0 && got.entrance == 0.0;
    }
  }
  // Both branches of the crossing case ran many times.
  EXPECT_GT(zero, 5000);
  EXPECT_GT(crossing - zero, 5000);
}

TEST(Containment, FourCrossingsSettledAtOnceAreContainedLinks) {
  // plainly_contained_crossings4 (the evaluator's batch of four): every lane it settles is a
  // link that link_containment_excess finds contained (both excesses +0), and it settles most
  // of the crossing links that are contained, near the hole's rim, with tilted rails too.
  std::mt19937_64 rng(41);
  long settled = 0, contained_crossings = 0;
  for (int trial = 0; trial < 50000; ++trial) {
    const RimScene scene = rim_scene(rng, trial);
    const ContainmentLimits limits(scene.tank, scene.link_radius, scene.rail);
    Vec3 a[4], b[4];
    const Vec3* from[4];
    const Vec3* to[4];
    for (int k = 0; k < 4; ++k) {
      rim_link(rng, scene.tank, trial + k, &a[k], &b[k]);
      from[k] = &a[k], to[k] = &b[k];
    }
    const int mask = detail::plainly_contained_crossings4(limits, from, to);
    for (int k = 0; k < 4; ++k) {
      const ContainmentExcess got = link_containment_excess(limits, a[k], b[k]);
      const bool contained = std::signbit(got.workspace) == 0 && got.workspace == 0.0 && std::signbit(got.entrance) == 0 &&
                             got.entrance == 0.0;
      if (mask >> k & 1) {
        ++settled;
        ASSERT_TRUE(contained) << "trial " << trial << " lane " << k << ": " << a[k].transpose() << " -> " << b[k].transpose();
      }
      contained_crossings += contained && (a[k].z() < 0.0) != (b[k].z() < 0.0);
    }
  }
  EXPECT_GT(contained_crossings, 5000);
  if (__builtin_cpu_supports("avx2")) EXPECT_GT(settled, contained_crossings * 9 / 10);
}

// --- broadphase ------------------------------------------------------------------------------

TEST(CollisionWorld, BroadphaseQueryMatchesBruteForceAabbOverlap) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> x(-60, 60), y(-40, 40), z(0, 30), size(0.1, 3), q(0, 15);
  std::vector<Obstacle> obstacles;
  for (int k = 0; k < 1000; ++k) {
    const Vec3 c(x(rng), y(rng), z(rng));
    if (k % 3 == 0) obstacles.push_back(Obstacle::sphere(k, c, size(rng)));
    else if (k % 3 == 1) obstacles.push_back(Obstacle::box(k, c, Vec3(size(rng), size(rng), size(rng))));
    else obstacles.push_back(Obstacle::capsule(k, c, size(rng), size(rng)));
  }
  CollisionWorld world;
  ASSERT_TRUE(CollisionWorld::build(Tank{}, obstacles, 2.0, 1.0, &world).ok());
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 lo(x(rng), y(rng), z(rng)), hi = lo + Vec3(q(rng), q(rng), q(rng));
    std::vector<int> found;
    world.query_box(lo, hi, &found);
    std::sort(found.begin(), found.end());
    std::vector<int> expected;
    for (int k = 0; k < 1000; ++k) {
      const Obstacle& o = obstacles[k];
      Vec3 half = o.type == ObstacleType::Sphere ? Vec3::Constant(o.radius)
                  : o.type == ObstacleType::Box  ? o.half_extents
                                                 : Vec3(o.radius, o.radius, o.radius + 0.5 * o.length);
      if (((o.center - half).array() <= hi.array()).all() && ((o.center + half).array() >= lo.array()).all())
        expected.push_back(k);
    }
    ASSERT_EQ(found, expected) << "query box " << test_support::str(lo) << " - " << test_support::str(hi);
  }
}

// The evaluator's broadphase: the flat scan finds exactly the tree's set (FCL's closed overlap
// test on the same boxes), in increasing order, including boxes that only touch the query box
// (the query's faces placed on an obstacle box's faces) and for every obstacle type.
TEST(CollisionWorld, FlatBroadphaseScanFindsTheTreesSet) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> x(-60, 60), y(-40, 40), z(0, 30), size(0.1, 3), q(0, 15), pick(0, 1);
  std::vector<Obstacle> obstacles;
  for (int k = 0; k < 203; ++k) {  // an odd count: the vector loops' tails are scanned too
    const Vec3 c(x(rng), y(rng), z(rng));
    const Mat3 r = test_support::random_rotation(rng);
    if (k % 4 == 0) obstacles.push_back(Obstacle::sphere(k, c, size(rng)));
    else if (k % 4 == 1) obstacles.push_back(Obstacle::box(k, c, Vec3(size(rng), size(rng), size(rng)), r));
    else if (k % 4 == 2) obstacles.push_back(Obstacle::capsule(k, c, size(rng), size(rng), r));
    else obstacles.push_back(Obstacle::cylinder(k, c, size(rng), size(rng), r));
  }
  BroadphaseOptions tree, flat;
  tree.flat_scan_max_obstacles = 0;
  flat.flat_scan_max_obstacles = 203;
  CollisionWorld by_tree, by_scan;
  ASSERT_TRUE(CollisionWorld::build(Tank{}, obstacles, 2.0, 1.0, &by_tree, MeshFieldOptions{}, tree).ok());
  ASSERT_TRUE(CollisionWorld::build(Tank{}, obstacles, 2.0, 1.0, &by_scan, MeshFieldOptions{}, flat).ok());
  ASSERT_FALSE(by_tree.flat_broadphase());
  ASSERT_TRUE(by_scan.flat_broadphase());
  int touching = 0;
  for (int trial = 0; trial < 600; ++trial) {
    Vec3 lo(x(rng), y(rng), z(rng)), hi = lo + Vec3(q(rng), q(rng), q(rng));
    if (trial % 3 == 0) {
      // A face of the query on a face of a sphere's box (FCL's: centre -+ radius).
      const Obstacle& s = obstacles[4 * (trial % 50)];
      const int axis = (trial / 3) % 3;
      lo = s.center - Vec3(q(rng), q(rng), q(rng));
      hi = s.center + Vec3(q(rng), q(rng), q(rng));
      if ((trial / 9) % 2 == 0) hi[axis] = s.center[axis] - s.radius, lo[axis] = hi[axis] - q(rng);
      else lo[axis] = s.center[axis] + s.radius, hi[axis] = lo[axis] + q(rng);
      ++touching;
    }
    std::vector<int> expected, scanned, asked;
    by_tree.query_box(lo, hi, &expected);
    std::sort(expected.begin(), expected.end());
    by_scan.overlapping_boxes(lo, hi, &scanned);
    by_tree.overlapping_boxes(lo, hi, &asked);
    std::sort(asked.begin(), asked.end());
    ASSERT_EQ(scanned, expected) << "query box " << test_support::str(lo) << " - " << test_support::str(hi);
    ASSERT_EQ(asked, expected);
    if (trial % 3 == 0) ASSERT_TRUE(std::binary_search(expected.begin(), expected.end(), 4 * (trial % 50)));
  }
  EXPECT_EQ(touching, 200);
  // An empty world and one obstacle.
  CollisionWorld none, one;
  ASSERT_TRUE(CollisionWorld::build(Tank{}, {}, 2.0, 1.0, &none).ok());
  ASSERT_TRUE(CollisionWorld::build(Tank{}, {obstacles[0]}, 2.0, 1.0, &one).ok());
  std::vector<int> found;
  none.overlapping_boxes(Vec3::Constant(-100), Vec3::Constant(100), &found);
  EXPECT_TRUE(found.empty());
  one.overlapping_boxes(Vec3::Constant(-100), Vec3::Constant(100), &found);
  EXPECT_EQ(found, std::vector<int>{0});
}

// overlapping_boxes_each (many queries at once: the clearance pass's chunks) gives the pairs of
// one overlapping_boxes call per query, each obstacle's queries in increasing order, with the flat
// scan (blocks of 16 queries, partial last blocks) and with the tree, a NaN bound included.
TEST(CollisionWorld, BroadphaseForManyQueriesGivesTheOneByOnePairs) {
  std::mt19937_64 rng(515);
  std::uniform_real_distribution<double> x(-60, 60), y(-40, 40), z(0, 30), size(0.1, 3), q(0, 20);
  std::uniform_int_distribution<int> count_of(0, 40);
  for (const int obstacles_count : {1, 3, 42, 70, 203}) {
    std::vector<Obstacle> obstacles;
    for (int k = 0; k < obstacles_count; ++k) {
      const Vec3 c(x(rng), y(rng), z(rng));
      if (k % 2 == 0) obstacles.push_back(Obstacle::sphere(k, c, size(rng)));
      else obstacles.push_back(Obstacle::box(k, c, Vec3(size(rng), size(rng), size(rng)), test_support::random_rotation(rng)));
    }
    for (const bool flat : {true, false}) {
      BroadphaseOptions options;
      options.flat_scan_max_obstacles = flat ? obstacles_count : 0;
      CollisionWorld world;
      ASSERT_TRUE(CollisionWorld::build(Tank{}, obstacles, 2.0, 1.0, &world, MeshFieldOptions{}, options).ok());
      ASSERT_EQ(world.flat_broadphase(), flat);
      long pairs_seen = 0;
      for (int trial = 0; trial < 60; ++trial) {
        Points lo, hi;
        const int count = count_of(rng);
        for (int k = 0; k < count; ++k) {
          lo.emplace_back(x(rng), y(rng), z(rng));
          hi.push_back(lo.back() + Vec3(q(rng), q(rng), q(rng)));
          if (trial == 7 && k == 2) lo.back().y() = std::numeric_limits<double>::quiet_NaN();
        }
        std::vector<std::pair<int, int>> pairs, expected;
        std::vector<int> scratch, one;
        world.overlapping_boxes_each(lo.data(), hi.data(), count, &pairs, &scratch);
        for (int k = 0; k < count; ++k) {
          one.clear();
          world.overlapping_boxes(lo[k], hi[k], &one);
          for (const int o : one) expected.emplace_back(o, k);
        }
        // Each obstacle's queries in increasing order (a stable sort by obstacle keeps the order).
        std::stable_sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        for (size_t k = 1; k < pairs.size(); ++k)
          if (pairs[k].first == pairs[k - 1].first) ASSERT_LT(pairs[k - 1].second, pairs[k].second);
        std::sort(expected.begin(), expected.end());
        ASSERT_EQ(pairs, expected) << obstacles_count << " obstacles, flat " << flat << ", trial " << trial;
        pairs_seen += static_cast<long>(pairs.size());
      }
      EXPECT_GT(pairs_seen, obstacles_count >= 42 ? 200 : 0);
    }
  }
}

}  // namespace
}  // namespace snakeplan
