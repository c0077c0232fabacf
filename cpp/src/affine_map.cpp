#include "snakeplan/affine_map.hpp"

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

  const int segments = static_cast<int>(spec.targets.size());
  const int dim = (spec.tangent_entry ? 1 : 3) + 3 * (m - 2) * segments;
  AffineMap map;
  map.num_segments = segments;
  map.order = m;
  map.A = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(segments) * (m + 1) * 3, dim);
  map.b = Eigen::VectorXd::Zero(map.A.rows());
  auto row = [m](int k, int i) { return static_cast<Eigen::Index>((k * (m + 1) + i) * 3); };
  int column = 0;
  auto free_point = [&](int k, int i) {
    map.A.block(row(k, i), column, 3, 3).setIdentity();
    for (int a = 0; a < 3; ++a) {
      map.variable_names.push_back("P" + str(k + 1) + "," + str(i) + "." + "xyz"[a]);
      map.lower.push_back(spec.lower[a]);
      map.upper.push_back(spec.upper[a]);
    }
    column += 3;
  };
  for (int k = 0; k < segments; ++k) {
    map.b.segment(row(k, 0), 3) = k == 0 ? spec.entrance : spec.targets[k - 1];
    if (k > 0) {  // C1 at the junction (Eq. 18)
      map.A.middleRows(row(k, 1), 3) = 2.0 * map.A.middleRows(row(k - 1, m), 3) - map.A.middleRows(row(k - 1, m - 1), 3);
      map.b.segment(row(k, 1), 3) = 2.0 * map.b.segment(row(k - 1, m), 3) - map.b.segment(row(k - 1, m - 1), 3);
    } else if (spec.tangent_entry) {
      const Vec3 rail = spec.rail_direction.normalized();
      const double reach = ((spec.upper - spec.entrance).cwiseProduct(rail.cwiseAbs())).maxCoeff();
      if (!(reach > 0.0))
        return Outcome::error(Status::ErrorInvalidWorkspace, "the box does not extend from the entrance along rail_direction");
      map.A.block(row(0, 1), column++, 3, 1) = rail;
      map.b.segment(row(0, 1), 3) = spec.entrance;
      map.variable_names.push_back("P1,1.h");
      map.lower.push_back(0.0);
      map.upper.push_back(reach);
    } else {
      free_point(0, 1);
    }
    for (int i = 2; i < m; ++i) free_point(k, i);
    map.b.segment(row(k, m), 3) = spec.targets[k];
  }
  *out = std::move(map);
  return Outcome::success();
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
