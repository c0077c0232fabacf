#include "snakeplan/affine_map.hpp"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>

#include "validation.hpp"

namespace snakeplan {
namespace {

Outcome mismatch(const std::string& message) { return Outcome::error(Status::ErrorDimensionMismatch, message); }

}  // namespace

Outcome validate(const AffineMap& map) {
  using detail::str;
  if (map.num_segments < 1)
    return Outcome::error(Status::ErrorInvalidParameter, "map.num_segments must be >= 1 (got " + str(map.num_segments) + ")");
  if (map.order < 1 || map.order > kMaxBezierOrder)
    return Outcome::error(Status::ErrorInvalidParameter, "map.order must be in [1, " + str(kMaxBezierOrder) +
                                                             "] (got " + str(map.order) + ")");
  const Eigen::Index rows = static_cast<Eigen::Index>(map.num_points()) * 3;
  if (map.A.rows() != rows)
    return mismatch("map.A has " + str(map.A.rows()) + " rows, expected num_segments * (order + 1) * 3 = " + str(rows));
  if (map.b.size() != rows) return mismatch("map.b has " + str(map.b.size()) + " entries, expected " + str(rows));
  if (map.A.cols() < 1) return mismatch("map.A has no columns: the map has no free variables");
  const size_t dim = static_cast<size_t>(map.A.cols());
  if (map.lower.size() != dim || map.upper.size() != dim)
    return mismatch("map.lower and map.upper must have " + str(dim) + " entries (the columns of map.A), got " +
                    str(map.lower.size()) + " and " + str(map.upper.size()));
  if (!map.A.allFinite()) return Outcome::error(Status::ErrorNonFinite, "map.A has a non-finite entry");
  if (!map.b.allFinite()) return Outcome::error(Status::ErrorNonFinite, "map.b has a non-finite entry");
  if (!map.variable_names.empty() && map.variable_names.size() != dim)
    return mismatch("map.variable_names must be empty or have " + str(dim) + " entries, got " +
                    str(map.variable_names.size()));
  for (size_t j = 0; j < dim; ++j) {
    if (!std::isfinite(map.lower[j])) return Outcome::error(Status::ErrorNonFinite, "map.lower[" + str(j) + "] is not finite");
    if (!std::isfinite(map.upper[j])) return Outcome::error(Status::ErrorNonFinite, "map.upper[" + str(j) + "] is not finite");
    if (!(map.lower[j] < map.upper[j]))
      return Outcome::error(Status::ErrorInvalidParameter, "map bounds are empty or inverted for variable " + str(j) +
                                                               ": lower " + str(map.lower[j]) + " must be < upper " +
                                                               str(map.upper[j]));
  }
  const double scale = 1.0 + map.A.cwiseAbs().maxCoeff() + map.b.cwiseAbs().maxCoeff();
  for (int k = 1; k < map.num_segments; ++k) {
    const Eigen::Index end = (static_cast<Eigen::Index>(k) * (map.order + 1) - 1) * 3;
    const Eigen::Index start = end + 3;
    const double gap = (map.A.middleRows(end, 3) - map.A.middleRows(start, 3)).cwiseAbs().maxCoeff() +
                       (map.b.segment(end, 3) - map.b.segment(start, 3)).cwiseAbs().maxCoeff();
    if (gap > 1e-12 * scale)
      return Outcome::error(Status::ErrorDiscontinuousChain, "map: segment " + str(k - 1) + " does not end where segment " +
                                                                 str(k) + " starts (their rows in A and b differ)");
  }
  for (const ApproachConstraint& c : map.approaches)
    if (Outcome ok = validate(c, map.num_segments); !ok.ok()) return ok;
  for (size_t k = 0; k < map.target_segments.size(); ++k) {
    const int s = map.target_segments[k];
    const int before = k == 0 ? -1 : map.target_segments[k - 1];
    if (s <= before || s >= map.num_segments)
      return Outcome::error(Status::ErrorInvalidParameter, "map.target_segments[" + str(k) + "] = " + str(s) +
                                                               " must increase and be < num_segments " + str(map.num_segments));
  }
  if (!map.target_segments.empty() && map.target_segments.back() != map.num_segments - 1)
    return Outcome::error(Status::ErrorInvalidParameter, "map.target_segments must end with the last segment (" +
                                                             str(map.num_segments - 1) + ")");
  return Outcome::success();
}

void apply(const AffineMap& map, const double* x, BezierChain* chain) {
  const int per = map.order + 1;
  chain->segments.resize(map.num_segments);
  const Eigen::Index dim = map.A.cols();
  for (int k = 0; k < map.num_segments; ++k) {
    Points& points = chain->segments[k].control_points;
    points.resize(per);
    for (int i = 0; i < per; ++i) {
      for (int axis = 0; axis < 3; ++axis) {
        const Eigen::Index row = (static_cast<Eigen::Index>(k) * per + i) * 3 + axis;
        double value = map.b[row];
        for (Eigen::Index j = 0; j < dim; ++j) value += map.A(row, j) * x[j];
        points[i][axis] = value;
      }
    }
  }
}

std::vector<double> fit_decision_vector(const AffineMap& map, const BezierChain& segments) {
  const int per = map.order + 1;
  Eigen::VectorXd wanted = map.b;
  for (int k = 0; k < map.num_segments && k < static_cast<int>(segments.segments.size()); ++k)
    for (int i = 0; i < per && i < static_cast<int>(segments.segments[k].control_points.size()); ++i)
      wanted.segment((static_cast<Eigen::Index>(k) * per + i) * 3, 3) = segments.segments[k].control_points[i];
  const Eigen::VectorXd x = map.A.colPivHouseholderQr().solve(wanted - map.b);
  std::vector<double> out(x.size());
  for (Eigen::Index j = 0; j < x.size(); ++j)
    out[j] = std::isfinite(x[j]) ? std::clamp(x[j], map.lower[j], map.upper[j]) : 0.5 * (map.lower[j] + map.upper[j]);
  return out;
}

Outcome chain_map(const ChainSpec& spec, AffineMap* out) {
  using detail::str;
  if (out == nullptr) return Outcome::error(Status::ErrorInvalidParameter, "out must not be null");
  if (spec.targets.empty()) return Outcome::error(Status::ErrorInvalidParameter, "targets: at least one target is needed");
  if (!detail::finite(spec.entrance)) return Outcome::error(Status::ErrorNonFinite, "entrance is not finite");
  for (size_t k = 0; k < spec.targets.size(); ++k)
    if (!detail::finite(spec.targets[k]))
      return Outcome::error(Status::ErrorNonFinite, "targets[" + str(k) + "] is not finite");
  if (!detail::finite(spec.lower) || !detail::finite(spec.upper))
    return Outcome::error(Status::ErrorNonFinite, "box corners are not finite");
  for (int a = 0; a < 3; ++a)
    if (!(spec.lower[a] < spec.upper[a]))
      return Outcome::error(Status::ErrorInvalidWorkspace, "box is empty or inverted on axis " + str(a) + ": min " +
                                                               str(spec.lower[a]) + " must be < max " + str(spec.upper[a]));
  const int m = spec.order;
  if (m < 2 || m > kMaxBezierOrder)
    return Outcome::error(Status::ErrorInvalidParameter, "order must be in [2, " + str(kMaxBezierOrder) +
                                                             "] (an interior control point is needed; got " + str(m) + ")");
  if (spec.tangent_entry && (!detail::finite(spec.rail_direction) || spec.rail_direction.norm() < 1e-12))
    return Outcome::error(Status::ErrorInvalidParameter, "rail_direction must be a finite non-zero vector");
  const int targets = static_cast<int>(spec.targets.size());
  if (!spec.approaches.empty() && static_cast<int>(spec.approaches.size()) != targets)
    return Outcome::error(Status::ErrorDimensionMismatch, "approaches must be empty or one per target (got " +
                                                              str(spec.approaches.size()) + " for " + str(targets) + ")");
  if (!spec.via_points.empty() && static_cast<int>(spec.via_points.size()) != targets)
    return Outcome::error(Status::ErrorDimensionMismatch, "via_points must be empty or one count per target (got " +
                                                              str(spec.via_points.size()) + " for " + str(targets) + ")");
  for (size_t k = 0; k < spec.via_points.size(); ++k)
    if (spec.via_points[k] < 0 || spec.via_points[k] > kMaxViaPoints)
      return Outcome::error(Status::ErrorInvalidParameter, "via_points[" + str(k) + "] must be in [0, " + str(kMaxViaPoints) +
                                                               "] (got " + str(spec.via_points[k]) + ")");
  if (!std::isfinite(spec.min_approach_length) || spec.min_approach_length < 0.0)
    return Outcome::error(Status::ErrorInvalidParameter, "min_approach_length must be finite and >= 0 (got " +
                                                             str(spec.min_approach_length) + ")");
  const TargetApproach none;
  auto approach = [&](int k) -> const TargetApproach& { return spec.approaches.empty() ? none : spec.approaches[k]; };
  // Segment layout: target k's via points, then the segment ending at target k.
  std::vector<int> target_of;      // target each segment leads to
  std::vector<int> via_of;         // via number (from 0) the segment ends at, or -1 at the target
  std::vector<int> ends;           // the segment ending at each target
  for (int k = 0; k < targets; ++k) {
    const int vias = spec.via_points.empty() ? 0 : spec.via_points[k];
    for (int j = 0; j <= vias; ++j) {
      target_of.push_back(k);
      via_of.push_back(j < vias ? j : -1);
    }
    ends.push_back(static_cast<int>(target_of.size()) - 1);
  }
  const int segments = static_cast<int>(target_of.size());
  for (int k = 0; k < targets; ++k) {
    const std::string name = "targets[" + str(k) + "]";
    if (Outcome ok = validate(approach(k), name); !ok.ok()) return ok;
    // The last inner point P_{k,m-1} must be free: with m = 2 it is fixed by C1 (a segment
    // after the first) or by the tangent entry (the first).
    if (approach(k).has_direction() && m == 2 && (ends[k] > 0 || spec.tangent_entry))
      return Outcome::error(Status::ErrorInvalidParameter, name + ": an approach direction needs order >= 3 here " +
                                                               "(with order 2 the segment's only inner point is fixed " +
                                                               (ends[k] > 0 ? "by the C1 junction)" : "by the tangent entry)"));
  }

  AffineMap map;
  map.num_segments = segments;
  map.order = m;
  map.A = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(segments) * (m + 1) * 3, 3 * m * segments);
  map.b = Eigen::VectorXd::Zero(map.A.rows());
  auto row = [m](int s, int i) { return static_cast<Eigen::Index>((s * (m + 1) + i) * 3); };
  int column = 0;
  auto add_variable = [&](const std::string& name, double lower, double upper) {
    map.variable_names.push_back(name);
    map.lower.push_back(lower);
    map.upper.push_back(upper);
    return column++;
  };
  auto free_point = [&](int s, int i, const std::string& name) {
    map.A.block(row(s, i), column, 3, 3).setIdentity();
    for (int a = 0; a < 3; ++a) add_variable(name + "." + "xyz"[a], spec.lower[a], spec.upper[a]);
  };
  auto tip = [&](int k) { return approach(k).tip_point(spec.targets[k]); };
  for (int s = 0; s < segments; ++s) {
    const int k = target_of[s];
    // Named by target and the segment's place among target k's pieces (plain chains: Pk,i).
    const int piece = s - (k == 0 ? 0 : ends[k - 1] + 1);
    const std::string point_prefix = "P" + str(k + 1) + (piece > 0 ? "." + str(piece + 1) : "") + ",";
    if (s == 0) {
      map.b.segment(row(0, 0), 3) = spec.entrance;
    } else {  // starts where the previous segment ends (a target, or a free via point)
      map.A.middleRows(row(s, 0), 3) = map.A.middleRows(row(s - 1, m), 3);
      map.b.segment(row(s, 0), 3) = map.b.segment(row(s - 1, m), 3);
    }
    const bool at_target = via_of[s] < 0;
    for (int i = 1; i < m; ++i) {
      if (i == 1 && s > 0) {  // C1 at the junction (Eq. 18)
        map.A.middleRows(row(s, 1), 3) = 2.0 * map.A.middleRows(row(s - 1, m), 3) - map.A.middleRows(row(s - 1, m - 1), 3);
        map.b.segment(row(s, 1), 3) = 2.0 * map.b.segment(row(s - 1, m), 3) - map.b.segment(row(s - 1, m - 1), 3);
      } else if (i == 1 && spec.tangent_entry) {
        const Vec3 rail = spec.rail_direction.normalized();
        const double reach = ((spec.upper - spec.entrance).cwiseProduct(rail.cwiseAbs())).maxCoeff();
        if (!(reach > 0.0))
          return Outcome::error(Status::ErrorInvalidWorkspace, "the box does not extend from the entrance along rail_direction");
        map.A.block(row(0, 1), add_variable("P1,1.h", 0.0, reach), 3, 1) = rail;
        map.b.segment(row(0, 1), 3) = spec.entrance;
      } else if (i == m - 1 && at_target && approach(k).has_direction()) {
        const TargetApproach& how = approach(k);
        const Vec3 a = how.unit(), end = tip(k);
        double reach = 0.0;  // how far the box extends behind the tip point, against a
        for (int axis = 0; axis < 3; ++axis)
          reach += std::max((spec.upper[axis] - end[axis]) * -a[axis], (spec.lower[axis] - end[axis]) * -a[axis]);
        if (!(reach > 0.0))
          return Outcome::error(Status::ErrorInvalidWorkspace, "targets[" + str(k) + "]: the box does not extend behind "
                                                               "the tip point " + str(end) + " against the approach " + str(a));
        const std::string name = point_prefix + str(i);
        map.b.segment(row(s, i), 3) = end;
        map.A.block(row(s, i), add_variable(name + ".h", std::min(spec.min_approach_length, 0.5 * reach), reach), 3, 1) = -a;
        if (how.tolerance > 0.0) {
          const Vec3 helper = std::abs(a.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
          const Vec3 e1 = a.cross(helper).normalized(), e2 = a.cross(e1);
          const double side = reach * std::min(std::tan(how.tolerance), 10.0);
          map.A.block(row(s, i), add_variable(name + ".u", -side, side), 3, 1) = e1;
          map.A.block(row(s, i), add_variable(name + ".v", -side, side), 3, 1) = e2;
          map.approaches.push_back(ApproachConstraint{s, a, how.tolerance});
        }
      } else {
        free_point(s, i, point_prefix + str(i));
      }
    }
    if (at_target) {
      map.b.segment(row(s, m), 3) = tip(k);
    } else {
      free_point(s, m, "V" + str(k + 1) + "," + str(via_of[s] + 1));
    }
  }
  map.A.conservativeResize(Eigen::NoChange, column);
  if (segments != targets) map.target_segments = ends;
  *out = std::move(map);
  return Outcome::success();
}

std::vector<int> target_segments(const AffineMap& map) {
  if (!map.target_segments.empty()) return map.target_segments;
  std::vector<int> ends(map.num_segments);
  for (int k = 0; k < map.num_segments; ++k) ends[k] = k;
  return ends;
}

Outcome single_target_map(const Vec3& entrance, const Vec3& target, const Vec3& box_min, const Vec3& box_max,
                          int order, bool tangent_entry, const Vec3& rail_direction, AffineMap* out) {
  ChainSpec spec;
  spec.entrance = entrance;
  spec.targets = {target};
  spec.order = order;
  spec.lower = box_min;
  spec.upper = box_max;
  spec.tangent_entry = tangent_entry;
  spec.rail_direction = rail_direction;
  return chain_map(spec, out);
}

}  // namespace snakeplan
