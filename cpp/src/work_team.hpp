#pragma once
// A persistent team of threads for the swarm's short parallel steps (one per iteration, ~1 ms).
// OpenMP under OMP_WAIT_POLICY=PASSIVE puts an idle thread to sleep at once, and on a VM whose
// idle vCPU halts, waking it again at the next step costs far more than the step's own sync.
// Here a waiting thread first yields its core (std::this_thread::yield) for a bounded time and
// only then sleeps: on an idle machine the next step finds it awake, on a loaded one the yield
// hands the core to whoever needs it (e.g. the thread it waits for).
#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace snakeplan::detail {

class WorkTeam {
 public:
  /// fn(item, worker): `worker` in [0, team) and distinct between concurrent calls (the caller
  /// of run() is worker 0).
  using Task = std::function<void(int item, int worker)>;

  /// The caller plus threads - 1 workers, started now and stopped by the destructor.
  explicit WorkTeam(int threads);
  ~WorkTeam();
  WorkTeam(const WorkTeam&) = delete;
  WorkTeam& operator=(const WorkTeam&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  /// task(i, worker) for every i in [0, count), handed out one at a time in order to the caller
  /// and the first team - 1 workers (team clamped to [1, size()]); returns when all are done.
  /// Rethrows the first exception a task threw (the other items still run). Not reentrant:
  /// called from one thread at a time, never from inside a task.
  void run(int count, int team, const Task& task);

  /// The team made current on the calling thread by a Scope (nullptr if none): SplitEvaluator
  /// runs its pose ranges on it.
  static WorkTeam* current();
  /// The calling thread is running a task of some team's run() (nested work stays serial).
  static bool in_task();

  /// Makes `team` current on this thread for the scope's lifetime.
  class Scope {
   public:
    explicit Scope(WorkTeam* team);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    WorkTeam* previous_;
  };

 private:
  void work(int id);
  void take_items(int worker);
  template <class Ready>
  void wait_for(const Ready& ready);
  void wake();

  const Task* task_ = nullptr;  // the current step; published by generation_
  int count_ = 0;
  std::atomic<int> next_{0};
  std::atomic<unsigned> generation_{0};
  std::atomic<int> pending_{0};  // workers yet to finish the current step
  std::atomic<bool> stop_{false};
  std::atomic<int> sleepers_{0};
  std::mutex mutex_;
  std::condition_variable wakeup_;
  std::mutex error_mutex_;
  std::exception_ptr error_;
  int team_ = 1;
  std::vector<std::thread> workers_;
};

}  // namespace snakeplan::detail
