#include "work_team.hpp"

#include <algorithm>
#include <chrono>
#include <system_error>

namespace snakeplan::detail {
namespace {

// How long a waiting thread yields before it sleeps: longer than the swarm's waits within a run
// (a particle evaluation, a serial step between two parallel ones: tens of µs), short enough
// that an idle team costs little CPU.
constexpr std::chrono::microseconds kYieldFor{500};

thread_local WorkTeam* current_team = nullptr;
thread_local bool inside_task = false;

}  // namespace

WorkTeam::WorkTeam(int threads) {
  const int workers = std::max(threads, 1) - 1;
  workers_.reserve(workers);
  for (int w = 1; w <= workers; ++w) {
    try {
      workers_.emplace_back([this, w] { work(w); });
    } catch (const std::system_error&) {
      break;  // no more threads: a smaller team, as OpenMP would (results do not depend on its size)
    }
  }
}

WorkTeam::~WorkTeam() {
  stop_.store(true);
  wake();
  for (std::thread& t : workers_) t.join();
}

WorkTeam* WorkTeam::current() { return current_team; }
bool WorkTeam::in_task() { return inside_task; }

WorkTeam::Scope::Scope(WorkTeam* team) : previous_(current_team) { current_team = team; }
WorkTeam::Scope::~Scope() { current_team = previous_; }

template <class Ready>
void WorkTeam::wait_for(const Ready& ready) {
  if (ready()) return;
  const auto until = std::chrono::steady_clock::now() + kYieldFor;
  while (std::chrono::steady_clock::now() < until) {
    std::this_thread::yield();
    if (ready()) return;
  }
  std::unique_lock<std::mutex> lock(mutex_);
  sleepers_.fetch_add(1);  // seq_cst, paired with wake(): a waker either sees it or we see its change
  wakeup_.wait(lock, ready);
  sleepers_.fetch_sub(1);
}

void WorkTeam::wake() {
  if (sleepers_.load() == 0) return;
  std::lock_guard<std::mutex> lock(mutex_);
  wakeup_.notify_all();
}

void WorkTeam::take_items(int worker) {
  inside_task = true;
  for (int i = next_.fetch_add(1, std::memory_order_relaxed); i < count_; i = next_.fetch_add(1, std::memory_order_relaxed)) {
    try {
      (*task_)(i, worker);
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex_);
      if (!error_) error_ = std::current_exception();
    }
  }
  inside_task = false;
}

void WorkTeam::work(int id) {
  unsigned seen = 0;
  while (true) {
    wait_for([&] { return stop_.load() || generation_.load() != seen; });
    if (stop_.load()) return;
    seen = generation_.load();
    if (id < team_) take_items(id);
    if (pending_.fetch_sub(1) == 1) wake();  // every worker acknowledges every step
  }
}

void WorkTeam::run(int count, int team, const Task& task) {
  team = std::clamp(team, 1, size());
  if (count <= 0) return;
  if (team == 1 || count == 1) {  // no hand-off for one thread or one item
    task_ = &task;
    count_ = count;
    next_.store(0, std::memory_order_relaxed);
    take_items(0);
  } else {
    task_ = &task;
    count_ = count;
    team_ = team;
    next_.store(0, std::memory_order_relaxed);
    pending_.store(static_cast<int>(workers_.size()));
    generation_.fetch_add(1);  // publishes the step (seq_cst)
    wake();
    take_items(0);
    wait_for([&] { return pending_.load() == 0; });
  }
  std::exception_ptr error;
  {
    std::lock_guard<std::mutex> lock(error_mutex_);
    std::swap(error, error_);
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace snakeplan::detail
