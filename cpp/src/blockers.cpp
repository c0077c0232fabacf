// The blockers of an infeasible evaluation, read off its measured fields.
#include "snakeplan/blockers.hpp"

#include <algorithm>

namespace snakeplan {

std::vector<Blocker> find_blockers(const PathEvaluation& e, const Manipulator& arm) {
  std::vector<Blocker> out;
  if (e.feasible || e.status != Status::Ok) return out;
  // Fields in Blocker's order: kind, joint, link, obstacle_id, target, pose, excess, value.
  if (!(e.max_theta < arm.theta_max))
    out.push_back({BlockerKind::BendLimit, e.max_theta_joint, -1, -1, -1, e.max_theta_step,
                   std::max(0.0, e.max_theta - arm.theta_max), e.max_theta});
  if (!(e.min_clearance > 0.0))
    out.push_back({BlockerKind::Obstacle, -1, e.clearance_link, e.clearance_obstacle_id, -1, e.clearance_step,
                   -e.min_clearance, e.min_clearance});
  if (e.workspace_violation > 0.0)
    out.push_back({BlockerKind::Tank, -1, e.workspace_link, -1, -1, e.workspace_step, e.workspace_violation,
                   e.workspace_violation});
  if (e.entrance_violation > 0.0)
    out.push_back({BlockerKind::Entrance, -1, e.entrance_link, -1, -1, e.entrance_step, e.entrance_violation,
                   e.entrance_violation});
  if (e.feed_excess > 0.0) out.push_back({BlockerKind::Feed, -1, -1, -1, -1, -1, e.feed_excess, e.max_base_s});
  if (e.approach_excess > 0.0)
    out.push_back({BlockerKind::Approach, -1, -1, -1, e.approach_target, -1, e.approach_excess, e.approach_angle});
  return out;
}

}  // namespace snakeplan
