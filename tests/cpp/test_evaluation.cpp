// PathEvaluator: objective, clearance (where), containment, feed, grading, the dense re-check,
// pruning against brute force, threads and allocation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <thread>
#include <tuple>

#include "allocation_counter.hpp"
#include "random_paths.hpp"
#include "snakeplan/evaluation.hpp"
#include "snakeplan/motion.hpp"
#include "world_cases.hpp"

namespace snakeplan {
namespace {

using test_support::describe;

BezierChain chain_of(std::initializer_list<Points> segments) {
  BezierChain chain;
  for (const Points& s : segments) chain.segments.push_back({s});
  return chain;
}

BezierChain vertical_path() { return chain_of({{Vec3(0, 0, 0), Vec3(0, 0, 10), Vec3(0, 0, 20)}}); }

CollisionWorld make_world(std::vector<Obstacle> obstacles, double margin = 1.0, const Tank& tank = Tank{}) {
  CollisionWorld world;
  const Outcome ok = CollisionWorld::build(tank, std::move(obstacles), 2.0, margin, &world);
  EXPECT_TRUE(ok.ok()) << ok.message;
  return world;
}

std::string describe_evaluation(const PathEvaluation& e) {
  std::ostringstream out;
  out.precision(17);
  out << "feasible=" << e.feasible << " theta=" << e.max_theta << " @(" << e.max_theta_step << "," << e.max_theta_joint
      << ") clearance=" << e.min_clearance << " @(" << e.clearance_step << "," << e.clearance_link << ", id "
      << e.clearance_obstacle_id << ") ws=" << e.workspace_violation << " ent=" << e.entrance_violation
      << " feed=" << e.feed_excess << " violation=" << e.violation << " poses=" << e.num_poses;
  return out.str();
}

TEST(Evaluation, StraightVerticalPathInAnEmptyTankIsFeasibleWithZeroBend) {
  const CollisionWorld world = make_world({});
  PathEvaluator evaluator(Manipulator{}, world);
  const PathEvaluation e = evaluator.evaluate(vertical_path());
  ASSERT_EQ(e.status, Status::Ok) << e.message;
  EXPECT_TRUE(e.feasible) << describe_evaluation(e);
  EXPECT_EQ(e.max_theta, 0.0);
  EXPECT_EQ(e.violation, 0.0);
  EXPECT_EQ(e.num_poses, 61);
  EXPECT_NEAR(e.max_base_s, 20.0, 1e-12);
  EXPECT_EQ(e.min_clearance, std::numeric_limits<double>::infinity());
  EXPECT_EQ(e.clearance_obstacle_id, -1);
}

TEST(Evaluation, PathThroughASphereNamesTheStepLinkAndObstacle) {
  // The axis passes 2.5 from the centre: clearance 2.5 - (1 + 2 + 1) = -1.5, first reached when
  // the tip passes z = 15.2, i.e. at step 46 (z = 15.33), on the tip link (11).
  const CollisionWorld world = make_world({Obstacle::sphere(3, Vec3(30, 0, 10), 1.0), Obstacle::sphere(7, Vec3(2.5, 0, 15.2), 1.0)});
  PathEvaluator evaluator(Manipulator{}, world);
  const PathEvaluation e = evaluator.evaluate(vertical_path());
  EXPECT_FALSE(e.feasible);
  EXPECT_NEAR(e.min_clearance, -1.5, 1e-12);
  EXPECT_EQ(e.clearance_step, 46);
  EXPECT_EQ(e.clearance_link, 11);
  EXPECT_EQ(e.clearance_obstacle_id, 7);
  EXPECT_NEAR(e.violation, 1.5, 1e-12);
  EXPECT_EQ(e.max_theta, 0.0);
}

TEST(Evaluation, ViolationIsGradedByPenetrationDepth) {
  double previous = -1.0;
  for (double offset : {6.0, 3.9, 3.0, 2.0, 1.0, 0.0}) {
    const CollisionWorld world = make_world({Obstacle::sphere(0, Vec3(offset, 0, 12), 1.0)});
    PathEvaluator evaluator(Manipulator{}, world);
    const PathEvaluation e = evaluator.evaluate(vertical_path());
    EXPECT_NEAR(e.min_clearance, offset - 4.0, 1e-12);
    EXPECT_EQ(e.feasible, offset > 4.0);
    EXPECT_EQ(e.violation == 0.0, e.feasible);
    EXPECT_GT(e.violation, previous);
    previous = e.violation;
  }
}

TEST(Evaluation, BendLimitAndFeedLimit) {
  const CollisionWorld world = make_world({});
  // A 90 degree corner: theta far above 30 degrees.
  const BezierChain corner = chain_of({{Vec3(0, 0, 0), Vec3(0, 0, 20)}, {Vec3(0, 0, 20), Vec3(30, 0, 20)}});
  PathEvaluator evaluator(Manipulator{}, world);
  const PathEvaluation bent = evaluator.evaluate(corner);
  EXPECT_FALSE(bent.feasible);
  EXPECT_GT(bent.max_theta, deg_to_rad(30.0));
  EXPECT_NEAR(bent.violation, 9.0 * (bent.max_theta - deg_to_rad(30.0)), 1e-9);

  Manipulator short_feed;
  short_feed.feed_limit = 12.5;
  PathEvaluator limited(short_feed, world);
  const PathEvaluation fed = limited.evaluate(vertical_path());
  EXPECT_EQ(fed.status, Status::Ok);
  EXPECT_FALSE(fed.feasible);
  EXPECT_NEAR(fed.feed_excess, 7.5, 1e-12);
  EXPECT_NEAR(fed.violation, 7.5, 1e-12);
}

TEST(Evaluation, PathLongerThanTheArmIsAViolationNotACrash) {
  const CollisionWorld world = make_world({});
  // 25 + 55 + 38 = 118 > arm length 108 (the chords cut the two corners, so the base rises a
  // little less than 118 - 108), all inside the tank.
  const BezierChain chain = chain_of({{Vec3(0, 0, 0), Vec3(0, 0, 25)}, {Vec3(0, 0, 25), Vec3(55, 0, 25)},
                                      {Vec3(55, 0, 25), Vec3(55, 38, 25)}});
  PathEvaluator evaluator(Manipulator{}, world);
  const PathEvaluation e = evaluator.evaluate(chain);
  ASSERT_EQ(e.status, Status::Ok) << e.message;
  EXPECT_FALSE(e.feasible);
  Motion motion;
  ASSERT_TRUE(compute_motion(chain, Manipulator{}, GuideOptions{}, 1.0, nullptr, &motion).ok());
  const double rise = *std::max_element(motion.base_s.begin(), motion.base_s.end());
  EXPECT_NEAR(e.max_base_s, rise, 1e-9);
  EXPECT_NEAR(e.feed_excess, rise - 108.0, 1e-9);
  EXPECT_GT(e.feed_excess, 2.0);
  EXPECT_LE(e.feed_excess, 10.0 + 1e-9);
  EXPECT_GE(e.violation, e.feed_excess);
}

TEST(Evaluation, WorkspaceAndEntranceViolationsAreLocated) {
  const CollisionWorld world = make_world({});
  PathEvaluator evaluator(Manipulator{}, world);
  // Up through the ceiling.
  const PathEvaluation high = evaluator.evaluate(chain_of({{Vec3(0, 0, 0), Vec3(0, 0, 34)}}));
  EXPECT_NEAR(high.workspace_violation, 4.0, 1e-9);
  EXPECT_EQ(high.workspace_step, 60);
  EXPECT_EQ(high.workspace_link, 11);
  EXPECT_FALSE(high.feasible);
  // Leaving the hole at a shallow angle: the link crossing the floor is off-centre.
  const PathEvaluation flat = evaluator.evaluate(chain_of({{Vec3(0, 0, 0), Vec3(20, 0, 0.5), Vec3(40, 0, 3)}}));
  EXPECT_GT(flat.entrance_violation, 0.0);
  EXPECT_GE(flat.entrance_link, 0);
  EXPECT_FALSE(flat.feasible);
}

// The containment pass reads the links to measure link by link within each block of 64 poses;
// the violations must still name the first (pose, link) in pose-major order, as a plain loop over
// every link of every pose does. A path up through the ceiling and along above it: every link
// out there at the same height has the same excess, at links of many poses.
TEST(Evaluation, ContainmentTiesNameTheFirstPoseAndLinkAsThePlainLoop) {
  const CollisionWorld world = make_world({});
  const Manipulator arm;
  for (const double height : {38.0, 40.0, 45.0}) {
    const BezierChain chain = chain_of({{Vec3(0, 0, 0), Vec3(0, 0, height)}, {Vec3(0, 0, height), Vec3(50, 0, height)}});
    GuidePath path;
    ASSERT_TRUE(build_guide_path(chain, arm, GuideOptions{}, &path).ok());
    PathEvaluator evaluator(arm, world);
    const PathEvaluation e = evaluator.evaluate(path);
    ASSERT_EQ(e.status, Status::Ok) << e.message;
    ASSERT_GT(e.num_poses, 64);  // more than one block of poses
    // The plain loop: every link of every pose, pose-major, strict >.
    const ContainmentLimits limits(world.tank(), world.link_radius(), path.rail_direction);
    const int n = arm.num_links;
    Points joints(n + 1);
    double workspace = 0.0, entrance = 0.0;
    int workspace_at[2] = {-1, -1}, entrance_at[2] = {-1, -1};
    std::vector<std::pair<int, int>> worst;  // every (pose, link) at the largest workspace excess
    std::vector<ContainmentExcess> excess(static_cast<size_t>(e.num_poses) * n);
    for (int p = 0; p < e.num_poses; ++p) {
      ASSERT_EQ(place_arm(path, locate_point(path, path.stops[p]), n, arm.link_length, joints.data()), Status::Ok);
      for (int i = 0; i < n; ++i) {
        const ContainmentExcess x = link_containment_excess(limits, joints[i], joints[i + 1]);
        excess[static_cast<size_t>(p) * n + i] = x;
        if (x.workspace > workspace) workspace = x.workspace, workspace_at[0] = p, workspace_at[1] = i;
        if (x.entrance > entrance) entrance = x.entrance, entrance_at[0] = p, entrance_at[1] = i;
      }
    }
    for (int p = 0; p < e.num_poses; ++p)
      for (int i = 0; i < n; ++i)
        if (excess[static_cast<size_t>(p) * n + i].workspace == workspace) worst.push_back({p, i});
    // The case is a test of the order: some later pose holds the largest excess at a lower link.
    ASSERT_TRUE(std::any_of(worst.begin(), worst.end(), [&](const auto& w) { return w.second < worst.front().second; }))
        << "height " << height << ": " << worst.size() << " links at the largest excess";
    EXPECT_GT(workspace, 0.0);
    EXPECT_EQ(e.workspace_violation, workspace) << "height " << height;
    EXPECT_EQ(e.workspace_step, workspace_at[0]) << "height " << height;
    EXPECT_EQ(e.workspace_link, workspace_at[1]) << "height " << height;
    EXPECT_EQ(e.entrance_violation, entrance) << "height " << height;
    EXPECT_EQ(e.entrance_step, entrance_at[0]) << "height " << height;
    EXPECT_EQ(e.entrance_link, entrance_at[1]) << "height " << height;
  }
}

TEST(Evaluation, DenseRecheckCatchesACollisionBetweenStops) {
  // One portion per segment: the stops put the tip at the corner and at the end. Between them
  // the chord that cuts the corner sweeps towards the obstacle placed on the bisector.
  const BezierChain corner = chain_of({{Vec3(0, 0, 0), Vec3(0, 0, 20)}, {Vec3(0, 0, 20), Vec3(40, 0, 20)}});
  const Vec3 bisector = Vec3(1, 0, -1).normalized();
  const CollisionWorld world = make_world({Obstacle::sphere(5, Vec3(0, 0, 20) + 6.2 * bisector, 0.0)}, 0.0);
  GuideOptions guide;
  guide.portions_per_segment = 1;
  PathEvaluator coarse(Manipulator{}, world, guide);
  EvaluationOptions dense_options;
  dense_options.substeps = 50;
  PathEvaluator dense(Manipulator{}, world, guide, dense_options);
  const PathEvaluation at_stops = coarse.evaluate(corner);
  const PathEvaluation densely = dense.evaluate(corner);
  EXPECT_EQ(at_stops.num_poses, 3);
  EXPECT_EQ(densely.num_poses, 101);
  EXPECT_GT(at_stops.min_clearance, 0.0) << describe_evaluation(at_stops);
  EXPECT_LT(densely.min_clearance, 0.0) << describe_evaluation(densely);
  EXPECT_EQ(densely.clearance_obstacle_id, 5);
  EXPECT_GT(densely.clearance_step, 50);
  EXPECT_LT(densely.clearance_step, 100);
}

// Spheres (mostly) and a few boxes, capsules and cylinders scattered over the tank.
std::vector<Obstacle> random_obstacles(std::mt19937_64& rng, int count) {
  std::uniform_real_distribution<double> x(-60, 60), y(-40, 40), z(0, 30), size(0.2, 2.5), kind(0, 1);
  std::vector<Obstacle> out;
  for (int k = 0; k < count; ++k) {
    const Vec3 c(x(rng), y(rng), z(rng));
    const double u = kind(rng);
    if (u < 0.8) out.push_back(Obstacle::sphere(1000 + k, c, size(rng)));
    else if (u < 0.87) out.push_back(Obstacle::box(1000 + k, c, Vec3(size(rng), size(rng), size(rng)), test_support::random_rotation(rng)));
    else if (u < 0.94) out.push_back(Obstacle::capsule(1000 + k, c, size(rng), 3 * size(rng), test_support::random_rotation(rng)));
    else out.push_back(Obstacle::cylinder(1000 + k, c, size(rng), 3 * size(rng), test_support::random_rotation(rng)));
  }
  return out;
}

void expect_same_clearance(PathEvaluator& evaluator, const GuidePath& path, const std::string& what) {
  const PathEvaluation pruned = evaluator.evaluate(path);
  const PathEvaluation brute = evaluator.evaluate_brute_force(path);
  ASSERT_EQ(pruned.status, Status::Ok) << what;
  ASSERT_EQ(pruned.min_clearance, brute.min_clearance) << what << "\npruned: " << describe_evaluation(pruned)
                                                       << "\nbrute:  " << describe_evaluation(brute);
  ASSERT_EQ(pruned.clearance_obstacle_id, brute.clearance_obstacle_id) << what;
  ASSERT_EQ(pruned.feasible, brute.feasible) << what;
  ASSERT_EQ(pruned.violation, brute.violation) << what;
  ASSERT_LE(pruned.clearance_checks, brute.clearance_checks) << what;
}

TEST(Evaluation, PrunedClearanceEqualsBruteForceOnRandomPaths) {
  std::mt19937_64 rng(31337);
  const std::vector<Obstacle> obstacles = random_obstacles(rng, 150);
  const CollisionWorld world = make_world(obstacles);
  long long pruned_checks = 0, brute_checks = 0;
  for (int substeps : {1, 3}) {
    EvaluationOptions options;
    options.substeps = substeps;
    PathEvaluator evaluator(Manipulator{}, world, GuideOptions{}, options);
    for (int trial = 0; trial < 12; ++trial) {
      const BezierCurve curve = test_support::random_tank_curve(rng);
      GuidePath path;
      ASSERT_TRUE(build_guide_path(BezierChain{{curve}}, Manipulator{}, GuideOptions{}, &path).ok());
      expect_same_clearance(evaluator, path, test_support::describe(curve) + " substeps " + std::to_string(substeps));
      pruned_checks += evaluator.evaluate(path).clearance_checks;
      brute_checks += evaluator.evaluate_brute_force(path).clearance_checks;
    }
  }
  EXPECT_LT(pruned_checks * 5, brute_checks);  // the pruning does prune
}

// Claim (1) of the pruning proof: every link (a chord of length l spanning arc L of the guide
// polyline) stays within sqrt(L^2 - l^2) / 2 of the polyline piece between its ends.
TEST(Evaluation, LinksStayWithinTheChordDeviationBound) {
  std::mt19937_64 rng(2718);
  const Manipulator arm;
  double worst_ratio = 0.0;
  for (int trial = 0; trial < 40; ++trial) {
    const BezierCurve curve = test_support::random_tank_curve(rng);
    GuidePath path;
    Motion motion;
    GuideOptions guide;
    guide.portions_per_segment = trial % 2 ? 60 : 8;  // coarse sampling: long chords, large deviations
    ASSERT_TRUE(compute_motion(BezierChain{{curve}}, arm, guide, 1.0, &path, &motion).ok());
    for (int k = 0; k < motion.num_steps; ++k)
      for (int i = 0; i < arm.num_links; ++i) {
        const double s0 = motion.joint_arcs[k * (arm.num_links + 1) + i], s1 = motion.joint_arcs[k * (arm.num_links + 1) + i + 1];
        Points piece = {point_at_arc(path, s0)};
        for (size_t j = 0; j < path.points.size(); ++j)
          if (path.arc[j] > s0 && path.arc[j] < s1) piece.push_back(path.points[j]);
        piece.push_back(point_at_arc(path, s1));
        const double span = s1 - s0, l = arm.link_length;
        const double bound = 0.5 * std::sqrt(std::max(0.0, span * span - l * l));
        const Vec3 a = motion.joint(k, i), b = motion.joint(k, i + 1);
        for (int q = 0; q <= 50; ++q) {
          const double d = test_support::distance_to_polyline(piece, a + (b - a) * (q / 50.0));
          ASSERT_LE(d, bound + 1e-9) << test_support::describe(curve) << " step " << k << " link " << i;
          if (bound > 1e-3) worst_ratio = std::max(worst_ratio, d / bound);
        }
      }
  }
  EXPECT_GT(worst_ratio, 0.3);  // the bound is not vacuous on these paths
}

TEST(Evaluation, PrunedClearanceIsExactWhenEveryObstacleIsFar) {
  // A few obstacles in the far corners: the first passes find nothing and must widen.
  const CollisionWorld world = make_world({Obstacle::sphere(1, Vec3(-55, -35, 25), 1.0), Obstacle::sphere(2, Vec3(55, 35, 28), 0.5),
                                           Obstacle::box(3, Vec3(-50, 30, 5), Vec3(2, 3, 4))});
  PathEvaluator evaluator(Manipulator{}, world);
  GuidePath path;
  ASSERT_TRUE(build_guide_path(vertical_path(), Manipulator{}, GuideOptions{}, &path).ok());
  expect_same_clearance(evaluator, path, "vertical path, far obstacles");
  EXPECT_GT(evaluator.evaluate(path).min_clearance, 40.0);
}

bool same_bits(double a, double b) {
  std::uint64_t x, y;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  return x == y;
}

// Every field of two evaluations, doubles bit for bit (clearance_checks too: the broadphases
// find the same candidate sets, so even the diagnostic agrees).
void expect_identical(const PathEvaluation& a, const PathEvaluation& b, const std::string& what) {
  const std::string both = what + "\nflat: " + describe_evaluation(a) + "\ntree: " + describe_evaluation(b);
  EXPECT_EQ(a.status, b.status) << both;
  EXPECT_EQ(a.feasible, b.feasible) << both;
  for (const auto& [x, y, name] : {std::make_tuple(a.max_theta, b.max_theta, "max_theta"),
                                   std::make_tuple(a.min_clearance, b.min_clearance, "min_clearance"),
                                   std::make_tuple(a.workspace_violation, b.workspace_violation, "workspace"),
                                   std::make_tuple(a.entrance_violation, b.entrance_violation, "entrance"),
                                   std::make_tuple(a.max_base_s, b.max_base_s, "max_base_s"),
                                   std::make_tuple(a.feed_excess, b.feed_excess, "feed_excess"),
                                   std::make_tuple(a.violation, b.violation, "violation")})
    EXPECT_TRUE(same_bits(x, y)) << name << ": " << both;
  EXPECT_EQ(std::make_tuple(a.max_theta_step, a.max_theta_joint, a.clearance_step, a.clearance_link,
                            a.clearance_obstacle_id, a.workspace_step, a.workspace_link, a.entrance_step,
                            a.entrance_link, a.num_poses, a.clearance_checks),
            std::make_tuple(b.max_theta_step, b.max_theta_joint, b.clearance_step, b.clearance_link,
                            b.clearance_obstacle_id, b.workspace_step, b.workspace_link, b.entrance_step,
                            b.entrance_link, b.num_poses, b.clearance_checks))
      << both;
}

// The evaluator's broadphase (CollisionWorld::overlapping_boxes): the flat scan of small worlds
// and FCL's tree give the very same evaluation, on worlds of a few to a few hundred obstacles of
// every type (spheres, boxes, capsules, cylinders, closed meshes), paths that collide and that do
// not, with and without the dense re-check; and both equal the brute force.
TEST(Evaluation, PrunedClearanceIsTheSameWithTheFlatScanAndTheTree) {
  std::mt19937_64 rng(4242);
  const Points tetra = {Vec3(0, 0, 0), Vec3(6, 0, 0), Vec3(0, 6, 0), Vec3(0, 0, 6)};
  const std::vector<std::array<int, 3>> faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  BroadphaseOptions tree, flat;
  tree.flat_scan_max_obstacles = 0;
  flat.flat_scan_max_obstacles = 1 << 30;
  int compared = 0, colliding = 0;
  for (const int count : {1, 5, 42, 64, 65, 120, 257, 300}) {
    std::vector<Obstacle> obstacles = count == 42 ? paper_obstacles() : random_obstacles(rng, count);
    if (count == 65) {  // with meshes (their own pruning, (6)-(8))
      obstacles.push_back(Obstacle::mesh(1, tetra, faces, Vec3(5, 5, 8)));
      obstacles.push_back(Obstacle::mesh(2, tetra, faces, Vec3(-10, 0, 12)));
    }
    CollisionWorld by_tree, by_scan;
    ASSERT_TRUE(CollisionWorld::build(Tank{}, obstacles, 2.0, 1.0, &by_tree, MeshFieldOptions{}, tree).ok());
    ASSERT_TRUE(CollisionWorld::build(Tank{}, obstacles, 2.0, 1.0, &by_scan, MeshFieldOptions{}, flat).ok());
    ASSERT_FALSE(by_tree.flat_broadphase());
    ASSERT_TRUE(by_scan.flat_broadphase());
    for (const int substeps : {1, 3}) {
      EvaluationOptions options;
      options.substeps = substeps;
      PathEvaluator a(Manipulator{}, by_scan, GuideOptions{}, options), b(Manipulator{}, by_tree, GuideOptions{}, options);
      for (int trial = 0; trial < (substeps == 1 ? 8 : 3); ++trial) {
        const BezierCurve curve = test_support::random_tank_curve(rng);
        GuidePath path;
        ASSERT_TRUE(build_guide_path(BezierChain{{curve}}, Manipulator{}, GuideOptions{}, &path).ok());
        const std::string what = std::to_string(count) + " obstacles, substeps " + std::to_string(substeps) + ", " +
                                 test_support::describe(curve);
        const PathEvaluation scanned = a.evaluate(path);
        expect_identical(scanned, b.evaluate(path), what);
        if (trial % 3 == 0) expect_same_clearance(a, path, what);
        ++compared;
        colliding += scanned.min_clearance < 0.0;
      }
    }
  }
  EXPECT_EQ(compared, 8 * 11);
  EXPECT_GT(colliding, 8);  // both sides of the envelopes
  EXPECT_LT(colliding, compared - 8);
}

TEST(Evaluation, ThreadsWithTheirOwnEvaluatorsAgreeWithSerial) {
  std::mt19937_64 rng(8);
  std::vector<Obstacle> obstacles = random_obstacles(rng, 300);
  // Two closed tetrahedra: FCL mesh queries run concurrently too.
  const Points tetra = {Vec3(0, 0, 0), Vec3(6, 0, 0), Vec3(0, 6, 0), Vec3(0, 0, 6)};
  const std::vector<std::array<int, 3>> faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  obstacles.push_back(Obstacle::mesh(1, tetra, faces, Vec3(5, 5, 8)));
  obstacles.push_back(Obstacle::mesh(2, tetra, faces, Vec3(-10, 0, 12)));
  const CollisionWorld world = make_world(obstacles);
  std::vector<BezierChain> chains;
  for (int k = 0; k < 16; ++k) chains.push_back(BezierChain{{test_support::random_tank_curve(rng)}});
  PathEvaluator serial(Manipulator{}, world);
  std::vector<double> expected;
  for (const BezierChain& c : chains) expected.push_back(serial.evaluate(c).violation + serial.evaluate(c).min_clearance);
  std::vector<double> got(chains.size());
  auto work = [&](int first) {
    PathEvaluator mine(Manipulator{}, world);
    for (size_t k = first; k < chains.size(); k += 2) got[k] = mine.evaluate(chains[k]).violation + mine.evaluate(chains[k]).min_clearance;
  };
  std::thread a(work, 0), b(work, 1);
  a.join();
  b.join();
  EXPECT_EQ(got, expected);
}

TEST(Evaluation, NoAllocationAfterWarmUp) {
  std::mt19937_64 rng(12);
  const CollisionWorld world = make_world(random_obstacles(rng, 200));
  EvaluationOptions options;
  options.substeps = 2;
  PathEvaluator evaluator(Manipulator{}, world, GuideOptions{}, options);
  std::vector<GuidePath> paths(8);
  for (GuidePath& p : paths)
    ASSERT_TRUE(build_guide_path(BezierChain{{test_support::random_tank_curve(rng)}}, Manipulator{}, GuideOptions{}, &p).ok());
  for (const GuidePath& p : paths) evaluator.evaluate(p);  // warm-up at these sizes
  test_support::AllocationCounter::start();
  double sink = 0.0;
  for (const GuidePath& p : paths) sink += evaluator.evaluate(p).violation;
  EXPECT_EQ(test_support::AllocationCounter::stop(), 0);
  EXPECT_GE(sink, 0.0);
}

TEST(Evaluation, BadInputIsAStatusNotACrash) {
  const CollisionWorld world = make_world({});
  PathEvaluator evaluator(Manipulator{}, world);
  const PathEvaluation nan = evaluator.evaluate(chain_of({{Vec3(0, 0, 0), Vec3(0, std::nan(""), 10)}}));
  EXPECT_EQ(nan.status, Status::ErrorNonFinite);
  EXPECT_FALSE(nan.feasible);
  EXPECT_EQ(nan.violation, std::numeric_limits<double>::infinity());
  EvaluationOptions zero;
  zero.substeps = 0;
  PathEvaluator bad(Manipulator{}, world, GuideOptions{}, zero);
  EXPECT_EQ(bad.setup().status, Status::ErrorInvalidParameter);
  EXPECT_NE(bad.setup().message.find("substeps"), std::string::npos);
  EXPECT_EQ(bad.evaluate(vertical_path()).status, Status::ErrorInvalidParameter);
  Manipulator thick;
  thick.diameter = 6.0;
  PathEvaluator mismatch(thick, world);
  EXPECT_NE(mismatch.setup().message.find("link_radius"), std::string::npos);
}

}  // namespace
}  // namespace snakeplan
