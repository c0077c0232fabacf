// 1 -> 2 thread speed-up of one plan of the paper's case 5.2 (two C1 segments, converged), wall
// time. One round per seed: the plan on 1 then 2 threads, then a control on 1 then 2 threads (a
// fixed number of independent evaluations of one paper-5.2 path, each thread its own evaluator,
// one join at the end: the ceiling any plan can reach on the machine at that moment) and a
// regions control (the same evaluations as OpenMP regions of one swarm's size: what waking a
// team per step costs; and the same steps on the swarm's own team). Each round prints the speed-ups and the plan's share of the control's
// (its parallel efficiency relative to the machine's ceiling), and the end prints their medians:
// on a noisy shared machine the share is the figure to read. --compare adds, in the same rounds,
// the plan on 2 threads with its parallel steps as OpenMP regions (PsoOptions::openmp_steps, the
// code before the swarm's own team). Also prints the thread sleeps (voluntary context switches)
// and the CPU time of the 2-thread plans, and the load average before and after.
//   bench_threads [PLANS] [--compare]      (default 6 seeds; --help prints the usage)
#include <omp.h>

#include <sys/resource.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include "../cpp/src/work_team.hpp"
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

// Voluntary context switches of the whole process so far (a thread blocking: a sleeping worker or
// master waiting for the other thread under OMP_WAIT_POLICY=PASSIVE).
long voluntary_switches() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_nvcsw;
}

// CPU seconds of the whole process so far (user + system, all threads).
double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return s(usage.ru_utime) + s(usage.ru_stime);
}

double plan_seconds(const PlanProblem& problem, int threads, std::uint64_t seed, PlanResult* out,
                    bool openmp_steps = false) {
  PlannerOptions options;
  options.pso.seed = seed;
  options.pso.threads = threads;
  options.pso.openmp_steps = openmp_steps;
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

// Wall time of the same evaluations as the control, but `per_step` at a time, one step each as
// the swarm evaluates one iteration's particles: on the swarm's own team (detail::WorkTeam), or
// as an OpenMP region with schedule(dynamic, 1) (`openmp`). What this costs beyond the control is
// the price of the steps (waking the threads, the join, the tail of each step), without anything
// else a plan does.
double steps_seconds(const PlanProblem& problem, const CollisionWorld& world, const BezierChain& chain, int threads,
                     int count, int per_step, bool openmp, double* sink) {
  std::vector<PathEvaluator> evaluators(threads, PathEvaluator(problem.manipulator, world, problem.guide));
  std::vector<double> sums(threads, 0.0);
  auto evaluate = [&](int, int t) { sums[t] += evaluators[t].evaluate(chain).max_theta; };
  detail::WorkTeam team(openmp ? 1 : threads);
  const auto t0 = std::chrono::steady_clock::now();
  for (int done = 0; done < count; done += per_step) {
    if (!openmp) {
      team.run(per_step, threads, evaluate);
      continue;
    }
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
    for (int k = 0; k < per_step; ++k) evaluate(k, omp_get_thread_num());
  }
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
    "usage: bench_threads [PLANS] [--compare]\n"
    "  Plans paper 5.2 (converged) with 1 and 2 threads for seeds 1..PLANS (default 6), one round\n"
    "  per seed with a control (independent evaluations on 1 and 2 threads) in the same round, and\n"
    "  prints per round and as medians the plan's speed-up, the control's and the plan's share of\n"
    "  the control's, the total wall times and whether the plans are identical.\n"
    "  Also per round: the control's evaluations as OpenMP regions (rgn) and as steps on the swarm's\n"
    "  team (team), each of one swarm's size, against the control.\n"
    "  --compare: also the 2-thread plan with its steps as OpenMP regions (openmp_steps), same rounds.\n"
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
  bool compare = false, have_plans = false;
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--help") == 0 || std::strcmp(argv[k], "-h") == 0) {
      std::printf("%s", kUsage);
      return 0;
    }
    if (std::strcmp(argv[k], "--compare") == 0) {
      compare = true;
      continue;
    }
    plans = have_plans ? -1 : parse_plans(argv[k]);
    have_plans = true;
    if (plans < 0) {
      std::fprintf(stderr, "bench_threads: expected PLANS, a whole number from 1 to 100000, once (got '%s')\n%s", argv[k],
                   kUsage);
      return 2;
    }
  }
  PlanProblem problem;
  problem.obstacles = paper_obstacles();
  problem.map = test_support::paper_case_52_map(problem.tank);
  const char* policy = std::getenv("OMP_WAIT_POLICY");
  const char* spin = std::getenv("GOMP_SPINCOUNT");
  std::printf("paper 5.2, converged, %d seeds; 2-thread steps on the swarm's team%s; OMP_WAIT_POLICY=%s GOMP_SPINCOUNT=%s; "
              "load average before: %s\n",
              plans, compare ? " and (omp) as OpenMP regions" : "", policy ? policy : "(unset)", spin ? spin : "(unset)",
              load_average().c_str());
  // The control's path: a feasible paper-5.2 plan (seed 1's), evaluated over and over.
  CollisionWorld world;
  if (!CollisionWorld::build(problem.tank, problem.obstacles, 0.5 * problem.manipulator.diameter, problem.safety_margin,
                             &world)
           .ok())
    return 1;
  PlanResult first;
  plan_seconds(problem, 1, 1, &first);
  const int count = 2000, per_region = PlannerOptions{}.pso.swarm_size;
  double one = 0.0, two = 0.0, two_omp = 0.0, control_one = 0.0, control_two = 0.0, sink = 0.0;
  double cpu_one = 0.0, cpu_two = 0.0, cpu_omp = 0.0;
  std::vector<double> plan_ratio, omp_ratio, control_ratio, region_ratio, team_ratio, share, omp_share, region_share,
      team_share;
  int identical = 0;
  long dense = 0, evaluations = 0, sleeps = 0, sleeps_omp = 0;
  std::printf("%5s %8s %8s %7s %7s %7s %7s %8s %8s %8s %8s\n", "seed", "1 thr s", "2 thr s", "plan x", "omp x", "ctl x",
              "rgn x", "plan/ctl", "omp/ctl", "rgn/ctl", "team/ctl");
  for (int seed = 1; seed <= plans; ++seed) {
    PlanResult a, b, c;
    double cpu = cpu_seconds();
    const double t1 = plan_seconds(problem, 1, seed, &a);
    cpu_one += cpu_seconds() - cpu;
    long switches = voluntary_switches();
    cpu = cpu_seconds();
    const double t2 = plan_seconds(problem, 2, seed, &b);
    cpu_two += cpu_seconds() - cpu;
    sleeps += voluntary_switches() - switches;
    double t3 = 0.0;
    if (compare) {
      switches = voluntary_switches();
      cpu = cpu_seconds();
      t3 = plan_seconds(problem, 2, seed, &c, /*openmp_steps=*/true);
      cpu_omp += cpu_seconds() - cpu;
      sleeps_omp += voluntary_switches() - switches;
    }
    const double c1 = control_seconds(problem, world, first.chain, 1, count, &sink);
    const double c2 = control_seconds(problem, world, first.chain, 2, count, &sink);
    const double r1 = steps_seconds(problem, world, first.chain, 1, count, per_region, /*openmp=*/true, &sink);
    const double r2 = steps_seconds(problem, world, first.chain, 2, count, per_region, /*openmp=*/true, &sink);
    const double s1 = steps_seconds(problem, world, first.chain, 1, count, per_region, /*openmp=*/false, &sink);
    const double s2 = steps_seconds(problem, world, first.chain, 2, count, per_region, /*openmp=*/false, &sink);
    const bool same = a.decision == b.decision && a.history_objective == b.history_objective &&
                      (!compare || (a.decision == c.decision && a.history_objective == c.history_objective));
    identical += same;
    dense += a.dense_evaluations;
    evaluations += a.evaluations;
    one += t1, two += t2, two_omp += t3, control_one += c1, control_two += c2;
    plan_ratio.push_back(t1 / t2);
    control_ratio.push_back(c1 / c2);
    region_ratio.push_back(r1 / r2);
    share.push_back(plan_ratio.back() / control_ratio.back());
    region_share.push_back(region_ratio.back() / control_ratio.back());
    team_ratio.push_back(s1 / s2);
    team_share.push_back(team_ratio.back() / control_ratio.back());
    if (compare) {
      omp_ratio.push_back(t1 / t3);
      omp_share.push_back(omp_ratio.back() / control_ratio.back());
    }
    std::printf("%5d %8.3f %8.3f %6.2fx %6.2fx %6.2fx %6.2fx %8.2f %8.2f %8.2f %8.2f%s\n", seed, t1, t2, plan_ratio.back(),
                compare ? omp_ratio.back() : 0.0, control_ratio.back(), region_ratio.back(), share.back(),
                compare ? omp_share.back() : 0.0, region_share.back(), team_share.back(), same ? "" : "  (plans differ)");
  }
  std::printf("%-44s %10.3f s\n", "1 thread, total wall", one);
  std::printf("%-44s %10.3f s\n", "2 threads, total wall", two);
  std::printf("%-44s %10.2fx\n", "speed-up 1 -> 2 threads (totals)", one / two);
  if (compare) std::printf("%-44s %10.2fx  (%.3f s)\n", "omp: speed-up 1 -> 2 threads (totals)", one / two_omp, two_omp);
  std::printf("%-44s %10.2fx  (%.3f s vs %.3f s, %d x %d evaluations)\n", "control: independent evaluations 1 -> 2",
              control_one / control_two, control_one, control_two, plans, count);
  std::printf("%-44s %10.2fx\n", "median plan speed-up over rounds", median(plan_ratio));
  if (compare) std::printf("%-44s %10.2fx\n", "omp: median plan speed-up over rounds", median(omp_ratio));
  std::printf("%-44s %10.2fx\n", "median control speed-up over rounds", median(control_ratio));
  std::printf("%-44s %10.2fx  (%d regions of %d evaluations)\n", "median regions-control speed-up", median(region_ratio),
              count / per_region, per_region);
  std::printf("%-44s %10.2f\n", "median plan / control over rounds", median(share));
  if (compare) std::printf("%-44s %10.2f\n", "omp: median plan / control over rounds", median(omp_share));
  std::printf("%-44s %10.2f\n", "median regions-control / control", median(region_share));
  std::printf("%-44s %10.2f  (the same steps on the swarm's team)\n", "median team-steps-control / control",
              median(team_share));
  std::printf("%-44s %7d / %d\n", compare ? "plans identical, 1 / 2 / 2 omp threads" : "plans identical with 1 and 2 threads",
              identical, plans);
  std::printf("%-44s %10ld / %ld\n", "dense re-checks / search evaluations", dense, evaluations);
  std::printf("%-44s %10.0f", "thread sleeps per 2-thread plan", static_cast<double>(sleeps) / plans);
  if (compare) std::printf("  (omp: %.0f)", static_cast<double>(sleeps_omp) / plans);
  std::printf("\n%-44s %10.2f", "CPU time of 2-thread / 1-thread plans", cpu_two / cpu_one);
  if (compare) std::printf("  (omp: %.2f)", cpu_omp / cpu_one);
  std::printf("  (1 thread: %.3f CPU-s)\n", cpu_one);
  std::printf("load average after: %s\n", load_average().c_str());
  return identical == plans ? 0 : 1;
}
