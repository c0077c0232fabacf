// 02: plan the paper's case 5.1: a 12-link arm enters the tank through the 10 cm hole and reaches
// (50, 30, 0) past the 42 spherical obstacles, no joint bending more than 30 degrees. The result
// is checked at a dense sampling before it is called feasible; an unreachable target would be a
// result with a reason, not an error.
#include <snakeplan/planner.hpp>

#include <cstdio>

using namespace snakeplan;

int main() {
  PlanProblem problem;
  problem.manipulator = Manipulator{12, 9.0, 4.0, deg_to_rad(30.0), 0.0};
  problem.obstacles = paper_obstacles();
  problem.safety_margin = 1.0;
  const Vec3 target(50, 30, 0);
  if (Outcome ok = single_target_map(problem.tank.entrance, target, problem.tank.min_corner, problem.tank.max_corner,
                                     4, false, problem.guide.rail_direction, &problem.map);
      !ok.ok()) {
    std::fprintf(stderr, "map: %s\n", ok.message.c_str());
    return 1;
  }

  PlannerOptions options;
  options.pso.seed = 1;
  options.pso.threads = 2;
  PlanResult result;
  if (Outcome ok = plan(problem, options, {}, &result); !ok.ok()) {
    std::fprintf(stderr, "plan: %s (%s)\n", ok.message.c_str(), status_name(ok.status));
    return 1;
  }
  const PathEvaluation& e = result.evaluation;
  std::printf("feasible: %s%s%s\n", result.feasible ? "yes" : "no", result.feasible ? "" : " - ", result.reason.c_str());
  std::printf("largest bend %.2f deg (limit 30), smallest clearance %.3f cm, %ld evaluations, %.2f s\n",
              rad_to_deg(e.max_theta), e.min_clearance, result.evaluations, result.total_time_s);
  std::printf("control points:");
  for (const Vec3& p : result.chain.segments[0].control_points) std::printf(" (%.2f, %.2f, %.2f)", p.x(), p.y(), p.z());
  std::printf("\nmotion: %d steps; at the end the base has risen %.2f cm\n", result.motion.num_steps,
              result.motion.base_s.back());
  return 0;
}
