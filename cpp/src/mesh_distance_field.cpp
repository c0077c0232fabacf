#include "mesh_distance_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace snakeplan::detail {
namespace {

// The largest float not above v (a float lower bound of a double).
float float_below(double v) {
  float f = static_cast<float>(v);
  if (static_cast<double>(f) > v) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}

// Most sphere-tracing steps from each end of a segment before the rest is left to the exact query.
constexpr int kMaxStepsPerEnd = 2;

}  // namespace

MeshDistanceField::MeshDistanceField(const Points& vertices, const std::vector<std::array<int, 3>>& triangles,
                                     const TriangleDistanceTree& tree, const TriangleRayTree* inside, double spacing,
                                     double reach, long max_nodes) {
  if (triangles.empty() || !(spacing > 0.0) || !(reach > 0.0) || max_nodes < 8) return;
  box_lo_ = box_hi_ = vertices[triangles[0][0]];
  for (const auto& t : triangles)
    for (int k : t) {
      box_lo_ = box_lo_.cwiseMin(vertices[k]);
      box_hi_ = box_hi_.cwiseMax(vertices[k]);
    }
  // Far above the rounding of a computed distance (~1e-16 of the coordinates).
  tolerance_ = 1e-9 * ((box_hi_ - box_lo_).norm() + box_lo_.cwiseAbs().maxCoeff() + box_hi_.cwiseAbs().maxCoeff()) + 1e-12;
  // A grid offset by an odd fraction of the spacing, so that nodes rarely sit on a modelled plane.
  const Vec3 extent = (box_hi_ - box_lo_).array() + 2.0 * reach;
  h_ = spacing;
  for (;;) {
    nx_ = static_cast<int>(std::ceil(extent.x() / h_ + 0.37)) + 1;
    ny_ = static_cast<int>(std::ceil(extent.y() / h_ + 0.37)) + 1;
    nz_ = static_cast<int>(std::ceil(extent.z() / h_ + 0.37)) + 1;
    if (static_cast<double>(nx_) * ny_ * nz_ <= static_cast<double>(max_nodes)) break;
    h_ *= 1.25;
  }
  inv_h_ = 1.0 / h_;
  reach_ = reach;
  origin_ = box_lo_.array() - reach - 0.37 * h_;
  values_.resize(static_cast<size_t>(nx_) * ny_ * nz_);
  const double inf = std::numeric_limits<double>::infinity();
  for (int k = 0; k < nz_; ++k)
    for (int j = 0; j < ny_; ++j) {
      double previous = inf;  // the exact distance at the previous node of the row, if below reach
      for (int i = 0; i < nx_; ++i) {
        const Vec3 p = origin_ + h_ * Vec3(i, j, k);
        // |d(p) - d(previous node)| <= h: a cutoff just above d(previous) + h prunes the search
        // from the start; the tree returns the exact distance below its cutoff, else >= it.
        const double cutoff = std::min(reach, previous + h_ + 2.0 * tolerance_);
        const double r = tree.distance(vertices, triangles, p, p, cutoff);
        const bool exact = r < cutoff;
        previous = exact ? r : inf;
        double value = std::min(r, reach);  // <= the unsigned distance
        // Near the surface -r is a bound either way (sd >= -d >= -r); farther, a closed mesh's
        // inside says which.
        const bool in_box = ((p - box_lo_).minCoeff() >= -tolerance_) && ((box_hi_ - p).minCoeff() >= -tolerance_);
        if (r < h_) {
          value = -r;
        } else if (inside != nullptr && in_box && inside_by_parity(*inside, vertices, triangles, p)) {
          value = exact ? -r : -inf;  // -d >= -r when r is a computed triangle distance
        }
        values_[(static_cast<size_t>(k) * ny_ + j) * nx_ + i] = float_below(value);
      }
    }
}

double MeshDistanceField::quick_bound(const Vec3& p) const {
  const Vec3 q = (p - origin_) * inv_h_;
  const int i = static_cast<int>(std::clamp(q.x(), 0.0, nx_ - 1.0) + 0.5);
  const int j = static_cast<int>(std::clamp(q.y(), 0.0, ny_ - 1.0) + 0.5);
  const int k = static_cast<int>(std::clamp(q.z(), 0.0, nz_ - 1.0) + 0.5);
  const Vec3 node = origin_ + h_ * Vec3(i, j, k);
  return static_cast<double>(values_[(static_cast<size_t>(k) * ny_ + j) * nx_ + i]) - (p - node).norm() - tolerance_;
}

double MeshDistanceField::upper_estimate(const Vec3& p) const {
  const double none = std::numeric_limits<double>::infinity();
  if (values_.empty()) return none;
  // Trilinear in the cell of p clamped into the grid, plus the distance from p to that point.
  const Vec3 q = (p - origin_) * inv_h_;
  const Vec3 c(std::clamp(q.x(), 0.0, nx_ - 1.0), std::clamp(q.y(), 0.0, ny_ - 1.0), std::clamp(q.z(), 0.0, nz_ - 1.0));
  const int i = std::min(static_cast<int>(c.x()), nx_ - 2), j = std::min(static_cast<int>(c.y()), ny_ - 2),
            k = std::min(static_cast<int>(c.z()), nz_ - 2);
  const Vec3 f = c - Vec3(i, j, k);
  const float* base = &values_[(static_cast<size_t>(k) * ny_ + j) * nx_ + i];
  const size_t row = static_cast<size_t>(nx_), slice = static_cast<size_t>(nx_) * ny_;
  const double cap = (1.0 - 1e-6) * reach_;
  double estimate = 0.0;
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx) {
        const double v = std::abs(static_cast<double>(base[dz * slice + dy * row + dx]));
        if (!(v < cap)) return none;  // capped, or inside and not searched: no estimate
        estimate += (dx ? f.x() : 1.0 - f.x()) * (dy ? f.y() : 1.0 - f.y()) * (dz ? f.z() : 1.0 - f.z()) * v;
      }
  return estimate + h_ * (q - c).norm();
}

double MeshDistanceField::lower_bound(const Vec3& p) const {
  // The cell's 8 corners (of the point clamped into the grid): each gives v(n) - |p - n|.
  const Vec3 q = (p - origin_) * inv_h_;
  const int i = static_cast<int>(std::clamp(q.x(), 0.0, nx_ - 2.0));
  const int j = static_cast<int>(std::clamp(q.y(), 0.0, ny_ - 2.0));
  const int k = static_cast<int>(std::clamp(q.z(), 0.0, nz_ - 2.0));
  const Vec3 corner = origin_ + h_ * Vec3(i, j, k);
  const Vec3 r = p - corner;
  const double x2[2] = {r.x() * r.x(), (r.x() - h_) * (r.x() - h_)};
  const double y2[2] = {r.y() * r.y(), (r.y() - h_) * (r.y() - h_)};
  const double z2[2] = {r.z() * r.z(), (r.z() - h_) * (r.z() - h_)};
  const float* base = &values_[(static_cast<size_t>(k) * ny_ + j) * nx_ + i];
  const size_t row = static_cast<size_t>(nx_), slice = static_cast<size_t>(nx_) * ny_;
  double bound = -std::numeric_limits<double>::infinity();
#if defined(__SSE2__)
  // The same corner values, two square roots at a time (sqrtpd rounds as sqrtsd: correctly), the
  // same maximum in the same order.
  const __m128d xx = _mm_loadu_pd(x2);
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy) {
      double root[2];  // sqrt((x2[dx] + y2[dy]) + z2[dz]), dx = 0, 1
      _mm_storeu_pd(root, _mm_sqrt_pd(_mm_add_pd(_mm_add_pd(xx, _mm_set1_pd(y2[dy])), _mm_set1_pd(z2[dz]))));
      const float* v = &base[dz * slice + dy * row];
      bound = std::max(bound, static_cast<double>(v[0]) - root[0]);
      bound = std::max(bound, static_cast<double>(v[1]) - root[1]);
    }
#else
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx)
        bound = std::max(bound, static_cast<double>(base[dz * slice + dy * row + dx]) - std::sqrt(x2[dx] + y2[dy] + z2[dz]));
#endif
  // Outside the mesh's box: at least the distance to the box.
  const Vec3 gap = (box_lo_ - p).cwiseMax(p - box_hi_).cwiseMax(0.0);
  if (gap.maxCoeff() > 0.0) bound = std::max(bound, gap.norm());
  return bound - tolerance_;
}

bool MeshDistanceField::clears(const Vec3& a, const Vec3& b, double t, double* s0, double* s1) const {
  const Vec3 d = b - a;
  const double length = d.norm();
  *s0 = 0.0;
  *s1 = length;
  if (values_.empty() || !(t > 0.0)) return false;
  const Vec3 u = length > 0.0 ? Vec3(d / length) : Vec3::Zero();
  // Every point within r = lower_bound(x) - t of x has sd >= t (1-Lipschitz): step by r.
  // Far links first: the midpoint's ball may hold the whole segment.
  if (quick_bound(0.5 * (a + b)) - t >= 0.5 * length) return true;
  double lo = 0.0;
  // The nearest node's bound first, the cell's corners when that is not enough.
  const auto step_at = [&](const Vec3& x) {
    const double r = quick_bound(x) - t;
    return r > h_ ? r : std::max(r, lower_bound(x) - t);
  };
  for (int step = 0; step < kMaxStepsPerEnd; ++step) {
    const double r = step_at(a + lo * u);
    if (!(r > 0.0)) break;
    if (lo + r >= length) return true;
    lo += r;
  }
  double hi = length;
  for (int step = 0; step < kMaxStepsPerEnd; ++step) {
    const double r = step_at(a + hi * u);
    if (!(r > 0.0)) break;
    if (hi - r <= lo) return true;
    hi -= r;
  }
  *s0 = lo;
  *s1 = hi;
  return false;
}

}  // namespace snakeplan::detail
