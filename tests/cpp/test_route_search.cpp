// The global route search, checked step by step against brute-force geometry, and the route fit
// against a closed form (a straight route is a degree-elevated line).
#include <gtest/gtest.h>

#include <cmath>

#include "expect_outcome.hpp"
#include "snakeplan/route_search.hpp"

namespace snakeplan {
namespace {

CollisionWorld paper_world() {
  CollisionWorld world;
  EXPECT_TRUE(CollisionWorld::build(Tank{}, paper_obstacles(), 2.0, 1.0, &world).ok());
  return world;
}

double angle(const Vec3& a, const Vec3& b) { return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)); }

TEST(RouteSearch, PaperRouteKeepsEveryStepClearInsideAndWithinTheTurnBudget) {
  const CollisionWorld world = paper_world();
  Manipulator arm;  // 12 x 9 cm, 30 deg
  RouteSearchOptions options;
  options.turn_fraction = 0.95;
  options.clearance = 0.2;
  const std::vector<Vec3> targets = {Vec3(20, 15, 15), Vec3(50, 40, 0)};
  Route route;
  ASSERT_TRUE(search_route(arm, world, targets, Vec3::UnitZ(), options, &route).ok());
  ASSERT_TRUE(route.found);
  ASSERT_EQ(route.target_index.size(), 2u);
  EXPECT_EQ(route.points.front(), Vec3(0, 0, 0));
  EXPECT_EQ(route.points[route.target_index[0]], targets[0]);
  EXPECT_EQ(route.points.back(), targets[1]);
  double length = 0.0;
  Vec3 heading = Vec3::UnitZ();
  double previous_corner = 0.0;
  for (size_t i = 0; i + 1 < route.points.size(); ++i) {
    const Vec3 a = route.points[i], b = route.points[i + 1];
    const double step = (b - a).norm();
    length += step;
    EXPECT_LE(step, arm.link_length + 1e-9);  // half a link, or a landing step of up to a link
    for (int o = 0; o < world.num_obstacles(); ++o)  // every obstacle, no broadphase
      EXPECT_GE(world.link_clearance(a, b, o), options.clearance - 1e-9) << "step " << i << " obstacle " << o;
    const ContainmentExcess e = world.containment_excess(a, b, Vec3::UnitZ());
    EXPECT_EQ(e.workspace, 0.0);
    EXPECT_EQ(e.entrance, 0.0);
    const double corner = angle(heading, b - a);
    EXPECT_LE(corner + previous_corner, options.turn_fraction * arm.theta_max + 1e-6) << "step " << i;
    previous_corner = corner;
    heading = b - a;
  }
  EXPECT_NEAR(route.length, length, 1e-9);
  EXPECT_LE(length, arm.effective_feed_limit());
}

TEST(RouteSearch, TargetInsideAnEnvelopeGivesNoRouteAndNoError) {
  CollisionWorld world;
  ASSERT_TRUE(CollisionWorld::build(Tank{}, {Obstacle::sphere(7, Vec3(30, 0, 10), 3.0)}, 2.0, 1.0, &world).ok());
  RouteSearchOptions options;
  options.max_expansions = 300;
  Route route;
  ASSERT_TRUE(search_route(Manipulator{}, world, {Vec3(30, 0, 10)}, Vec3::UnitZ(), options, &route).ok());
  EXPECT_FALSE(route.found);
  EXPECT_TRUE(route.points.empty());
  EXPECT_LE(route.expansions, 300);
}

TEST(RouteSearch, StraightRouteFitsTheEvenlySpacedLineExactly) {
  const Vec3 target(20, 10, 25);
  AffineMap map;
  ASSERT_TRUE(single_target_map(Vec3::Zero(), target, Vec3(-60, -40, 0), Vec3(60, 40, 30), 4, false, Vec3::UnitZ(), &map).ok());
  Route route;
  route.found = true;
  for (int i = 0; i <= 7; ++i) route.points.push_back(target * (i / 7.0));
  route.target_index = {7};
  double deviation = -1.0;
  const std::vector<double> x = fit_route(map, route, &deviation);
  EXPECT_LT(deviation, 1e-9);
  BezierChain chain;
  apply(map, x.data(), &chain);
  for (int i = 0; i <= 4; ++i) EXPECT_LT((chain.segments[0].control_points[i] - target * (i / 4.0)).norm(), 1e-9) << i;
}

TEST(RouteSearch, ViaPointsLetTheChainFollowACornerOneSegmentCannot) {
  // An L-shaped route: up 20, then across 20. One quartic segment cuts the corner; with a via
  // point the two segments share the route by arc length and follow it much closer, and the via
  // lands near the corner (the piece's midpoint by arc length). Closed form: the corner is at
  // (0, 0, 20), half-way along the 40-long route.
  const Vec3 corner(0, 0, 20), target(20, 0, 20);
  Route route;
  route.found = true;
  for (int i = 0; i <= 8; ++i) route.points.push_back(corner * (i / 8.0));
  for (int i = 1; i <= 8; ++i) route.points.push_back(corner + (target - corner) * (i / 8.0));
  route.target_index = {16};
  ChainSpec spec;
  spec.targets = {target};
  AffineMap plain, split;
  ASSERT_TRUE(chain_map(spec, &plain).ok());
  spec.via_points = {1};
  ASSERT_TRUE(chain_map(spec, &split).ok());
  double one = 0.0, two = 0.0;
  std::vector<double> pieces;
  fit_route(plain, route, &one);
  const std::vector<double> x = fit_route(split, route, &two, &pieces);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_DOUBLE_EQ(pieces[0], two);
  EXPECT_GT(one, 1.0);
  EXPECT_LT(two, 0.5 * one);
  BezierChain chain;
  apply(split, x.data(), &chain);
  EXPECT_LT((chain.segments[0].control_points.back() - corner).norm(), 2.0);
  EXPECT_LT((chain.segments[1].control_points.back() - target).norm(), 1e-12);
  EXPECT_EQ(map_targets(split), (std::vector<Vec3>{target}));
}

TEST(RouteSearch, BadOptionsNameTheField) {
  RouteSearchOptions o;
  o.turn_fraction = 0.0;
  test_support::expect_error(validate(o), Status::ErrorInvalidParameter, "turn_fraction");
  o = RouteSearchOptions{};
  o.heuristic_weight = 0.5;
  test_support::expect_error(validate(o), Status::ErrorInvalidParameter, "heuristic_weight");
  o = RouteSearchOptions{};
  o.max_expansions = 0;
  test_support::expect_error(validate(o), Status::ErrorInvalidParameter, "max_expansions");
}


// The rungs of the ladder run side by side with threads > 1; the routes taken (in ladder order,
// up to the count) and the expansions counted must not depend on the thread count.
TEST(RouteSearch, RoutesDoNotDependOnTheThreadCount) {
  const CollisionWorld world = paper_world();
  const Manipulator arm;
  const std::vector<Vec3> targets = {Vec3(50, 30, 0)};
  for (int count : {1, 2, 5}) {
    long one_expansions = -1;
    const std::vector<Route> one = search_routes(arm, world, targets, Vec3::UnitZ(), count, &one_expansions, 1);
    EXPECT_LE(static_cast<int>(one.size()), count);
    if (count == 5) EXPECT_GE(one.size(), 2u);  // several rungs contribute
    for (int threads : {2, 5}) {
      long expansions = -1;
      const std::vector<Route> many = search_routes(arm, world, targets, Vec3::UnitZ(), count, &expansions, threads);
      ASSERT_EQ(many.size(), one.size()) << "count " << count << ", threads " << threads;
      EXPECT_EQ(expansions, one_expansions) << "count " << count << ", threads " << threads;
      for (size_t r = 0; r < one.size(); ++r) {
        EXPECT_EQ(many[r].points, one[r].points);
        EXPECT_EQ(many[r].expansions, one[r].expansions);
        EXPECT_EQ(many[r].turn_fraction, one[r].turn_fraction);
      }
    }
  }
}

// The planner overlaps the last rung with the swarm: the first kRouteRungs - 1 rungs, then the
// last rung taken with take_route, must give exactly the whole ladder's routes, both where the
// last rung adds a route and where it is not needed; a bad rung index is an error.
TEST(RouteSearch, LastRungApartGivesTheWholeLadder) {
  const CollisionWorld world = paper_world();
  const Manipulator arm;
  int added = 0;
  for (const Vec3& target : {Vec3(50, 30, 0), Vec3(60, 30, 0), Vec3(60, 20, 10)}) {
    const std::vector<Vec3> targets = {target};
    for (int count : {1, 2, 4}) {
      const std::vector<Route> whole = search_routes(arm, world, targets, Vec3::UnitZ(), count);
      std::vector<Route> apart = search_routes(arm, world, targets, Vec3::UnitZ(), count, nullptr, 2, kRouteRungs - 1);
      Route last;
      ASSERT_TRUE(search_route_rung(arm, world, targets, Vec3::UnitZ(), kRouteRungs - 1, &last).ok());
      EXPECT_EQ(last.turn_fraction, 1.0);
      added += take_route(&apart, last, count);
      ASSERT_EQ(apart.size(), whole.size()) << target.transpose() << ", count " << count;
      for (size_t r = 0; r < whole.size(); ++r) EXPECT_EQ(apart[r].points, whole[r].points);
    }
  }
  EXPECT_GT(added, 0);  // the case the planner must start over for is covered
  Route route;
  test_support::expect_error(search_route_rung(arm, world, {Vec3(50, 30, 0)}, Vec3::UnitZ(), kRouteRungs, &route),
                             Status::ErrorInvalidParameter, "rung");
}

}  // namespace
}  // namespace snakeplan

namespace snakeplan {
namespace {

TEST(RouteSearch, ClearanceNearATargetIsHalfItsClearanceToTheNearestObstacle) {
  // The target is 0.6 from a small sphere's envelope and far from eight others round the walls: steps near it
  // need min(clearance, 0.3), wherever the near sphere is in the list (measured against the first
  // candidate the broadphase listed only, a far one could set 2 and no step could reach it).
  const Vec3 target(30, 0, 10);
  for (int place = 0; place <= 8; ++place) {
    std::vector<Obstacle> obstacles;
    for (int k = 0; k < 8; ++k)  // round the tank's walls, on both sides of the target
      obstacles.push_back(Obstacle::sphere(10 + k, Vec3(52 * std::cos(0.785 * k), 32 * std::sin(0.785 * k), 5 + 3 * k), 1.0));
    obstacles.insert(obstacles.begin() + place, Obstacle::sphere(1, Vec3(30, 0, 14.6), 1.0));  // 4.6 - 1 - 3 = 0.6
    CollisionWorld world;
    ASSERT_TRUE(CollisionWorld::build(Tank{}, obstacles, 2.0, 1.0, &world).ok());
    Manipulator arm;
    arm.theta_max = deg_to_rad(45.0);
    RouteSearchOptions options;
    options.clearance = 2.0;
    Route route;
    ASSERT_TRUE(search_route(arm, world, {target}, Vec3::UnitZ(), options, &route).ok());
    EXPECT_TRUE(route.found) << "near sphere at " << place;
  }
}

}  // namespace
}  // namespace snakeplan
