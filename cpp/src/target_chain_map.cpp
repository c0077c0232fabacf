#include "snakeplan/target_chain_map.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "validation.hpp"

namespace snakeplan {
namespace {

using detail::str;

// A control point as coefficients over the decision columns plus a constant.
struct PointExpr {
  Eigen::MatrixXd coef;  // 3 x max_columns
  Vec3 constant = Vec3::Zero();
};

class Columns {
 public:
  explicit Columns(int max_columns) : max_(max_columns) {}
  PointExpr fixed(const Vec3& p) const { return {Eigen::MatrixXd::Zero(3, max_), p}; }
  // `origin` + sum of free numbers times `directions`, each number in its own bounds.
  int add(double lower, double upper) {
    lower_.push_back(lower);
    upper_.push_back(upper);
    return static_cast<int>(lower_.size()) - 1;
  }
  PointExpr free_point(const Vec3& lo, const Vec3& hi) {
    PointExpr e = fixed(Vec3::Zero());
    for (int a = 0; a < 3; ++a) e.coef(a, add(lo[a], hi[a])) = 1.0;
    return e;
  }
  int count() const { return static_cast<int>(lower_.size()); }
  std::vector<double>& lower() { return lower_; }
  std::vector<double>& upper() { return upper_; }

 private:
  int max_;
  std::vector<double> lower_, upper_;
};

// Farthest the box extends from p along d (>= 0 when p is in the box).
double reach_along(const Vec3& p, const Vec3& d, const Vec3& lo, const Vec3& hi) {
  double reach = 0.0;
  for (int a = 0; a < 3; ++a) reach += std::max((hi[a] - p[a]) * d[a], (lo[a] - p[a]) * d[a]);
  return reach;
}

// Two unit vectors completing a to an orthonormal basis.
void lateral_basis(const Vec3& a, Vec3* e1, Vec3* e2) {
  const Vec3 helper = std::abs(a.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  *e1 = a.cross(helper).normalized();
  *e2 = a.cross(*e1);
}

}  // namespace

Outcome target_chain_map(const Vec3& entrance, const std::vector<ChainTarget>& targets,
                         const TargetChainOptions& o, AffineMap* out) {
  if (out == nullptr) return Outcome::error(Status::ErrorInvalidParameter, "out must not be null");
  if (!detail::finite(entrance)) return Outcome::error(Status::ErrorNonFinite, "entrance is not finite");
  if (targets.empty()) return Outcome::error(Status::ErrorInvalidParameter, "targets: at least one target is needed");
  const int m = o.order;
  if (m < 2 || m > kMaxBezierOrder)
    return Outcome::error(Status::ErrorInvalidParameter, "order must be in [2, " + str(kMaxBezierOrder) + "] (got " +
                                                             str(m) + ")");
  if (!detail::finite(o.box_min) || !detail::finite(o.box_max))
    return Outcome::error(Status::ErrorNonFinite, "box corners are not finite");
  for (int a = 0; a < 3; ++a)
    if (!(o.box_min[a] < o.box_max[a]))
      return Outcome::error(Status::ErrorInvalidWorkspace, "box is empty or inverted on axis " + str(a));
  if (o.tangent_entry && (!detail::finite(o.rail_direction) || o.rail_direction.norm() < 1e-12))
    return Outcome::error(Status::ErrorInvalidParameter, "rail_direction must be a finite non-zero vector");
  if (!std::isfinite(o.min_approach_length) || o.min_approach_length < 0.0)
    return Outcome::error(Status::ErrorInvalidParameter, "min_approach_length must be finite and >= 0 (got " +
                                                             str(o.min_approach_length) + ")");
  for (size_t k = 0; k < targets.size(); ++k) {
    const std::string name = "targets[" + str(k) + "]";
    if (Outcome ok = validate(targets[k], name); !ok.ok()) return ok;
    if (!targets[k].has_approach()) continue;
    // The last inner point P_{k,m-1} must be free: for k > 0 with m = 2 it is fixed by C1, for
    // k = 0 with m = 2 and tangent_entry it is on the rail.
    if (m == 2 && (k > 0 || o.tangent_entry))
      return Outcome::error(Status::ErrorInvalidParameter, name + ": an approach direction needs order >= 3 here " +
                                                               "(with order 2 the segment's only inner point is fixed " +
                                                               (k > 0 ? "by the C1 junction)" : "by the tangent entry)"));
  }

  const int segments = static_cast<int>(targets.size());
  Columns columns(segments * (m - 1) * 3);
  std::vector<std::vector<PointExpr>> points(segments);
  AffineMap map;
  map.num_segments = segments;
  map.order = m;
  for (int k = 0; k < segments; ++k) {
    const ChainTarget& target = targets[k];
    const Vec3 start = k == 0 ? entrance : targets[k - 1].tip_point();
    const Vec3 end = target.tip_point();
    std::vector<PointExpr>& p = points[k];
    p.push_back(columns.fixed(start));
    for (int i = 1; i < m; ++i) {
      const bool last_inner = i == m - 1;
      if (i == 1 && k == 0 && o.tangent_entry) {
        const Vec3 rail = o.rail_direction.normalized();
        const double reach = reach_along(entrance, rail, o.box_min, o.box_max);
        if (!(reach > 0.0))
          return Outcome::error(Status::ErrorInvalidWorkspace, "the box does not extend from the entrance along rail_direction");
        PointExpr e = columns.fixed(entrance);
        e.coef.col(columns.add(0.0, reach)) = rail;
        p.push_back(std::move(e));
      } else if (i == 1 && k > 0) {  // C1: P_{k,1} = 2 P_{k-1,m} - P_{k-1,m-1}
        const PointExpr& a = points[k - 1][m];
        const PointExpr& b = points[k - 1][m - 1];
        p.push_back({2.0 * a.coef - b.coef, 2.0 * a.constant - b.constant});
      } else if (last_inner && target.has_approach()) {
        const Vec3 a = target.direction();
        const double reach = reach_along(end, -a, o.box_min, o.box_max);
        if (!(reach > 0.0))
          return Outcome::error(Status::ErrorInvalidWorkspace, "targets[" + str(k) + "]: the box does not extend behind the "
                                                               "tip point " + str(end) + " against the approach " + str(a));
        PointExpr e = columns.fixed(end);
        e.coef.col(columns.add(std::min(o.min_approach_length, 0.5 * reach), reach)) = -a;
        if (target.tolerance > 0.0) {
          Vec3 e1, e2;
          lateral_basis(a, &e1, &e2);
          const double side = reach * std::min(std::tan(target.tolerance), 10.0);
          e.coef.col(columns.add(-side, side)) = e1;
          e.coef.col(columns.add(-side, side)) = e2;
          map.approaches.push_back(ApproachConstraint{k, a, target.tolerance});
        }
        p.push_back(std::move(e));
      } else {
        p.push_back(columns.free_point(o.box_min, o.box_max));
      }
    }
    p.push_back(columns.fixed(end));
  }

  const int dim = columns.count();
  const Eigen::Index rows = static_cast<Eigen::Index>(segments) * (m + 1) * 3;
  map.A = Eigen::MatrixXd::Zero(rows, dim);
  map.b = Eigen::VectorXd::Zero(rows);
  for (int k = 0; k < segments; ++k)
    for (int i = 0; i <= m; ++i) {
      const Eigen::Index row = (static_cast<Eigen::Index>(k) * (m + 1) + i) * 3;
      map.A.middleRows(row, 3) = points[k][i].coef.leftCols(dim);
      map.b.segment(row, 3) = points[k][i].constant;
    }
  map.lower = std::move(columns.lower());
  map.upper = std::move(columns.upper());
  *out = std::move(map);
  return Outcome::success();
}

}  // namespace snakeplan
