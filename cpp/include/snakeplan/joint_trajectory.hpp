#pragma once
// Continuous joint commands over a whole motion. compute_joint_angles reads every pose on its
// own (roll in (-pi, pi], roll 0 while a module is straight), so a module's roll snaps when it
// starts to bend and wraps at +-pi. Here the commands of each module are chosen over the whole
// motion, module by module from the rail to the tip:
//  - angles are unwrapped (the 2 pi multiple nearest the previous step's value);
//  - while a roll-bend module is straight (bend <= straight_tolerance) its roll is free: it holds
//    the value it will need when it starts to bend, or moves smoothly (smoothstep in the tip's
//    arc) between the values before and after a straight stretch, never snapping;
//  - with BendSign::Signed the equivalent branch (phi + pi, -theta) is taken whenever it is
//    nearer the previous roll; the chosen angles define the next module's frame (a flipped branch
//    turns it by a half-turn), so the choice propagates down the chain;
//  - ModuleModel::PitchYaw modules (universal joints: a pitch about the frame's x axis, then a
//    yaw about the new y axis) have no free roll; their angles are unique for bends below 90 deg.
// forward_kinematics(model, ...) of the chosen angles reproduces the motion's joints.
#include "snakeplan/enum_names.hpp"
#include "snakeplan/motion.hpp"

namespace snakeplan {

/// How one module turns link i+1 relative to link i (the rail for module 0).
enum class ModuleModel : int {
  RollBend = 0,  ///< The paper's module: roll phi about the incoming axis, then bend theta about y.
  PitchYaw = 1,  ///< Universal joint: pitch alpha about x, then yaw beta about the new y.
};

/// Which bends a roll-bend module can make.
enum class BendSign : int {
  Positive = 0,  ///< theta >= 0 only (the paper's module).
  Signed = 1,    ///< Either way: (phi, theta) or (phi + pi, -theta), whichever rolls less.
};

/// Name tables (configuration reads 'roll-bend' or 'roll_bend'; module_model_name writes 'roll-bend').
inline constexpr std::array<EnumName<ModuleModel>, 2> kModuleModelNames{
    {{ModuleModel::RollBend, "roll_bend"}, {ModuleModel::PitchYaw, "pitch_yaw"}}};
inline constexpr std::array<EnumName<BendSign>, 2> kBendSignNames{
    {{BendSign::Positive, "positive"}, {BendSign::Signed, "signed"}}};

struct JointTrajectoryOptions {
  ModuleModel model = ModuleModel::RollBend;
  BendSign bend_sign = BendSign::Positive;  ///< Roll-bend modules only.
  double straight_tolerance = 1e-12;  ///< Bend (rad) at or below which a roll is free; in [0, 1e-6].
};

/// The commands of every module at every step of a motion. For roll-bend modules `first` is the
/// roll phi_i and `second` the bend theta_i; for pitch-yaw modules `first` is the pitch alpha_i
/// and `second` the yaw beta_i. Angles in radians, unwrapped.
struct JointTrajectory {
  int num_steps = 0;  ///< T
  int num_links = 0;  ///< n
  ModuleModel model = ModuleModel::RollBend;
  BendSign bend_sign = BendSign::Positive;
  double link_length = 0.0;
  Vec3 base_rest = Vec3::Zero();         ///< Base position at s = 0.
  Vec3 rail_direction = Vec3::UnitZ();
  std::vector<double> arc;     ///< T, tip arc from the entrance (the path parameter of the timing)
  std::vector<double> base_s;  ///< T, base rise
  std::vector<double> first;   ///< T x n, step-major
  std::vector<double> second;  ///< T x n, step-major

  double first_at(int step, int i) const { return first[step * num_links + i]; }
  double second_at(int step, int i) const { return second[step * num_links + i]; }
};

/// Rotation of one module from link i's frame to link i+1's frame (z = link direction).
Mat3 module_rotation(ModuleModel model, double first, double second) noexcept;

/// Forward kinematics for either module model: `first`/`second` hold n values, `joints` gets
/// n + 1 points. For RollBend this equals forward_kinematics(base_s, theta=second, phi=first).
void forward_kinematics(ModuleModel model, double base_s, const double* first, const double* second,
                        int num_links, double link_length, const Vec3& base_rest,
                        const Vec3& rail_direction, Vec3* joints) noexcept;

/// Where the arm is mounted and how long its links are: all a trajectory needs besides the poses.
struct ArmMount {
  Vec3 base_rest = Vec3::Zero();       ///< Base position at s = 0.
  Vec3 rail_direction = Vec3::UnitZ();  ///< Unit feed direction.
  double link_length = 1.0;
  double entrance_arc = 0.0;  ///< Arc position of the entrance on the guide (tip arc origin).
};

/// The continuous commands of `motion`; uses motion.joints, the tip's joint_arcs and base_s.
Outcome compute_joint_trajectory(const Motion& motion, const ArmMount& mount, const JointTrajectoryOptions& options,
                                 JointTrajectory* out);

/// The same for a motion computed on `path` for `arm` (the mount from the path).
Outcome compute_joint_trajectory(const Motion& motion, const GuidePath& path, const Manipulator& arm,
                                 const JointTrajectoryOptions& options, JointTrajectory* out);

/// The largest distance between the joints of `motion` and forward kinematics of `trajectory`,
/// over every step whose base is on the rail (s <= feed limit); a check for tests and verify.
double forward_kinematics_error(const JointTrajectory& trajectory, const Motion& motion, double feed_limit);

const char* module_model_name(ModuleModel model) noexcept;
const char* bend_sign_name(BendSign sign) noexcept;

}  // namespace snakeplan
