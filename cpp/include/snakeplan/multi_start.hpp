#pragma once
// Restarts of the planner's swarm from diverse initial guesses: each later attempt gathers most
// of a fresh swarm round one guess (a route seed, an arch), so that the swarm explores that
// guess's neighbourhood instead of being pulled back to the previous attempt's local optimum.
#include <cstdint>
#include <vector>

namespace snakeplan {

/// The seed of attempt `attempt` (0 = `seed` itself): a hash, so attempts are independent.
std::uint64_t attempt_seed(std::uint64_t seed, int attempt);

/// `count` positions round `guess`: the guess itself first, then points drawn uniformly within
/// +-spread * (upper - lower) of it per coordinate, clamped to the bounds. Deterministic in
/// (seed, attempt); independent of threads.
std::vector<std::vector<double>> gathered_swarm(const std::vector<double>& guess, const std::vector<double>& lower,
                                                const std::vector<double>& upper, int count, double spread,
                                                std::uint64_t seed, int attempt);

}  // namespace snakeplan
