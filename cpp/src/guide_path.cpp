#include "snakeplan/guide_path.hpp"

#include <algorithm>
#include <cmath>

#include "bezier_batch.hpp"
#include "validation.hpp"

namespace snakeplan {
namespace {

void append(GuidePath& path, const Vec3& p) {
  const double step = path.points.empty() ? 0.0 : (p - path.points.back()).norm();
  path.arc.push_back(path.arc.empty() ? 0.0 : path.arc.back() + step);
  path.points.push_back(p);
}

// Points [first, first + portions) of a path sized for them: the same values as append(path,
// k == portions ? the end point : bezier_point(curve, k / portions)) for k = 1 .. portions, each a
// stop. The samples and their chords in blocks (bezier_uniform_points, chords_and_points), then
// the running arc length.
void fill_uniform_samples(const BezierCurve& curve, int portions, size_t first, GuidePath& path) {
  constexpr int kBlock = 64;
  alignas(32) double x[kBlock + 1], y[kBlock + 1], z[kBlock + 1], chord[kBlock];  // [0]: the previous point
  Vec3* points = path.points.data();
  double* arc = path.arc.data();
  int* stops = path.stops.data();
  for (size_t index = first; index < first + portions;) {
    const int k0 = static_cast<int>(index - first), count = std::min(kBlock, portions - k0);
    const Vec3& previous = points[index - 1];
    x[0] = previous.x(), y[0] = previous.y(), z[0] = previous.z();
    detail::bezier_uniform_points(curve, k0 + 1, count, portions, x + 1, y + 1, z + 1);
    if (k0 + count == portions) {  // the last sample is the end point itself
      const Vec3& end = curve.control_points.back();
      x[count] = end.x(), y[count] = end.y(), z[count] = end.z();
    }
    detail::chords_and_points(x, y, z, count, chord, points + index);
    double running = arc[index - 1];
#pragma GCC unroll 4
    for (int q = 0; q < count; ++q) arc[index + q] = running += chord[q];
    for (int q = 0; q < count; ++q) stops[index - 1 + q] = static_cast<int>(index) + q;  // stop j is point j + 1
    index += count;
  }
}

// Sub-parameters in (t0, t1] such that no chord exceeds max_spacing.
int refinement_count(const BezierCurve& curve, double t0, double t1, double max_spacing) {
  int count = std::max(1, static_cast<int>(std::ceil(bezier_arc_length(curve, t0, t1) / max_spacing)));
  for (int attempt = 0; attempt < 30; ++attempt) {
    bool fits = true;
    Vec3 prev = bezier_point(curve, t0);
    for (int q = 1; q <= count && fits; ++q) {
      const Vec3 p = bezier_point(curve, t0 + (t1 - t0) * q / count);
      fits = (p - prev).norm() <= max_spacing;
      prev = p;
    }
    if (fits) break;
    count *= 2;
  }
  return count;
}

}  // namespace

Outcome build_guide_path(const BezierChain& chain, const Manipulator& arm,
                         const GuideOptions& options, GuidePath* out) {
  using detail::str;
  if (Outcome ok = validate(arm); !ok.ok()) return ok;
  if (Outcome ok = validate(chain); !ok.ok()) return ok;
  if (options.portions_per_segment < 1)
    return Outcome::error(Status::ErrorInvalidPortions,
                          "portions_per_segment must be >= 1 (got " + str(options.portions_per_segment) + ")");
  if (!std::isfinite(options.max_spacing) || options.max_spacing < 0.0)
    return Outcome::error(Status::ErrorInvalidParameter,
                          "max_spacing must be finite and >= 0 (got " + str(options.max_spacing) + ")");
  if (!detail::finite(options.rail_direction) || options.rail_direction.norm() < 1e-12)
    return Outcome::error(Status::ErrorInvalidParameter, "rail_direction must be a finite non-zero vector");

  // A Bezier curve has zero length exactly when all its control points coincide (the Bernstein
  // basis is linearly independent), which is much cheaper to test than the arc length.
  double spread = 0.0;
  for (const BezierCurve& segment : chain.segments)
    for (const Vec3& p : segment.control_points) spread = std::max(spread, (p - segment.control_points.front()).norm());
  if (!(spread > 1e-12 * arm.link_length))
    return Outcome::error(Status::ErrorDegeneratePath, "the path has zero length (all control points coincide)");

  GuidePath& path = *out;  // every check has passed: build in place, reusing its capacity
  path.rail_direction = options.rail_direction.normalized();
  path.entrance_index = 1;
  path.rest_base_arc = arm.link_length;
  const Vec3 entrance = chain.segments.front().control_points.front();
  // One spare link of rail below the rest position keeps the base strictly inside the polyline.
  const double rail_length = arm.arm_length() + arm.link_length;
  const Vec3 rail_start = entrance - rail_length * path.rail_direction;
  const int portions = options.portions_per_segment;
  const bool uniform = options.sampling == Sampling::UniformT;

  if (uniform && !(options.max_spacing > 0.0)) {
    // The common case, the same values as the loop below: every size known, the vectors resized
    // (no work when they have that size already, as the evaluator's path has) and filled in place.
    const size_t total = 2 + chain.segments.size() * static_cast<size_t>(portions);
    path.points.resize(total);
    path.arc.resize(total);
    path.stops.resize(total - 1);
    path.points[0] = rail_start;
    path.arc[0] = 0.0;
    path.points[1] = entrance;
    path.arc[1] = path.arc[0] + (entrance - rail_start).norm();
    path.stops[0] = 1;
    for (size_t k = 0; k < chain.segments.size(); ++k)
      fill_uniform_samples(chain.segments[k], portions, 2 + k * portions, path);
    return Outcome::success();
  }

  path.points.clear();
  path.arc.clear();
  path.stops.clear();
  append(path, rail_start);
  append(path, entrance);
  path.stops.push_back(1);
  std::vector<double> arc_parameters;  // only arc-length sampling needs a table
  for (const BezierCurve& segment : chain.segments) {
    if (!uniform) arc_parameters = sample_parameters(segment, portions, options.sampling);
    const auto t = [&](int k) { return uniform ? static_cast<double>(k) / portions : arc_parameters[k]; };
    for (int k = 0; k < portions; ++k) {
      const int sub = options.max_spacing > 0.0 ? refinement_count(segment, t(k), t(k + 1), options.max_spacing) : 1;
      for (int q = 1; q < sub; ++q) append(path, bezier_point(segment, t(k) + (t(k + 1) - t(k)) * q / sub));
      append(path, k + 1 == portions ? segment.control_points.back() : bezier_point(segment, t(k + 1)));
      path.stops.push_back(static_cast<int>(path.points.size()) - 1);
    }
  }
  return Outcome::success();
}

Outcome guide_path_from_polyline(const Points& polyline, GuidePath* out) {
  if (polyline.size() < 2)
    return Outcome::error(Status::ErrorTooFewControlPoints, "a polyline needs at least 2 points");
  for (size_t i = 0; i < polyline.size(); ++i)
    if (!detail::finite(polyline[i]))
      return Outcome::error(Status::ErrorNonFinite, "polyline point " + detail::str(i) + " is not finite");
  GuidePath path;
  for (const Vec3& p : polyline) append(path, p);
  if (!(path.arc.back() > 0.0)) return Outcome::error(Status::ErrorDegeneratePath, "the polyline has zero length");
  for (size_t i = 0; i < polyline.size(); ++i) path.stops.push_back(static_cast<int>(i));
  const Vec3 first = polyline[1] - polyline[0];
  path.rail_direction = first.norm() > 0.0 ? first.normalized() : Vec3(0, 0, 1);
  *out = std::move(path);
  return Outcome::success();
}

double max_curve_spacing(const GuidePath& path) {
  double spacing = 0.0;
  for (size_t i = path.entrance_index + 1; i < path.points.size(); ++i)
    spacing = std::max(spacing, path.arc[i] - path.arc[i - 1]);
  return spacing;
}

Vec3 point_at_arc(const GuidePath& path, double s, int* segment) {
  const int last = static_cast<int>(path.points.size()) - 1;
  s = std::clamp(s, 0.0, path.arc.back());
  int j = static_cast<int>(std::upper_bound(path.arc.begin(), path.arc.end(), s) - path.arc.begin()) - 1;
  j = std::clamp(j, 0, last - 1);
  if (segment) *segment = j;
  const double length = path.arc[j + 1] - path.arc[j];
  const double f = length > 0.0 ? (s - path.arc[j]) / length : 0.0;
  return path.points[j] + f * (path.points[j + 1] - path.points[j]);
}

}  // namespace snakeplan
