#include "snakeplan/timing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "validation.hpp"

namespace snakeplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTinySlope = 1e-9;
// The forward pass's x stays within the backward pass's reach up to rounding; the kept bands
// cover a little more (beyond it, the forward pass takes all bands again).
constexpr double kEnvelopeSlack = 1.0 + 1e-9;  // |dq/dsigma| below it: the acceleration is q'' x alone

// One command curve: values q at the plan's steps (stride apart in memory) and its slopes.
struct Curve {
  const double* q;
  double* d;
  int stride;
  double rate, accel;
  ActiveLimit rate_limit, accel_limit;
  int module;
};

int sign(double v) { return (v > 0.0) - (v < 0.0); }

// Monotone cubic Hermite slopes (Fritsch-Carlson, with SciPy PchipInterpolator's end rule).
void pchip_slopes(const double* x, const double* q, int stride, int count, double* d) {
  auto Q = [&](int k) { return q[static_cast<size_t>(k) * stride]; };
  auto D = [&](int k) -> double& { return d[static_cast<size_t>(k) * stride]; };
  if (count == 2) {
    D(0) = D(1) = (Q(1) - Q(0)) / (x[1] - x[0]);
    return;
  }
  for (int k = 1; k + 1 < count; ++k) {
    const double h0 = x[k] - x[k - 1], h1 = x[k + 1] - x[k];
    const double m0 = (Q(k) - Q(k - 1)) / h0, m1 = (Q(k + 1) - Q(k)) / h1;
    if (sign(m0) * sign(m1) <= 0) {
      D(k) = 0.0;
    } else {
      const double w1 = 2.0 * h1 + h0, w2 = h1 + 2.0 * h0;
      D(k) = (w1 + w2) / (w1 / m0 + w2 / m1);
    }
  }
  auto edge = [](double h0, double h1, double m0, double m1) {
    double e = ((2.0 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
    if (sign(e) != sign(m0)) e = 0.0;
    else if (sign(m0) != sign(m1) && std::abs(e) > 3.0 * std::abs(m0)) e = 3.0 * m0;
    return e;
  };
  D(0) = edge(x[1] - x[0], x[2] - x[1], (Q(1) - Q(0)) / (x[1] - x[0]), (Q(2) - Q(1)) / (x[2] - x[1]));
  const int e = count - 1;
  D(e) = edge(x[e] - x[e - 1], x[e - 1] - x[e - 2], (Q(e) - Q(e - 1)) / (x[e] - x[e - 1]),
              (Q(e - 1) - Q(e - 2)) / (x[e - 1] - x[e - 2]));
}

// Hermite value, first and second derivative on [x0, x0 + h] at local t in [0, 1].
struct Hermite {
  double q0, q1, d0, d1, h;
  double value(double t) const {
    const double t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * q0 + (t3 - 2 * t2 + t) * h * d0 + (-2 * t3 + 3 * t2) * q1 + (t3 - t2) * h * d1;
  }
  double slope(double t) const {
    const double t2 = t * t;
    return (6 * t2 - 6 * t) * (q0 - q1) / h + (3 * t2 - 4 * t + 1) * d0 + (3 * t2 - 2 * t) * d1;
  }
  double curvature(double t) const {
    return (12 * t - 6) * (q0 - q1) / (h * h) + ((6 * t - 4) * d0 + (6 * t - 2) * d1) / h;
  }
  // Largest |slope| on the interval (a quadratic: ends and vertex).
  double max_abs_slope() const {
    double best = std::max(std::abs(d0), std::abs(d1));
    const double a = 6 * (q0 - q1) / h + 3 * d0 + 3 * d1, b = -6 * (q0 - q1) / h - 4 * d0 - 2 * d1;
    if (a != 0.0) {
      const double t = -b / (2 * a);
      if (t > 0.0 && t < 1.0) best = std::max(best, std::abs(slope(t)));
    }
    return best;
  }
};

Hermite piece(const Curve& c, const std::vector<double>& x, int k) {
  const size_t a = static_cast<size_t>(k) * c.stride, b = a + c.stride;
  return {c.q[a], c.q[b], c.d[a], c.d[b], x[k + 1] - x[k]};
}

// The curves on the timing grid, evaluated a grid point at a time (nothing is materialised):
// value and slope of the plan interval's cubic at the point, the step value itself at a step.
// A curve that holds still over a plan interval (equal step values, zero slopes) is `idle`
// there: its value is the step value exactly and its slope zero, so it bounds nothing and the
// passes skip it.
struct GridCurves {
  const std::vector<Curve>& curves;
  const std::vector<double>& x;  // the plan's tip arcs
  int substeps, steps, last;
  std::vector<char> idle;         // (steps - 1) x curves
  std::vector<int> moving;        // per plan interval, the curves not idle there, in order
  std::vector<int> moving_start;  // steps: plan interval k's curves are moving[start[k], start[k+1])

  GridCurves(const std::vector<Curve>& c, const std::vector<double>& arc, int sub, int num_steps)
      : curves(c), x(arc), substeps(sub), steps(num_steps), last((num_steps - 1) * sub),
        idle(static_cast<size_t>(num_steps - 1) * c.size()), moving_start(num_steps, 0) {
    const int count = size();
    for (int k = 0; k + 1 < steps; ++k) {
      for (int j = 0; j < count; ++j) {
        const Curve& curve = curves[j];
        const size_t a = static_cast<size_t>(k) * curve.stride, b = a + curve.stride;
        const bool still = curve.q[a] == curve.q[b] && curve.d[a] == 0.0 && curve.d[b] == 0.0;
        idle[static_cast<size_t>(k) * count + j] = still;
        if (!still) moving.push_back(j);
      }
      moving_start[k + 1] = static_cast<int>(moving.size());
    }
  }
  int size() const { return static_cast<int>(curves.size()); }
  int interval(int g) const { return std::min(g / substeps, steps - 2); }  // the plan interval of [g, g+1]
  const char* idle_on(int k) const { return idle.data() + static_cast<size_t>(k) * size(); }

  void at(int g, double* q, double* d) const {
    const int k = interval(g);
    const double local = static_cast<double>(g - k * substeps) / substeps;
    const bool step = g % substeps == 0 && g != last;
    const char* still = idle_on(k);
    const int count = size();
    for (int j = 0; j < count; ++j) {
      const Curve& curve = curves[j];
      if (still[j]) {
        q[j] = curve.q[static_cast<size_t>(k) * curve.stride];
        d[j] = 0.0;
        continue;
      }
      const Hermite h = piece(curve, x, k);
      q[j] = step ? curve.q[static_cast<size_t>(k) * curve.stride] : h.value(local);
      d[j] = h.slope(local);
    }
  }
};

// One grid point's curve values and slopes.
struct GridPoint {
  std::vector<double> q, d;
  explicit GridPoint(int curves) : q(curves), d(curves) {}
};

// Largest |slope| of every curve on the grid interval from a to b (length h); 0 if idle.
void max_slopes(const GridPoint& a, const GridPoint& b, double h, const char* idle, double* out) {
  const int count = static_cast<int>(a.q.size());
  for (int j = 0; j < count; ++j)
    out[j] = idle[j] ? 0.0 : Hermite{a.q[j], b.q[j], a.d[j], b.d[j], h}.max_abs_slope();
}

// The acceleration constraints of one grid interval, as u in [-c - m x, c - m x]: three bands
// per moving curve (the value at the start, at the end, the middle Bernstein coefficient), in
// curve order. A band that cannot bind (its u coefficient below kTinySlope) is {inf, 0}.
struct Bands {
  std::vector<double> c, m;
  std::vector<int> curve;
  int count = 0;
  explicit Bands(int curves) : c(3 * static_cast<size_t>(curves)), m(c.size()), curve(c.size()) {}
};

// The rate-limit bound on x at a grid point, from the largest slopes on the intervals before
// and after it (either may be null at the ends of the grid).
struct RateBound {
  const double* before;
  const double* after;
  double* x_max;
  int* x_curve;
};

// The bands of the grid interval from a to b (length h) of the curves `moving` (count of them).
// With `rate` (the backward pass), also lowers *rate.x_max by every curve's rate limit and by
// the acceleration of a curve whose u coefficient is tiny, curve by curve in order (the first
// curve reaching the bound names it).
void interval_bands(const std::vector<Curve>& curves, const int* moving, int count, const GridPoint& a,
                    const GridPoint& b, double h, const RateBound* rate, Bands* bands) {
  bands->count = 0;
  int next_moving = 0;
  const int num_curves = static_cast<int>(curves.size());
  for (int j = 0; j < num_curves; ++j) {
    const Curve& curve = curves[j];
    if (rate) {
      double slope_bound = 0.0;
      if (rate->before) slope_bound = std::max(slope_bound, rate->before[j]);
      if (rate->after) slope_bound = std::max(slope_bound, rate->after[j]);
      if (slope_bound > 0.0) {
        const double bound = (curve.rate / slope_bound) * (curve.rate / slope_bound);
        if (bound < *rate->x_max) { *rate->x_max = bound; *rate->x_curve = j; }
      }
    }
    if (next_moving == count || moving[next_moving] != j) continue;  // idle: no acceleration
    ++next_moving;
    // The acceleration over the whole interval: q-ddot(t) = x_k F_x(t) + u_k F_u(t), a
    // quadratic in the local t. Its three Bernstein coefficients (each linear in x_k and u_k)
    // bound it (convex hull), so holding them within +-accel holds the limit everywhere on the
    // interval. (Splitting the interval in parts tightens the bound with the square of the
    // parts; on the paper cases at 64 substeps 2 and 4 parts gave the same total times as one,
    // to 1 ms, at 2-4x the cost.)
    const Hermite p{a.q[j], b.q[j], a.d[j], b.d[j], h};
    double fx[3], fu[3];
    for (int e = 0; e <= 2; ++e) {
      const double t = static_cast<double>(e) / 2;
      fx[e] = p.curvature(t);
      fu[e] = p.slope(t) + 2.0 * h * t * p.curvature(t);
    }
    // |a u + b x| <= accel. For |a| below kTinySlope the band's c and m are huge and c - m x
    // cancels catastrophically (a garbage bound on u): hold |b| x <= accel (1 - 1e-6) instead,
    // the 1e-6 covering |a u|.
    auto add = [&](double bx, double au) {
      const int band = bands->count++;
      bands->curve[band] = j;
      if (std::abs(au) > kTinySlope) {
        bands->c[band] = curve.accel / std::abs(au);
        bands->m[band] = bx * sign(au) / std::abs(au);
        return;
      }
      bands->c[band] = kInf;
      bands->m[band] = 0.0;
      if (rate && std::abs(bx) > 0.0) {
        const double bound = curve.accel * (1.0 - 1e-6) / std::abs(bx);
        if (bound < *rate->x_max) { *rate->x_max = bound; *rate->x_curve = j; }
      }
    };
    add(fx[0], fu[0]);
    add(fx[2], fu[2]);
    add(2.0 * fx[1] - 0.5 * (fx[0] + fx[2]), 2.0 * fu[1] - 0.5 * (fu[0] + fu[2]));
  }
}

// The bands that can give the smallest c - m x somewhere on [0, x_end] (the forward pass's
// fastest admissible u), appended to `c`, `m`: a band is left out only when one of the two
// bands smallest at 0 and at x_end is below it at both ends by a margin far above rounding,
// so the smallest value over the kept bands is the smallest over all, to the bit, for every x
// in [0, x_end]. All bands are kept if x_end is not finite.
void lower_envelope(const Bands& bands, double x_end, std::vector<double>* c, std::vector<double>* m) {
  const int count = bands.count;
  const double* bc = bands.c.data();
  const double* bm = bands.m.data();
  // The smallest values at both ends (two chains each, the order does not change a minimum),
  // then the first band reaching each.
  double best0[2] = {kInf, kInf}, best_end[2] = {kInf, kInf};
  int j = 0;
  for (; j + 1 < count; j += 2)
    for (int lane = 0; lane < 2; ++lane) {
      best0[lane] = std::min(best0[lane], bc[j + lane]);
      best_end[lane] = std::min(best_end[lane], bc[j + lane] - bm[j + lane] * x_end);
    }
  if (j < count) {
    best0[0] = std::min(best0[0], bc[j]);
    best_end[0] = std::min(best_end[0], bc[j] - bm[j] * x_end);
  }
  const double low0 = std::min(best0[0], best0[1]), low_end = std::min(best_end[0], best_end[1]);
  int at0 = -1, at_end = -1;
  for (j = 0; j < count && (at0 < 0 || at_end < 0); ++j) {
    if (at0 < 0 && bc[j] == low0) at0 = j;
    if (at_end < 0 && bc[j] - bm[j] * x_end == low_end) at_end = j;
  }
  if (at0 < 0 || at_end < 0 || !std::isfinite(x_end) || !std::isfinite(low0) || !std::isfinite(low_end)) {
    for (j = 0; j < count; ++j)
      if (std::isfinite(bands.c[j])) { c->push_back(bands.c[j]); m->push_back(bands.m[j]); }
    return;
  }
  auto below = [&](int i, int j) {  // band i below band j on all of [0, x_end], by the margin
    const double margin = 1e-12 * (std::abs(bands.c[i]) + std::abs(bands.c[j]) +
                                   (std::abs(bands.m[i]) + std::abs(bands.m[j])) * x_end);
    return bands.c[i] + margin < bands.c[j] &&
           bands.c[i] - bands.m[i] * x_end + margin < bands.c[j] - bands.m[j] * x_end;
  };
  for (j = 0; j < count; ++j) {
    if (!std::isfinite(bands.c[j])) continue;  // an inactive band
    if (j != at0 && j != at_end && (below(at0, j) || below(at_end, j))) continue;
    c->push_back(bands.c[j]);
    m->push_back(bands.m[j]);
  }
}

// std::min(best, numerator / denominator) for denominator > 0, without the division when the
// quotient cannot be below best: numerator >= best x denominator with a margin far above the
// product's rounding means the exact quotient is above best, so its rounding is not below it.
inline double lower_quotient(double best, double numerator, double denominator) {
  const double product = best * denominator;
  if (numerator >= product + std::abs(product) * 1e-12 + 1e-300) return best;
  return std::min(best, numerator / denominator);
}

// Feasible x of the bands at a point: the largest x <= *x_max with upper_i(x) >= lower_j(x) for
// every pair, i.e. g(x) = min_i (c_i - m_i x) + min_j (c_j + m_j x) >= 0. g is concave with
// g(0) > 0, so its feasible set is [0, r]; Newton from the right of r converges monotonically
// (finitely: g is piecewise linear). Falls back to all pairs if it does not settle.
void band_limit(const Bands& bands, double* x_max, int* x_curve) {
  const int count = bands.count;
  const double* c = bands.c.data();
  const double* m = bands.m.data();
  // g(x) and the first bands giving its two minima (the order of a minimum does not change it,
  // so the values come from two chains and the bands from a second scan, when they are needed).
  auto value = [&](double x) {
    double upper[2] = {kInf, kInf}, lower[2] = {kInf, kInf};
    int i = 0;
    for (; i + 1 < count; i += 2)
      for (int lane = 0; lane < 2; ++lane) {
        upper[lane] = std::min(upper[lane], c[i + lane] - m[i + lane] * x);
        lower[lane] = std::min(lower[lane], c[i + lane] + m[i + lane] * x);
      }
    if (i < count) {
      upper[0] = std::min(upper[0], c[i] - m[i] * x);
      lower[0] = std::min(lower[0], c[i] + m[i] * x);
    }
    return std::pair<double, double>(std::min(upper[0], upper[1]), std::min(lower[0], lower[1]));
  };
  auto evaluate = [&](double x, int* upper, int* lower) {
    const auto [best_upper, best_lower] = value(x);
    *upper = *lower = -1;
    for (int i = 0; i < count && (*upper < 0 || *lower < 0); ++i) {
      if (*upper < 0 && c[i] - m[i] * x == best_upper) *upper = i;
      if (*lower < 0 && c[i] + m[i] * x == best_lower) *lower = i;
    }
    return best_upper + best_lower;
  };
  double x = *x_max;
  if (std::isfinite(x)) {
    int upper = 0, lower = 0;
    for (int iteration = 0; iteration < 64; ++iteration) {
      if (iteration == 0) {  // mostly feasible at once: no band to name
        const auto [best_upper, best_lower] = value(x);
        if (best_upper + best_lower >= 0.0) return;
      }
      const double g = evaluate(x, &upper, &lower);
      if (g >= 0.0) {
        if (x < *x_max) { *x_max = x; *x_curve = bands.curve[upper]; }
        return;
      }
      const double slope = m[lower] - m[upper];  // < 0 right of the root
      if (!(slope < 0.0)) break;
      const double next = std::max(0.0, x - g / slope);
      if (!(next < x) || x - next <= 1e-15 * x) {  // at the root up to rounding
        if (x < *x_max) { *x_max = x; *x_curve = bands.curve[upper]; }
        return;
      }
      x = next;
    }
  }
  for (int i = 0; i < count; ++i)
    for (int j = 0; j < count; ++j)
      if (m[i] > m[j]) {
        const double bound = (c[i] + c[j]) / (m[i] - m[j]);
        if (bound < *x_max) { *x_max = bound; *x_curve = bands.curve[i]; }
      }
}

}  // namespace

Outcome validate(const MotionLimits& limits) {
  using detail::str;
  const std::pair<const char*, double> fields[] = {
      {"feed_speed", limits.feed_speed}, {"feed_accel", limits.feed_accel}, {"bend_rate", limits.bend_rate},
      {"bend_accel", limits.bend_accel}, {"roll_rate", limits.roll_rate},   {"roll_accel", limits.roll_accel}};
  for (const auto& [name, value] : fields)
    if (!std::isfinite(value) || value <= 0.0)
      return Outcome::error(Status::ErrorInvalidParameter,
                            std::string("limits.") + name + " must be finite and > 0 (got " + str(value) + ")");
  return Outcome::success();
}

Outcome validate(const TimedMotion& timed) {
  using detail::str;
  const JointTrajectory& c = timed.commands;
  if (c.num_steps < 2 || timed.grid_time.size() < 2)
    return Outcome::error(Status::ErrorNotInitialized, "the timed plan is empty (time it with time_optimal_timing)");
  if (c.num_links < 1)
    return Outcome::error(Status::ErrorDimensionMismatch, "timed plan: num_links must be >= 1 (got " + str(c.num_links) + ")");
  if (timed.substeps < 1 || timed.substeps > 256)
    return Outcome::error(Status::ErrorInvalidParameter, "timed plan: substeps must be in [1, 256] (got " + str(timed.substeps) + ")");
  const size_t steps = static_cast<size_t>(c.num_steps), values = steps * static_cast<size_t>(c.num_links);
  const size_t grid = (steps - 1) * static_cast<size_t>(timed.substeps) + 1;
  const std::pair<const char*, std::pair<size_t, size_t>> sizes[] = {
      {"commands.arc", {c.arc.size(), steps}},         {"commands.base_s", {c.base_s.size(), steps}},
      {"commands.first", {c.first.size(), values}},    {"commands.second", {c.second.size(), values}},
      {"base_slope", {timed.base_slope.size(), steps}}, {"first_slope", {timed.first_slope.size(), values}},
      {"second_slope", {timed.second_slope.size(), values}}, {"time", {timed.time.size(), steps}},
      {"speed", {timed.speed.size(), steps}},           {"grid_arc", {timed.grid_arc.size(), grid}},
      {"grid_time", {timed.grid_time.size(), grid}},    {"grid_speed", {timed.grid_speed.size(), grid}},
      {"grid_accel", {timed.grid_accel.size(), grid - 1}}};
  for (const auto& [name, size] : sizes)
    if (size.first != size.second)
      return Outcome::error(Status::ErrorDimensionMismatch, std::string("timed plan: ") + name + " holds " +
                                                                str(size.first) + " values, expected " +
                                                                str(size.second));
  for (size_t g = 0; g < grid; ++g)
    if (!std::isfinite(timed.grid_time[g]) || (g > 0 && timed.grid_time[g] < timed.grid_time[g - 1]))
      return Outcome::error(Status::ErrorInvalidParameter, "timed plan: grid_time must be finite and non-decreasing (grid point " +
                                                               str(g) + ")");
  return Outcome::success();
}

Outcome time_optimal_timing(const JointTrajectory& commands, const MotionLimits& limits, TimedMotion* out,
                            int substeps) {
  using detail::str;
  if (Outcome ok = validate(limits); !ok.ok()) return ok;
  const int steps = commands.num_steps, n = commands.num_links;
  if (steps < 3)
    return Outcome::error(Status::ErrorPathTooShort, "the timing needs at least 3 steps (got " + str(steps) + ")");
  if (commands.arc.size() != static_cast<size_t>(steps) || commands.base_s.size() != static_cast<size_t>(steps) ||
      commands.first.size() != static_cast<size_t>(steps) * n || commands.second.size() != commands.first.size())
    return Outcome::error(Status::ErrorDimensionMismatch, "the joint trajectory arrays do not match num_steps x num_links");
  const std::vector<double>& x = commands.arc;
  for (int k = 0; k + 1 < steps; ++k)
    if (!(x[k + 1] > x[k]))
      return Outcome::error(Status::ErrorDegeneratePath, "the tip arc does not increase between steps " + str(k) +
                                                             " and " + str(k + 1) + " (" + str(x[k]) + ", " +
                                                             str(x[k + 1]) + ")");

  if (substeps < 1 || substeps > 256)
    return Outcome::error(Status::ErrorInvalidParameter, "substeps must be in [1, 256] (got " + str(substeps) + ")");

  TimedMotion timed;
  timed.commands = commands;
  timed.limits = limits;
  timed.substeps = substeps;
  timed.base_slope.resize(steps);
  timed.first_slope.resize(commands.first.size());
  timed.second_slope.resize(commands.first.size());
  const JointTrajectory& c = timed.commands;

  // The command curves on the plan's steps: values and monotone slopes.
  const bool roll_bend = c.model == ModuleModel::RollBend;
  std::vector<Curve> curves;
  curves.reserve(2 * n + 1);
  curves.push_back({c.base_s.data(), timed.base_slope.data(), 1, limits.feed_speed, limits.feed_accel,
                    ActiveLimit::FeedSpeed, ActiveLimit::FeedAccel, -1});
  for (int i = 0; i < n; ++i) {
    curves.push_back({c.first.data() + i, timed.first_slope.data() + i, n,
                      roll_bend ? limits.roll_rate : limits.bend_rate, roll_bend ? limits.roll_accel : limits.bend_accel,
                      roll_bend ? ActiveLimit::RollRate : ActiveLimit::BendRate,
                      roll_bend ? ActiveLimit::RollAccel : ActiveLimit::BendAccel, i});
    curves.push_back({c.second.data() + i, timed.second_slope.data() + i, n, limits.bend_rate, limits.bend_accel,
                      ActiveLimit::BendRate, ActiveLimit::BendAccel, i});
  }
  for (const Curve& curve : curves) pchip_slopes(x.data(), curve.q, curve.stride, steps, curve.d);

  // The timing grid: every plan interval split into `substeps` (the same cubic on each part).
  // Nothing per grid point is materialised but the outputs and the backward pass's reach: the
  // curves' values, slopes and constraints of a grid interval are computed when a pass gets
  // there (twice in all), from a window of grid points.
  const int grid = (steps - 1) * substeps + 1, last = grid - 1;
  const int num_curves = static_cast<int>(curves.size());
  timed.grid_arc.resize(grid);
  for (int g = 0; g < grid; ++g) {
    const int k = std::min(g / substeps, steps - 2);
    const double local = static_cast<double>(g - k * substeps) / substeps;
    timed.grid_arc[g] = g == last ? x[steps - 1] : x[k] + local * (x[k + 1] - x[k]);
  }
  const std::vector<double>& gx = timed.grid_arc;
  const GridCurves on_grid(curves, x, substeps, steps);
  GridPoint here(num_curves), ahead(num_curves), behind(num_curves);  // grid points k, k + 1, k - 1
  std::vector<double> slopes_after(num_curves), slopes_before(num_curves);  // on [k, k+1], [k-1, k]
  Bands bands(num_curves);
  auto moving = [&](int k) { return on_grid.moving.data() + on_grid.moving_start[on_grid.interval(k)]; };
  auto num_moving = [&](int k) {
    const int p = on_grid.interval(k);
    return on_grid.moving_start[p + 1] - on_grid.moving_start[p];
  };
  auto all_bands = [&](int k, const GridPoint& a, const GridPoint& b, const RateBound* rate) {
    interval_bands(curves, moving(k), num_moving(k), a, b, gx[k + 1] - gx[k], rate, &bands);
  };

  // Backward pass: the largest controllable x at every grid point (end at rest), with the rate
  // limits and the bands' feasible x bounding it (x_max at the plan's steps kept for the forward
  // pass's active limit). The bands that can bind the forward pass are kept (lower_envelope).
  std::vector<double> reach(grid), step_x_max(steps, kInf);
  std::vector<int> step_x_curve(steps, -1);
  std::vector<double> kept_c, kept_m;
  std::vector<int> kept_start(grid, 0);  // interval k's kept bands end at kept_start[k] (stored from the end)
  kept_c.reserve(4 * static_cast<size_t>(grid));
  kept_m.reserve(kept_c.capacity());
  reach[last] = 0.0;
  on_grid.at(last, ahead.q.data(), ahead.d.data());
  on_grid.at(last - 1, here.q.data(), here.d.data());
  max_slopes(here, ahead, gx[last] - gx[last - 1], on_grid.idle_on(on_grid.interval(last - 1)), slopes_after.data());
  for (int k = last - 1; k >= 0; --k) {
    if (k > 0) {
      on_grid.at(k - 1, behind.q.data(), behind.d.data());
      max_slopes(behind, here, gx[k] - gx[k - 1], on_grid.idle_on(on_grid.interval(k - 1)), slopes_before.data());
    }
    double x_max = kInf;
    int x_curve = -1;
    const RateBound rate{k > 0 ? slopes_before.data() : nullptr, slopes_after.data(), &x_max, &x_curve};
    all_bands(k, here, ahead, &rate);
    band_limit(bands, &x_max, &x_curve);
    if (k % substeps == 0) { step_x_max[k / substeps] = x_max; step_x_curve[k / substeps] = x_curve; }

    const double delta2 = 2.0 * (gx[k + 1] - gx[k]);
    // Landing at rest one point before the end would stall (x = 0 at both ends of the last
    // interval): keep a quarter of the reachable speed there.
    const double floor = k + 2 == last ? 0.25 * reach[k + 1] : 0.0;
    double best = x_max;
    for (int j = 0; j < bands.count; ++j) {
      // Some u in the band must land in [floor, reach[k+1]]: x + 2 delta (-c - m x) <= reach[k+1]
      // (the slowest admissible u) and x + 2 delta (c - m x) >= floor (the fastest).
      const double coefficient = 1.0 - delta2 * bands.m[j];
      if (coefficient > 0.0) best = lower_quotient(best, reach[k + 1] + delta2 * bands.c[j], coefficient);
      if (coefficient < 0.0) best = lower_quotient(best, delta2 * bands.c[j] - floor, -coefficient);
    }
    reach[k] = std::max(0.0, best);
    lower_envelope(bands, reach[k] * kEnvelopeSlack, &kept_c, &kept_m);
    kept_start[k] = static_cast<int>(kept_c.size());
    std::swap(ahead, here);
    std::swap(here, behind);
    std::swap(slopes_after, slopes_before);
  }

  // Forward pass: the largest admissible acceleration from rest.
  timed.grid_time.assign(grid, 0.0);
  timed.grid_speed.assign(grid, 0.0);
  timed.grid_accel.assign(last, 0.0);
  timed.active.assign(steps, ActiveLimit::None);
  timed.active_module.assign(steps, -1);
  double xk = 0.0;
  for (int k = 0; k < last; ++k) {
    const double delta2 = 2.0 * (gx[k + 1] - gx[k]);
    double upper = kInf;
    int upper_band = -1;
    const bool at_step = k % substeps == 0, all = at_step || !(xk <= reach[k] * kEnvelopeSlack);
    if (!all) {  // the kept bands give the same smallest value
      const int end = kept_start[k], begin = k + 1 < last ? kept_start[k + 1] : 0;
      for (int j = begin; j < end; ++j) upper = std::min(upper, kept_c[j] - kept_m[j] * xk);
    } else {  // all bands (at a step, to name the active limit)
      on_grid.at(k, here.q.data(), here.d.data());
      on_grid.at(k + 1, ahead.q.data(), ahead.d.data());
      all_bands(k, here, ahead, nullptr);
      for (int j = 0; j < bands.count; ++j) {
        const double value = bands.c[j] - bands.m[j] * xk;
        if (value < upper) { upper = value; upper_band = j; }
      }
    }
    const double braking = (reach[k + 1] - xk) / delta2;
    double u = std::min(upper, braking);
    if (!std::isfinite(u)) u = 0.0;
    if (at_step) {  // a plan step: which limit bounds the motion leaving it
      const int step = k / substeps;
      int curve = -1;
      bool rate = false;
      if (xk >= step_x_max[step] * (1.0 - 1e-9) && step_x_curve[step] >= 0) {
        curve = step_x_curve[step];
        rate = true;
      } else if (upper <= braking) {
        curve = upper_band < 0 ? -1 : bands.curve[upper_band];
      } else {  // braking for a later limit: the deceleration band that is tight
        double lower = -kInf;
        for (int j = 0; j < bands.count; ++j) {
          const double value = -bands.c[j] - bands.m[j] * xk;
          if (value > lower) { lower = value; curve = bands.curve[j]; }
        }
      }
      if (curve >= 0) {
        timed.active[step] = rate ? curves[curve].rate_limit : curves[curve].accel_limit;
        timed.active_module[step] = curves[curve].module;
      }
    }
    const double next = std::max(0.0, xk + delta2 * u);  // >= 0 up to rounding (backward pass)
    u = (next - xk) / delta2;
    timed.grid_accel[k] = u;
    timed.grid_speed[k] = std::sqrt(xk);
    const double sum = std::sqrt(xk) + std::sqrt(next);
    if (!(sum > 0.0))
      return Outcome::error(Status::ErrorInvalidParameter, "the timing stalls at tip arc " + str(gx[k]) +
                                                               " (no admissible speed)");
    timed.grid_time[k + 1] = timed.grid_time[k] + delta2 / sum;
    xk = next;
  }
  timed.grid_speed[last] = std::sqrt(xk);

  // The plan's steps: every substeps-th grid point.
  timed.time.resize(steps);
  timed.speed.resize(steps);
  for (int k = 0; k < steps; ++k) {
    timed.time[k] = timed.grid_time[static_cast<size_t>(k) * substeps];
    timed.speed[k] = timed.grid_speed[static_cast<size_t>(k) * substeps];
  }
  *out = std::move(timed);
  return Outcome::success();
}

void sample_timed_motion(const TimedMotion& timed, double t, TimedSample* sample, int* hint) noexcept {
  const JointTrajectory& c = timed.commands;
  const int steps = c.num_steps, n = c.num_links, grid = static_cast<int>(timed.grid_time.size());
  if (steps < 2 || grid < 2 || !sample) return;
  const std::vector<double>& gt = timed.grid_time;
  t = std::clamp(t, 0.0, timed.total_time());
  int g = hint ? std::clamp(*hint, 0, grid - 2) : 0;
  if (!(gt[g] <= t && t <= gt[g + 1])) {
    if (hint && g + 2 < grid && gt[g + 1] <= t && t <= gt[g + 2]) {
      ++g;
    } else {
      const auto it = std::upper_bound(gt.begin(), gt.end(), t);
      g = std::clamp(static_cast<int>(it - gt.begin()) - 1, 0, grid - 2);
    }
  }
  if (hint) *hint = g;
  const double tau = t - gt[g];
  const double speed = std::max(0.0, timed.grid_speed[g] + timed.grid_accel[g] * tau);
  const double arc = std::min(timed.grid_arc[g + 1],
                              timed.grid_arc[g] + timed.grid_speed[g] * tau + 0.5 * timed.grid_accel[g] * tau * tau);
  const int k = std::min(g / timed.substeps, steps - 2);
  const double h = c.arc[k + 1] - c.arc[k];
  const double local = std::clamp((arc - c.arc[k]) / h, 0.0, 1.0);
  sample->time = t;
  sample->arc = arc;
  sample->speed = speed;
  const Hermite base{c.base_s[k], c.base_s[k + 1], timed.base_slope[k], timed.base_slope[k + 1], h};
  sample->base_s = base.value(local);
  sample->base_rate = base.slope(local) * speed;
  const size_t a = static_cast<size_t>(k) * n, b = a + n;
  for (int i = 0; i < n; ++i) {
    const Hermite f{c.first[a + i], c.first[b + i], timed.first_slope[a + i], timed.first_slope[b + i], h};
    const Hermite s{c.second[a + i], c.second[b + i], timed.second_slope[a + i], timed.second_slope[b + i], h};
    if (sample->first) sample->first[i] = f.value(local);
    if (sample->second) sample->second[i] = s.value(local);
    if (sample->first_rate) sample->first_rate[i] = f.slope(local) * speed;
    if (sample->second_rate) sample->second_rate[i] = s.slope(local) * speed;
  }
}

}  // namespace snakeplan
