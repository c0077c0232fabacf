// The blockers of an infeasible evaluation, read off its measured fields.
#include "snakeplan/blockers.hpp"

#include <algorithm>

namespace snakeplan {

std::vector<Blocker> find_blockers(const PathEvaluation& e, const Manipulator& arm) {
  std::vector<Blocker> out;
  if (e.feasible || e.status != Status::Ok) return out;
  if (!(e.max_theta < arm.theta_max)) {
    Blocker b;
    b.kind = BlockerKind::BendLimit;
    b.joint = e.max_theta_joint;
    b.pose = e.max_theta_step;
    b.excess = std::max(0.0, e.max_theta - arm.theta_max);
    b.value = e.max_theta;
    out.push_back(b);
  }
  if (!(e.min_clearance > 0.0)) {
    Blocker b;
    b.kind = BlockerKind::Obstacle;
    b.link = e.clearance_link;
    b.obstacle_id = e.clearance_obstacle_id;
    b.pose = e.clearance_step;
    b.excess = -e.min_clearance;
    b.value = e.min_clearance;
    out.push_back(b);
  }
  if (e.workspace_violation > 0.0) {
    Blocker b;
    b.kind = BlockerKind::Tank;
    b.link = e.workspace_link;
    b.pose = e.workspace_step;
    b.excess = b.value = e.workspace_violation;
    out.push_back(b);
  }
  if (e.entrance_violation > 0.0) {
    Blocker b;
    b.kind = BlockerKind::Entrance;
    b.link = e.entrance_link;
    b.pose = e.entrance_step;
    b.excess = b.value = e.entrance_violation;
    out.push_back(b);
  }
  if (e.feed_excess > 0.0) {
    Blocker b;
    b.kind = BlockerKind::Feed;
    b.excess = e.feed_excess;
    b.value = e.max_base_s;
    out.push_back(b);
  }
  if (e.approach_excess > 0.0) {
    Blocker b;
    b.kind = BlockerKind::Approach;
    b.target = e.approach_target;
    b.excess = e.approach_excess;
    b.value = e.approach_angle;
    out.push_back(b);
  }
  return out;
}

}  // namespace snakeplan
