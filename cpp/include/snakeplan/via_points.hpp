#pragma once
// Automatic via points (issue 12): when one Bezier segment per target cannot express the route
// the global route search found (a spiral round an obstacle above the hole, say), the target's
// piece is split by free via points into more C1 segments until the chain fits the route.
#include <vector>

#include "snakeplan/affine_map.hpp"
#include "snakeplan/collision_world.hpp"
#include "snakeplan/manipulator.hpp"
#include "snakeplan/status.hpp"

namespace snakeplan {

struct ViaPointOptions {
  /// Via points added per target at most, in [0, kMaxViaPoints]; 0 = never add any. One is
  /// what paper-5.3 needs (two or none in its first piece, or none in its second, fail there).
  int max_per_target = 1;
  /// A target's piece is split while the least-squares fit of its segments to the route
  /// deviates by more than this fraction of a link length somewhere (> 0), scaled by the
  /// route's spare bending: min(1, (1 - f) / 0.05) for a route searched with turn_fraction f.
  /// A route that needed the whole bending budget (f = 1, the last rung of search_routes) must
  /// be followed closely, so every piece of it is split (up to max_per_target); one found with
  /// f <= 0.95 is split only where it deviates by more than the tolerance.
  double tolerance = 0.2;
};

/// Checks every field; the message names the first bad one.
Outcome validate(const ViaPointOptions& options);

struct ViaPointChoice {
  ChainSpec spec;            ///< The input spec with via_points set (unchanged when none added).
  std::vector<int> added;    ///< Via points added per target (all 0 when none).
  bool route_found = false;  ///< false: the route search found no route; nothing was added.
  double deviation_before = 0.0;  ///< Largest fit deviation of the input spec's chain to the route.
  double deviation_after = 0.0;   ///< The same for the returned spec.
  int total_added() const;
};

/// Searches routes through the spec's targets (search_routes, the first one found), fits the
/// spec's chain to it and, while some target's piece deviates by more than the tolerance, adds
/// one via point to the worst such target (up to max_per_target each). Deterministic. Errors
/// are for bad input only (the spec's chain_map errors, bad options).
Outcome choose_via_points(const Manipulator& arm, const CollisionWorld& world, const ChainSpec& spec,
                          const ViaPointOptions& options, ViaPointChoice* out);

}  // namespace snakeplan
