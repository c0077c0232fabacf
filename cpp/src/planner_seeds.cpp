// Arch-shaped initial guesses: up from a segment's start, over at some height, down to its end.
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

#include "snakeplan/planner_seeds.hpp"

namespace snakeplan {
namespace {

// A tilted-leg arch, in units of the segment's horizontal span L: legs of length `leg` * L
// leaving the start at `depart` degrees from the rail direction (toward the end) and reaching
// the end at `arrive` degrees; the middle `height` * L above the ends' mean height, bowed
// sideways by `bow` * L. Leaving tilted, not straight up, clears an obstacle right above the hole.
struct TiltedArch {
  double leg, depart_deg, height, arrive_deg, bow;
};

// A lifted-chord arch: the interior control points on the chord, lifted to `height` (fraction of
// the box height above its floor) and bowed sideways by `bow` * L. Unlike the tilted legs it
// also gives a shape to segments with no horizontal span (a target straight above a start).
struct LiftedChord {
  double height, bow;
};

struct ArchShape {
  bool tilted;
  TiltedArch tilt;
  LiftedChord chord;
};

constexpr ArchShape tilted(double leg, double depart, double height, double arrive, double bow) {
  return {true, {leg, depart, height, arrive, bow}, {0, 0}};
}
constexpr ArchShape lifted(double height, double bow) { return {false, {0, 0, 0, 0, 0}, {height, bow}}; }

// The two kinds alternate so that any share of the swarm gets both; the most generally useful
// of each kind come first.
constexpr std::array<ArchShape, 15> kShapes = {{
    tilted(0.5, 20, 0.55, 20, 0.0), lifted(0.5, 0.0),  tilted(0.4, 20, 0.7, 0, 0.0),    lifted(0.7, 0.0),
    tilted(0.5, 20, 0.4, 40, 0.0),  lifted(0.35, 0.0), tilted(0.4, 35, 0.55, 20, 0.0),  lifted(0.85, 0.0),
    tilted(0.5, 20, 0.55, 20, 0.2), lifted(0.6, 0.0),  tilted(0.5, 20, 0.55, 20, -0.2), lifted(0.5, 0.3),
    tilted(0.3, 35, 0.4, 40, 0.0),  lifted(0.5, -0.3), tilted(0.4, 0, 0.55, 0, 0.0),
}};

BezierCurve tilted_arch(const Vec3& start, const Vec3& end, int order, const TiltedArch& shape, const Vec3& up,
                        double min_span) {
  const Vec3 chord = end - start;
  Vec3 along = chord - chord.dot(up) * up;  // horizontal direction start -> end
  const double span = std::max(along.norm(), min_span);
  along = along.norm() > 1e-9 ? along.normalized() : up.unitOrthogonal();
  const Vec3 across = up.cross(along);
  const double rad = kPi / 180.0;
  const Vec3 first = start + shape.leg * span * (std::cos(shape.depart_deg * rad) * up + std::sin(shape.depart_deg * rad) * along);
  const Vec3 last = end + shape.leg * span * (std::cos(shape.arrive_deg * rad) * up - std::sin(shape.arrive_deg * rad) * along);
  const double top = 0.5 * (start + end).dot(up) + shape.height * span;

  BezierCurve curve;
  curve.control_points.resize(order + 1);
  curve.control_points.front() = start;
  curve.control_points.back() = end;
  for (int i = 1; i < order; ++i) {
    const double t = static_cast<double>(i) / order;
    Vec3 p;
    if (order == 2) {
      p = 0.5 * (start + end) + (top - 0.5 * (start + end).dot(up)) * up;
    } else if (i == 1) {
      p = first;
    } else if (i == order - 1) {
      p = last;
    } else {  // between the legs, lifted to the top height
      const double u = static_cast<double>(i - 1) / (order - 2);
      p = first + u * (last - first);
      p += std::max(0.0, top - p.dot(up)) * up;
    }
    curve.control_points[i] = p + shape.bow * span * 4.0 * t * (1.0 - t) * across;
  }
  return curve;
}

BezierCurve lifted_chord(const Vec3& start, const Vec3& end, int order, const LiftedChord& shape, const Vec3& up,
                         double floor, double ceiling) {
  const Vec3 chord = end - start;
  const double span = (chord - chord.dot(up) * up).norm();
  const Vec3 cross = up.cross(chord);
  const Vec3 across = cross.norm() > 1e-12 ? cross.normalized() : up.unitOrthogonal();
  const double height = std::max({start.dot(up), end.dot(up), floor + shape.height * (ceiling - floor)});
  BezierCurve curve;
  curve.control_points.resize(order + 1);
  for (int i = 0; i <= order; ++i) {
    const double t = static_cast<double>(i) / order;
    Vec3 p = start + t * chord + shape.bow * span * 4.0 * t * (1.0 - t) * across;
    if (i > 0 && i < order) p += (height - p.dot(up)) * up;
    curve.control_points[i] = p;
  }
  return curve;
}

}  // namespace

std::vector<std::vector<double>> arch_guesses(const AffineMap& map, const Tank& tank, const Vec3& rail_direction,
                                              int count) {
  std::vector<std::vector<double>> guesses;
  if (count <= 0 || !validate(map).ok()) return guesses;
  std::vector<double> middle(map.dimension());
  for (int j = 0; j < map.dimension(); ++j) middle[j] = 0.5 * (map.lower[j] + map.upper[j]);
  BezierChain ends;
  apply(map, middle.data(), &ends);  // the segment ends, fixed in any sensible map

  const Vec3 up = rail_direction.norm() > 1e-12 ? rail_direction.normalized() : Vec3::UnitZ();
  const double floor = std::min(tank.min_corner.dot(up), tank.max_corner.dot(up));
  const double ceiling = std::max(tank.min_corner.dot(up), tank.max_corner.dot(up));
  count = std::min<int>(count, kShapes.size());
  for (int g = 0; g < count; ++g) {
    BezierChain chain;
    for (const BezierCurve& segment : ends.segments) {
      const Vec3& start = segment.control_points.front();
      const Vec3& end = segment.control_points.back();
      chain.segments.push_back(kShapes[g].tilted
                                   ? tilted_arch(start, end, map.order, kShapes[g].tilt, up, 0.5 * (ceiling - floor))
                                   : lifted_chord(start, end, map.order, kShapes[g].chord, up, floor, ceiling));
    }
    guesses.push_back(fit_decision_vector(map, chain));  // clamped into the bounds
  }
  return guesses;
}

}  // namespace snakeplan
