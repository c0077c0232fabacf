#pragma once
// Initial guesses for the planner's swarm (Initializer::Arches).
#include <vector>

#include "snakeplan/affine_map.hpp"
#include "snakeplan/tank.hpp"
#include "snakeplan/types.hpp"

namespace snakeplan {

/// Arch-shaped initial guesses in decision space: for each segment, paths that rise from its
/// start, run over at a range of heights and lateral offsets, and come down to its end, fitted
/// to the map by least squares and clamped to the bounds. Up to `count` (at most 15) distinct
/// guesses, deterministic.
std::vector<std::vector<double>> arch_guesses(const AffineMap& map, const Tank& tank, const Vec3& rail_direction,
                                              int count);

}  // namespace snakeplan
