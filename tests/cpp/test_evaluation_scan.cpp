// The per-joint pass of an evaluation (bends, chord deviation, the links the joints' places leave
// unsettled) with each kernel against a plain loop written as the evaluator had it: the same
// values bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>

#include "../../cpp/src/evaluation_scan.hpp"
#include "../../cpp/src/placement_motion_kernels.hpp"
#include "random_paths.hpp"
#include "snakeplan/guide_path.hpp"
#include "snakeplan/manipulator.hpp"
#include "snakeplan/placement.hpp"

using namespace snakeplan;
using detail::BendScan;
using detail::JointPlaceTest;

namespace {

// The evaluator's loop before the kernels (short-circuit tests, running maxima, pose by pose).
BendScan plain_scan(const Points& joints, const std::vector<double>& arcs, int poses, int n, double l, const Vec3& rail,
                    const JointPlaceTest& t, std::vector<unsigned char>* places) {
  const size_t stride = static_cast<size_t>(n) + 1;
  const double inv_l = 1.0 / l, l2 = l * l;
  const auto where = [&](const Vec3& q) -> unsigned char {
    if (q.x() >= t.lo.x() && q.y() >= t.lo.y() && q.z() >= t.lo.z() && q.x() <= t.hi.x() && q.y() <= t.hi.y() &&
        q.z() <= t.hi.z())
      return detail::kInside;
    const Vec3 v = q - t.origin;
    const double along = v.dot(t.axis);
    if (q.z() < t.floor && v.squaredNorm() - along * along <= t.radius2) return detail::kOnRail;
    return detail::kElsewhere;
  };
  BendScan out;
  places->assign(poses * stride, 255);
  for (int p = 0; p < poses; ++p) {
    const Vec3* joint = &joints[p * stride];
    const double* arc = &arcs[p * stride];
    Vec3 previous = rail;
    (*places)[p * stride] = where(joint[0]);
    for (int i = 0; i < n; ++i) {
      const Vec3 u = (joint[i + 1] - joint[i]) * inv_l;
      const double bend = (previous - u).squaredNorm();
      if (bend > out.worst_bend) {
        out.worst_bend = bend;
        out.pose = p;
        out.joint = i;
      }
      previous = u;
      const double span = arc[i + 1] - arc[i];
      out.deviation = std::max(out.deviation, span * span - l2);
      (*places)[p * stride + i + 1] = where(joint[i + 1]);
    }
  }
  return out;
}

// The unsettled link masks of those places (evaluation_scan.hpp), from their definition: link i
// of pose p is measured unless its joints are both inside or both on the rail.
std::vector<uint64_t> unsettled_of(const std::vector<unsigned char>& places, int poses, int n) {
  const size_t stride = static_cast<size_t>(n) + 1;
  std::vector<uint64_t> words(detail::unsettled_words(poses, n), 0);
  for (int p = 0; p < poses; ++p)
    for (int i = 0; i < n; ++i) {
      const unsigned char a = places[p * stride + i], b = places[p * stride + i + 1];
      const bool settled = a == b && (a == detail::kInside || a == detail::kOnRail);
      if (!settled) words[(p / 64) * n + i] |= uint64_t{1} << (p % 64);
    }
  return words;
}

// A random motion to scan: an arm, a tank curve's guide path (portions random when asked), the
// placed poses (1 .. all: counts that are and are not multiples of the lanes) and a box that
// some joints leave and a rail cylinder some leave too (every place occurs); on odd trials a box
// face through a joint, so the comparisons meet equality.
struct ScanCase {
  Manipulator arm;
  BezierCurve curve;
  GuidePath path;
  std::vector<PathLocation> tips;
  int poses = 0;
  Points joints;
  std::vector<double> arcs;
  std::vector<int> segments;
  JointPlaceTest test;
};

ScanCase random_scan_case(std::mt19937_64& rng, int trial, bool random_portions) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  ScanCase c;
  c.arm.num_links = std::uniform_int_distribution<int>(1, 20)(rng);
  c.arm.link_length = 0.5 + 11.0 * unit(rng);
  c.curve = test_support::random_tank_curve(rng);
  GuideOptions guide;
  if (random_portions) guide.portions_per_segment = std::uniform_int_distribution<int>(5, 200)(rng);
  EXPECT_TRUE(build_guide_path(BezierChain{{c.curve}}, c.arm, guide, &c.path).ok());
  const size_t stride = static_cast<size_t>(c.arm.num_links) + 1;
  for (int k = 0; k < c.path.num_steps(); ++k) c.tips.push_back(locate_point(c.path, c.path.stops[k]));
  c.poses = std::uniform_int_distribution<int>(1, static_cast<int>(c.tips.size()))(rng);
  c.joints.resize(c.poses * stride);
  c.arcs.resize(c.joints.size());
  c.segments.resize(c.joints.size());
  EXPECT_EQ(place_motion(c.path, c.tips.data(), c.poses, c.arm.num_links, c.arm.link_length, c.joints.data(),
                         c.arcs.data(), c.segments.data()),
            Status::Ok);
  c.test = JointPlaceTest{Vec3(-60 + 50 * unit(rng), -40 + 30 * unit(rng), 0.0),
                          Vec3(10 + 50 * unit(rng), 5 + 35 * unit(rng), 10 + 20 * unit(rng)), 0.0, Vec3::Zero(),
                          c.path.rail_direction, std::pow(0.5 + 3.0 * unit(rng), 2)};
  if (trial % 2 == 1) c.test.hi.x() = c.joints[std::uniform_int_distribution<size_t>(0, c.joints.size() - 1)(rng)].x();
  return c;
}

// A path straight up the rail axis, points 0.5 apart, and an arm of 7 links of 3 (21 long); the
// joint test: a thin box above the floor around the axis, the rail cylinder below it.
struct StraightRail {
  Manipulator arm;
  GuidePath path;
  JointPlaceTest test{Vec3(-1, -1, 0), Vec3(1, 1, 100), 0.0, Vec3::Zero(), Vec3::UnitZ(), 1.0};
};

// What a placement of `poses` poses of n links writes.
struct MotionBuffers {
  MotionBuffers(int poses, int n)
      : joints(poses * (static_cast<size_t>(n) + 1)), arcs(joints.size()), segments(joints.size()),
        unsettled(detail::unsettled_words(poses, n)) {}
  Points joints;
  std::vector<double> arcs;
  std::vector<int> segments;
  std::vector<uint64_t> unsettled;
};

StraightRail straight_rail(int points) {
  StraightRail r;
  r.arm.num_links = 7;
  r.arm.link_length = 3.0;
  Points line;
  for (int k = 0; k < points; ++k) line.push_back(Vec3(0, 0, 0.5 * k));
  EXPECT_TRUE(guide_path_from_polyline(line, &r.path).ok());
  return r;
}

}  // namespace

TEST(EvaluationScan, TheScanMatchesThePlainLoopBitForBit) {
  std::mt19937_64 rng(2718);
  int every_place = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const ScanCase c = random_scan_case(rng, trial, false);
    const auto& [arm, curve, path, tips, poses, joints, arcs, segments, test] = c;
    const int n = arm.num_links;
    std::vector<unsigned char> expected_places;
    const BendScan expected = plain_scan(joints, arcs, poses, n, arm.link_length, path.rail_direction, test, &expected_places);
    every_place += std::count(expected_places.begin(), expected_places.end(), detail::kInside) > 0 &&
                   std::count(expected_places.begin(), expected_places.end(), detail::kOnRail) > 0 &&
                   std::count(expected_places.begin(), expected_places.end(), detail::kElsewhere) > 0;
    std::vector<uint64_t> unsettled(detail::unsettled_words(poses, n), 0xA5A5A5A5A5A5A5A5ull);  // all written
    const BendScan got = detail::scan_joints(joints.data(), arcs.data(), poses, n, arm.link_length,
                                             path.rail_direction, test, unsettled.data());
    const std::string what = test_support::describe(curve);
    EXPECT_EQ(std::memcmp(&got.worst_bend, &expected.worst_bend, sizeof(double)), 0) << what;
    EXPECT_EQ(std::memcmp(&got.deviation, &expected.deviation, sizeof(double)), 0) << what;
    EXPECT_EQ(got.pose, expected.pose) << what;
    EXPECT_EQ(got.joint, expected.joint) << what;
    EXPECT_EQ(unsettled, unsettled_of(expected_places, poses, n)) << what;
  }
  EXPECT_GE(every_place, 10);  // the cases meet all three places together
}

TEST(EvaluationScan, TiesGoToTheFirstPoseAndJoint) {
  // A straight arm along the rail repeated: every bend is 0, so the first joint of the first
  // pose must be named, whichever lane of which register held it.
  const int n = 5, poses = 11;
  const size_t stride = n + 1;
  Points joints(poses * stride);
  std::vector<double> arcs(joints.size());
  for (int p = 0; p < poses; ++p)
    for (int i = 0; i <= n; ++i) {
      joints[p * stride + i] = Vec3(0, 0, 2.0 * i + p);
      arcs[p * stride + i] = 2.0 * i + p;
    }
  const JointPlaceTest test{Vec3(-1, -1, 0), Vec3(1, 1, 100), 0.0, Vec3::Zero(), Vec3::UnitZ(), 1.0};
  std::vector<uint64_t> unsettled(detail::unsettled_words(poses, n));
  const BendScan got = detail::scan_joints(joints.data(), arcs.data(), poses, n, 2.0, Vec3::UnitZ(), test, unsettled.data());
  EXPECT_EQ(got.worst_bend, 0.0);
  EXPECT_EQ(got.pose, 0);
  EXPECT_EQ(got.joint, 0);
  EXPECT_EQ(got.deviation, 0.0);
}

TEST(EvaluationScan, PlacingAndScanningInOnePassMatchesPlacingThenThePlainLoop) {
  // The evaluator's fused pass (the AVX2 placement kernel scans each joint as it places it) and
  // its scalar fallback, against place_motion then the plain loop: joints, arcs, segments, the
  // unsettled masks and the scan bit for bit, on pose counts across the 64-pose chunks and
  // 4-pose lanes.
  std::mt19937_64 rng(31415);
  int fused_runs = 0;
  for (int trial = 0; trial < 80; ++trial) {
    const ScanCase c = random_scan_case(rng, trial, true);
    const auto& [arm, curve, path, tips, poses, joints, arcs, segments, test] = c;
    const int n = arm.num_links;
    std::vector<unsigned char> expected_places;
    const BendScan expected = plain_scan(joints, arcs, poses, n, arm.link_length, path.rail_direction, test, &expected_places);
    for (const auto kernel : {detail::PlacementKernel::Automatic, detail::PlacementKernel::Scalar}) {
      fused_runs += kernel == detail::PlacementKernel::Automatic && detail::avx2_placement_available();
      Points got_joints(joints.size(), Vec3::Constant(7.0));
      std::vector<double> got_arcs(joints.size(), 7.0);
      std::vector<int> got_segments(joints.size(), 7);
      std::vector<uint64_t> unsettled(detail::unsettled_words(poses, n), 0xA5A5A5A5A5A5A5A5ull);  // all written
      BendScan got;
      got.worst_bend = 99.0;  // written, not continued
      ASSERT_EQ(detail::place_and_scan_motion(kernel, path, tips.data(), poses, n, arm.link_length, got_joints.data(),
                                              got_arcs.data(), got_segments.data(), test, unsettled.data(), &got, nullptr),
                Status::Ok);
      const std::string what = test_support::describe(curve) + " n " + std::to_string(n) + " poses " +
                               std::to_string(poses) + (kernel == detail::PlacementKernel::Scalar ? " [scalar]" : "");
      EXPECT_EQ(std::memcmp(got_joints.data(), joints.data(), joints.size() * sizeof(Vec3)), 0) << what;
      EXPECT_EQ(std::memcmp(got_arcs.data(), arcs.data(), arcs.size() * sizeof(double)), 0) << what;
      EXPECT_EQ(got_segments, segments) << what;
      EXPECT_EQ(std::memcmp(&got.worst_bend, &expected.worst_bend, sizeof(double)), 0) << what;
      EXPECT_EQ(std::memcmp(&got.deviation, &expected.deviation, sizeof(double)), 0) << what;
      EXPECT_EQ(got.pose, expected.pose) << what;
      EXPECT_EQ(got.joint, expected.joint) << what;
      EXPECT_EQ(unsettled, unsettled_of(expected_places, poses, n)) << what;
    }
  }
  if (detail::avx2_placement_available()) EXPECT_EQ(fused_runs, 80);
}

TEST(EvaluationScan, OnePassTiesGoToTheFirstPoseAndJoint) {
  // A straight path up the rail: every bend of every pose is 0, so the fused pass (joints placed
  // tip first) must still name joint 0 of pose 0.
  const auto [arm, path, test] = straight_rail(141);
  std::vector<PathLocation> tips;
  for (int k = 60; k <= 140; ++k) tips.push_back(locate_point(path, k));
  const int poses = static_cast<int>(tips.size()), n = arm.num_links;
  MotionBuffers out(poses, n);
  for (const auto kernel : {detail::PlacementKernel::Automatic, detail::PlacementKernel::Scalar}) {
    BendScan got;
    ASSERT_EQ(detail::place_and_scan_motion(kernel, path, tips.data(), poses, n, arm.link_length, out.joints.data(),
                                            out.arcs.data(), out.segments.data(), test, out.unsettled.data(), &got,
                                            nullptr),
              Status::Ok);
    EXPECT_EQ(got.worst_bend, 0.0);
    EXPECT_EQ(got.pose, 0);
    EXPECT_EQ(got.joint, 0);
  }
}

TEST(EvaluationScan, OnePassNamesTheFirstPoseThatCannotBePlacedAsTheScalarKernel) {
  // Tips along a straight path, each far enough from its start but the last: the first pose that
  // cannot hold the arm is the last one, in a full register of four or a padded one, in the first
  // chunk of 64 poses or a later one, and either kernel names it.
  const auto [arm, path, test] = straight_rail(161);
  const int n = arm.num_links;
  for (const int poses : {1, 2, 3, 4, 5, 7, 61, 63, 64, 65, 66, 67, 68, 129}) {
    std::vector<PathLocation> tips;
    for (int p = 0; p + 1 < poses; ++p) tips.push_back(locate_arc(path, 79.0 - 0.25 * p));
    tips.push_back(locate_arc(path, 10.0));  // behind it the path is shorter than the arm (21)
    MotionBuffers out(poses, n);
    for (const auto kernel : {detail::PlacementKernel::Automatic, detail::PlacementKernel::Scalar}) {
      BendScan got;
      int failed = -1;
      EXPECT_EQ(detail::place_and_scan_motion(kernel, path, tips.data(), poses, n, arm.link_length, out.joints.data(),
                                              out.arcs.data(), out.segments.data(), test, out.unsettled.data(), &got,
                                              &failed),
                Status::ErrorPathTooShort)
          << poses << " poses";
      EXPECT_EQ(failed, poses - 1) << poses << " poses" << (kernel == detail::PlacementKernel::Scalar ? " [scalar]" : "");
    }
  }
}
