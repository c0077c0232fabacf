#include "last_rung.hpp"

#include <utility>

namespace snakeplan::detail {

LastRung::LastRung(const Manipulator& arm, const CollisionWorld& world, std::vector<Vec3> targets,
                   const Vec3& rail_direction)
    : targets_(std::move(targets)),
      thread_([this, arm, &world, rail_direction] {
        try {
          ok_ = search_route_rung(arm, world, targets_, rail_direction, kRouteRungs - 1, &route_).ok();
        } catch (...) {
          error_ = std::current_exception();
        }
        done_.store(true, std::memory_order_release);
      }) {}

LastRung::~LastRung() {
  if (thread_.joinable()) thread_.join();
}

bool LastRung::take(std::vector<Route>* routes, int count) {
  if (!thread_.joinable()) return false;
  thread_.join();
  if (error_) std::rethrow_exception(error_);
  return ok_ && take_route(routes, std::move(route_), count);
}

}  // namespace snakeplan::detail
