// Path evaluation cost: the paper's case (12 links x 9 cm, d = 4, 60 portions, 42 spheres) and how
// it grows with links and obstacles. Times are thread CPU time per evaluation on one core
// (median of repeated batches), so other load on the machine inflates them little.
//   bench_evaluation [--quick] [--rib]   (--rib: only the 42-sphere base and the rib rows)
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <random>
#include <vector>

#include "snakeplan/distance.hpp"
#include "snakeplan/evaluation.hpp"
#include "snakeplan/placement.hpp"
#include "../cpp/src/placement_motion_kernels.hpp"
#include "rib_mesh.hpp"

using namespace snakeplan;

namespace {

double cpu_us() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e6 + t.tv_nsec * 1e-3;
}

// Median over `batches` of the mean cost of `per_batch` calls.
template <class F>
double median_us(F&& f, int per_batch, int batches) {
  for (int i = 0; i < per_batch / 4 + 1; ++i) f();
  std::vector<double> t;
  for (int b = 0; b < batches; ++b) {
    const double t0 = cpu_us();
    for (int i = 0; i < per_batch; ++i) f();
    t.push_back((cpu_us() - t0) / per_batch);
  }
  std::nth_element(t.begin(), t.begin() + batches / 2, t.end());
  return t[batches / 2];
}

// The benchmark path: up from the hole, over the rows of spheres and down to (50, 30, 0).
BezierChain paper_path() {
  return BezierChain{{BezierCurve{{Vec3(0, 0, 0), Vec3(3, 5, 20), Vec3(25, 15, 30), Vec3(42, 26, 26), Vec3(50, 30, 0)}}}};
}

// The paper's 42 spheres plus unit spheres spread uniformly over the tank; with keep_out > 0
// none lies within keep_out of the guide polyline (a cluttered tank with a free corridor).
std::vector<Obstacle> spheres(int total, double keep_out, const GuidePath& path, std::mt19937_64& rng) {
  std::vector<Obstacle> out = paper_obstacles();
  std::uniform_real_distribution<double> x(-60, 60), y(-40, 40), z(0, 30);
  while (static_cast<int>(out.size()) < total) {
    const Vec3 c(x(rng), y(rng), z(rng));
    double nearest = 1e300;
    for (size_t j = 0; j + 1 < path.points.size() && keep_out > 0.0; ++j)
      nearest = std::min(nearest, segment_point_distance(path.points[j], path.points[j + 1], c));
    if (keep_out > 0.0 && nearest < keep_out) continue;
    out.push_back(Obstacle::sphere(static_cast<int>(out.size()), c, 1.0));
  }
  return out;
}

CollisionWorld world_of(std::vector<Obstacle> obstacles, double link_radius) {
  CollisionWorld world;
  const Outcome ok = CollisionWorld::build(Tank{}, std::move(obstacles), link_radius, 1.0, &world);
  if (!ok.ok()) std::fprintf(stderr, "world: %s\n", ok.message.c_str());
  return world;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false, rib_only = false;
  for (int a = 1; a < argc; ++a) {
    quick = quick || std::strcmp(argv[a], "--quick") == 0;
    rib_only = rib_only || std::strcmp(argv[a], "--rib") == 0;
  }
  const int per_batch = quick ? 200 : 2000, batches = quick ? 3 : 7;
  const Manipulator arm;  // 12 x 9 cm, d = 4, theta_max 30 deg
  const BezierChain chain = paper_path();
  GuidePath path;
  build_guide_path(chain, arm, GuideOptions{}, &path);
  std::mt19937_64 rng(2024);
  double sink = 0.0;

  std::printf("snakeplan path evaluation benchmark (thread CPU time, median of %d x %d)\n", batches, per_batch);
  std::printf("path: (0,0,0) (3,5,20) (25,15,30) (42,26,26) (50,30,0); arm 12 x 9 cm, d = 4; 60 portions\n\n");

  const CollisionWorld paper = world_of(paper_obstacles(), 2.0);
  const CollisionWorld empty = world_of({}, 2.0);
  PathEvaluator evaluator(arm, paper);
  PathEvaluator in_empty(arm, empty);
  const PathEvaluation result = evaluator.evaluate(chain);
  std::printf("paper case: feasible=%d  J=%.3f deg  min clearance=%.4f cm (obstacle %d)  checks=%lld\n", result.feasible,
              rad_to_deg(result.max_theta), result.min_clearance, result.clearance_obstacle_id, result.clearance_checks);

  if (!rib_only) {
    Points joints(arm.num_links + 1);
    std::vector<double> arcs(arm.num_links + 1);
    const double t_guide = median_us([&] { GuidePath p; build_guide_path(chain, arm, GuideOptions{}, &p); sink += p.arc.back(); }, per_batch, batches);
    const double t_place = median_us([&] {
      for (int k = 0; k < path.num_steps(); ++k)
        place_arm(path, locate_point(path, path.stops[k]), arm.num_links, arm.link_length, joints.data(), arcs.data());
      sink += joints[0].x();
    }, per_batch, batches);
    std::vector<PathLocation> tips;
    for (int k = 0; k < path.num_steps(); ++k) tips.push_back(locate_point(path, path.stops[k]));
    Points motion_joints(tips.size() * (arm.num_links + 1));
    std::vector<double> motion_arcs(motion_joints.size());
    std::vector<int> motion_segments(motion_joints.size());
    const double t_motion = median_us([&] {
      place_motion(path, tips.data(), static_cast<int>(tips.size()), arm.num_links, arm.link_length, motion_joints.data(),
                   motion_arcs.data(), motion_segments.data());
      sink += motion_joints[0].x();
    }, per_batch, batches);
    const double t_motion_scalar = median_us([&] {
      detail::place_motion_with(detail::PlacementKernel::Scalar, path, tips.data(), static_cast<int>(tips.size()),
                                arm.num_links, arm.link_length, motion_joints.data(), motion_arcs.data(),
                                motion_segments.data(), nullptr);
      sink += motion_joints[0].x();
    }, per_batch, batches);
    const double t_empty = median_us([&] { sink += in_empty.evaluate(path).max_theta; }, per_batch, batches);
    const double t_path = median_us([&] { sink += evaluator.evaluate(path).max_theta; }, per_batch, batches);
    const double t_chain = median_us([&] { sink += evaluator.evaluate(chain).max_theta; }, per_batch, batches);
    std::printf("\n%-58s %9s\n", "one evaluation of the paper's case", "us");
    std::printf("%-58s %9.2f\n", "  evaluate(chain): guide path + motion + all checks", t_chain);
    std::printf("%-58s %9.2f\n", "  evaluate(guide path): motion + all checks", t_path);
    std::printf("%-58s %9.2f\n", "  evaluate(guide path), no obstacles", t_empty);
    std::printf("%-58s %9.2f\n", "  of which core build_guide_path", t_guide);
    std::printf("%-58s %9.2f\n", "  of which core place_arm x 61 poses", t_place);
    std::printf("%-58s %9.2f\n", detail::avx2_placement_available() ? "  of which core place_motion, 61 poses (AVX2 kernel)"
                                                                    : "  of which core place_motion, 61 poses (scalar: no AVX2)", t_motion);
    std::printf("%-58s %9.2f\n", "  core place_motion, 61 poses, scalar kernel (fallback)", t_motion_scalar);
    std::printf("%-58s %9.2f\n", "  clearance of 42 spheres (difference)", t_path - t_empty);
    std::printf("%-58s %9.0f\n", "  evaluations / second (one core)", 1e6 / t_chain);

    std::printf("\n%-8s %-10s %-9s %8s %10s %12s\n", "links", "link (cm)", "portions", "poses", "us/eval", "vs 12 links");
    double base = 0.0;
    for (int n : {12, 25, 50, 100}) {
      Manipulator many = arm;
      many.num_links = n;
      many.link_length = 108.0 / n;  // the same 108 cm arm in more, shorter modules
      GuideOptions guide;
      guide.portions_per_segment = 5 * n;  // fixed portions per link (60 for 12)
      PathEvaluator e(many, paper, guide);
      const double t = median_us([&] { sink += e.evaluate(chain).max_theta; }, std::max(10, per_batch * 12 / (n * n / 12 + 1)), batches);
      if (n == 12) base = t;
      std::printf("%-8d %-10.2f %-9d %8d %10.2f %11.1fx\n", n, many.link_length, guide.portions_per_segment, e.evaluate(chain).num_poses, t, t / base);
    }

  }

  std::printf("\n%-10s %-36s %10s %12s %9s %10s\n", "spheres", "placement", "us/eval", "vs 42", "checks", "clearance");
  double base_obstacles = 0.0;
  for (double keep_out : {8.0, 0.0}) {
    for (int total : {42, 1000, 10000}) {
      if ((keep_out == 0.0 && total == 42) || (rib_only && total != 42)) continue;
      const CollisionWorld world = world_of(spheres(total, keep_out, path, rng), 2.0);
      PathEvaluator e(arm, world);
      const double t = median_us([&] { sink += e.evaluate(chain).max_theta; }, per_batch, batches);
      if (total == 42) base_obstacles = t;
      const PathEvaluation r = e.evaluate(chain);
      std::printf("%-10d %-36s %10.2f %11.2fx %9lld %10.4f\n", total,
                  total == 42 ? "the paper's" : keep_out > 0 ? "paper + uniform, >= 8 cm off the path" : "paper + uniform (path collides)",
                  t, t / base_obstacles, r.clearance_checks, r.min_clearance);
    }
  }

  // The rib scene (issue 14): a plate with an opening as closed meshes; the path crosses the plate.
  // Meshes of 1,000 triangles or more get a distance field (MeshFieldOptions); "no field" rows
  // measure the same world without it (the exact triangle tree alone).
  EvaluationOptions dense;
  dense.substeps = 10;
  std::printf("\n%-10s %-22s %10s %12s %9s %10s %9s %12s %10s\n", "triangles", "the rib (4 closed meshes)", "us/eval",
              "vs 42 sph.", "checks", "clearance", "build s", "field nodes", "dense us");
  double target_ratio[2] = {0.0, 0.0};  // the field rows at 4,800 and 101,568 triangles
  for (int k : {1, 10, 46}) {
    for (bool field : {true, false}) {
      if (!field && k == 1) continue;  // 48 triangles: no field either way
      const std::vector<Obstacle> rib = bench::rib_obstacles(k);
      MeshFieldOptions options;
      options.enabled = field;
      CollisionWorld world;
      const double t0 = cpu_us();
      if (!CollisionWorld::build(Tank{}, rib, 2.0, 1.0, &world, options).ok()) std::fprintf(stderr, "rib world failed\n");
      const double build_s = (cpu_us() - t0) * 1e-6;
      long nodes = 0;
      for (int o = 0; o < world.num_obstacles(); ++o) nodes += world.mesh_field_nodes(o);
      PathEvaluator e(arm, world);
      PathEvaluator d(arm, world, GuideOptions{}, dense);
      const bool slow = !field && k == 46;
      const int reps = slow ? 1 : std::max(4, per_batch / 10);
      const double t = median_us([&] { sink += e.evaluate(chain).max_theta; }, reps, slow ? 1 : batches);
      const double td = median_us([&] { sink += d.evaluate(chain).max_theta; }, slow ? 1 : std::max(2, reps / 10), slow ? 1 : batches);
      const PathEvaluation r = e.evaluate(chain);
      if (field && k > 1) target_ratio[k == 46] = t / base_obstacles;
      std::printf("%-10zu %-22s %10.1f %11.1fx %9lld %10.4f %9.3f %12ld %10.0f\n", bench::triangle_count(rib),
                  field ? (k == 1 ? "tree only (small)" : "field + tree") : "no field (tree only)", t, t / base_obstacles,
                  r.clearance_checks, r.min_clearance, build_s, nodes, td);
    }
  }

  // Issue 14 item 6: one evaluation of the rib (field + tree) at most 5x the 42-sphere case.
  std::printf("rib vs 42 spheres (target <= 5x): 4,800 triangles %.1fx, 101,568 triangles %.1fx: %s\n",
              target_ratio[0], target_ratio[1], target_ratio[0] <= 5.0 && target_ratio[1] <= 5.0 ? "met" : "NOT met");

  PathEvaluator dense_evaluator(arm, paper, GuideOptions{}, dense);
  const double t_dense = median_us([&] { sink += dense_evaluator.evaluate(chain).max_theta; }, per_batch / 4, batches);
  std::printf("\ndense re-check (10 substeps, %d poses): %.2f us\n", dense_evaluator.evaluate(chain).num_poses, t_dense);
  return sink == 12345.678 ? 1 : 0;
}
