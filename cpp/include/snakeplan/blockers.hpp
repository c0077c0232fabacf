#pragma once
// What blocks an infeasible path, as values: one entry per violated constraint of an evaluation
// (the structured form of infeasibility_reason's text).
#include <array>
#include <vector>

#include "snakeplan/enum_names.hpp"
#include "snakeplan/evaluation.hpp"

namespace snakeplan {

enum class BlockerKind : int {
  BendLimit = 0,  ///< A joint bends to theta_max or beyond.
  Obstacle = 1,   ///< A link enters an obstacle's envelope (obstacle radius + d/2 + safety margin).
  Tank = 2,       ///< A link leaves the tank (workspace W).
  Entrance = 3,   ///< A link misses the entrance hole.
  Feed = 4,       ///< The base would rise beyond the feed limit (the path is too long).
  Approach = 5,   ///< The tip arrives at a target outside its approach tolerance.
};
inline constexpr std::array<EnumName<BlockerKind>, 6> kBlockerKindNames = {
    {{BlockerKind::BendLimit, "bend_limit"},
     {BlockerKind::Obstacle, "obstacle"},
     {BlockerKind::Tank, "tank"},
     {BlockerKind::Entrance, "entrance"},
     {BlockerKind::Feed, "feed"},
     {BlockerKind::Approach, "approach"}}};

/// One violated constraint of an evaluation. Indices are -1 where they do not apply; `pose` is
/// the evaluation's pose index (time step pose / substeps).
struct Blocker {
  BlockerKind kind = BlockerKind::BendLimit;
  int joint = -1;        ///< BendLimit: the joint (base first).
  int link = -1;         ///< Obstacle, Tank, Entrance: the link (base first).
  int obstacle_id = -1;  ///< Obstacle: the obstacle's id.
  int target = -1;       ///< Approach: the target (chain segment).
  int pose = -1;         ///< Where in the motion (-1: the whole motion, e.g. Feed).
  /// How far beyond the limit, >= 0 (0 = met with equality): rad for BendLimit and Approach,
  /// length units otherwise (penetration depth, distance outside, base rise over the limit).
  double excess = 0.0;
  /// The measured value the limit is compared with: the angle (rad), the clearance (< 0), the
  /// largest base rise; the excess again for Tank and Entrance.
  double value = 0.0;
};

/// Every violated constraint of `evaluation`, in the order infeasibility_reason names them;
/// empty when it is feasible or could not be evaluated.
std::vector<Blocker> find_blockers(const PathEvaluation& evaluation, const Manipulator& arm);

}  // namespace snakeplan
