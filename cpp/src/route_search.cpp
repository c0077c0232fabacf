// Best-first search over curvature-limited polyline routes, and their fit to an affine map.
#include "snakeplan/route_search.hpp"

#include <omp.h>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <queue>
#include <unordered_set>

#include "validation.hpp"

namespace snakeplan {
namespace {

struct Node {
  Vec3 p, d;
  double g;
  double corner;  // turn taken where this node's step began (rad)
  int k;       // next target
  int parent;  // -1 for the root
};

struct Queued {
  double f;
  int id;
  bool operator<(const Queued& o) const { return f != o.f ? f > o.f : id > o.id; }  // min-heap, id ties
};

std::uint64_t cell_key(const Vec3& p, const Vec3& d, int k, double cell, double dir_cell) {
  auto q = [](double v, double c) { return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / c)) & 0x3FF); };
  std::uint64_t key = static_cast<std::uint64_t>(k & 0xF);
  for (int a = 0; a < 3; ++a) key = (key << 10) | q(p[a], cell);
  for (int a = 0; a < 3; ++a) key = (key << 5) | (q(d[a] + 1.0, dir_cell) & 0x1F);
  return key;
}

class Searcher {
 public:
  Searcher(const Manipulator& arm, const CollisionWorld& world, const std::vector<Vec3>& targets, const Vec3& rail,
           const RouteSearchOptions& o)
      : world_(world), targets_(targets), rail_(rail), o_(o), h_(0.5 * arm.link_length),
        turn_(o.turn_fraction * arm.theta_max), feed_(arm.effective_feed_limit()) {
    rest_.assign(targets.size() + 1, 0.0);
    for (int k = static_cast<int>(targets.size()) - 2; k >= 0; --k)
      rest_[k] = rest_[k + 1] + (targets[k + 1] - targets[k]).norm();
    for (const Vec3& t : targets) target_clearance_.push_back(nearest_clearance(t));
  }

  Route run() {
    Route route;
    nodes_.push_back(Node{world_.tank().entrance, rail_, 0.0, 0.0, 0, -1});
    queue_.push(Queued{priority(nodes_.back()), 0});
    while (!queue_.empty() && route.expansions < o_.max_expansions) {
      const int id = queue_.top().id;
      queue_.pop();
      ++route.expansions;
      const int done = expand(id);
      if (done >= 0) {
        trace(done, &route);
        return route;
      }
    }
    return route;
  }

 private:
  double priority(const Node& n) const {
    const double to_go = n.k < static_cast<int>(targets_.size()) ? (targets_[n.k] - n.p).norm() + rest_[n.k] : 0.0;
    return n.g + o_.heuristic_weight * to_go;
  }

  // Smallest clearance of segment a-b from any envelope, stopping early once below `enough`.
  double clearance(const Vec3& a, const Vec3& b, double enough) {
    return clearance_within(a, b, std::max(0.0, std::min(enough, 1e3)), enough);
  }

  // The target's clearance to its nearest obstacle within 10 m (+inf if none): every candidate
  // is measured (clearance() stops at the first one below its `enough`).
  double nearest_clearance(const Vec3& t) {
    return clearance_within(t, t, 1e3, -std::numeric_limits<double>::infinity());
  }

  // Smallest clearance of segment a-b from the envelopes of the obstacles whose box comes within
  // `reach` of its own, stopping early once below `enough`.
  double clearance_within(const Vec3& a, const Vec3& b, double reach, double enough) {
    const double grow = world_.inflation() + reach;
    candidates_.clear();
    world_.query_box(a.cwiseMin(b).array() - grow, a.cwiseMax(b).array() + grow, &candidates_);
    double best = std::numeric_limits<double>::infinity();
    for (const int o : candidates_) {
      best = std::min(best, world_.link_clearance(a, b, o));
      if (best < enough) break;
    }
    return best;
  }

  bool step_ok(const Vec3& a, const Vec3& b, double needed) {
    const ContainmentExcess e = world_.containment_excess(a, b, rail_);
    if (e.workspace > 0.0 || e.entrance > 0.0) return false;
    return clearance(a, b, needed) >= needed;
  }

  // Expands node `id`; returns the id of a node that completes the route, or -1.
  int expand(int id) {
    const Node n = nodes_[id];
    const int last = static_cast<int>(targets_.size());
    const Vec3& t = targets_[n.k];
    const double dist = (t - n.p).norm();
    // Two consecutive corners share one link's worth of bending (steps of half a link).
    const double allowed = std::max(0.0, turn_ - n.corner);
    if (dist <= 2.0 * h_ && dist > 1e-9) {  // try to land on the target
      const Vec3 e = (t - n.p) / dist;
      const double needed = std::min(o_.clearance, 0.5 * target_clearance_[n.k]);
      const double turn = std::acos(std::clamp(n.d.dot(e), -1.0, 1.0));
      if (turn <= allowed && n.g + dist + rest_[n.k] <= feed_ && step_ok(n.p, t, needed)) {
        nodes_.push_back(Node{t, e, n.g + dist, turn, n.k + 1, id});
        const int child = static_cast<int>(nodes_.size()) - 1;
        if (n.k + 1 == last) return child;
        queue_.push(Queued{priority(nodes_.back()), child});
      }
    }
    const Vec3 u = n.d.unitOrthogonal();
    const Vec3 v = n.d.cross(u);
    const int count = allowed > 0.0 ? 1 + 2 * o_.azimuths : 1;
    for (int c = 0; c < count; ++c) {
      Vec3 d = n.d;
      double beta = 0.0;
      if (c > 0) {
        beta = (c <= o_.azimuths ? 0.5 : 1.0) * allowed;
        const double phi = 2.0 * kPi * ((c - 1) % o_.azimuths) / o_.azimuths;
        d = (std::cos(beta) * n.d + std::sin(beta) * (std::cos(phi) * u + std::sin(phi) * v)).normalized();
      }
      const Vec3 p = n.p + h_ * d;
      const double g = n.g + h_;
      if (g + (t - p).norm() + rest_[n.k] > feed_) continue;
      if (!visited_.insert(cell_key(p, d, n.k, 0.5 * h_, 0.35)).second) continue;
      if (!step_ok(n.p, p, o_.clearance)) continue;
      nodes_.push_back(Node{p, d, g, beta, n.k, id});
      queue_.push(Queued{priority(nodes_.back()), static_cast<int>(nodes_.size()) - 1});
    }
    return -1;
  }

  void trace(int id, Route* route) const {
    std::vector<int> chain;
    for (int i = id; i >= 0; i = nodes_[i].parent) chain.push_back(i);
    std::reverse(chain.begin(), chain.end());
    route->found = true;
    route->length = nodes_[id].g;
    int k = 0;
    for (const int i : chain) {
      route->points.push_back(nodes_[i].p);
      if (nodes_[i].k > k) {  // this node landed on target k
        route->target_index.push_back(static_cast<int>(route->points.size()) - 1);
        k = nodes_[i].k;
      }
    }
  }

  const CollisionWorld& world_;
  const std::vector<Vec3>& targets_;
  Vec3 rail_;
  const RouteSearchOptions& o_;
  double h_, turn_, feed_;
  std::vector<double> rest_, target_clearance_;
  std::vector<Node> nodes_;
  std::priority_queue<Queued> queue_;
  std::unordered_set<std::uint64_t> visited_;
  std::vector<int> candidates_;
};

// Bernstein basis value B_{i,m}(t).
double bernstein(int m, int i, double t) {
  double c = 1.0;
  for (int j = 1; j <= i; ++j) c = c * (m - i + j) / j;
  return c * std::pow(t, i) * std::pow(1.0 - t, m - i);
}

// The point at arc fraction u of route piece [from, to].
Vec3 route_point(const Points& points, int from, int to, double u) {
  double total = 0.0;
  for (int i = from; i < to; ++i) total += (points[i + 1] - points[i]).norm();
  double want = u * total;
  for (int i = from; i < to; ++i) {
    const double len = (points[i + 1] - points[i]).norm();
    if (want <= len || i + 1 == to) return points[i] + (len > 0.0 ? std::min(1.0, want / len) : 0.0) * (points[i + 1] - points[i]);
    want -= len;
  }
  return points[to];
}

}  // namespace

Outcome validate(const RouteSearchOptions& o) {
  using detail::str;
  auto bad = [](const std::string& m) { return Outcome::error(Status::ErrorInvalidParameter, m); };
  if (!(o.turn_fraction > 0.0 && o.turn_fraction <= 1.0)) return bad("route turn_fraction must be in (0, 1] (got " + str(o.turn_fraction) + ")");
  if (o.azimuths < 1) return bad("route azimuths must be >= 1 (got " + str(o.azimuths) + ")");
  if (!(std::isfinite(o.clearance) && o.clearance >= 0.0)) return bad("route clearance must be finite and >= 0 (got " + str(o.clearance) + ")");
  if (!(std::isfinite(o.heuristic_weight) && o.heuristic_weight >= 1.0))
    return bad("route heuristic_weight must be finite and >= 1 (got " + str(o.heuristic_weight) + ")");
  if (o.max_expansions < 1) return bad("route max_expansions must be >= 1 (got " + str(o.max_expansions) + ")");
  return Outcome::success();
}

Outcome search_route(const Manipulator& arm, const CollisionWorld& world, const std::vector<Vec3>& targets,
                     const Vec3& rail_direction, const RouteSearchOptions& options, Route* out) {
  if (out == nullptr) return Outcome::error(Status::ErrorInvalidParameter, "out must not be null");
  if (Outcome ok = validate(arm); !ok.ok()) return ok;
  if (Outcome ok = validate(options); !ok.ok()) return ok;
  if (targets.empty()) return Outcome::error(Status::ErrorInvalidParameter, "at least one target is needed");
  if (targets.size() > 15) return Outcome::error(Status::ErrorInvalidParameter, "at most 15 targets (got " + detail::str(targets.size()) + ")");
  for (const Vec3& t : targets)
    if (!detail::finite(t)) return Outcome::error(Status::ErrorNonFinite, "a target is not finite");
  if (!detail::finite(rail_direction) || rail_direction.norm() < 1e-12)
    return Outcome::error(Status::ErrorInvalidParameter, "rail_direction must be a finite non-zero vector");
  Searcher searcher(arm, world, targets, rail_direction.normalized(), options);
  *out = searcher.run();
  out->turn_fraction = options.turn_fraction;
  return Outcome::success();
}

std::vector<double> fit_route(const AffineMap& map, const Route& route, double* max_deviation,
                              std::vector<double>* target_deviation) {
  constexpr int kSamples = 16;  // per segment, interior
  const int m = map.order, per = m + 1, dim = map.dimension();
  const std::vector<int> ends = target_segments(map);
  const int pieces = std::min<int>(static_cast<int>(ends.size()), static_cast<int>(route.target_index.size()));
  const int segments = pieces > 0 ? ends[pieces - 1] + 1 : 0;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(3 * kSamples * std::max(segments, 1), dim);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(M.rows());
  std::vector<int> row_piece;  // route piece of each sample (3 rows)
  int row = 0;
  for (int k = 0; k < pieces; ++k) {
    const int from = k == 0 ? 0 : route.target_index[k - 1];
    const int to = route.target_index[k];
    const int first = k == 0 ? 0 : ends[k - 1] + 1, count = ends[k] - first + 1;
    // Target k's segments share its route piece at equal arc-length fractions.
    for (int seg = first; seg <= ends[k]; ++seg) {
      for (int sample = 1; sample <= kSamples; ++sample) {
        const double u = static_cast<double>(sample) / (kSamples + 1);
        const Vec3 want = route_point(route.points, from, to, (seg - first + u) / count);
        row_piece.push_back(k);
        for (int axis = 0; axis < 3; ++axis, ++row) {
          rhs[row] = want[axis];
          for (int i = 0; i < per; ++i) {
            const Eigen::Index r = (static_cast<Eigen::Index>(seg) * per + i) * 3 + axis;
            const double w = bernstein(m, i, u);
            M.row(row) += w * map.A.row(r);
            rhs[row] -= w * map.b[r];
          }
        }
      }
    }
  }
  Eigen::VectorXd x = M.colPivHouseholderQr().solve(rhs);
  if (max_deviation != nullptr || target_deviation != nullptr) {
    const Eigen::VectorXd residual = M * x - rhs;
    std::vector<double> worst(std::max(pieces, 0), 0.0);
    for (size_t s = 0; s < row_piece.size(); ++s)
      worst[row_piece[s]] = std::max(worst[row_piece[s]], residual.segment(3 * static_cast<Eigen::Index>(s), 3).norm());
    if (max_deviation != nullptr) *max_deviation = worst.empty() ? 0.0 : *std::max_element(worst.begin(), worst.end());
    if (target_deviation != nullptr) *target_deviation = std::move(worst);
  }
  std::vector<double> out(dim);
  for (int j = 0; j < dim; ++j)
    out[j] = std::isfinite(x[j]) ? std::clamp(x[j], map.lower[j], map.upper[j]) : 0.5 * (map.lower[j] + map.upper[j]);
  return out;
}

std::vector<Vec3> map_targets(const AffineMap& map) {
  std::vector<Vec3> targets;
  if (!validate(map).ok()) return targets;
  std::vector<double> middle(map.dimension());
  for (int j = 0; j < map.dimension(); ++j) middle[j] = 0.5 * (map.lower[j] + map.upper[j]);
  BezierChain ends;
  apply(map, middle.data(), &ends);  // the targets' segment ends, fixed in any sensible map
  for (const int s : target_segments(map)) targets.push_back(ends.segments[s].control_points.back());
  return targets;
}

namespace {

struct Rung { double turn, clearance, weight; };

// The ladder: gentle and roomy first, then tighter turns and less clearance, then shorter.
std::array<Rung, kRouteRungs> route_ladder(const Manipulator& arm) {
  const double d = arm.diameter;
  return {{{0.8, 0.25 * d, 2.0}, {0.95, 0.05 * d, 2.0}, {0.95, 0.05 * d, 1.2}, {0.7, 0.5 * d, 1.5}, {1.0, 0.0, 3.0}}};
}

}  // namespace

Outcome search_route_rung(const Manipulator& arm, const CollisionWorld& world, const std::vector<Vec3>& targets,
                          const Vec3& rail_direction, int rung, Route* out) {
  if (rung < 0 || rung >= kRouteRungs)
    return Outcome::error(Status::ErrorInvalidParameter, "rung must be in [0, " + detail::str(kRouteRungs) + ")");
  const Rung r = route_ladder(arm)[rung];
  RouteSearchOptions o;
  o.turn_fraction = r.turn;
  o.clearance = r.clearance;
  o.heuristic_weight = r.weight;
  if (r.turn == 1.0) o.max_expansions = 60000;
  return search_route(arm, world, targets, rail_direction, o, out);
}

bool take_route(std::vector<Route>* routes, Route route, int count) {
  if (static_cast<int>(routes->size()) >= count || !route.found) return false;
  if (std::any_of(routes->begin(), routes->end(), [&](const Route& x) { return x.points == route.points; })) return false;
  routes->push_back(std::move(route));
  return true;
}

std::vector<Route> search_routes(const Manipulator& arm, const CollisionWorld& world, const std::vector<Vec3>& targets,
                                 const Vec3& rail_direction, int count, long* stats_expansions, int threads, int rungs) {
  std::vector<Route> routes;
  if (stats_expansions != nullptr) *stats_expansions = 0;
  if (count <= 0 || targets.empty()) return routes;
  const int used = std::clamp(rungs, 0, kRouteRungs);
  // The rungs are independent searches: `threads` of them run side by side, and their results
  // are taken in ladder order as one thread would (the ones past the stop are discarded), so
  // the routes do not depend on the thread count.
  const int batch = std::clamp(threads, 1, kRouteRungs);
  std::array<Route, kRouteRungs> found;
  std::array<bool, kRouteRungs> ok{};
  for (int first = 0; first < used; first += batch) {
    if (static_cast<int>(routes.size()) >= count) break;
    const int end = std::min(used, first + batch);
#pragma omp parallel for num_threads(end - first) schedule(static, 1) if (end - first > 1 && !omp_in_parallel())
    for (int r = first; r < end; ++r) ok[r] = search_route_rung(arm, world, targets, rail_direction, r, &found[r]).ok();
    for (int r = first; r < end; ++r) {
      if (static_cast<int>(routes.size()) >= count || !ok[r]) return routes;
      if (stats_expansions != nullptr) *stats_expansions += found[r].expansions;
      take_route(&routes, std::move(found[r]), count);
    }
  }
  return routes;
}

std::vector<std::vector<double>> route_guesses(const Manipulator& arm, const CollisionWorld& world,
                                               const AffineMap& map, const Vec3& rail_direction, int count,
                                               long* stats_expansions, int threads) {
  std::vector<std::vector<double>> guesses;
  if (stats_expansions != nullptr) *stats_expansions = 0;
  if (count <= 0 || !validate(map).ok()) return guesses;
  for (const Route& route : search_routes(arm, world, map_targets(map), rail_direction, count, stats_expansions, threads))
    guesses.push_back(fit_route(map, route));
  return guesses;
}

}  // namespace snakeplan
