// 1 -> 2 thread speed-up of one plan of the paper's case 5.2 (two C1 segments, converged), wall
// time. One round per seed: the plan on 1 then 2 threads, then a control on 1 then 2 threads (a
// fixed number of independent evaluations of one paper-5.2 path, each thread its own evaluator,
// one join at the end: the ceiling any plan can reach on the machine at that moment). Each round
// prints both speed-ups and the plan's share of the control's (its parallel efficiency relative
// to the machine's ceiling), and the end prints their medians: on a noisy shared machine the
// share is the figure to read. Prints the load average before and after.
//   bench_threads [plans]      (default 6 seeds; --help prints the usage)
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>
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

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

constexpr const char* kUsage =
    "usage: bench_threads [PLANS]\n"
    "  Plans paper 5.2 (converged) with 1 and 2 threads for seeds 1..PLANS (default 6), one round\n"
    "  per seed with a control (independent evaluations on 1 and 2 threads) in the same round, and\n"
    "  prints per round and as medians the plan's speed-up, the control's and the plan's share of\n"
    "  the control's, the total wall times and whether the plans are identical.\n"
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
  // The control's path: a feasible paper-5.2 plan (seed 1's), evaluated over and over.
  CollisionWorld world;
  if (!CollisionWorld::build(problem.tank, problem.obstacles, 0.5 * problem.manipulator.diameter, problem.safety_margin,
                             &world)
           .ok())
    return 1;
  PlanResult first;
  plan_seconds(problem, 1, 1, &first);
  const int count = 2000;
  double one = 0.0, two = 0.0, control_one = 0.0, control_two = 0.0, sink = 0.0;
  std::vector<double> plan_ratio, control_ratio, share;
  int identical = 0;
  long dense = 0, evaluations = 0;
  std::printf("%5s %9s %9s %8s %10s %10s %8s %8s\n", "seed", "1 thr s", "2 thr s", "plan x", "ctl 1 s", "ctl 2 s",
              "ctl x", "plan/ctl");
  for (int seed = 1; seed <= plans; ++seed) {
    PlanResult a, b;
    const double t1 = plan_seconds(problem, 1, seed, &a);
    const double t2 = plan_seconds(problem, 2, seed, &b);
    const double c1 = control_seconds(problem, world, first.chain, 1, count, &sink);
    const double c2 = control_seconds(problem, world, first.chain, 2, count, &sink);
    const bool same = a.decision == b.decision && a.history_objective == b.history_objective;
    identical += same;
    dense += a.dense_evaluations;
    evaluations += a.evaluations;
    one += t1, two += t2, control_one += c1, control_two += c2;
    plan_ratio.push_back(t1 / t2);
    control_ratio.push_back(c1 / c2);
    share.push_back(plan_ratio.back() / control_ratio.back());
    std::printf("%5d %9.3f %9.3f %7.2fx %10.3f %10.3f %7.2fx %8.2f%s\n", seed, t1, t2, plan_ratio.back(), c1, c2,
                control_ratio.back(), share.back(), same ? "" : "  (plans differ)");
  }
  std::printf("%-44s %10.3f s\n", "1 thread, total wall", one);
  std::printf("%-44s %10.3f s\n", "2 threads, total wall", two);
  std::printf("%-44s %10.2fx\n", "speed-up 1 -> 2 threads (totals)", one / two);
  std::printf("%-44s %10.2fx  (%.3f s vs %.3f s, %d x %d evaluations)\n", "control: independent evaluations 1 -> 2",
              control_one / control_two, control_one, control_two, plans, count);
  std::printf("%-44s %10.2fx\n", "median plan speed-up over rounds", median(plan_ratio));
  std::printf("%-44s %10.2fx\n", "median control speed-up over rounds", median(control_ratio));
  std::printf("%-44s %10.2f\n", "median plan / control over rounds", median(share));
  std::printf("%-44s %7d / %d\n", "plans identical with 1 and 2 threads", identical, plans);
  std::printf("%-44s %10ld / %ld\n", "dense re-checks / search evaluations", dense, evaluations);
  std::printf("load average after: %s\n", load_average().c_str());
  return identical == plans ? 0 : 1;
}
