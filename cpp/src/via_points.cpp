// Automatic via points: split a target's piece while its segments cannot follow the route.
#include "snakeplan/via_points.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "snakeplan/route_search.hpp"
#include "validation.hpp"

namespace snakeplan {

int ViaPointChoice::total_added() const { return std::accumulate(added.begin(), added.end(), 0); }

Outcome validate(const ViaPointOptions& o) {
  using detail::str;
  if (o.max_per_target < 0 || o.max_per_target > kMaxViaPoints)
    return Outcome::error(Status::ErrorInvalidParameter, "via max_per_target must be in [0, " + str(kMaxViaPoints) +
                                                             "] (got " + str(o.max_per_target) + ")");
  if (!(std::isfinite(o.tolerance) && o.tolerance > 0.0))
    return Outcome::error(Status::ErrorInvalidParameter, "via tolerance must be finite and > 0 (got " + str(o.tolerance) + ")");
  return Outcome::success();
}

Outcome choose_via_points(const Manipulator& arm, const CollisionWorld& world, const ChainSpec& spec,
                          const ViaPointOptions& options, ViaPointChoice* out) {
  if (out == nullptr) return Outcome::error(Status::ErrorInvalidParameter, "out must not be null");
  if (Outcome ok = validate(arm); !ok.ok()) return ok;
  if (Outcome ok = validate(options); !ok.ok()) return ok;
  AffineMap map;
  if (Outcome ok = chain_map(spec, &map); !ok.ok()) return ok;

  ViaPointChoice choice;
  choice.spec = spec;
  const int targets = static_cast<int>(spec.targets.size());
  choice.added.assign(targets, 0);
  if (choice.spec.via_points.empty()) choice.spec.via_points.assign(targets, 0);
  const std::vector<Route> routes = search_routes(arm, world, map_targets(map), spec.rail_direction, 1);
  choice.route_found = !routes.empty();
  if (choice.route_found) {
    const double spare = std::clamp((1.0 - routes.front().turn_fraction) / 0.05, 0.0, 1.0);
    const double tolerance = options.tolerance * arm.link_length * spare;
    std::vector<double> deviation;
    fit_route(map, routes.front(), &choice.deviation_before, &deviation);
    choice.deviation_after = choice.deviation_before;
    for (;;) {
      int worst = -1;
      for (int k = 0; k < targets; ++k)
        if (deviation[k] > tolerance && choice.added[k] < options.max_per_target &&
            choice.spec.via_points[k] < kMaxViaPoints && (worst < 0 || deviation[k] > deviation[worst]))
          worst = k;
      if (worst < 0) break;
      ++choice.spec.via_points[worst];
      ++choice.added[worst];
      if (Outcome ok = chain_map(choice.spec, &map); !ok.ok()) return ok;
      fit_route(map, routes.front(), &choice.deviation_after, &deviation);
    }
  }
  if (choice.total_added() == 0) choice.spec.via_points = spec.via_points;
  *out = std::move(choice);
  return Outcome::success();
}

}  // namespace snakeplan
