// The reason text of an infeasible evaluation: composed here only (the planner and the Python
// package both use it).
#include <algorithm>

#include "snakeplan/evaluation.hpp"
#include "validation.hpp"

namespace snakeplan {
namespace {

// Time step of evaluation pose p, for messages.
std::string step_text(int pose, int substeps) {
  if (pose < 0) return "no step";
  if (substeps <= 1 || pose % substeps == 0) return "at step " + detail::str(pose / std::max(1, substeps));
  return "at step " + detail::str(static_cast<double>(pose) / substeps);
}

}  // namespace

std::string infeasibility_reason(const PathEvaluation& e, const Manipulator& arm, int substeps) {
  using detail::str;
  if (e.feasible) return {};
  if (e.status != Status::Ok) return std::string("the path cannot be evaluated: ") + e.message;
  std::string reason;
  auto add = [&reason](const std::string& part) { reason += (reason.empty() ? "" : "; ") + part; };
  if (!(e.max_theta < arm.theta_max))
    add("bending angle " + str(rad_to_deg(e.max_theta)) + " deg at joint " + str(e.max_theta_joint) + " (" +
        step_text(e.max_theta_step, substeps) + ") reaches theta_max " + str(rad_to_deg(arm.theta_max)) + " deg");
  if (!(e.min_clearance > 0.0))
    add("link " + str(e.clearance_link) + " enters the envelope of obstacle " + str(e.clearance_obstacle_id) +
        " by " + str(-e.min_clearance) + " (" + step_text(e.clearance_step, substeps) + ")");
  if (e.workspace_violation > 0.0)
    add("link " + str(e.workspace_link) + " leaves the tank by " + str(e.workspace_violation) + " (" +
        step_text(e.workspace_step, substeps) + ")");
  if (e.entrance_violation > 0.0)
    add("link " + str(e.entrance_link) + " misses the entrance hole by " + str(e.entrance_violation) + " (" +
        step_text(e.entrance_step, substeps) + ")");
  if (e.feed_excess > 0.0)
    add("the base would rise " + str(e.max_base_s) + ", beyond the feed limit " + str(arm.effective_feed_limit()) +
        " (the path is too long for the arm)");
  if (reason.empty()) reason = "constraint violation " + str(e.violation);
  return reason;
}

}  // namespace snakeplan
