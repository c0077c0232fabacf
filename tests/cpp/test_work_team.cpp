// The swarm's persistent team: every item once, worker indices in range and distinct between
// concurrent tasks, steps after the threads went to sleep, exceptions, nested work serial, and a
// dense re-check split on it equal to the one-pass evaluation.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "../../cpp/src/work_team.hpp"
#include "chain_maps.hpp"
#include "snakeplan/evaluation.hpp"
#include "snakeplan/evaluation_split.hpp"
#include "snakeplan/planner.hpp"

namespace snakeplan {
namespace {

using detail::WorkTeam;

TEST(WorkTeam, RunsEveryItemOnceOnDistinctWorkersInRange) {
  WorkTeam team(3);
  EXPECT_EQ(team.size(), 3);
  for (int size : {1, 2, 3, 7}) {  // teams larger than the thread count are clamped
    for (int count : {0, 1, 2, 5, 40, 1000}) {
      std::vector<std::atomic<int>> hits(count);
      std::vector<std::atomic<int>> busy(3);  // a worker index used by two tasks at once shows here
      std::atomic<int> bad_worker{0}, overlap{0};
      team.run(count, size, [&](int i, int worker) {
        if (worker < 0 || worker >= std::min(size, 3)) {
          ++bad_worker;
          return;
        }
        if (busy[worker].fetch_add(1) != 0) ++overlap;
        ++hits[i];
        busy[worker].fetch_sub(1);
      });
      for (int i = 0; i < count; ++i) EXPECT_EQ(hits[i].load(), 1) << "item " << i << " of " << count << ", team " << size;
      EXPECT_EQ(bad_worker.load(), 0);
      EXPECT_EQ(overlap.load(), 0);
    }
  }
}

TEST(WorkTeam, BothThreadsWorkAndStepsAfterSleepStillRun) {
  WorkTeam team(2);
  std::atomic<int> by_worker{0};
  for (int step = 0; step < 6; ++step) {
    // Items that take a while, so the second thread takes some; pauses long enough for it to
    // stop yielding and sleep between some steps.
    team.run(8, 2, [&](int, int worker) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      if (worker == 1) ++by_worker;
    });
    if (step % 2 == 1) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_GT(by_worker.load(), 0);
  EXPECT_LT(by_worker.load(), 48);  // the caller works too
}

TEST(WorkTeam, RethrowsTheFirstExceptionAfterTheOtherItemsRan) {
  WorkTeam team(2);
  std::atomic<int> ran{0};
  EXPECT_THROW(team.run(10, 2,
                        [&](int i, int) {
                          ++ran;
                          if (i == 3) throw std::runtime_error("item 3");
                        }),
               std::runtime_error);
  EXPECT_EQ(ran.load(), 10);
  ran = 0;
  team.run(4, 2, [&](int, int) { ++ran; });  // usable afterwards, no stale error
  EXPECT_EQ(ran.load(), 4);
}

TEST(WorkTeam, TasksKnowTheyAreInsideAndScopesNest) {
  EXPECT_EQ(WorkTeam::current(), nullptr);
  EXPECT_FALSE(WorkTeam::in_task());
  WorkTeam a(2), b(2);
  {
    WorkTeam::Scope outer(&a);
    EXPECT_EQ(WorkTeam::current(), &a);
    {
      WorkTeam::Scope inner(&b);
      EXPECT_EQ(WorkTeam::current(), &b);
    }
    EXPECT_EQ(WorkTeam::current(), &a);
    std::atomic<int> outside{0};
    a.run(6, 2, [&](int, int) { outside += WorkTeam::in_task() ? 0 : 1; });
    EXPECT_EQ(outside.load(), 0);
    EXPECT_FALSE(WorkTeam::in_task());
  }
  EXPECT_EQ(WorkTeam::current(), nullptr);
}

// A split evaluation on a current team (as the swarm's lone re-check runs), and the same from
// inside a team task (serial), equal the one-pass evaluation.
TEST(WorkTeam, SplitEvaluationOnTheTeamEqualsOnePass) {
  PlanProblem problem;
  problem.obstacles = paper_obstacles();
  problem.map = test_support::paper_case_52_map(problem.tank);
  CollisionWorld world;
  ASSERT_TRUE(CollisionWorld::build(problem.tank, problem.obstacles, 0.5 * problem.manipulator.diameter,
                                    problem.safety_margin, &world)
                  .ok());
  const EvaluationOptions dense{4, problem.map.approaches};
  PathEvaluator one_pass(problem.manipulator, world, problem.guide, dense);
  BezierChain chain;
  std::vector<double> mid(problem.map.dimension());
  for (size_t j = 0; j < mid.size(); ++j) mid[j] = 0.5 * (problem.map.lower[j] + problem.map.upper[j]);
  apply(problem.map, mid.data(), &chain);
  const PathEvaluation expected = one_pass.evaluate(chain);
  ASSERT_EQ(expected.status, Status::Ok);
  WorkTeam team(2);
  WorkTeam::Scope scope(&team);
  SplitEvaluator split(problem.manipulator, world, problem.guide, dense);
  auto same = [&](const PathEvaluation& got) {
    EXPECT_EQ(got.max_theta, expected.max_theta);
    EXPECT_EQ(got.violation, expected.violation);
    EXPECT_EQ(got.min_clearance, expected.min_clearance);
    EXPECT_EQ(got.num_poses, expected.num_poses);
    EXPECT_EQ(got.feasible, expected.feasible);
  };
  same(split.evaluate(chain, 2));
  team.run(1, 2, [&](int, int) { same(split.evaluate(chain, 2)); });  // nested: serial
}

}  // namespace
}  // namespace snakeplan
