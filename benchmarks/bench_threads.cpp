// 1 -> 2 thread speed-up of one plan of the paper's case 5.2 (two C1 segments, converged), wall
// time, the two thread counts interleaved seed by seed so drifting load hits both alike. Prints
// the load average before and after: on a shared machine the ratio is a lower bound. A control in
// the same run: the same number of independent evaluations of one paper-5.2 path on 1 and on 2
// threads (each thread its own evaluator, one join at the end), the ceiling any plan can reach.
//   bench_threads [plans]      (default 6 seeds; --help prints the usage)
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "../tests/cpp/chain_maps.hpp"
#include "snakeplan/evaluation.hpp"
#include "snakeplan/planner.hpp"

using namespace snakeplan;

namespace {

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen;
}

double plan_seconds(const PlanProblem& problem, int threads, std::uint64_t seed, PlanResult* out) {
  PlannerOptions options;
  options.pso.seed = seed;
  options.pso.threads = threads;
  const auto t0 = std::chrono::steady_clock::now();
  if (!plan(problem, options, nullptr, out).ok()) std::fprintf(stderr, "plan failed\n");
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Wall time of `count` evaluations of `chain` on `threads` threads, split statically, no sync but
// the final join.
double control_seconds(const PlanProblem& problem, const CollisionWorld& world, const BezierChain& chain, int threads,
                       int count, double* sink) {
  std::vector<PathEvaluator> evaluators(threads, PathEvaluator(problem.manipulator, world, problem.guide));
  std::vector<double> sums(threads, 0.0);
  const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel for num_threads(threads) schedule(static, 1)
  for (int t = 0; t < threads; ++t)
    for (int k = 0; k < count / threads; ++k) sums[t] += evaluators[t].evaluate(chain).max_theta;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (double v : sums) *sink += v;
  return seconds;
}

constexpr const char* kUsage =
    "usage: bench_threads [PLANS]\n"
    "  Plans paper 5.2 (converged) with 1 and 2 threads for seeds 1..PLANS (default 6), interleaved,\n"
    "  and prints the wall times, the speed-up and whether the plans are identical.\n"
    "  Exit status: 0 if every plan is identical with 1 and 2 threads, 1 if not, 2 on bad arguments.\n";

// A whole decimal number in [1, 100000], or -1.
int parse_plans(const char* text) {
  errno = 0;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0' || value < 1 || value > 100000) return -1;
  return static_cast<int>(value);
}

}  // namespace

int main(int argc, char** argv) {
  int plans = 6;
  if (argc > 2) {
    std::fprintf(stderr, "bench_threads: expected at most one argument (got %d)\n%s", argc - 1, kUsage);
    return 2;
  }
  if (argc == 2) {
    if (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
      std::printf("%s", kUsage);
      return 0;
    }
    plans = parse_plans(argv[1]);
    if (plans < 0) {
      std::fprintf(stderr, "bench_threads: PLANS must be a whole number from 1 to 100000 (got '%s')\n%s", argv[1], kUsage);
      return 2;
    }
  }
  PlanProblem problem;
  problem.obstacles = paper_obstacles();
  problem.map = test_support::paper_case_52_map(problem.tank);
  const char* policy = std::getenv("OMP_WAIT_POLICY");
  std::printf("paper 5.2, converged, %d seeds; OMP_WAIT_POLICY=%s; load average before: %s\n", plans,
              policy ? policy : "(unset)", load_average().c_str());
  double one = 0.0, two = 0.0;
  int identical = 0;
  long dense = 0, evaluations = 0;
  for (int seed = 1; seed <= plans; ++seed) {
    PlanResult a, b;
    one += plan_seconds(problem, 1, seed, &a);
    two += plan_seconds(problem, 2, seed, &b);
    identical += a.decision == b.decision && a.history_objective == b.history_objective;
    dense += a.dense_evaluations;
    evaluations += a.evaluations;
  }
  std::printf("%-44s %10.3f s\n", "1 thread, total wall", one);
  std::printf("%-44s %10.3f s\n", "2 threads, total wall", two);
  std::printf("%-44s %10.2fx\n", "speed-up 1 -> 2 threads", one / two);
  std::printf("%-44s %7d / %d\n", "plans identical with 1 and 2 threads", identical, plans);
  // The control: a feasible paper-5.2 path (the seed-1 plan's), evaluated over and over.
  CollisionWorld world;
  if (!CollisionWorld::build(problem.tank, problem.obstacles, 0.5 * problem.manipulator.diameter, problem.safety_margin,
                             &world)
           .ok())
    return 1;
  PlanResult first;
  plan_seconds(problem, 1, 1, &first);
  double sink = 0.0, control_one = 0.0, control_two = 0.0;
  const int count = 4000;
  for (int round = 0; round < 3; ++round) {  // interleaved, like the plans
    control_one += control_seconds(problem, world, first.chain, 1, count, &sink);
    control_two += control_seconds(problem, world, first.chain, 2, count, &sink);
  }
  std::printf("%-44s %10.2fx  (%.3f s vs %.3f s, 3 x %d evaluations)\n", "control: independent evaluations 1 -> 2",
              control_one / control_two, control_one, control_two, count);
  std::printf("%-44s %10ld / %ld\n", "dense re-checks / search evaluations", dense, evaluations);
  std::printf("load average after: %s\n", load_average().c_str());
  return identical == plans ? 0 : 1;
}
