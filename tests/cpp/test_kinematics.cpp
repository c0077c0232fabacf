#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "random_paths.hpp"
#include "snakeplan/joint_commands.hpp"
#include "snakeplan/kinematics.hpp"
#include "snakeplan/motion.hpp"

using namespace snakeplan;

TEST(Kinematics, JointCommandsThenForwardKinematicsGiveTheSameJoints) {
  std::mt19937_64 rng(31337);
  for (int trial = 0; trial < 200; ++trial) {
    Manipulator arm;
    arm.num_links = 12 + trial % 5;
    arm.link_length = 5.0 + trial % 5;
    const BezierCurve curve = test_support::random_tank_curve(rng);
    GuidePath path;
    Motion motion;
    ASSERT_TRUE(compute_motion(BezierChain{{curve}}, arm, GuideOptions{}, 1.0, &path, &motion).ok());
    const int n = arm.num_links;
    const Vec3 base_rest = path.points[path.entrance_index] - arm.arm_length() * path.rail_direction;
    std::vector<Vec3> joints(n + 1);
    for (int k = 0; k < motion.num_steps; ++k) {
      // The round trip holds while the base is on the rail (the physical arm).
      if (motion.base_s[k] > arm.effective_feed_limit()) continue;
      forward_kinematics(motion.base_s[k], &motion.theta[k * n], &motion.phi_relative[k * n], n, arm.link_length,
                         base_rest, path.rail_direction, joints.data());
      for (int j = 0; j <= n; ++j)
        ASSERT_LT((joints[j] - motion.joint(k, j)).norm(), 1e-9)
            << test_support::describe(curve) << " n=" << n << " l=" << arm.link_length << " step " << k << " joint " << j;
    }
  }
}

TEST(Kinematics, ForwardThenJointCommandsRecoverRandomAngles) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> bend(0.01, 1.2), roll(-kPi + 1e-3, kPi - 1e-3), lift(0, 50);
  const int n = 16;
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<double> theta(n), phi(n), theta_back(n), phi_back(n), azimuth(n);
    for (int i = 0; i < n; ++i) { theta[i] = bend(rng); phi[i] = roll(rng); }
    std::vector<Vec3> joints(n + 1);
    const Vec3 rail = Vec3(0.1, -0.2, 1).normalized();
    forward_kinematics(lift(rng), theta.data(), phi.data(), n, 7.0, Vec3(1, 2, -3), rail, joints.data());
    compute_joint_angles(joints.data(), n, rail, theta_back.data(), phi_back.data(), azimuth.data());
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(theta_back[i], theta[i], 1e-9) << "joint " << i;
      EXPECT_NEAR(std::remainder(phi_back[i] - phi[i], 2 * kPi), 0.0, 1e-8) << "joint " << i;
      const Vec3 u = joints[i + 1] - joints[i];
      EXPECT_NEAR(azimuth[i], std::atan2(u.y(), u.x()), 1e-12);
    }
  }
}

TEST(Kinematics, BendingAngleIsEq6ArccosOfConsecutiveLinks) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0, 1);
  const int n = 10;
  std::vector<Vec3> joints(n + 1);
  joints[0] = Vec3::Zero();
  joints[1] = Vec3(0, 0, 1);
  for (int i = 2; i <= n; ++i) joints[i] = joints[i - 1] + Vec3(g(rng), g(rng), g(rng) + 2).normalized() * 3.0;
  std::vector<double> theta(n);
  compute_joint_angles(joints.data(), n, Vec3(0, 0, 1), theta.data(), nullptr, nullptr);
  EXPECT_NEAR(theta[0], 0.0, 1e-12);  // link 1 is on the rail
  for (int i = 1; i < n; ++i) {
    const Vec3 a = joints[i] - joints[i - 1], b = joints[i + 1] - joints[i];
    EXPECT_NEAR(theta[i], std::acos(a.dot(b) / (a.norm() * b.norm())), 1e-9);
  }
}

TEST(Kinematics, RollIsZeroOnAStraightArmAndPlanarBendsNeedOneRollOnly) {
  // A planar arc in the xz plane bending toward +x: the first module rolls to 0, the rest keep 0.
  const int n = 6;
  std::vector<Vec3> joints(n + 1);
  double heading = 0;
  joints[0] = Vec3::Zero();
  for (int i = 1; i <= n; ++i) {
    joints[i] = joints[i - 1] + 2.0 * Vec3(std::sin(heading), 0, std::cos(heading));
    heading += 0.2;
  }
  std::vector<double> theta(n), phi(n);
  compute_joint_angles(joints.data(), n, Vec3(0, 0, 1), theta.data(), phi.data(), nullptr);
  EXPECT_NEAR(theta[0], 0.0, 1e-12);
  EXPECT_NEAR(phi[0], 0.0, 1e-12);  // no bend, no roll
  for (int i = 1; i < n; ++i) {
    EXPECT_NEAR(theta[i], 0.2, 1e-12);
    EXPECT_NEAR(phi[i], 0.0, 1e-9) << "joint " << i;
  }
}
