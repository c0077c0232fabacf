// Seeded randomized invariant tests of the whole engine. Every sample comes from its own
// generator (seed, stream, index), so a failure prints the exact input and the command that
// reproduces it alone.
//
//   random_invariants [--placements N] [--evaluations N] [--plans N] [--seed S] [--only K]
//
// placements:  random smooth paths (chains of order 1-6), arms n 2-200, l 1-20, guide options
//              (portions, sampling, max spacing, rail direction); at random tip positions
//              (stops, polyline nodes, anywhere): every link has length l, every joint lies on
//              the guide polyline and is the nearest solution behind the next one, the FK round
//              trip reproduces the joints, theta from the propagated module frames equals Eq. 6
//              from the link vectors. 1 in 20 samples is deliberately invalid and must be
//              rejected by build_guide_path with the expected Status.
// evaluations: random worlds (spheres, boxes, cylinders, capsules, meshes) and paths: the pruned
//              clearance equals the brute force one, spheres match an independent closed form,
//              max theta equals compute_motion's, feasible <=> violation == 0.
// plans:       small random planning problems: the same seed gives bit-identical results with 1
//              and 2 threads.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "random_samples.hpp"
#include "snakeplan/evaluation.hpp"
#include "snakeplan/joint_commands.hpp"
#include "snakeplan/kinematics.hpp"
#include "snakeplan/motion.hpp"
#include "snakeplan/placement.hpp"
#include "snakeplan/planner.hpp"

using namespace snakeplan;
using namespace snakeplan::test_support;

namespace {

constexpr std::uint64_t kPathStream = 1, kEvaluationStream = 2, kPlanStream = 3;
constexpr int kMaxReportedFailures = 5;

struct Args {
  long placements = 100000;
  long evaluations = 1000;
  long plans = 4;
  std::uint64_t seed = 1;
  long only = -1;  ///< Run only sample `only` of each stream (to reproduce a failure).
};

struct Tally {
  long placements = 0, paths = 0, evaluations = 0, plans = 0, failures = 0;
  std::map<std::string, long> rejected;  ///< Deliberately invalid samples, by status.
  double worst_link = 0, worst_on_path = 0, worst_fk = 0, worst_fk_global = 0, worst_theta = 0, worst_clearance = 0;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string key = argv[i];
    if (i + 1 >= argc) {
      std::fprintf(stderr, "missing value after %s\n", key.c_str());
      std::exit(2);
    }
    char* end = nullptr;
    const char* text = argv[++i];
    const long long value = std::strtoll(text, &end, 10);
    if (*end != '\0' || value < 0) {
      std::fprintf(stderr, "%s needs a non-negative integer (got '%s')\n", key.c_str(), text);
      std::exit(2);
    }
    if (key == "--placements") a.placements = value;
    else if (key == "--evaluations") a.evaluations = value;
    else if (key == "--plans") a.plans = value;
    else if (key == "--seed") a.seed = static_cast<std::uint64_t>(value);
    else if (key == "--only") a.only = value;
    else {
      std::fprintf(stderr, "unknown option %s\nusage: %s [--placements N] [--evaluations N] [--plans N] [--seed S] [--only K]\n",
                   key.c_str(), argv[0]);
      std::exit(2);
    }
  }
  return a;
}

void fail(Tally* t, const Args& a, const char* stream, long index, const std::string& what, const std::string& input) {
  ++t->failures;
  if (t->failures > kMaxReportedFailures) return;
  std::printf("FAIL [%s sample %ld] %s\ninput:\n%s  reproduce: random_invariants --seed %llu --only %ld\n\n", stream, index,
              what.c_str(), input.c_str(), static_cast<unsigned long long>(a.seed), index);
}

std::string fmt(const char* format, double a, double b = 0, double c = 0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, format, a, b, c);
  return buffer;
}

// Distance from p to segment [a, b].
double segment_distance(const Vec3& a, const Vec3& b, const Vec3& p) {
  const Vec3 w = b - a;
  const double ww = w.squaredNorm();
  const double f = ww > 0 ? std::clamp((p - a).dot(w) / ww, 0.0, 1.0) : 0.0;
  return (a + f * w - p).norm();
}

// Polyline segment containing arc position s (own binary search, not the engine's).
int segment_of_arc(const GuidePath& path, double s) {
  const int last = static_cast<int>(path.arc.size()) - 2;
  int lo = 0, hi = last;
  while (lo < hi) {
    const int mid = (lo + hi + 1) / 2;
    if (path.arc[mid] <= s) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

// Closest distance between segments [p0, p1] and the point set of a sphere's centre: for a
// sphere the clearance is segment_distance(centre) - radius - inflation.
double sphere_clearance(const Vec3& a, const Vec3& b, const Obstacle& o, double inflation) {
  return segment_distance(a, b, o.center) - o.radius - inflation;
}

// Checks one placement; returns an empty string or what failed.
std::string check_placement(const GuidePath& path, const Manipulator& arm, const PathLocation& tip, const Vec3* joints,
                            const double* arcs, Tally* t) {
  const int n = arm.num_links;
  const double l = arm.link_length;
  const double tip_arc = arc_of(path, tip);
  // The tip is where it was put.
  if ((joints[n] - point_of(path, tip)).norm() > 1e-12 * (1 + joints[n].norm())) return "the tip is not at the requested point";
  for (int i = 0; i < n; ++i) {
    const double err = std::abs((joints[i + 1] - joints[i]).norm() - l);
    t->worst_link = std::max(t->worst_link, err);
    if (err > 1e-9) return fmt("link %g has length error %.3g", i, err);
    if (!(arcs[i] < arcs[i + 1])) return fmt("joint %g is not behind joint %g along the path", i, i + 1);
  }
  if (std::abs(arcs[n] - tip_arc) > 1e-9) return "the tip's arc position is wrong";
  for (int j = 0; j <= n; ++j) {
    // On the polyline: within 1e-9 of the segment its arc position falls on.
    const int seg = segment_of_arc(path, arcs[j]);
    double d = segment_distance(path.points[seg], path.points[seg + 1], joints[j]);
    if (seg > 0) d = std::min(d, segment_distance(path.points[seg - 1], path.points[seg], joints[j]));
    t->worst_on_path = std::max(t->worst_on_path, d);
    if (d > 1e-9) return fmt("joint %g is %.3g off the guide polyline", j, d);
  }
  // Nearest solution behind: every polyline node strictly between joint i and joint i+1 is
  // closer than l to joint i+1 (distance along a segment is convex, so nodes suffice).
  for (int i = 0; i < n; ++i) {
    for (int v = segment_of_arc(path, arcs[i]) + 1; v < static_cast<int>(path.points.size()) && path.arc[v] < arcs[i + 1]; ++v)
      if ((path.points[v] - joints[i + 1]).norm() > l + 1e-9)
        return fmt("joint %g is not the nearest solution: node %g is farther than l from joint %g", i, v, i + 1);
  }
  // FK round trip and theta two ways.
  std::vector<double> theta(n), roll(n), azimuth(n);
  compute_joint_angles(joints, n, path.rail_direction, theta.data(), roll.data(), azimuth.data());
  Points rebuilt(n + 1);
  // With the base on the rail, FK from the rise s; past the entrance (a path longer than the arm
  // pulls the base off the rail) from the base position itself.
  const bool base_on_rail = arcs[0] <= path.entrance_arc();
  const double s = base_on_rail ? arcs[0] - path.rest_base_arc : 0.0;
  const Vec3 base_rest = base_on_rail ? Vec3(path.points[0] + path.rest_base_arc * path.rail_direction) : joints[0];
  forward_kinematics(s, theta.data(), roll.data(), n, l, base_rest, path.rail_direction, rebuilt.data());
  // Link by link to 1e-9; globally the placed links' own length errors (near-tangent
  // intersections far out on a long rail) add up along the arm, so 1e-9 per 100 length units.
  const double global_tolerance = 1e-9 * std::max(1.0, arm.arm_length() / 100.0);
  for (int j = 0; j <= n; ++j) {
    const double err = (rebuilt[j] - joints[j]).norm();
    const double link_err = j < n ? ((rebuilt[j + 1] - rebuilt[j]) - (joints[j + 1] - joints[j])).norm() : 0.0;
    t->worst_fk = std::max(t->worst_fk, link_err);
    t->worst_fk_global = std::max(t->worst_fk_global, err / std::max(1.0, arm.arm_length() / 100.0));
    if (link_err > 1e-9) return fmt("FK round trip: link %g differs by %.3g", j, link_err);
    if (err > global_tolerance) return fmt("FK round trip: joint %g is %.3g away (tolerance %.3g)", j, err, global_tolerance);
  }
  Vec3 incoming = path.rail_direction;
  for (int i = 0; i < n; ++i) {
    const Vec3 u = joints[i + 1] - joints[i];
    const double eq6 = std::atan2(incoming.cross(u).norm(), incoming.dot(u));  // Eq. 6, stable form
    const double err = std::abs(eq6 - theta[i]);
    t->worst_theta = std::max(t->worst_theta, err);
    if (err > 1e-9) return fmt("theta_%g: frames give %.17g, Eq. 6 gives %.17g", i, theta[i], eq6);
    incoming = u;
  }
  return {};
}

void run_placements(const Args& a, Tally* t) {
  std::vector<Vec3> joints;
  std::vector<double> arcs;
  for (long index = a.only >= 0 ? a.only : 0; t->placements < a.placements || a.only >= 0; ++index) {
    std::mt19937_64 rng = sample_rng(a.seed, kPathStream, index);
    const PathSample sample = random_path_sample(rng);
    ++t->paths;
    GuidePath path;
    const Outcome built = build_guide_path(sample.chain, sample.arm, sample.guide, &path);
    if (sample.expected != Status::Ok) {
      if (built.status != sample.expected || built.message.empty())
        fail(t, a, "path", index,
             std::string("invalid sample (") + sample.corruption + ") answered '" + status_name(built.status) + ": " +
                 built.message + "', expected '" + status_name(sample.expected) + "'",
             describe(sample));
      else
        ++t->rejected[status_name(built.status)];
    } else if (!built.ok()) {
      fail(t, a, "path", index, "a valid sample was rejected: " + built.message, describe(sample));
    } else {
      const int n = sample.arm.num_links;
      joints.resize(n + 1);
      arcs.resize(n + 1);
      const int placements = uniform_int(rng, 16, 48);
      std::vector<PathLocation> tips;
      Points expected_joints;
      std::vector<double> expected_arcs;
      for (int k = 0; k < placements; ++k) {
        PathLocation tip;
        const int kind = uniform_int(rng, 0, 3);
        if (kind == 0) tip = locate_point(path, path.stops[uniform_int(rng, 0, path.num_steps() - 1)]);
        else if (kind == 1) tip = locate_arc(path, path.arc[uniform_int(rng, path.entrance_index, static_cast<int>(path.arc.size()) - 1)]);
        else tip = locate_arc(path, uniform(rng, path.entrance_arc(), path.total_length()));
        const Status placed = place_arm(path, tip, n, sample.arm.link_length, joints.data(), arcs.data());
        ++t->placements;
        std::string what = placed == Status::Ok ? check_placement(path, sample.arm, tip, joints.data(), arcs.data(), t)
                                                : std::string("place_arm: ") + status_name(placed);
        if (!what.empty()) {
          fail(t, a, "path", index, what + fmt(" (tip at arc %.17g of %.17g)", arc_of(path, tip), path.total_length()),
               describe(sample));
          tips.clear();
          break;
        }
        tips.push_back(tip);
        expected_joints.insert(expected_joints.end(), joints.begin(), joints.end());
        expected_arcs.insert(expected_arcs.end(), arcs.begin(), arcs.end());
      }
      // The whole-motion placement (random tip order: its hints come from unrelated poses) must
      // give place_arm's joints bit for bit.
      if (!tips.empty()) {
        const int poses = static_cast<int>(tips.size());
        Points motion_joints(expected_joints.size());
        std::vector<double> motion_arcs(expected_arcs.size());
        std::vector<int> segments(expected_arcs.size());
        const Status placed = place_motion(path, tips.data(), poses, n, sample.arm.link_length, motion_joints.data(),
                                           motion_arcs.data(), segments.data());
        if (placed != Status::Ok || motion_joints != expected_joints || motion_arcs != expected_arcs)
          fail(t, a, "path", index, std::string("place_motion differs from place_arm (") + status_name(placed) + ")",
               describe(sample));
      }
    }
    if (a.only >= 0) break;
  }
}

void run_evaluations(const Args& a, Tally* t) {
  for (long index = a.only >= 0 ? a.only : 0; t->evaluations < a.evaluations || (a.only >= 0 && index == a.only); ++index) {
    if (a.only >= 0 && index > a.only) break;
    std::mt19937_64 rng = sample_rng(a.seed, kEvaluationStream, index);
    const bool spheres_only = uniform_int(rng, 0, 2) == 0;
    std::vector<Obstacle> obstacles = random_obstacles(rng, spheres_only, 12);
    Manipulator arm = random_arm(rng, 24);
    arm.diameter = uniform(rng, 0.5, 9.5);
    const double margin = uniform(rng, 0.0, 1.5);
    GuideOptions guide = random_guide(rng);
    guide.rail_direction = Vec3(0, 0, 1);
    guide.portions_per_segment = uniform_int(rng, 5, 25);
    guide.max_spacing = 0.0;
    const BezierChain chain = random_chain(rng, Vec3::Zero());
    EvaluationOptions options;
    options.substeps = uniform_int(rng, 1, 2);

    std::string input = describe(arm) + fmt(" safety_margin=%.17g substeps=%g\n", margin, options.substeps) +
                        describe(guide) + "\n" + describe(chain);
    for (const Obstacle& o : obstacles) input += describe(o);

    // 1 in 20 worlds is deliberately invalid: the build must refuse it with the right status.
    if (!obstacles.empty() && uniform_int(rng, 0, 19) == 0) {
      Obstacle& victim = obstacles[uniform_int(rng, 0, static_cast<int>(obstacles.size()) - 1)];
      const int how = uniform_int(rng, 0, 2);
      Status expected = Status::ErrorInvalidObstacle;
      if (how == 0) {
        victim.center.x() = std::numeric_limits<double>::quiet_NaN();
        expected = Status::ErrorNonFinite;
      } else if (how == 1) {
        victim.radius = victim.half_extents.x() = -1.0;
        victim.triangles.clear();  // meshes have no radius: an empty mesh instead
      } else {
        obstacles.push_back(Obstacle::sphere(victim.id, Vec3(0, 0, 15), 1.0));  // duplicate id
      }
      CollisionWorld rejected;
      const Outcome refused = CollisionWorld::build(Tank{}, obstacles, 0.5 * arm.diameter, margin, &rejected);
      if (refused.status != expected || refused.message.empty())
        fail(t, a, "evaluation", index,
             std::string("invalid world answered '") + status_name(refused.status) + ": " + refused.message + "', expected '" +
                 status_name(expected) + "'",
             input);
      else
        ++t->rejected[std::string("world: ") + status_name(expected)];
      continue;
    }
    CollisionWorld world;
    const Outcome made = CollisionWorld::build(Tank{}, obstacles, 0.5 * arm.diameter, margin, &world);
    if (!made.ok()) {
      fail(t, a, "evaluation", index, "a valid world was rejected: " + made.message, input);
      continue;
    }
    GuidePath path;
    if (Outcome ok = build_guide_path(chain, arm, guide, &path); !ok.ok()) {
      fail(t, a, "evaluation", index, "a valid path was rejected: " + ok.message, input);
      continue;
    }
    PathEvaluator evaluator(arm, world, guide, options);
    const PathEvaluation pruned = evaluator.evaluate(chain);
    const PathEvaluation brute = evaluator.evaluate_brute_force(path);
    ++t->evaluations;
    std::string what;
    const double scale = 1e-9 * (1 + std::abs(brute.min_clearance));
    if (pruned.status != Status::Ok || brute.status != Status::Ok) what = "evaluation failed: " + pruned.message + brute.message;
    else if (!(pruned.violation >= 0.0)) what = fmt("violation %.17g is negative", pruned.violation);
    else if (pruned.feasible != (pruned.violation == 0.0)) what = "feasible disagrees with violation == 0";
    else if (std::isinf(brute.min_clearance) != std::isinf(pruned.min_clearance) ||
             (std::isfinite(brute.min_clearance) && std::abs(pruned.min_clearance - brute.min_clearance) > scale))
      what = fmt("pruned clearance %.17g, brute force %.17g", pruned.min_clearance, brute.min_clearance);
    else if (std::abs(pruned.max_theta - brute.max_theta) > 1e-12 || std::abs(pruned.violation - brute.violation) > 1e-9)
      what = fmt("pruned and brute force differ: theta %.17g vs %.17g", pruned.max_theta, brute.max_theta);
    else if (pruned.feasible != brute.feasible)
      what = "pruned and brute force disagree on feasibility";
    if (std::isfinite(brute.min_clearance))
      t->worst_clearance = std::max(t->worst_clearance, std::abs(pruned.min_clearance - brute.min_clearance));

    // Independent closed form over the brute force's poses for the spheres.
    if (what.empty() && !obstacles.empty()) {
      const Points& joints = evaluator.last_joints();
      const int n = arm.num_links;
      double closed = std::numeric_limits<double>::infinity();
      for (size_t p = 0; p + 1 <= joints.size() / (n + 1); ++p)
        for (int i = 0; i < n; ++i)
          for (const Obstacle& o : obstacles)
            if (o.type == ObstacleType::Sphere)
              closed = std::min(closed, sphere_clearance(joints[p * (n + 1) + i], joints[p * (n + 1) + i + 1], o, world.inflation()));
      if (brute.min_clearance > closed + 1e-9 || (spheres_only && std::abs(brute.min_clearance - closed) > 1e-9))
        what = fmt("clearance %.17g disagrees with the closed form over spheres %.17g", brute.min_clearance, closed);
    }
    // At the stops the objective is compute_motion's largest theta.
    if (what.empty() && options.substeps == 1) {
      Motion motion;
      if (Outcome ok = compute_motion(path, arm, 1.0, &motion); !ok.ok()) what = "compute_motion: " + ok.message;
      else if (std::abs(*std::max_element(motion.theta.begin(), motion.theta.end()) - pruned.max_theta) > 1e-12)
        what = "max theta differs from compute_motion's";
    }
    if (!what.empty()) fail(t, a, "evaluation", index, what, input);
  }
}

bool same(const PlanResult& x, const PlanResult& y) {
  return x.decision == y.decision && x.feasible == y.feasible && x.evaluation.max_theta == y.evaluation.max_theta &&
         x.evaluation.violation == y.evaluation.violation && x.evaluations == y.evaluations &&
         x.history_objective == y.history_objective && x.motion.joints == y.motion.joints;
}

void run_plans(const Args& a, Tally* t) {
  for (long index = a.only >= 0 ? a.only : 0; index < a.plans || (a.only >= 0 && index == a.only); ++index) {
    if (a.only >= 0 && index > a.only) break;
    std::mt19937_64 rng = sample_rng(a.seed, kPlanStream, index);
    PlanProblem problem;
    problem.manipulator = Manipulator{uniform_int(rng, 6, 14), uniform(rng, 5, 9), 4.0, deg_to_rad(uniform(rng, 25, 60)), 0.0};
    problem.obstacles = random_obstacles(rng, true);
    problem.guide.portions_per_segment = uniform_int(rng, 10, 30);
    const Vec3 target = uniform_box(rng, Vec3(-55, -35, 0), Vec3(55, 35, 25));
    std::string input = describe(problem.manipulator) + "\n  target " + str(target) + "\n";
    for (const Obstacle& o : problem.obstacles) input += describe(o);
    if (Outcome ok = single_target_map(problem.tank.entrance, target, problem.tank.min_corner, problem.tank.max_corner, 4,
                                       uniform_int(rng, 0, 1) == 1, problem.guide.rail_direction, &problem.map);
        !ok.ok()) {
      fail(t, a, "plan", index, "single_target_map rejected a valid target: " + ok.message, input);
      continue;
    }
    PlannerOptions options;
    options.pso.swarm_size = uniform_int(rng, 6, 16);
    options.pso.max_iterations = uniform_int(rng, 5, 15);
    options.pso.seed = rng();
    options.dense_substeps = 2;
    PlanResult one, two;
    options.pso.threads = 1;
    const Outcome first = plan(problem, options, {}, &one);
    options.pso.threads = 2;
    const Outcome second = plan(problem, options, {}, &two);
    ++t->plans;
    if (!first.ok() || !second.ok()) fail(t, a, "plan", index, "plan failed: " + first.message + second.message, input);
    else if (!same(one, two)) fail(t, a, "plan", index, "1 and 2 threads give different plans for the same seed", input);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse(argc, argv);
  Tally tally;
  const auto start = std::chrono::steady_clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

  run_placements(args, &tally);
  const double t_place = seconds();
  run_evaluations(args, &tally);
  const double t_eval = seconds();
  run_plans(args, &tally);
  const double t_plan = seconds();

  long rejected = 0;
  for (const auto& [name, count] : tally.rejected) rejected += count;
  std::printf("random_invariants seed %llu\n", static_cast<unsigned long long>(args.seed));
  std::printf("  placements:  %ld on %ld random paths (%.1f s); %ld invalid samples rejected as expected:",
              tally.placements, tally.paths, t_place, rejected);
  for (const auto& [name, count] : tally.rejected) std::printf(" %s %ld;", name.c_str(), count);
  std::printf("\n    worst errors: link length %.2e, off path %.2e, FK round trip per link %.2e (per joint %.2e per 100"
              " length units), theta two ways %.2e\n",
              tally.worst_link, tally.worst_on_path, tally.worst_fk, tally.worst_fk_global, tally.worst_theta);
  std::printf("  evaluations: %ld random worlds and paths (%.1f s); worst pruned vs brute-force clearance %.2e\n",
              tally.evaluations, t_eval - t_place, tally.worst_clearance);
  std::printf("  plans:       %ld random problems planned with 1 and 2 threads (%.1f s)\n", tally.plans, t_plan - t_eval);
  std::printf("  failures:    %ld\n", tally.failures);
  return tally.failures == 0 ? 0 : 1;
}
