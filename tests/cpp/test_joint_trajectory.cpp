// Continuous joint commands: hand-made motions with known angles (closed form), both module
// models and both bend signs, and the paper-like guided motion.
#include <gtest/gtest.h>

#include <cmath>

#include "angle_motions.hpp"
#include "expect_outcome.hpp"
#include "snakeplan/joint_commands.hpp"
#include "snakeplan/kinematics.hpp"

using namespace snakeplan;
using namespace snakeplan::test_support;

namespace {

constexpr double kFk = 1e-9;

double largest_step(const JointTrajectory& t, int module, bool first) {
  double worst = 0.0;
  for (int k = 1; k < t.num_steps; ++k) {
    const double a = first ? t.first_at(k - 1, module) : t.second_at(k - 1, module);
    const double b = first ? t.first_at(k, module) : t.second_at(k, module);
    worst = std::max(worst, std::abs(b - a));
  }
  return worst;
}

}  // namespace

TEST(JointTrajectory, StraightModuleStartingToBendIsPrePositionedNotSnapped) {
  // Module 1 is straight for steps 0-4, then bends towards roll 100 deg; module 0 stays straight.
  const double roll = deg_to_rad(100.0);
  const AngleMotion m = motion_from_angles(ModuleModel::RollBend, 12, 3, [&](int k, int i, double* f, double* s) {
    *f = i == 1 ? roll : 0.0;
    *s = i == 1 ? std::max(0.0, 0.05 * (k - 4)) : (i == 2 ? 0.2 : 0.0);
  });
  // The per-pose commands snap: roll 0 while straight, then 100 deg (and module 2 counter-rolls).
  std::vector<double> theta(3), phi(3);
  compute_joint_angles(&m.motion.joints[4 * 4], 3, m.path.rail_direction, theta.data(), phi.data(), nullptr);
  EXPECT_EQ(phi[1], 0.0);
  const JointTrajectory t = trajectory_of(m, ModuleModel::RollBend, BendSign::Positive);
  for (int k = 0; k < t.num_steps; ++k) EXPECT_NEAR(t.first_at(k, 1), roll, 1e-9) << "step " << k;
  EXPECT_LT(largest_step(t, 2, true), 1e-9);  // no counter-roll downstream
  EXPECT_LT(forward_kinematics_error(t, m.motion, 1e9), kFk);
}

TEST(JointTrajectory, RailModuleStartingToBendHoldsItsFutureRoll) {
  const double roll = deg_to_rad(-130.0);
  const AngleMotion m = motion_from_angles(ModuleModel::RollBend, 10, 2, [&](int k, int i, double* f, double* s) {
    *f = i == 0 ? roll : 0.4;
    *s = i == 0 ? std::max(0.0, 0.1 * (k - 6)) : 0.3;
  });
  const JointTrajectory t = trajectory_of(m, ModuleModel::RollBend, BendSign::Positive);
  for (int k = 0; k < t.num_steps; ++k) {
    EXPECT_NEAR(t.first_at(k, 0), roll, 1e-9) << "step " << k;
    EXPECT_NEAR(t.first_at(k, 1), 0.4, 1e-9) << "step " << k;
  }
  EXPECT_LT(forward_kinematics_error(t, m.motion, 1e9), kFk);
}

// Module 1 bends along a fixed direction (roll 40 deg) with a signed bend going from +0.3 to
// -0.3 through exactly straight at step 10; module 2 keeps a fixed bend.
AngleMotion through_straight() {
  return motion_from_angles(ModuleModel::RollBend, 21, 3, [](int k, int i, double* f, double* s) {
    *f = i == 1 ? deg_to_rad(40.0) : (i == 2 ? 0.5 : 0.0);
    *s = i == 1 ? 0.03 * (10 - k) : (i == 2 ? 0.25 : 0.0);
  });
}

TEST(JointTrajectory, SignedBendPassesThroughStraightWithoutRolling) {
  const AngleMotion m = through_straight();
  const JointTrajectory t = trajectory_of(m, ModuleModel::RollBend, BendSign::Signed);
  for (int k = 0; k < t.num_steps; ++k) {
    EXPECT_NEAR(t.first_at(k, 1), deg_to_rad(40.0), 1e-9) << "step " << k;
    EXPECT_NEAR(t.second_at(k, 1), 0.03 * (10 - k), 1e-9) << "step " << k;
  }
  // The branch choice propagates: module 2 sees a continuous frame and does not roll either.
  for (int k = 0; k < t.num_steps; ++k) EXPECT_NEAR(t.first_at(k, 2), 0.5, 1e-9) << "step " << k;
  EXPECT_LT(forward_kinematics_error(t, m.motion, 1e9), kFk);
}

TEST(JointTrajectory, PositiveBendRollsHalfATurnSmoothlyThroughStraight) {
  const AngleMotion m = through_straight();
  const JointTrajectory t = trajectory_of(m, ModuleModel::RollBend, BendSign::Positive);
  for (int k = 0; k < t.num_steps; ++k) EXPECT_GE(t.second_at(k, 1), 0.0) << "step " << k;
  EXPECT_NEAR(t.first_at(0, 1), deg_to_rad(40.0), 1e-9);
  EXPECT_NEAR(std::abs(t.first_at(20, 1) - t.first_at(0, 1)), kPi, 1e-9);  // the half-turn
  // ... spread over steps 9-11 (smoothstep at the straight step), never a wrap.
  EXPECT_LT(largest_step(t, 1, true), kPi / 2 + 1e-9);
  // Module 1's half-turn turns module 2's frame: module 2 counter-rolls by a half-turn as well.
  EXPECT_NEAR(std::abs(t.first_at(20, 2) - t.first_at(0, 2)), kPi, 1e-9);
  EXPECT_LT(forward_kinematics_error(t, m.motion, 1e9), kFk);
}

TEST(JointTrajectory, UnwrapsRollPastHalfATurn) {
  // A bend direction turning steadily through 3 full turns: the roll keeps increasing.
  const AngleMotion m = motion_from_angles(ModuleModel::RollBend, 73, 2, [](int k, int i, double* f, double* s) {
    *f = i == 0 ? deg_to_rad(15.0 * k) : 0.0;
    *s = i == 0 ? 0.2 : 0.1;
  });
  for (BendSign sign : {BendSign::Positive, BendSign::Signed}) {
    const JointTrajectory t = trajectory_of(m, ModuleModel::RollBend, sign);
    for (int k = 0; k < t.num_steps; ++k) EXPECT_NEAR(t.first_at(k, 0), deg_to_rad(15.0 * k), 1e-9) << "step " << k;
    EXPECT_LT(forward_kinematics_error(t, m.motion, 1e9), kFk);
  }
}

TEST(JointTrajectory, SignedBranchFlipPropagatesDownTheChain) {
  // Module 0's bend direction reverses between steps 4 and 5 without a straight sample: the
  // positive module must roll half a turn in one step, the signed one flips its bend sign; the
  // flipped frame gives every later module the same local angles (no jump down the chain).
  const AngleMotion m = motion_from_angles(ModuleModel::RollBend, 10, 4, [](int k, int i, double* f, double* s) {
    *f = i == 0 ? 0.3 : 0.2 * i;
    *s = i == 0 ? 0.05 * (4.5 - k) : 0.15;
  });
  const JointTrajectory positive = trajectory_of(m, ModuleModel::RollBend, BendSign::Positive);
  EXPECT_NEAR(largest_step(positive, 0, true), kPi, 1e-9);
  const JointTrajectory t = trajectory_of(m, ModuleModel::RollBend, BendSign::Signed);
  EXPECT_LT(largest_step(t, 0, true), 1e-9);
  EXPECT_LT(t.second_at(9, 0), 0.0);
  for (int i = 1; i < 4; ++i) {
    EXPECT_LT(largest_step(t, i, true), 1e-9) << "module " << i;
    EXPECT_NEAR(t.first_at(9, i), 0.2 * i, 1e-9) << "module " << i;
  }
  EXPECT_LT(forward_kinematics_error(t, m.motion, 1e9), kFk);
  EXPECT_LT(forward_kinematics_error(positive, m.motion, 1e9), kFk);
}

TEST(JointTrajectory, PitchYawRecoversItsAnglesThroughZero) {
  // Pitch and yaw of every module swing through zero; the commands are the angles themselves.
  auto angles = [](int k, int i, double* f, double* s) {
    *f = 0.6 * std::sin(0.2 * k + i);
    *s = 0.5 * std::cos(0.15 * k + 2 * i);
  };
  const AngleMotion m = motion_from_angles(ModuleModel::PitchYaw, 40, 6, angles);
  const JointTrajectory t = trajectory_of(m, ModuleModel::PitchYaw, BendSign::Positive);
  for (int k = 0; k < t.num_steps; ++k)
    for (int i = 0; i < 6; ++i) {
      double f, s;
      angles(k, i, &f, &s);
      EXPECT_NEAR(t.first_at(k, i), f, 1e-9);
      EXPECT_NEAR(t.second_at(k, i), s, 1e-9);
    }
  EXPECT_LT(forward_kinematics_error(t, m.motion, 1e9), kFk);
}

TEST(JointTrajectory, RollBendForwardKinematicsMatchesThePaperModule) {
  const double first[3] = {0.3, -2.0, 1.0}, second[3] = {0.2, 0.4, -0.1};
  Vec3 a[4], b[4];
  forward_kinematics(ModuleModel::RollBend, 2.0, first, second, 3, 4.0, Vec3(1, 2, 3), Vec3(0, 0, 1), a);
  forward_kinematics(2.0, second, first, 3, 4.0, Vec3(1, 2, 3), Vec3(0, 0, 1), b);
  for (int j = 0; j < 4; ++j) EXPECT_LT((a[j] - b[j]).norm(), 1e-14);
}

TEST(JointTrajectory, GuidedMotionIsContinuousForBothModelsAndSigns) {
  Manipulator arm;
  BezierCurve curve;
  curve.control_points = {Vec3(0, 0, 0), Vec3(0, 0, 30), Vec3(40, 20, 40), Vec3(50, 30, 0)};
  GuidePath path;
  Motion motion;
  ASSERT_TRUE(compute_motion(BezierChain{{curve}}, arm, GuideOptions{}, 1.0, &path, &motion).ok());
  for (ModuleModel model : {ModuleModel::RollBend, ModuleModel::PitchYaw})
    for (BendSign sign : {BendSign::Positive, BendSign::Signed}) {
      JointTrajectoryOptions options;
      options.model = model;
      options.bend_sign = sign;
      JointTrajectory t;
      ASSERT_TRUE(compute_joint_trajectory(motion, path, arm, options, &t).ok());
      EXPECT_LT(forward_kinematics_error(t, motion, arm.effective_feed_limit()), kFk);
      for (int i = 0; i < arm.num_links; ++i) EXPECT_LT(largest_step(t, i, true), 0.5) << module_model_name(model);
    }
}

TEST(JointTrajectory, RejectsBadOptions) {
  const AngleMotion m = through_straight();
  JointTrajectoryOptions options;
  options.straight_tolerance = 0.1;
  JointTrajectory t;
  expect_error(compute_joint_trajectory(m.motion, m.path, m.arm, options, &t), Status::ErrorInvalidParameter,
               "straight_tolerance");
  options = {};
  options.model = static_cast<ModuleModel>(7);
  expect_error(compute_joint_trajectory(m.motion, m.path, m.arm, options, &t), Status::ErrorInvalidParameter, "model");
}
