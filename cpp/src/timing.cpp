#include "snakeplan/timing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "validation.hpp"

namespace snakeplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Parts of a grid interval over which the acceleration's Bernstein bound is taken: the bound's
// excess over the true largest acceleration shrinks with the square of the parts. On the paper
// cases at 64 substeps, 2 and 4 parts gave the same total times as 1 (to 1 ms) at 2-4x the cost.
constexpr int kAccelPieces = 1;
constexpr double kTinySlope = 1e-9;  // |dq/dsigma| below it: the acceleration is q'' x alone

// One command curve: values q at the steps of a grid (stride apart in memory) and its slopes.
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

// Acceleration constraint of one curve at a step, as u in [-c - m x, c - m x].
struct Band {
  double c, m;
  int curve;
};

// Feasible x of the bands at a point: the largest x <= *x_max with upper_i(x) >= lower_j(x) for
// every pair, i.e. g(x) = min_i (c_i - m_i x) + min_j (c_j + m_j x) >= 0. g is concave with
// g(0) > 0, so its feasible set is [0, r]; Newton from the right of r converges monotonically
// (finitely: g is piecewise linear). Falls back to all pairs if it does not settle.
void band_limit(const Band* bands, int count, double* x_max, int* x_curve) {
  if (count < 2) return;
  auto evaluate = [&](double x, int* upper, int* lower) {
    double best_upper = kInf, best_lower = kInf;
    for (int i = 0; i < count; ++i) {
      const double u = bands[i].c - bands[i].m * x, l = bands[i].c + bands[i].m * x;
      if (u < best_upper) { best_upper = u; *upper = i; }
      if (l < best_lower) { best_lower = l; *lower = i; }
    }
    return best_upper + best_lower;
  };
  double x = *x_max;
  if (std::isfinite(x)) {
    int upper = 0, lower = 0;
    for (int iteration = 0; iteration < 64; ++iteration) {
      const double g = evaluate(x, &upper, &lower);
      if (g >= 0.0) {
        if (x < *x_max) { *x_max = x; *x_curve = bands[upper].curve; }
        return;
      }
      const double slope = bands[lower].m - bands[upper].m;  // < 0 right of the root
      if (!(slope < 0.0)) break;
      const double next = std::max(0.0, x - g / slope);
      if (!(next < x) || x - next <= 1e-15 * x) {  // at the root up to rounding
        if (x < *x_max) { *x_max = x; *x_curve = bands[upper].curve; }
        return;
      }
      x = next;
    }
  }
  for (int i = 0; i < count; ++i)
    for (int j = 0; j < count; ++j)
      if (bands[i].m > bands[j].m) {
        const double bound = (bands[i].c + bands[j].c) / (bands[i].m - bands[j].m);
        if (bound < *x_max) { *x_max = bound; *x_curve = bands[i].curve; }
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
  const int grid = (steps - 1) * substeps + 1, last = grid - 1;
  const int num_curves = static_cast<int>(curves.size());
  timed.grid_arc.resize(grid);
  std::vector<double> grid_q(static_cast<size_t>(num_curves) * grid), grid_d(grid_q.size());
  for (int g = 0; g < grid; ++g) {
    const int k = std::min(g / substeps, steps - 2);
    const double local = static_cast<double>(g - k * substeps) / substeps;
    timed.grid_arc[g] = g == last ? x[steps - 1] : x[k] + local * (x[k + 1] - x[k]);
    for (int j = 0; j < num_curves; ++j) {
      const Hermite h = piece(curves[j], x, k);
      grid_q[static_cast<size_t>(j) * grid + g] = g % substeps == 0 && g != last ? curves[j].q[static_cast<size_t>(k) * curves[j].stride] : h.value(local);
      grid_d[static_cast<size_t>(j) * grid + g] = h.slope(local);
    }
  }
  const std::vector<double>& gx = timed.grid_arc;
  std::vector<Curve> on_grid = curves;
  for (int j = 0; j < num_curves; ++j) {
    on_grid[j].q = grid_q.data() + static_cast<size_t>(j) * grid;
    on_grid[j].d = grid_d.data() + static_cast<size_t>(j) * grid;
    on_grid[j].stride = 1;
  }

  // Per grid point: the largest x from the rate limits (and which curve), and the acceleration bands.
  std::vector<double> x_max(grid, kInf);
  std::vector<int> x_curve(grid, -1);
  std::vector<Band> bands;
  std::vector<int> band_start(grid + 1, 0);
  bands.reserve(static_cast<size_t>(grid) * num_curves);
  for (int k = 0; k < grid; ++k) {
    for (int j = 0; j < num_curves; ++j) {
      const Curve& curve = on_grid[j];
      double slope_bound = 0.0;
      if (k > 0) slope_bound = std::max(slope_bound, piece(curve, gx, k - 1).max_abs_slope());
      if (k < last) slope_bound = std::max(slope_bound, piece(curve, gx, k).max_abs_slope());
      if (slope_bound > 0.0) {
        const double bound = (curve.rate / slope_bound) * (curve.rate / slope_bound);
        if (bound < x_max[k]) { x_max[k] = bound; x_curve[k] = j; }
      }
      if (k == last) continue;
      // The acceleration over the whole interval: q-ddot(t) = x_k F_x(t) + u_k F_u(t), a
      // quadratic in the local t. Split in kAccelPieces parts, the three Bernstein coefficients
      // of each part (each linear in x_k and u_k) bound it there (convex hull), so holding them
      // within +-accel holds the limit everywhere on the interval.
      const Hermite h = piece(curve, gx, k);
      const double hk = gx[k + 1] - gx[k];
      double fx[2 * kAccelPieces + 1], fu[2 * kAccelPieces + 1];
      for (int e = 0; e <= 2 * kAccelPieces; ++e) {
        const double t = static_cast<double>(e) / (2 * kAccelPieces);
        fx[e] = h.curvature(t);
        fu[e] = h.slope(t) + 2.0 * hk * t * h.curvature(t);
      }
      // |a u + b x| <= accel. For |a| below kTinySlope the band's c and m are huge and c - m x
      // cancels catastrophically (a garbage bound on u): hold |b| x <= accel (1 - 1e-6) instead,
      // the 1e-6 covering |a u|.
      auto add = [&](double b, double a) {
        if (std::abs(a) > kTinySlope) {
          bands.push_back({curve.accel / std::abs(a), b * sign(a) / std::abs(a), j});
        } else if (std::abs(b) > 0.0) {
          const double bound = curve.accel * (1.0 - 1e-6) / std::abs(b);
          if (bound < x_max[k]) { x_max[k] = bound; x_curve[k] = j; }
        }
      };
      for (int e = 0; e <= 2 * kAccelPieces; e += 2) add(fx[e], fu[e]);  // the values at the part ends
      for (int e = 1; e < 2 * kAccelPieces; e += 2)                         // the middle coefficients
        add(2.0 * fx[e] - 0.5 * (fx[e - 1] + fx[e + 1]), 2.0 * fu[e] - 0.5 * (fu[e - 1] + fu[e + 1]));
    }
    band_start[k + 1] = static_cast<int>(bands.size());
  }
  for (int k = 0; k < last; ++k) band_limit(bands.data() + band_start[k], band_start[k + 1] - band_start[k], &x_max[k], &x_curve[k]);

  // Backward pass: the largest controllable x at every grid point (end at rest).
  std::vector<double> reach(grid);
  reach[last] = 0.0;
  for (int k = last - 1; k >= 0; --k) {
    const double delta2 = 2.0 * (gx[k + 1] - gx[k]);
    // Landing at rest one point before the end would stall (x = 0 at both ends of the last
    // interval): keep a quarter of the reachable speed there.
    const double floor = k + 2 == last ? 0.25 * reach[k + 1] : 0.0;
    double best = x_max[k];
    for (int j = band_start[k]; j < band_start[k + 1]; ++j) {
      // Some u in the band must land in [floor, reach[k+1]]: x + 2 delta (-c - m x) <= reach[k+1]
      // (the slowest admissible u) and x + 2 delta (c - m x) >= floor (the fastest).
      const double coefficient = 1.0 - delta2 * bands[j].m;
      if (coefficient > 0.0) best = std::min(best, (reach[k + 1] + delta2 * bands[j].c) / coefficient);
      if (coefficient < 0.0) best = std::min(best, (delta2 * bands[j].c - floor) / -coefficient);
    }
    reach[k] = std::max(0.0, best);
  }

  // Forward pass: the largest admissible acceleration from rest.
  timed.grid_time.assign(grid, 0.0);
  timed.grid_speed.assign(grid, 0.0);
  timed.grid_accel.assign(last, 0.0);
  std::vector<ActiveLimit> active(grid, ActiveLimit::None);
  std::vector<int> active_module(grid, -1);
  double xk = 0.0;
  for (int k = 0; k < last; ++k) {
    const double delta2 = 2.0 * (gx[k + 1] - gx[k]);
    double upper = kInf;
    int upper_curve = -1;
    for (int j = band_start[k]; j < band_start[k + 1]; ++j) {
      const double value = bands[j].c - bands[j].m * xk;
      if (value < upper) { upper = value; upper_curve = bands[j].curve; }
    }
    const double braking = (reach[k + 1] - xk) / delta2;
    double u = std::min(upper, braking);
    if (!std::isfinite(u)) u = 0.0;
    int curve = -1;
    bool rate = false;
    if (xk >= x_max[k] * (1.0 - 1e-9) && x_curve[k] >= 0) {
      curve = x_curve[k];
      rate = true;
    } else if (upper <= braking) {
      curve = upper_curve;
    } else {  // braking for a later limit: the deceleration band that is tight
      double lower = -kInf;
      for (int j = band_start[k]; j < band_start[k + 1]; ++j) {
        const double value = -bands[j].c - bands[j].m * xk;
        if (value > lower) { lower = value; curve = bands[j].curve; }
      }
    }
    if (curve >= 0) {
      active[k] = rate ? curves[curve].rate_limit : curves[curve].accel_limit;
      active_module[k] = curves[curve].module;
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
  timed.active.resize(steps);
  timed.active_module.resize(steps);
  for (int k = 0; k < steps; ++k) {
    const int g = k * substeps;
    timed.time[k] = timed.grid_time[g];
    timed.speed[k] = timed.grid_speed[g];
    timed.active[k] = active[g];
    timed.active_module[k] = active_module[g];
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
