// Deterministic initial swarms for the planner's restarts.
#include "snakeplan/multi_start.hpp"

#include <algorithm>

#include "counter_rng.hpp"

namespace snakeplan {
namespace {
constexpr std::uint64_t kGatherStream = 0x4000000000000000ULL;  // disjoint from the swarm's streams
}

std::uint64_t attempt_seed(std::uint64_t seed, int attempt) {
  return attempt == 0 ? seed : detail::splitmix64(seed ^ detail::splitmix64(static_cast<std::uint64_t>(attempt)));
}

std::vector<std::vector<double>> gathered_swarm(const std::vector<double>& guess, const std::vector<double>& lower,
                                                const std::vector<double>& upper, int count, double spread,
                                                std::uint64_t seed, int attempt) {
  std::vector<std::vector<double>> out;
  if (count <= 0 || guess.size() != lower.size() || guess.size() != upper.size()) return out;
  out.push_back(guess);
  for (int i = 1; i < count; ++i) {
    detail::CounterRng rng(seed, kGatherStream + static_cast<std::uint64_t>(attempt), static_cast<std::uint64_t>(i));
    std::vector<double> x(guess.size());
    for (size_t j = 0; j < guess.size(); ++j) {
      const double half = spread * (upper[j] - lower[j]);
      x[j] = std::clamp(guess[j] + rng.uniform(-half, half), lower[j], upper[j]);
    }
    out.push_back(std::move(x));
  }
  return out;
}

}  // namespace snakeplan
