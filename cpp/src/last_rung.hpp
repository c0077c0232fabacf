#pragma once
// The route ladder's last rung on a thread of its own, so that the swarm can start beside it.
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

#include "snakeplan/route_search.hpp"

namespace snakeplan::detail {

/// search_route_rung(kRouteRungs - 1) on a new thread. The destructor waits for it.
class LastRung {
 public:
  LastRung(const Manipulator& arm, const CollisionWorld& world, std::vector<Vec3> targets, const Vec3& rail_direction);
  ~LastRung();
  LastRung(const LastRung&) = delete;
  LastRung& operator=(const LastRung&) = delete;

  /// Started and not yet taken.
  bool pending() const { return thread_.joinable(); }
  /// The search is over (take() will not wait).
  bool finished() const { return done_.load(std::memory_order_acquire); }
  /// Waits for the search, then take_route(routes, its route, count) if it succeeded; returns
  /// whether `routes` changed. Rethrows what the search threw. Once only (pending() after).
  bool take(std::vector<Route>* routes, int count);

 private:
  std::vector<Vec3> targets_;
  Route route_;
  bool ok_ = false;
  std::exception_ptr error_;
  std::atomic<bool> done_{false};
  std::thread thread_;  // last: starts once the rest is built
};

}  // namespace snakeplan::detail
