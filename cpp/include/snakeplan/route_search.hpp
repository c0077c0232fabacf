#pragma once
// Global seeding: a discrete best-first search over curvature-limited routes from the entrance
// through every target in order, pruned by the collision world and the tank, and the
// least-squares fit of a route to a chain's affine map. It finds routes a local swarm misses
// (round an obstacle right above the hole, through a gap between two envelopes) and hands them
// to the swarm as initial particles.
#include <vector>

#include "snakeplan/affine_map.hpp"
#include "snakeplan/manipulator.hpp"
#include "snakeplan/status.hpp"
#include "snakeplan/world.hpp"

namespace snakeplan {

struct RouteSearchOptions {
  /// Largest bending per link length as a fraction of theta_max, in (0, 1]. Steps are half a
  /// link long and turn at their start (a corner); two consecutive corners (one link's worth)
  /// sum to at most turn_fraction * theta_max, so the joint angles of the arm following the
  /// polyline stay near that bound. The first corner is at the entrance, against the rail.
  double turn_fraction = 0.9;
  /// Directions tried round the current heading (> 0): each at half and all of the turn left.
  int azimuths = 8;
  /// Clearance (length units, >= 0) every step keeps from the obstacle envelopes.
  double clearance = 0.2;
  /// Weight of the distance-to-go in the best-first order (>= 1; larger = greedier).
  double heuristic_weight = 2.0;
  /// Expansions at most (the deterministic budget); the search gives up after it.
  int max_expansions = 4000;
};

/// Checks every field; the message names the first bad one.
Outcome validate(const RouteSearchOptions& options);

/// A route: a polyline from the entrance through every target in order.
struct Route {
  bool found = false;       ///< false: no route within the budget (points is then empty).
  Points points;            ///< Entrance first; passes every target exactly.
  std::vector<int> target_index;  ///< Index in `points` of each target.
  double length = 0.0;      ///< Polyline length.
  int expansions = 0;       ///< Nodes expanded.
  double turn_fraction = 0.0;  ///< The search's RouteSearchOptions::turn_fraction (1: no bending to spare).
};

/// Searches one route: steps of l / 2 from the entrance (heading along the rail),
/// each turning at most the allowed angle, every step clear of the envelopes by `clearance`
/// and inside the tank, total length within the feed limit; best-first by length plus weighted
/// distance to go. Deterministic. An empty result (found = false) is not an error.
Outcome search_route(const Manipulator& arm, const CollisionWorld& world, const std::vector<Vec3>& targets,
                     const Vec3& rail_direction, const RouteSearchOptions& options, Route* out);

/// The decision vector whose chain follows `route` best (least squares over points sampled on
/// both at matching arc-length fractions within each target's piece), clamped to the map's
/// bounds. Linear in x since control points are A x + b. `max_deviation` (optional) receives
/// the largest distance between a route sample and its chain point before clamping, and
/// `target_deviation` (optional) the same per route piece (one per target). With via points
/// (map.target_segments) a target's segments share its piece at equal arc-length fractions.
std::vector<double> fit_route(const AffineMap& map, const Route& route, double* max_deviation = nullptr,
                              std::vector<double>* target_deviation = nullptr);

/// The targets of a map: the fixed ends of the segments in target_segments(map).
std::vector<Vec3> map_targets(const AffineMap& map);

/// Rungs of the ladder that search_routes climbs.
constexpr int kRouteRungs = 5;
/// The search of one rung of that ladder (0 .. kRouteRungs - 1) alone. The last rung (the whole
/// bending budget, no clearance, 60,000 expansions) is by far the costliest when no route exists.
Outcome search_route_rung(const Manipulator& arm, const CollisionWorld& world, const std::vector<Vec3>& targets,
                          const Vec3& rail_direction, int rung, Route* out);
/// Takes a later rung's route as search_routes does: appended if found, not already in `routes`
/// and fewer than `count` routes so far. Returns whether `routes` changed.
bool take_route(std::vector<Route>* routes, Route route, int count);
/// Up to `count` distinct routes through `targets` from a fixed ladder of search settings
/// (gentler turns and more clearance first). `stats_expansions` (optional): total expansions.
/// `threads` > 1 runs that many settings side by side; the result does not depend on it.
/// `rungs` < kRouteRungs climbs only the first `rungs`: taking a rung that failed validation
/// ends the ladder, so search_routes(all) = search_routes(first kRouteRungs - 1), then
/// take_route(search_route_rung(last)) when that rung's search succeeds (the planner overlaps it).
std::vector<Route> search_routes(const Manipulator& arm, const CollisionWorld& world, const std::vector<Vec3>& targets,
                                 const Vec3& rail_direction, int count, long* stats_expansions = nullptr,
                                 int threads = 1, int rungs = kRouteRungs);

/// Route seeds for the planner: up to `count` routes from a fixed ladder of search settings
/// (gentler turns and more clearance first), each fitted to `map`; distinct routes only.
/// `stats_expansions` (optional) receives the total expansions; `threads` as in search_routes.
std::vector<std::vector<double>> route_guesses(const Manipulator& arm, const CollisionWorld& world,
                                               const AffineMap& map, const Vec3& rail_direction, int count,
                                               long* stats_expansions = nullptr, int threads = 1);

}  // namespace snakeplan
